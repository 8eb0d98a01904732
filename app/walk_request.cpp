#include "app/walk_request.hpp"

#include <cmath>

namespace rh1 {
namespace {
constexpr double kDeg = lag::kPi / 180.0;
constexpr double kSlopeProbe = 0.05;  // [m] half-distance of the slope probes
}  // namespace

lag::GaitParams gaitParams(const GaitSpec& gait, double home_com_height, double dt,
                           double toe_offset) {
  lag::GaitParams p;
  p.step_time_s = gait.step_time;
  p.double_support_s = gait.double_support;
  p.com_height_m = gait.com_height.value_or(home_com_height);
  p.swing_height_m = gait.swing_height;
  p.preview_s = gait.preview;
  p.dt_s = dt;
  p.toe_off.max_pitch_rad = gait.toe_off_deg * kDeg;
  p.toe_off.toe_offset_m = toe_offset;
  p.zmp_offset_x_m = gait.zmp_offset_x;
  return p;
}

std::vector<PlannedStep> expandSteps(const WalkSpec& walk) {
  std::vector<PlannedStep> out;
  for (const StepSpec& s : walk.steps) {
    PlannedStep p;
    p.params.lx = s.lx;
    p.params.ly = s.ly;
    p.params.lz = s.lz.value_or(0.0);
    p.params.yaw = s.yaw_deg * kDeg;
    p.params.roll = s.roll_deg.value_or(0.0) * kDeg;
    p.params.pitch = -s.pitch_deg.value_or(0.0) * kDeg;
    p.lz_given = s.lz.has_value();
    p.roll_given = s.roll_deg.has_value();
    p.pitch_given = s.pitch_deg.has_value();
    p.line = s.line;
    for (int r = 0; r < s.repeat; ++r) out.push_back(p);
  }
  return out;
}

void followTerrain(std::vector<PlannedStep>& steps, size_t first, const lag::FootPose& left0,
                   const lag::FootPose& right0, lag::Side first_swing,
                   const TerrainHeight& terrain) {
  // feet[0]: the first swing foot standing, feet[1]: the first support foot (lag's layout)
  std::vector<lag::FootPose> feet = {first_swing == lag::Side::kLeft ? left0 : right0,
                                     first_swing == lag::Side::kLeft ? right0 : left0};
  lag::Side side = first_swing;
  for (size_t n = 0; n < steps.size(); ++n) {
    const lag::FootPose& support = feet.back();
    lag::StepParams& p = steps[n].params;
    if (n >= first) {
      // where the sole lands on level ground, then the terrain under it
      lag::StepParams level = p;
      level.lz = 0;
      const lag::FootPose flat = lag::landingPose(support, level, side);
      const Eigen::Vector2d c = flat.p_W.head<2>();
      const double heading = flat.yaw();
      const Eigen::Vector2d fwd(std::cos(heading), std::sin(heading)), left(-fwd.y(), fwd.x());
      auto h = [&](const Eigen::Vector2d& q) { return terrain(q.x(), q.y()); };
      if (!steps[n].lz_given) p.lz = h(c) - support.p_W.z();
      const double rise_fwd =
          (h(c + kSlopeProbe * fwd) - h(c - kSlopeProbe * fwd)) / (2 * kSlopeProbe);
      const double rise_left =
          (h(c + kSlopeProbe * left) - h(c - kSlopeProbe * left)) / (2 * kSlopeProbe);
      if (!steps[n].pitch_given) p.pitch = -std::atan(rise_fwd);
      if (!steps[n].roll_given) p.roll = std::atan(rise_left);
    }
    feet.push_back(lag::landingPose(support, p, side));
    side = lag::opposite(side);
  }
}

lag::StepCommand stepCommand(const CommandEvent& c) {
  lag::StepCommand out;
  out.lx = c.lx;
  out.ly = c.ly;
  out.lz = c.lz;
  if (c.yaw_deg) out.yaw = *c.yaw_deg * kDeg;
  if (c.roll_deg) out.roll = *c.roll_deg * kDeg;
  if (c.pitch_deg) out.pitch = -*c.pitch_deg * kDeg;
  return out;
}

bool isClosingStep(const std::vector<PlannedStep>& steps, size_t index) {
  return index + 1 == steps.size() && steps[index].params.lx == 0 && steps[index].params.yaw == 0;
}

}  // namespace rh1
