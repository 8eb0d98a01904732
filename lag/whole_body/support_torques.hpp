// Joint torques of a planned motion on its supporting feet (the paper's Fig. 5), and the same
// computation as a per-tick feed-forward for the controller.
//
// The floating base has no actuator, so the six base rows of the inverse dynamics
//   M(q)·v̇ + C(q, v)·v + N(q) = [0; τ] + Σ_feet J_footᵀ·F_foot
// fix the total contact wrench. In single support the support foot carries all of it (unique).
// In double support it is split between the feet by weighted minimum norm,
//   min Σ |F_i|² / w_i  subject to  Σ F_i = the total (moved to one point),
// with each F_i taken at its own sole centre and the weights from where the total wrench's
// centre of pressure falls on the segment between the sole centres (w_right = s, w_left = 1 − s,
// s clamped to [0, 1]): the split moves continuously from one foot to the other as the ZMP
// does, equals single support at either end, and creates no internal (squeezing) wrench. The
// joint torques then follow from the joint rows. Joint damping is added (τ += d·q̇): the motor
// must overcome it (MuJoCo applies it as a passive force).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "lag/model/dynamics.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/model/kinematic_tree.hpp"
#include "lag/model/motion_rates.hpp"

namespace lag {

struct FootSites {
  int left = -1, right = -1;                             // tree sites at the sole centres
  static FootSites fromTree(const KinematicTree& tree);  // "l_sole", "r_sole"
};

struct SupportDynamics {
  Eigen::VectorXd tau;                  // [N·m] joint torques, tree joint order
  Vector6d F_left = Vector6d::Zero();   // (moment [N·m], force [N]) on the left sole, at its
  Vector6d F_right = Vector6d::Zero();  //   centre, world axes; likewise the right
  double right_share = 0.0;             // s: the right foot's weight in the split [0, 1]
  // [m] the total contact wrench's centre of pressure (the ZMP this motion really needs) on
  // the horizontal plane at the support height (the soles' heights weighted by the split);
  // the cart-table model's ZMP differs from it by the legs' angular momentum and the COM's
  // vertical motion
  Eigen::Vector2d cop_W = Eigen::Vector2d::Zero();
};

// Scratch space, reused from tick to tick (no allocation once sized).
struct SupportWorkspace {
  TreeKinematics kin;
  DynamicsWorkspace dyn;
  Eigen::VectorXd generalized;
};

// One tick: the torques that make the floating-base tree follow (v, v̇) at `config` on the
// feet of `support`. Needs a floating-base tree (throws std::invalid_argument otherwise).
// In double support `right_share` in [0, 1] (the plan's GaitSample::right_share) sets the
// split; negative: from the wrench's own centre of pressure, as above.
void feedForwardTorques(const KinematicTree& tree, const FootSites& feet,
                        const Configuration& config, const Eigen::VectorXd& v,
                        const Eigen::VectorXd& vd, SupportPhase support, SupportWorkspace& ws,
                        SupportDynamics& out, double right_share = -1.0);

// A whole planned motion, samples dt_s apart, rates by motionRates().
// right_shares: one per sample, or empty for the centre-of-pressure split.
std::vector<SupportDynamics> supportTorques(const KinematicTree& tree, const FootSites& feet,
                                            const std::vector<Configuration>& motion,
                                            const std::vector<SupportPhase>& support, double dt_s,
                                            const std::vector<double>& right_shares = {});
// The same with the motion's rates already computed (motionRates(tree, motion, dt_s)).
std::vector<SupportDynamics> supportTorques(const KinematicTree& tree, const FootSites& feet,
                                            const std::vector<Configuration>& motion,
                                            const MotionRates& rates,
                                            const std::vector<SupportPhase>& support,
                                            const std::vector<double>& right_shares = {});

}  // namespace lag
