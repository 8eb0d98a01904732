// The support a plan counts on, tick by tick: the part of each standing sole that bears on
// the ground, as the run's contacts will have it. Its margin to the ZMP the planned whole-body
// motion needs is the plan check's dynamic ZMP figure (WalkPlan::min_dynamic_zmp_margin).
#pragma once

#include <utility>

#include <Eigen/Core>

#include "lag/planning/foothold.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/whole_body/plan_checks.hpp"

namespace rh1 {

class PlannedSupport {
 public:
  // terrain and sole_ground must outlive this
  PlannedSupport(const lag::GroundHeight& terrain, const lag::FootholdOptions& sole_ground,
                 const lag::SoleRectangle& sole);

  // [m] how far inside the planned support `zmp` lies at `sample` (negative: outside). Call in
  // time order: a foot's rest pitch and bearing part come from where it last stood still.
  double margin(const lag::GaitSample& sample, const Eigen::Vector2d& zmp);

  // [m] With both feet down and one heel rising (before that foot's lift-off; not one lowering
  // after a landing on the toe), that sole bears on its toe line alone: how far
  // inside its own bearing part, along its length, the other sole's centre of pressure must
  // then be for the two to make `zmp` with the sample's split (negative: past an end, the
  // split and the ZMP cannot both hold). +inf where no heel is up. Call after margin().
  double toeBearingMargin(const lag::GaitSample& sample, const Eigen::Vector2d& zmp) const;

  // [m along the sole from its rectangle's centre] the part of the sole that bore where the
  // foot (0 left, 1 right) last stood still: all of it, or on one face of a convex edge (the
  // top of a ramp) only the part on that face
  std::pair<double, double> bearingPart(int side) const;

 private:
  void standsAt(int side, const lag::FootPose& foot);
  // [rad] how far the foot's pitch has turned from the ground's where it last stood still
  double turnedFromRest(int side, const lag::FootState& foot) const;
  // whether that turn has taken its heel off the ground
  bool heelUp(int side, const lag::FootState& foot) const;
  // [m] the point (x, y) from the sole rectangle's centre, on the ground plane, the foot at
  // X_W (FootPose::X_W(), formed once per foot: it costs three angle-axis rotations)
  Eigen::Vector2d solePoint(const Eigen::Isometry3d& X_W, double x, double y) const;

  struct Standing {
    bool known = false;
    Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
    double yaw = 0, pitch = 0;  // the ground's pitch: a foot pitched more is raising its heel
    std::pair<double, double> bearing;
  };
  const lag::GroundHeight& terrain_;
  const lag::FootholdOptions& sole_ground_;
  lag::SoleRectangle sole_;
  Standing standing_[2];
};

}  // namespace rh1
