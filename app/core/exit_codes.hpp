// What rh1bench's exit status means, the same for every subcommand, so that CI and scripts
// can tell a failed walk from a bad file from a broken bench.
#pragma once

namespace rh1::exit_code {

constexpr int kOk = 0;         // done, and every verdict is as expected
constexpr int kFailed = 1;     // a verdict is not as expected (a walk failed, a regression)
constexpr int kBadInput = 2;   // the input cannot be used: a malformed file, an unwritable path
constexpr int kInternal = 3;   // the bench itself failed: a crash, a missing tool

}  // namespace rh1::exit_code
