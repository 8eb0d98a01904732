// The plan's rates and predicted torques (lag::motionRates, lag::supportTorques), computed on a
// second thread while the plan is still being made, and handed tick by tick, in time order, to
// what the plan check makes of them (on that thread too).
//
// Why: a plan check is made of two halves of about equal cost, the plan itself (the preview
// controller, its look-ahead and the whole-body reference, tick by tick and in order) and the
// inverse dynamics of every tick, which needs only its tick and the two beside it. Gait shaping
// makes tens of plans per walk, one after the other, and on this machine's second core the
// inverse dynamics of one tick runs while the plan makes the next. The figures are the same
// bits as the one-thread functions': the same arithmetic on the same inputs, in the same order.
// Without a thread (planThreads() == 1, see plan_threads.hpp) the same work is done on the
// caller's, as the samples are published.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "lag/model/kinematic_tree.hpp"
#include "lag/model/motion_rates.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/whole_body/support_torques.hpp"

namespace rh1 {

class StreamedTorques {
 public:
  // Called on the worker for k = 0, 1, 2, ... in order: sample k and its configuration (the
  // callee must not index the vectors, which the caller is still filling), its rates (nv) and
  // its dynamics (lag::feedForwardTorques with the sample's support and right share), which
  // the callee may take from.
  using Each = std::function<void(std::size_t k, const lag::GaitSample& sample,
                                  const lag::Configuration& config, const Eigen::VectorXd& v,
                                  lag::SupportDynamics& dynamics)>;

  // `samples` and `configs` are the plan's, filled by the caller in step; both must already
  // hold the capacity for every sample they will get (so that they never move while the worker
  // reads them), and outlive this. The worker reads their elements through data(), never the
  // vectors themselves, which push_back changes. threaded: on a second thread, else on the caller's (in
  // published() and finish()). Throws std::invalid_argument for a tree without a floating base
  // or dt_s <= 0.
  StreamedTorques(const lag::KinematicTree& tree, double dt_s,
                  const std::vector<lag::GaitSample>& samples,
                  const std::vector<lag::Configuration>& configs, Each each, bool threaded);
  // stops the worker, without handing over what is left, if finish() was not called (an
  // exception, a plan of fewer than 3 samples)
  ~StreamedTorques();
  StreamedTorques(const StreamedTorques&) = delete;
  StreamedTorques& operator=(const StreamedTorques&) = delete;

  // The first `count` samples and configurations are final (call after each push_back; past
  // the capacity the vectors have moved already, and this throws std::logic_error).
  void published(std::size_t count);

  // Waits until `each` has had every sample (the samples now in `samples`: at least 3), with
  // the rates and torques lag::motionRates and lag::supportTorques give them. Rethrows what the
  // worker (or `each`) threw.
  void finish();

 private:
  // the worker's side: samples [0, count) are final; last: no more come; abandon: stop now
  void tell(std::size_t count, bool last, bool abandon = false);
  void work();
  // hands over every sample before available - 1 (each needs its successor); last: all
  void advance(std::size_t available, bool last);
  void handOver(std::size_t k);

  const lag::KinematicTree& tree_;
  const lag::FootSites feet_;
  const double dt_s_;
  const std::vector<lag::GaitSample>& samples_;     // the caller's side only (size())
  const std::vector<lag::Configuration>& configs_;  //   likewise
  const lag::GaitSample* const sample_at_;          // their elements, for the worker
  const lag::Configuration* const config_at_;
  const std::size_t capacity_;
  const Each each_;

  std::size_t next_ = 1;  // the next sample whose central rates are due
  lag::MotionRates rates_;
  lag::SupportWorkspace ws_;

  std::mutex mutex_;
  std::condition_variable wake_;
  std::size_t published_ = 0;  // guarded by mutex_
  bool last_ = false;          // guarded: no more samples come
  bool abandon_ = false;       // guarded: stop without handing over the rest
  std::size_t told_ = 0;       // the caller's side: the count last passed to the worker
  std::exception_ptr error_;  // set by the worker, read by the caller after the join
  std::thread worker_;
};

}  // namespace rh1
