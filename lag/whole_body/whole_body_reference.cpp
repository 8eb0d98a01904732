#include "lag/whole_body/whole_body_reference.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace lag {
namespace {

std::vector<int> legJoints(const WholeBodyLayout& layout) {
  std::vector<int> joints(layout.left.joints.begin(), layout.left.joints.end());
  joints.insert(joints.end(), layout.right.joints.begin(), layout.right.joints.end());
  return joints;
}

}  // namespace

WholeBodyLayout WholeBodyLayout::fromTree(const KinematicTree& tree) {
  WholeBodyLayout l;
  l.left = LegChain::fromTree(tree, legJointNames("l_"), "l_sole");
  l.right = LegChain::fromTree(tree, legJointNames("r_"), "r_sole");
  l.waist_yaw = tree.requireJoint("waist_yaw");
  l.l_shoulder_pitch = tree.requireJoint("l_shoulder_pitch");
  l.r_shoulder_pitch = tree.requireJoint("r_shoulder_pitch");
  return l;
}

WholeBodyReferenceSolver::WholeBodyReferenceSolver(const KinematicTree& tree,
                                                   WholeBodyLayout layout, WholeBodyParams params)
    : tree_(tree),
      layout_(std::move(layout)),
      params_(std::move(params)),
      com_(tree, legJoints(layout_)),
      leg_cos_sin_(static_cast<size_t>(tree.numJoints()), Eigen::Vector2d(1.0, 0.0)) {
  if (params_.q_nominal.size() == 0) params_.q_nominal = Eigen::VectorXd::Zero(tree.numJoints());
  if (params_.q_nominal.size() != tree.numJoints())
    throw std::invalid_argument("WholeBodyParams::q_nominal needs one angle per tree joint");
  if (!(params_.com_tolerance_m > 0) || params_.max_iterations < 1)
    throw std::invalid_argument("WholeBodyParams: tolerance and iterations must be positive");
  // first guess of the COM in the pelvis frame: the nominal posture with the pelvis at rest
  Configuration c;
  c.q = params_.q_nominal;
  c.X_WB.setIdentity();
  TreeKinematics kin;
  forwardKinematics(tree_, c, kin, /*with_screws=*/false);
  p_BC_last_.fill(centerOfMass(tree_, kin) - kin.X_WB.translation());
}

Eigen::Vector3d WholeBodyReferenceSolver::predictedComInPelvis() const {
  // the COM drifts in the pelvis frame as smoothly as the legs move: the cubic through the
  // last four solutions lands within the tolerance more often than not, where the last
  // solution alone is a step behind (a change of posture far from the last ones, after a
  // jump of the sampled time, falls back to the last)
  constexpr double kMaxPrediction_m = 0.002;
  const auto& h = p_BC_last_;
  const Eigen::Vector3d cubic = 4.0 * h[0] - 6.0 * h[1] + 4.0 * h[2] - h[3];
  return (cubic - h[0]).norm() < kMaxPrediction_m ? cubic : h[0];
}

Eigen::Vector3d WholeBodyReferenceSolver::comWithPelvisAt(const Eigen::Vector3d& p_WB,
                                                          WholeBodyReference& ref) {
  // the COM needs the leg joints' cosines and sines only: the angles wait for the final pelvis
  ref.config.X_WB.translation() = p_WB;
  legJointCosSin(layout_.left, ref.config.X_WB, target_left_, leg_cos_sin_);
  legJointCosSin(layout_.right, ref.config.X_WB, target_right_, leg_cos_sin_);
  return com_.at(ref.config.X_WB, leg_cos_sin_);
}

void WholeBodyReferenceSolver::refreshChord(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& c,
                                            WholeBodyReference& ref) {
  // forward differences: K needs only to be near ∂c/∂p for the chord iteration to contract
  constexpr double kStep = 1e-5;  // [m]
  Eigen::Matrix3d K;
  for (int a = 0; a < 3; ++a)
    K.col(a) = (comWithPelvisAt(p_WB + kStep * Eigen::Vector3d::Unit(a), ref) - c) / kStep;
  K_inv_ = K.inverse();
  have_chord_ = true;
}

