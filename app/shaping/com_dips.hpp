// COM dips for the steps whose legs a gait leaves out of reach (<gait com_dips>, lag's
// GaitParams::com_dip_m): the last move of a shaping that ends refused and whose rules' values
// plan a foot out of reach (gait_shaper.cpp).
//
// Why not com_height: a long step stretches its legs only around its own double support (the
// lead leg forward at the landing, the trailing one back at the next lift-off, while the COM is
// still over the other foot). A lower com_height bends every knee of the walk for it: on flat
// ground a 0.27 m step from closed feet was 0.0 mm out of reach, and lowering the whole walk's
// COM into reach then broke an ankle's range (the rescue's -2.76 on 8 cm step-to stairs at
// 1.3 s steps). The dips are measured, not modelled: each plan says how far each step's legs
// go past thigh + shank, and the next deepens that step's dip by (excess + target) / 0.9.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "lag/planning/foothold.hpp"

namespace rh1 {

struct ComDipFit {
  int plans = 0;
  std::vector<double> dips_m;  // per step, as <gait com_dips> (empty: none needed)
  // [m] the worst hip-to-ankle distance past thigh + shank, before and with the dips
  double excess_before_m = 0.0, excess_after_m = 0.0;
  bool in_reach = true;  // with the dips, no planned ankle past its leg's full stretch
  bool kept = false;     // the walk's shaping uses them (it fits with them, not without)
  // shaped with them and refused all the same: what bound that shaping's best, and its score
  // (lag::bindingLimit, lag::shapingScore; empty: not shaped with them, or kept)
  std::string refused_binding;
  double refused_score = 0.0;
};

struct ComDipOptions {
  int rounds = 4;            // plans at most (0: no dips)
  double target_m = 0.002;   // [m] each leg kept this short of a straight knee
  double max_dip_m = 0.06;   // [m] no step's COM lower than this below its profile
};

// Plans `s` as it is (its shaping values set) at plan_dt_s; when a foot is out of reach, dips
// the COM at each step whose legs go past reach less target_m, by that excess over the share
// of a dip a stretched leg gains (kReachPerDip), and plans again, up to `rounds` plans. Leaves
// `s` untouched: the caller keeps dips_m when it will.
ComDipFit fitComDips(const Scenario& s, const mjModel* m, const RobotModel& robot,
                     const mjData* initial, const LagModel& lag_model, double plan_dt_s,
                     const lag::GroundHeight& terrain, const ComDipOptions& options = {});

}  // namespace rh1
