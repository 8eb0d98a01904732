#include "lag/gait/toe_off.hpp"

#include <algorithm>
#include <cmath>

#include "lag/math/quintic.hpp"

namespace lag {
namespace {

// 0 → 1 over [0, 1] with zero slope and curvature at both ends
const Quintic kRise(1.0, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
double smoothstep(double u) {
  return kRise.evaluate(u).pos;
}

// s = t / T; the rise begins at s0 = −lead / T (0 without a lead)
double bump(double s, double s0, const ToeOff& p) {
  if (s <= s0 || s >= p.end_fraction) return 0;
  if (s < p.peak_fraction) return smoothstep((s - s0) / (p.peak_fraction - s0));
  return 1 - smoothstep((s - p.peak_fraction) / (p.end_fraction - p.peak_fraction));
}

FootPose turnAboutToe(const FootPose& flat, double theta, double toe_offset) {
  const Eigen::Matrix3d R = flat.R_W();
  const Eigen::Vector3d toe = flat.p_W + R * Eigen::Vector3d(toe_offset, 0, 0);
  const Eigen::Matrix3d R_new =
      R * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
  FootPose out;
  out.p_W = toe + R_new * Eigen::Vector3d(-toe_offset, 0, 0);
  // roll, pitch, yaw of R_new = Rz·Ry·Rx, keeping the unwrapped heading
  const double pitch = std::asin(std::clamp(-R_new(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R_new(2, 1), R_new(2, 2));
  const double yaw = std::atan2(R_new(1, 0), R_new(0, 0));
  out.rpy = Eigen::Vector3d(roll, pitch, flat.yaw() + wrapAngle(yaw - flat.yaw()));
  return out;
}

}  // namespace

FootState applyToeOff(const FootState& flat, double t_s, double T_s, const ToeOff& p) {
  if (p.max_pitch_rad == 0 || T_s <= 0) return flat;
  const double s0 = -std::max(p.lead_s, 0.0) / T_s;
  auto theta = [&](double t) {
    const double lift = bump(t / T_s, s0, p), landing = bump((T_s - t) / T_s, s0, p);
    if (!p.reversed) return p.max_pitch_rad * lift;
    if (!p.stance_heel_rise) return p.max_pitch_rad * landing;
    // both: smooth, either share where the other is 0, never past the peak
    return p.max_pitch_rad * (1.0 - (1.0 - lift) * (1.0 - landing));
  };
  FootState out = flat;
  out.pose = turnAboutToe(flat.pose, theta(t_s), p.toe_offset_m);
  // rates: the flat rates plus those of the turn, by a central difference of the turn alone
  constexpr double h = 1e-5;  // [s]
  const FootPose a = turnAboutToe(flat.pose, theta(t_s - h), p.toe_offset_m);
  const FootPose b = turnAboutToe(flat.pose, theta(t_s + h), p.toe_offset_m);
  out.v_W += (b.p_W - a.p_W) / (2 * h);
  out.rpy_rate += (b.rpy - a.rpy) / (2 * h);
  return out;
}

}  // namespace lag
