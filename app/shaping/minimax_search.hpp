// The worst of several margins, maximised with each margin a constraint of its own: NLopt's
// COBYLA over (x, t), maximising t subject to t <= margin_k(x) for every k. A search that
// reads only the worst margin (Subplex, CRS2) sees one kinked surface whose binding limit
// changes from point to point; COBYLA keeps a linear model of every margin, so it sees which
// limits a move trades against which. Gait shaping's rescue uses it (gait_shaper.cpp).
#pragma once

#include <functional>
#include <vector>

namespace rh1 {

struct MinimaxSearchOptions {
  double initial_step = 0.1;  // of each x, in its unit box [0, 1]
  int max_evaluations = 100;
  double stop_at = 1.0;       // done once the worst margin reaches this
  double xtol = 0.005;        // done once a step moves no x further than this
};

// Maximises min_k margins(x)[k] over x in [0, 1]^n from x0, whose margins are m0 (so x0 is not
// evaluated again). margins(x) is called once for each new point and must return as many
// margins as m0 has. After each call, stop() may end the search. The caller keeps its own best
// (the search's last point is not always its best).
void maximiseWorstMargin(const std::vector<double>& x0, const std::vector<double>& m0,
                         const MinimaxSearchOptions& options,
                         const std::function<std::vector<double>(const std::vector<double>&)>& margins,
                         const std::function<bool()>& stop);

}  // namespace rh1
