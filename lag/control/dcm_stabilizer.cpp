#include "lag/control/dcm_stabilizer.hpp"

#include <algorithm>
#include <cmath>

namespace lag {
namespace {

// p clamped into the sole rectangle (shrunk by the margin), in the sole's heading frame
Eigen::Vector2d clampToSole(const StabilizerGains& g, const FootPose& sole,
                            const Eigen::Vector2d& p) {
  const Eigen::Matrix2d R = rotationZ(sole.yaw()).topLeftCorner<2, 2>();
  Eigen::Vector2d local = R.transpose() * (p - sole.p_W.head<2>());
  local.x() = std::clamp(local.x(), -g.sole_half_length + g.sole_margin,
                         g.sole_half_length - g.sole_margin);
  local.y() =
      std::clamp(local.y(), -g.sole_half_width + g.sole_margin, g.sole_half_width - g.sole_margin);
  return sole.p_W.head<2>() + R * local;
}

// ankle (pitch, roll) torques that move the foot's centre of pressure by `shift` (world)
// under a normal force fz: toe-down pitch torque moves it forward, a right-edge-down roll
// torque moves it to the right
Eigen::Vector2d ankleTorques(const FootPose& sole, const Eigen::Vector2d& shift, double fz) {
  const Eigen::Matrix2d R = rotationZ(sole.yaw()).topLeftCorner<2, 2>();
  const Eigen::Vector2d local = R.transpose() * shift;
  return Eigen::Vector2d(fz * local.x(), -fz * local.y());
}

}  // namespace

StabilizerOutput stabilize(const StabilizerGains& g, double omega, const Eigen::Vector3d& p_com,
                           const Eigen::Vector3d& v_com, const Eigen::Vector3d& p_com_ref,
                           const Eigen::Vector3d& v_com_ref, const Eigen::Vector2d& zmp_ref,
                           const FootPose& left, const FootPose& right, SupportPhase support,
                           double fz_left, double fz_right, const Eigen::Matrix3d& R_W_torso,
                           double heading_ref, double pitch_ref) {
  StabilizerOutput out;
  const Eigen::Vector2d xi = (p_com + v_com / omega).head<2>();
  const Eigen::Vector2d xi_ref = (p_com_ref + v_com_ref / omega).head<2>();
  Eigen::Vector2d p_d = zmp_ref + g.k_dcm * (xi - xi_ref);
  out.zmp_wanted = p_d;

  // in single support the ZMP must stay on the supporting sole; in double support it is left
  // unclamped (the shift is split over both ankles, each limited by its own sole in physics)
  if (support == SupportPhase::kLeft) {
    p_d = clampToSole(g, left, p_d);
  } else if (support == SupportPhase::kRight) {
    p_d = clampToSole(g, right, p_d);
  }
  out.zmp_desired = p_d;

  // shifting every supporting foot's centre of pressure by the same amount shifts the total
  // ZMP by that amount, whatever the load split
  const Eigen::Vector2d shift = p_d - zmp_ref;
  if (support != SupportPhase::kRight) out.ankle_left = ankleTorques(left, shift, fz_left);
  if (support != SupportPhase::kLeft) out.ankle_right = ankleTorques(right, shift, fz_right);

  // torso tilt: R_W_torso against its plan, at the planned heading and lean
  const Eigen::Matrix3d R_ref = rotationFromRpy(Eigen::Vector3d(0.0, pitch_ref, heading_ref));
  const Eigen::AngleAxisd err(R_W_torso * R_ref.transpose());
  Eigen::Vector3d tilt = err.angle() * err.axis();
  tilt.z() = 0;  // heading is the plan's business
  tilt *= -g.attitude;
  if (tilt.norm() > g.max_attitude) tilt *= g.max_attitude / tilt.norm();
  if (tilt.norm() > 0)
    out.R_correction = Eigen::AngleAxisd(tilt.norm(), tilt.normalized()).toRotationMatrix();
  return out;
}

}  // namespace lag
