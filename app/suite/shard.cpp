#include "app/suite/shard.hpp"

#include <cctype>
#include <climits>
#include <cstdlib>

#include "app/core/errors.hpp"

namespace rh1 {
namespace {

// A positive decimal integer with nothing around it, or -1.
long positiveInteger(const std::string& text) {
  if (text.empty() || text.size() > 9) return -1;
  for (char c : text)
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
  const long v = std::strtol(text.c_str(), nullptr, 10);
  return v >= 1 ? v : -1;
}

}  // namespace

Shard parseShard(const std::string& text) {
  const size_t slash = text.find('/');
  const long k = slash == std::string::npos ? -1 : positiveInteger(text.substr(0, slash));
  const long n = slash == std::string::npos ? -1 : positiveInteger(text.substr(slash + 1));
  if (k < 1 || n < 1 || k > n) {
    throw InputError("", "--shard '" + text +
                             "': expected K/N with 1 <= K <= N (e.g. 2/4 for the second of "
                             "four shards)");
  }
  return {static_cast<int>(k), static_cast<int>(n)};
}

std::vector<size_t> shardPositions(size_t total, const Shard& shard) {
  std::vector<size_t> positions;
  for (size_t i = static_cast<size_t>(shard.index - 1); i < total;
       i += static_cast<size_t>(shard.count))
    positions.push_back(i);
  return positions;
}

std::string shardLabel(const std::optional<Shard>& shard) {
  return shard ? " (shard " + shard->text() + ")" : "";
}

}  // namespace rh1
