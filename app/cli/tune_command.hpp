// `rh1bench tune FILE --out TUNED.xml`: a global derivative-free search (NLopt) of a
// scenario's shaping quantities for the widest worst-case margin of its plan (with
// --closed-loop, of the simulated walk's ZMP margin and torque ratio too), written out as
// explicit attributes.
#pragma once

#include <string>

namespace rh1 {

struct TuneArgs {
  std::string file, out;
  bool closed_loop = false;
  int budget = 0;      // plans (or runs) at most; 0: 150, with --closed-loop 40
  unsigned seed = 1;   // of the global search: the same seed gives the same result
};

// Exit codes as for `run`: 0 the tuned plan keeps every limit, 1 it still breaks one (the file
// is written all the same, with the best found), 2 bad input, 3 internal error.
int tuneCommand(const TuneArgs& args);

}  // namespace rh1
