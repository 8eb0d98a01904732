#include "app/plan/streamed_torques.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace rh1 {
namespace {

// samples between wake-ups of the worker, which trails the plan by up to this many: waking a
// sleeping thread costs tens of microseconds here, a tick's inverse dynamics a few (the shaping
// of a 13 s walk: 0.50-0.80 s with 16 samples a wake-up, 0.47 s with 128, 0.62 s on one thread)
constexpr std::size_t kBatch = 128;

}  // namespace

StreamedTorques::StreamedTorques(const lag::KinematicTree& tree, double dt_s,
                                 const std::vector<lag::GaitSample>& samples,
                                 const std::vector<lag::Configuration>& configs, Each each,
                                 bool threaded)
    : tree_(tree),
      feet_(lag::FootSites::fromTree(tree)),
      dt_s_(dt_s),
      samples_(samples),
      configs_(configs),
      sample_at_(samples.data()),
      config_at_(configs.data()),
      capacity_(std::min(samples.capacity(), configs.capacity())),
      each_(std::move(each)) {
  if (!tree.floating())
    throw std::invalid_argument("StreamedTorques: the tree's base must be floating");
  if (!(dt_s > 0)) throw std::invalid_argument("StreamedTorques: dt_s must be > 0");
  rates_.v.resize(capacity_);
  rates_.vd.resize(capacity_);
  if (threaded) worker_ = std::thread([this] { work(); });
}

StreamedTorques::~StreamedTorques() {
  if (!worker_.joinable()) return;
  tell(told_, true, /*abandon=*/true);
  worker_.join();
}

void StreamedTorques::tell(std::size_t count, bool last, bool abandon) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    published_ = count;
    last_ = last;
    abandon_ = abandon;
  }
  told_ = count;
  wake_.notify_one();
}

void StreamedTorques::published(std::size_t count) {
  if (count > capacity_)
    throw std::logic_error("StreamedTorques: more samples than the reserved capacity");
  if (count < told_ + kBatch) return;
  if (worker_.joinable()) {
    tell(count, false);
  } else {
    told_ = count;
    advance(count, false);
  }
}

void StreamedTorques::handOver(std::size_t k) {
  const lag::GaitSample& s = sample_at_[k];
  lag::SupportDynamics dynamics;  // fresh, as lag::supportTorques fills each
  lag::feedForwardTorques(tree_, feet_, config_at_[k], rates_.v[k], rates_.vd[k], s.support, ws_,
                          dynamics, s.right_share);
  each_(k, s, config_at_[k], rates_.v[k], dynamics);
}

// Sample k's central rates need sample k + 1; the first sample takes the second's rates and
// the last the one before it (lag::motionRates), so the ends wait for their neighbours.
void StreamedTorques::advance(std::size_t available, bool last) {
  for (; next_ + 1 < available; ++next_) {
    lag::centralRates(config_at_[next_ - 1], config_at_[next_], config_at_[next_ + 1], dt_s_,
                      rates_.v[next_], rates_.vd[next_]);
    if (next_ == 1) {
      rates_.v[0] = rates_.v[1];
      rates_.vd[0] = rates_.vd[1];
      handOver(0);
    }
    handOver(next_);
  }
  if (last && available >= 3) {
    rates_.v[available - 1] = rates_.v[available - 2];
    rates_.vd[available - 1] = rates_.vd[available - 2];
    handOver(available - 1);
  }
}

void StreamedTorques::work() {
  try {
    for (;;) {
      std::size_t available;
      bool last;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return last_ || published_ > next_ + 1; });
        if (abandon_) return;
        available = published_;
        last = last_;
      }
      advance(available, last);
      if (last) return;
    }
  } catch (...) {
    error_ = std::current_exception();
  }
}

void StreamedTorques::finish() {
  const std::size_t n = std::min(samples_.size(), configs_.size());
  if (n < 3) throw std::invalid_argument("StreamedTorques: needs 3 samples or more");
  if (n > capacity_)
    throw std::logic_error("StreamedTorques: more samples than the reserved capacity");
  if (!worker_.joinable()) {
    advance(n, true);
    return;
  }
  tell(n, true);
  worker_.join();
  if (error_) std::rethrow_exception(error_);
}

}  // namespace rh1
