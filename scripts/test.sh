#!/usr/bin/env bash
# Builds rh1bench, runs every unit/end-to-end test (ctest) and every scenario under
# scenarios/ (each in its own process, so one crash cannot hide the others' results).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 900

out=build/scenario-results
mkdir -p "$out"
passed=0 failed=0
failed_names=()
while IFS= read -r -d '' file; do
  if build/app/rh1bench run --quiet --out "$out" "$file"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    failed_names+=("$file")
  fi
done < <(find scenarios -name '*.xml' -print0 | sort -z)

for f in "${failed_names[@]}"; do echo "scenario not as expected: $f"; done
echo "scenarios: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
