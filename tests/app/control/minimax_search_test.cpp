// The rescue's minimax search (app/shaping/minimax_search.hpp) on margins with a closed-form
// answer: it finds the point where two competing margins are equal, each new point is asked
// for once, and stop() ends it.
#include "app/shaping/minimax_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rh1 {
namespace {

// Two limits traded along x0 (best where 0.8 - x0 = x0 - 0.2, at 0.5, both 0.3) and a third
// that wants x1 within 0.2 of 0.4
std::vector<double> margins(const std::vector<double>& x) {
  return {x[0] - 0.2, 0.8 - x[0], 0.5 - std::abs(x[1] - 0.4)};
}

double worst(const std::vector<double>& m) { return *std::min_element(m.begin(), m.end()); }

TEST(MinimaxSearchTest, FindsWhereTwoCompetingMarginsMeet) {
  const std::vector<double> x0 = {0.05, 0.9};  // first limit broken (-0.15), third nearly
  std::vector<std::vector<double>> asked;
  double best = worst(margins(x0));
  std::vector<double> best_x = x0;
  MinimaxSearchOptions options;
  options.max_evaluations = 80;
  options.stop_at = 10.0;  // never: run to its own convergence
  maximiseWorstMargin(
      x0, margins(x0), options,
      [&](const std::vector<double>& x) {
        asked.push_back(x);
        const std::vector<double> m = margins(x);
        if (worst(m) > best) {
          best = worst(m);
          best_x = x;
        }
        return m;
      },
      [] { return false; });
  EXPECT_NEAR(best, 0.3, 0.01);
  EXPECT_NEAR(best_x[0], 0.5, 0.02);
  EXPECT_LE(std::abs(best_x[1] - 0.4), 0.2 + 1e-9);
  EXPECT_LE(asked.size(), 80u);
  // x0 came with its margins; no point is asked for twice
  for (size_t i = 0; i < asked.size(); ++i) {
    EXPECT_NE(asked[i], x0);
    for (size_t k = 0; k < i; ++k) EXPECT_NE(asked[i], asked[k]);
    for (double v : asked[i]) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  }
}

TEST(MinimaxSearchTest, StopsWhenTold) {
  const std::vector<double> x0 = {0.05, 0.9};
  int asked = 0;
  MinimaxSearchOptions options;
  options.max_evaluations = 80;
  maximiseWorstMargin(
      x0, margins(x0), options,
      [&](const std::vector<double>& x) {
        ++asked;
        return margins(x);
      },
      [&] { return asked >= 5; });
  EXPECT_EQ(asked, 5);
}

TEST(MinimaxSearchTest, StopsAtTheMarginAskedFor) {
  const std::vector<double> x0 = {0.05, 0.9};
  double last = -1.0;
  MinimaxSearchOptions options;
  options.max_evaluations = 80;
  options.stop_at = 0.1;
  int asked = 0;
  maximiseWorstMargin(
      x0, margins(x0), options,
      [&](const std::vector<double>& x) {
        ++asked;
        const std::vector<double> m = margins(x);
        last = worst(m);
        return m;
      },
      [] { return false; });
  EXPECT_LT(asked, 80);
  EXPECT_GE(last, 0.1 - 1e-6);
}

}  // namespace
}  // namespace rh1