WholeBodyReference WholeBodyReferenceSolver::solve(const Eigen::Vector3d& p_W_com,
                                                   const FootPose& left, const FootPose& right,
                                                   double pelvis_pitch_rad) {
  WholeBodyReference ref;
  solve(p_W_com, left, right, ref, pelvis_pitch_rad);
  return ref;
}

void WholeBodyReferenceSolver::solve(const Eigen::Vector3d& p_W_com, const FootPose& left,
                                     const FootPose& right, WholeBodyReference& ref,
                                     double pelvis_pitch_rad) {
  ref.iterations = 0;
  target_left_ = legIkTarget(layout_.left, left.X_W());
  target_right_ = legIkTarget(layout_.right, right.X_W());

  // pelvis heading the feet's mean yaw, upright or leaning by the plan's pitch
  const double heading = left.yaw() + 0.5 * wrapAngle(right.yaw() - left.yaw());
  ref.config.X_WB.setIdentity();
  ref.config.X_WB.linear() = rotationFromRpy(Eigen::Vector3d(0.0, pelvis_pitch_rad, heading));

  // waist and arms: nominal, shoulders counter-swinging with the feet
  ref.config.q = params_.q_nominal;
  const Eigen::Vector3d d_W = right.p_W - left.p_W;
  const double ahead_m = (rotationZ(heading).transpose() * d_W).x();  // right foot ahead of left
  ref.config.q[layout_.l_shoulder_pitch] -= params_.arm_swing_rad_per_m * ahead_m;
  ref.config.q[layout_.r_shoulder_pitch] += params_.arm_swing_rad_per_m * ahead_m;
  com_.setPosture(ref.config.q);

  // pelvis position: chord-Newton on the model's COM, from the predicted COM offset
  Eigen::Vector3d p = p_W_com - ref.config.X_WB.linear() * predictedComInPelvis();
  Eigen::Vector3d c = comWithPelvisAt(p, ref);
  double error = (p_W_com - c).norm();
  while (error > params_.com_tolerance_m && ref.iterations < params_.max_iterations) {
    if (!have_chord_) refreshChord(p, c, ref);
    const Eigen::Vector3d p_next = p + K_inv_ * (p_W_com - c);
    const Eigen::Vector3d c_next = comWithPelvisAt(p_next, ref);
    const double error_next = (p_W_com - c_next).norm();
    ++ref.iterations;
    if (error_next > 0.5 * error) have_chord_ = false;  // slow: refresh K at the next step
    // Broyden's update of K⁻¹ along the step just taken (Sherman–Morrison): K follows the
    // posture between refreshes for free, and the iteration keeps contracting fast
    const Eigen::Vector3d dp = p_next - p, K_inv_dc = K_inv_ * (c_next - c);
    const double along = dp.dot(K_inv_dc);
    if (std::abs(along) > 1e-30)
      K_inv_ += (dp - K_inv_dc) * (dp.transpose() * K_inv_) / along;
    p = p_next;
    c = c_next;
    error = error_next;
  }
  // the legs' angles at the final pelvis position (where the last evaluation put it)
  ref.left = solveLegIk(tree_, layout_.left, ref.config.X_WB, target_left_);
  ref.right = solveLegIk(tree_, layout_.right, ref.config.X_WB, target_right_);
  setLegAngles(layout_.left, ref.left, ref.config.q);
  setLegAngles(layout_.right, ref.right, ref.config.q);
  ref.p_W_com = c;
  ref.com_error_m = error;
  ref.converged = error <= params_.com_tolerance_m;
  for (size_t i = p_BC_last_.size() - 1; i > 0; --i) p_BC_last_[i] = p_BC_last_[i - 1];
  p_BC_last_[0] = ref.config.X_WB.linear().transpose() * (c - p);
}

}  // namespace lag
