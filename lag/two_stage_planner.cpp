#include "lag/two_stage_planner.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

namespace lag {
namespace {

constexpr double kRestPosition_m = 1e-4;
constexpr double kRestVelocity_mps = 1e-4;
constexpr double kRestAcceleration_mps2 = 1e-3;

// (v_WB_W, ω_WB_B, q̇) from a to b, dt apart
void rateBetween(const Configuration& a, const Configuration& b, double dt, Eigen::VectorXd& v) {
  const Eigen::Index n = a.q.size();
  v.resize(6 + n);
  v.head<3>() = (b.X_WB.translation() - a.X_WB.translation()) / dt;
  const Eigen::AngleAxisd turn(a.X_WB.rotation().transpose() * b.X_WB.rotation());
  v.segment<3>(3) = turn.angle() * turn.axis() / dt;
  v.tail(n) = (b.q - a.q) / dt;
}

}  // namespace

// The first stage one horizon ahead, its whole-body motion, and the second preview stage.
struct TwoStagePlanner::Lookahead {
  Lookahead(const GaitPlanner& first, const WholeBodyModel& m)
      : model(m),
        ahead(first),
        solver(*m.tree, m.layout, m.params),
        second(first.cartTable(), first.gains()),
        errors(static_cast<int>(first.gains().Gp.size()) + 1) {
    second.reset(Eigen::Vector2d::Zero());
  }

  // the multibody ZMP error of the middle of three first-stage samples
  Eigen::Vector2d error(int middle) {
    const double dt = ahead.params().dt_s;
    const Configuration& a = config[(middle + 2) % 3];
    const Configuration& c = config[middle];
    const Configuration& b = config[(middle + 1) % 3];
    rateBetween(a, b, 2 * dt, v);
    rateBetween(c, b, dt, v_next);
    rateBetween(a, c, dt, v_prev);
    vd = (v_next - v_prev) / dt;
    feedForwardTorques(*model.tree, model.feet, c, v, vd, sample[middle].support, ws, dyn,
                       sample[middle].right_share);
    return sample[middle].zmp_ref_W - dyn.cop_W;
  }

  // plans the next first-stage sample; returns the error of the one before it
  Eigen::Vector2d advance() {
    newest = (newest + 1) % 3;
    sample[newest] = ahead.step();
    config[newest] = solver.solve(sample[newest]).config;
    return error((newest + 2) % 3);
  }

  WholeBodyModel model;
  GaitPlanner ahead;
  WholeBodyReferenceSolver solver;
  PreviewController second;
  PreviewWindow errors;  // e(k), ..., e(k + N)
  GaitSample sample[3];  // a ring of the look-ahead's last three samples
  Configuration config[3];
  int newest = 0;
  SupportWorkspace ws;
  SupportDynamics dyn;
  Eigen::VectorXd v, v_next, v_prev, vd;
};

TwoStagePlanner::TwoStagePlanner(const GaitParams& params, const WalkRequest& walk,
                                 std::optional<WholeBodyModel> model)
    : now_(params, walk) {
  if (!model) return;
  if (model->tree == nullptr || !model->tree->floating())
    throw std::invalid_argument("TwoStagePlanner: the whole-body model needs a floating tree");
  lookahead_ = std::make_unique<Lookahead>(now_, *model);
  restartLookahead();
}

TwoStagePlanner::~TwoStagePlanner() = default;

void TwoStagePlanner::restartLookahead() {
  Lookahead& la = *lookahead_;
  la.ahead = now_;
  // the ring starts at the sample before now (the walk's start: now itself, at rest)
  GaitSample first = have_last_ ? last_ : la.ahead.step();
  la.newest = 0;
  la.sample[0] = first;
  la.config[0] = la.solver.solve(first).config;
  la.sample[2] = la.sample[0];
  la.config[2] = la.config[0];
  if (!have_last_) {
    // e(0) needs samples 0, 0 (at rest before the start) and 1
    la.errors.set(0, la.advance());
  } else {
    la.advance();  // sample k; its error needs k + 1
  }
  const int size = la.errors.size();
  for (int i = have_last_ ? 0 : 1; i < size; ++i) la.errors.set(i, la.advance());
}

GaitSample TwoStagePlanner::step() {
  GaitSample s = now_.step();
  last_ = s;
  have_last_ = true;
  if (!lookahead_) return s;
  Lookahead& la = *lookahead_;
  s.p_W_com.head<2>() += la.second.position();
  s.v_W_com.head<2>() += la.second.velocity();
  s.a_W_com.head<2>() += la.second.acceleration();
  la.second.update(la.errors.xs(), la.errors.ys());
  la.errors.push(la.advance());
  return s;
}

void TwoStagePlanner::replaceFutureSteps(std::vector<StepParams> steps) {
  now_.replaceFutureSteps(std::move(steps));
  if (lookahead_) restartLookahead();
}

void TwoStagePlanner::shiftSwingLanding(const Eigen::Vector2d& shift) {
  now_.shiftSwingLanding(shift);
  if (lookahead_) restartLookahead();
}

bool TwoStagePlanner::finished() const {
  if (!now_.finished()) return false;
  if (!lookahead_) return true;
  const PreviewController& c = lookahead_->second;
  return c.position().norm() < kRestPosition_m && c.velocity().norm() < kRestVelocity_mps &&
         c.acceleration().norm() < kRestAcceleration_mps2;
}

Eigen::Vector2d TwoStagePlanner::zmpError() const {
  return lookahead_ ? lookahead_->errors.front() : Eigen::Vector2d::Zero();
}

}  // namespace lag
