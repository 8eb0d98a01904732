// The plan as a CSV, one row per tick, for plotting and for comparing plans.
#pragma once

#include <string>
#include <vector>

#include "app/plan/walk_plan.hpp"
#include "app/world/robot_model.hpp"

namespace rh1 {

// One gait quantity as the walk uses it (the shaping's choice or the file's value), for the
// plan CSV's shape_<attribute> columns.
struct GaitValue {
  std::string attribute;
  double value = 0.0;
};

// Plan CSV (DESIGN.md), then the step number and one shape_<attribute> column per gait value:
// the same on every row, since the shaping chooses one set of values per walk; with COM dips
// (<gait com_dips>, one per step), shape_com_dip: the dip of the step whose dip covers the row
// (lag::comDipStep). Throws InputError when the file cannot be written.
void writePlanCsv(const std::string& path, const WalkPlan& plan, const RobotModel& robot,
                  const std::vector<GaitValue>& gait = {},
                  const std::vector<double>& com_dips = {});

}  // namespace rh1
