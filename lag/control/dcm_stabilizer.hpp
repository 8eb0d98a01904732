// Balance feedback on top of the planned motion, in the style of Kajita et al. (IROS 2010)
// and of DCM walking controllers:
//  - divergent component of motion ξ = c + ċ/ω (ω = √(g/Zc)); its error from the plan moves
//    the desired ZMP:  p_d = p_ref + k_dcm·(ξ − ξ_ref), kept inside the supporting soles;
//  - the ZMP shift becomes ankle torques on the supporting feet, Δτ = Fz × offset, Fz the
//    normal force the caller says each foot bears (the bench passes the measured load, at
//    most the planned one: a foot in the air gets no torque);
//  - the torso's tilt away from its planned attitude (upright, or leaning by the plan's pelvis
//    pitch) is returned as a pelvis correction for the leg IK, so the legs rotate the body back.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lag/footsteps/foot_pose.hpp"
#include "lag/planning/gait_planner.hpp"

namespace lag {

struct StabilizerGains {
  double k_dcm = 2.0;          // ZMP shift per DCM error [m/m]
  double attitude = 0.8;       // fraction of the torso tilt corrected through the legs
  double max_attitude = 0.15;  // [rad] clamp of that correction
  double sole_half_length = 0.11, sole_half_width = 0.065;  // [m] where the ZMP may go
  double sole_margin = 0.015;                               // [m] kept from the sole's edge
};

struct StabilizerOutput {
  Eigen::Vector2d zmp_desired = Eigen::Vector2d::Zero();  // [m] world
  // [m] world: p_ref + k_dcm·(ξ − ξ_ref) before it is kept on the supporting sole
  Eigen::Vector2d zmp_wanted = Eigen::Vector2d::Zero();
  // [N m] extra ankle pitch and roll torques, left and right (joint sign: pitch toe-down +,
  // roll right-edge-down +)
  Eigen::Vector2d ankle_left = Eigen::Vector2d::Zero(), ankle_right = Eigen::Vector2d::Zero();
  Eigen::Matrix3d R_correction = Eigen::Matrix3d::Identity();  // to apply to the pelvis target
};

StabilizerOutput stabilize(const StabilizerGains& gains, double omega, const Eigen::Vector3d& p_com,
                           const Eigen::Vector3d& v_com, const Eigen::Vector3d& p_com_ref,
                           const Eigen::Vector3d& v_com_ref, const Eigen::Vector2d& zmp_ref,
                           const FootPose& left, const FootPose& right, SupportPhase support,
                           double fz_left, double fz_right, const Eigen::Matrix3d& R_W_torso,
                           double heading_ref, double pitch_ref = 0.0);

}  // namespace lag
