// `rh1bench merge [--junit OUT.xml] [--out DIR] [--csv OUT.csv] [--envelope OUT.json] IN...`:
// combines the outputs of shards. IN may be JUnit files (*.xml, merged into --junit), report
// directories (their files copied into --out), sweep CSVs (*.csv, merged into --csv) and
// envelope JSONs (*.json, merged into --envelope, with the polar plot beside it as OUT.png). A
// testcase, file or variant found in two inputs is an error: shards never overlap.
#pragma once

#include <string>
#include <vector>

namespace rh1 {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string junit;
  std::string out_dir;
  std::string csv;
  std::string envelope;
};

// Exit code: 0 merged, 2 bad input (unreadable/malformed input, overlap, unwritable output).
int mergeCommand(const MergeArgs& args);

}  // namespace rh1
