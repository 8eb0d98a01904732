// Where rh1bench finds the files it ships with (the Rh-1 model, the plot scripts):
// share/rh1bench under the installation prefix, beside bin/. The build tree mirrors that
// layout (build/share/rh1bench), so the same lookup serves a build and an installation and no
// source path is compiled into the binary.
#pragma once

#include <string>

namespace rh1 {

// The path of `relative` (e.g. "mjcf/rh1.xml") under share/rh1bench, searched from the
// running executable's folder up to three levels. When it is nowhere, the nearest candidate,
// so that the error reading it names where it was looked for.
std::string sharedFile(const std::string& relative);

}  // namespace rh1
