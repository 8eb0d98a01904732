// How a command that runs scenarios as children (suite, sweep, envelope) ends when something
// throws: one line on stderr and the exit code the command's header promises.
#pragma once

#include <functional>
#include <string>

namespace rh1 {

// Runs `command` and returns its exit code. What it throws becomes a line on stderr and a
// code: InputError 2 (bad input), Interrupted 128+signal ("interrupted (signal N);
// <unwritten>", e.g. "no CSV written": the user learns what the interrupt cost), any other
// exception 3 (internal).
int guardCommand(const std::string& unwritten, const std::function<int()>& command);

}  // namespace rh1
