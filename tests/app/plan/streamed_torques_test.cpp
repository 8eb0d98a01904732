// The plan check's rates and torques made on a second thread while the plan is made must be
// the one-thread functions' to the bit, handed over in time order, and a failure on the worker
// must reach the caller.
#include "app/plan/streamed_torques.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "app/world/world_builder.hpp"
#include "lag/whole_body/two_stage_planner.hpp"
#include "lag/whole_body/whole_body_reference.hpp"

namespace rh1 {
namespace {

// the parameter: on a second thread, or on the caller's
class Streamed : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    model_ = loadModelFile(std::string(RH1_SOURCE_DIR) + "/mjcf/rh1.xml");
    robot_ = readRobotModel(model_.get(), "rh1.xml");
    lag_ = std::make_unique<LagModel>(buildLagModel(model_.get(), "rh1.xml"));
    const lag::Configuration home =
        lagConfiguration(*lag_, model_->key_qpos + robot_.home_key * model_->nq);
    lag::WholeBodyParams params;
    params.q_nominal = home.q;
    lag::WholeBodyReferenceSolver solver(lag_->tree, lag::WholeBodyLayout::fromTree(lag_->tree),
                                         params);
    // four 0.15 m steps of 0.8 s with a heel-rising toe-off, at the 4 ms of gait shaping
    lag::GaitParams gait;
    gait.dt_s = 0.004;
    gait.step_time_s = 0.8;
    gait.double_support_s = 0.2;
    gait.com_height_m = 0.7527;
    gait.toe_off.max_pitch_rad = 0.2;
    gait.toe_off.lead_s = 0.05;
    lag::WalkRequest walk;
    walk.left0.p_W = {0.045, 0.09, 0};
    walk.right0.p_W = {0.045, -0.09, 0};
    walk.p_W_com0 = {0.0148, 0, 0.7527};
    for (int i = 0; i < 4; ++i) walk.steps.push_back({0.15, 0.18});
    walk.steps.push_back({0.0, 0.18});
    lag::TwoStagePlanner planner(gait, walk, std::nullopt);
    while (!planner.finished()) {
      samples_.push_back(planner.step());
      configs_.push_back(solver.solve(samples_.back()).config);
    }
    dt_s_ = gait.dt_s;
  }

  ModelPtr model_;
  RobotModel robot_;
  std::unique_ptr<LagModel> lag_;
  std::vector<lag::GaitSample> samples_;
  std::vector<lag::Configuration> configs_;
  double dt_s_ = 0;
};

TEST_P(Streamed, GivesTheOneThreadRatesAndTorquesToTheBitInTimeOrder) {
  ASSERT_GT(samples_.size(), 500u);
  std::vector<lag::SupportPhase> support;
  std::vector<double> shares;
  for (const auto& s : samples_) {
    support.push_back(s.support);
    shares.push_back(s.right_share);
  }
  const lag::MotionRates rates = lag::motionRates(lag_->tree, configs_, dt_s_);
  const std::vector<lag::SupportDynamics> expected = lag::supportTorques(
      lag_->tree, lag::FootSites::fromTree(lag_->tree), configs_, rates, support, shares);

  // fed one sample at a time, as the plan makes them
  std::vector<lag::GaitSample> samples;
  std::vector<lag::Configuration> configs;
  samples.reserve(samples_.size());
  configs.reserve(configs_.size());
  std::vector<size_t> order;
  std::vector<Eigen::VectorXd> v, tau;
  std::vector<Eigen::Vector2d> cop;
  StreamedTorques streamed(lag_->tree, dt_s_, samples, configs,
                           [&](size_t k, const lag::GaitSample& sample,
                               const lag::Configuration& config, const Eigen::VectorXd& vk,
                               lag::SupportDynamics& d) {
                             // the tick's own sample and configuration
                             EXPECT_EQ(sample.t_s, samples_[k].t_s);
                             EXPECT_TRUE(config.q == configs_[k].q);
                             order.push_back(k);
                             v.push_back(vk);
                             tau.push_back(std::move(d.tau));
                             cop.push_back(d.cop_W);
                           },
                           GetParam());
  for (size_t k = 0; k < samples_.size(); ++k) {
    samples.push_back(samples_[k]);
    configs.push_back(configs_[k]);
    streamed.published(samples.size());
  }
  streamed.finish();

  ASSERT_EQ(order.size(), samples_.size());
  for (size_t k = 0; k < order.size(); ++k) {
    ASSERT_EQ(order[k], k);
    // exact: the same arithmetic on the same inputs
    ASSERT_TRUE(v[k] == rates.v[k]) << "tick " << k;
    ASSERT_TRUE(tau[k] == expected[k].tau) << "tick " << k;
    ASSERT_TRUE(cop[k] == expected[k].cop_W) << "tick " << k;
  }
}

