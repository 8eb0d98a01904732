#include "app/plan/terrain_moves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rh1 {

void countTerrainMove(double asked_lx, double fitted_lx, TerrainMoves& moves) {
  ++moves.steps;
  const double move = std::abs(fitted_lx - asked_lx);
  if (move >= kMovedStep_m) ++moves.moved;
  moves.largest_m = std::max(moves.largest_m, move);
  if (std::abs(asked_lx) >= kAskedStep_m && std::abs(fitted_lx) < kInPlace_m) ++moves.marking_time;
}

std::string terrainMovesText(const TerrainMoves& t) {
  char text[256];
  int n = std::snprintf(text, sizeof(text),
                        "%d of %d landings moved along their step (the largest %.3f m)", t.moved,
                        t.steps, t.largest_m);
  if (t.marking_time > 0 && n > 0 && n < static_cast<int>(sizeof(text)))
    std::snprintf(text + n, sizeof(text) - static_cast<size_t>(n),
                  "; %d step%s asked to go %.0f cm or more left in place beside the other foot",
                  t.marking_time, t.marking_time == 1 ? "" : "s", 100 * kAskedStep_m);
  return text;
}

std::string terrainMovesWarning(const TerrainMoves& t) {
  if (!t.followed || t.marking_time == 0) return {};
  char text[256];
  std::snprintf(text, sizeof(text),
                "terrain following left %d of the %d steps in place beside the other foot, each "
                "asked to go %.0f cm or more: the walk judged is shorter than the one written "
                "(rh1bench plan --csv gives the feet)",
                t.marking_time, t.steps, 100 * kAskedStep_m);
  return text;
}

}  // namespace rh1
