#!/usr/bin/env bash
# Installs every Debian package rh1bench needs and builds it into build/.
# Idempotent; run as root (or with sudo available) on a fresh Debian 12 machine.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libqhull-dev   # MuJoCo 2.2; its CMake config names qhull's include dir
  libeigen3-dev libtinyxml2-dev libcli11-dev nlohmann-json3-dev
  googletest libgtest-dev libbenchmark-dev
  libosmesa6-dev ffmpeg        # off-screen rendering and H.264 encoding
  python3-matplotlib python3-numpy
  chromium libpng-dev          # the HTML report's browser test (headless) and its screenshot check
  libnlopt-cxx-dev             # derivative-free search for rh1bench tune
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

scripts/build.sh