TEST_P(Streamed, AFailureOnTheWorkerReachesTheCaller) {
  std::vector<lag::GaitSample> samples = samples_;
  std::vector<lag::Configuration> configs = configs_;
  StreamedTorques streamed(lag_->tree, dt_s_, samples, configs,
                           [](size_t k, const lag::GaitSample&, const lag::Configuration&,
                              const Eigen::VectorXd&, lag::SupportDynamics&) {
                             if (k == 300) throw std::runtime_error("tick 300");
                           },
                           GetParam());
  EXPECT_THROW(
      {
        try {
          // on the caller's thread it is thrown here, on a second one by finish()
          streamed.published(samples.size());
          streamed.finish();
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "tick 300");
          throw;
        }
      },
      std::runtime_error);
}

TEST_P(Streamed, RefusesTooFewSamplesAndMoreThanItsCapacity) {
  std::vector<lag::GaitSample> samples(samples_.begin(), samples_.begin() + 2);
  std::vector<lag::Configuration> configs(configs_.begin(), configs_.begin() + 2);
  int handed = 0;
  {
    StreamedTorques streamed(lag_->tree, dt_s_, samples, configs,
                             [&](size_t, const lag::GaitSample&, const lag::Configuration&,
                                 const Eigen::VectorXd&, lag::SupportDynamics&) { ++handed; },
                             GetParam());
    streamed.published(2);
    EXPECT_THROW(streamed.published(samples.capacity() + 1), std::logic_error);
    EXPECT_THROW(streamed.finish(), std::invalid_argument);
  }  // and the worker stops without a finish
  EXPECT_EQ(handed, 0);
}

TEST_P(Streamed, StopsWithoutFinishingWhenTheCallerGivesUp) {
  // the caller's loop threw after two batches: what was handed over stays, in order, and the
  // worker stops without the rest (nor a last sample of its own)
  std::vector<lag::GaitSample> samples;
  std::vector<lag::Configuration> configs;
  samples.reserve(samples_.size());
  configs.reserve(configs_.size());
  std::vector<size_t> order;
  {
    StreamedTorques streamed(lag_->tree, dt_s_, samples, configs,
                             [&](size_t k, const lag::GaitSample&, const lag::Configuration&,
                                 const Eigen::VectorXd&, lag::SupportDynamics&) {
                               order.push_back(k);
                             },
                             GetParam());
    for (size_t k = 0; k < 300; ++k) {
      samples.push_back(samples_[k]);
      configs.push_back(configs_[k]);
      streamed.published(samples.size());
    }
  }
  for (size_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
  // the worker was last told of 256 samples (two batches of 128): tick 255, whose successor it
  // never saw, is not handed over as though it were the walk's last
  EXPECT_LE(order.size(), 255u);
  if (!GetParam()) {
    EXPECT_EQ(order.size(), 255u);  // on the caller's thread: all it was told
  }
}

INSTANTIATE_TEST_SUITE_P(OnTwoThreadsAndOnOne, Streamed, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& param) {
                           return param.param ? "Threaded" : "OnTheCallers";
                         });

}  // namespace
}  // namespace rh1
