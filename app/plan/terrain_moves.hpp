// What terrain following did to a walk's steps as the file writes them: `plan` prints it, and
// `run`'s summary and report carry it, so that a walk the fit shortened is seen to be judged on
// the walk it became.
#pragma once

#include <string>

namespace rh1 {

// Counted over the steps as written (follow only): the landings moved along their step by
// kMovedStep_m or more and the largest such move [m], and the steps asked to go
// kAskedStep_m or more that were left within kInPlace_m of the other foot (marking time).
struct TerrainMoves {
  bool followed = false;
  int steps = 0, moved = 0, marking_time = 0;
  double largest_m = 0.0;
};

inline constexpr double kMovedStep_m = 0.005;
inline constexpr double kAskedStep_m = 0.02;
inline constexpr double kInPlace_m = 0.01;

// Counts one step: asked lx, and the lx the fit gave it.
void countTerrainMove(double asked_lx, double fitted_lx, TerrainMoves& moves);

// "6 of 12 landings moved along their step (the largest 0.060 m); 4 steps asked to go 2 cm
// or more left in place beside the other foot"
std::string terrainMovesText(const TerrainMoves& moves);

// For a walk terrain following shortened into marking time: what a user is warned of (empty
// otherwise). The verdict stays the judges': the walk that was simulated is the one judged.
std::string terrainMovesWarning(const TerrainMoves& moves);

}  // namespace rh1
