// The Rh-1 as MuJoCo compiles it, floating and with its base welded, for checking lag's
// kinematics and dynamics against mj_kinematics, mj_jac*, mj_fullM and mj_rne.
#pragma once

#include <random>
#include <string>

#include <Eigen/Core>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/world/robot_model.hpp"
#include "lag/model/kinematic_tree.hpp"

namespace rh1::testing {

std::string rh1ModelPath();

// rh1.xml with the floor added (world_builder's loadModelFile): free-floating pelvis.
ModelPtr loadFloatingRh1();
// That model with its robot description, lag model and home posture.
struct FloatingRh1 {
  ModelPtr model = loadFloatingRh1();
  RobotModel robot = readRobotModel(model.get(), "rh1.xml");
  LagModel lag = buildLagModel(model.get(), "rh1.xml");
  lag::Configuration home = lagConfiguration(lag, model->key_qpos + robot.home_key * model->nq);
};
// rh1.xml without its <freejoint> (and the keyframe that sized qpos for it), compiled from
// memory: the pelvis welded where the model puts it.
ModelPtr loadFixedBaseRh1();

// A random configuration: base anywhere within 1 m, any orientation; joints uniform in
// [lo − margin, hi + margin] of each range ([−π, π] for an unlimited joint).
lag::Configuration randomConfiguration(const lag::KinematicTree& tree, std::mt19937& rng,
                                       double margin_rad = 0.0);
Eigen::VectorXd randomVector(int n, double scale, std::mt19937& rng);

// max |a − b| / max(1, max |b|): a relative error that stays meaningful near zero
double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

}  // namespace rh1::testing
