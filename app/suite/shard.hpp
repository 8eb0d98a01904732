// Deterministic split of a sorted list over N machines: `--shard K/N` (1-based K) takes the
// items at positions K-1, K-1+N, K-1+2N, ... (round-robin). The shards are disjoint, their
// union is the list, and their sizes differ by at most one.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rh1 {

struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N

  bool contains(size_t position) const {
    return static_cast<int>(position % static_cast<size_t>(count)) == index - 1;
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Parses "K/N" with 1 <= K <= N; throws InputError naming the flag.
Shard parseShard(const std::string& text);

// The positions of `total` items that belong to `shard`, ascending.
std::vector<size_t> shardPositions(size_t total, const Shard& shard);

// " (shard K/N)" for the summary lines of suite, sweep and envelope; "" for a whole run.
std::string shardLabel(const std::optional<Shard>& shard);

}  // namespace rh1
