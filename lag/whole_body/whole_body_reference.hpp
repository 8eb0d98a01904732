// From the planner's sample (COM, feet) to the robot's joint reference: the pelvis pose and
// all 21 joint angles, with the pelvis placed so that the whole model's COM — not a point
// mass — is where the plan puts it.
//
// - Pelvis orientation: heading the feet's mean yaw (the short way round), pitched by the
//   plan's lean (GaitSample::pelvis_pitch_rad; upright unless the gait leans into slopes).
// - Legs: analytic leg IK (leg_ik.hpp) from the pelvis to each planned sole pose.
// - Pelvis position: chord-Newton iterations on c(p) = COM of the tree with the pelvis at p
//   and the legs re-solved: p ← p + K⁻¹·(c* − c(p)), K ≈ ∂c/∂p from finite differences,
//   kept from call to call, updated along each step (Broyden) and refreshed when an iteration
//   fails to halve the error. The first p puts the COM where the last four solutions'
//   pelvis-frame COM extrapolates to, so most solves take one iteration. Only the
//   legs are re-posed in an iteration (moving_part_com.hpp), from their joints' cosines and
//   sines (legJointCosSin): the upper body's share of the COM is summed once per solve, and the
//   leg angles are solved once, at the final pelvis position.
// - Waist: its nominal angle — the pelvis already carries the heading, so the torso faces it.
// - Arms: nominal posture, shoulder pitch counter-swinging with the feet's fore-aft
//   separation (left arm forward when the right foot is ahead).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lag/footsteps/foot_pose.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/model/kinematic_tree.hpp"
#include "lag/model/leg_ik.hpp"
#include "lag/model/moving_part_com.hpp"

namespace lag {

// Which tree joints and sites play which part; found by the contract's names (DESIGN.md).
struct WholeBodyLayout {
  LegChain left, right;
  int waist_yaw = -1;
  int l_shoulder_pitch = -1, r_shoulder_pitch = -1;

  // throws std::invalid_argument naming what is missing or misarranged
  static WholeBodyLayout fromTree(const KinematicTree& tree);
};

struct WholeBodyParams {
  Eigen::VectorXd q_nominal;         // [rad] posture of the joints the legs do not set (n)
  double arm_swing_rad_per_m = 0.0;  // [rad/m] shoulder pitch per metre of foot separation
  double com_tolerance_m = 1e-7;     // [m] stop when |COM − target| is below this
  int max_iterations = 20;
};

struct WholeBodyReference {
  Configuration config;                               // pelvis pose X_WB and the n joint angles
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();  // [m] the model's COM at config
  double com_error_m = 0.0;                           // [m] |p_W_com − target|
  int iterations = 0;
  bool converged = false;
  LegIkResult left, right;
};

class WholeBodyReferenceSolver {
 public:
  // Keeps a reference to `tree`: it must outlive the solver.
  WholeBodyReferenceSolver(const KinematicTree& tree, WholeBodyLayout layout,
                           WholeBodyParams params);

  // pelvis_pitch_rad: the pelvis's pitch in its heading frame, positive leaning forward
  WholeBodyReference solve(const Eigen::Vector3d& p_W_com, const FootPose& left,
                           const FootPose& right, double pelvis_pitch_rad = 0.0);
  WholeBodyReference solve(const GaitSample& sample) {
    return solve(sample.p_W_com, sample.left.pose, sample.right.pose, sample.pelvis_pitch_rad);
  }
  // The same into `ref`, reusing its storage: no allocation once sized (the controller's tick).
  void solve(const Eigen::Vector3d& p_W_com, const FootPose& left, const FootPose& right,
             WholeBodyReference& ref, double pelvis_pitch_rad = 0.0);
  void solve(const GaitSample& sample, WholeBodyReference& ref) {
    solve(sample.p_W_com, sample.left.pose, sample.right.pose, ref, sample.pelvis_pitch_rad);
  }

  const WholeBodyLayout& layout() const { return layout_; }

 private:
  Eigen::Vector3d comWithPelvisAt(const Eigen::Vector3d& p_WB, WholeBodyReference& ref);
  Eigen::Vector3d predictedComInPelvis() const;
  void refreshChord(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& c, WholeBodyReference& ref);

  const KinematicTree& tree_;
  WholeBodyLayout layout_;
  WholeBodyParams params_;
  MovingPartCom com_;  // the legs move in the iteration; torso, waist and arms hold still
  std::vector<Eigen::Vector2d> leg_cos_sin_;  // per tree joint: (cos, sin) of its leg angle
  LegIkTarget target_left_, target_right_;    // the planned soles, prepared once per solve
  // [m] the COM in the pelvis frame at the last four solutions, the newest first
  std::array<Eigen::Vector3d, 4> p_BC_last_;
  Eigen::Matrix3d K_inv_ = Eigen::Matrix3d::Identity();   // chord: (∂c/∂p)⁻¹
  bool have_chord_ = false;
};

}  // namespace lag
