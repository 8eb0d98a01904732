// "When nothing fits, say what would": for a walk whose plan breaks a limit even shaped, the
// nearest change of the user's own quantities that the planner finds to fit. Three directions
// are tried, each over the same plan check `run` makes (shaped as `run` shapes), by bisection
// (the terrain's after a scan down in tenths):
// shorter steps (every lx and yaw scaled, and every ly's distance from the standing width, on
// flat ground only: scaled footholds on terrain would walk somewhere else), lower terrain
// (followed terrain only: every height scaled, each candidate its own world) and slower steps
// (step_time and double_support scaled, up to 2×).
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario.hpp"

namespace rh1 {

struct NearestFit {
  bool found = false;
  // e.g. "steps of 0.180 m fit (the longest asked: 0.190 m)", or what was tried
  std::string text;
};

// `scenario` as parsed (shaping is applied to each candidate as `run` would). `initial`: the
// placed start state. Costs up to 12 shaped plans; call it only for a plan that breaks a limit.
// `progress`: a bar on stderr while the candidates are planned, for a person watching (drawn
// only on a terminal outside CI, ProgressBar::wanted).
NearestFit findNearestFit(const Scenario& scenario, const mjModel* m, const RobotModel& robot,
                          const mjData* initial, const LagModel& lag_model, bool progress = false);

}  // namespace rh1
