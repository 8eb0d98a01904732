#include "lag/planning/com_height.hpp"

#include <stdexcept>
#include <utility>

namespace lag {
namespace {

// level 0: over the first support; level i: over P^i (feet[i + 1]); the last over both feet
std::vector<double> comLevels(const std::vector<Footstep>& feet, int n, double z_W_com0_m,
                              double com_height_m) {
  if (static_cast<int>(feet.size()) != n + 2) {
    throw std::invalid_argument("ComHeightProfile: need numSteps + 2 footsteps");
  }
  std::vector<double> levels;
  levels.reserve(n + 1);
  for (int i = 0; i < n; ++i) levels.push_back(feet[i + 1].pose.p_W.z() + com_height_m);
  const double z_final =
      n == 0 ? z_W_com0_m - com_height_m : 0.5 * (feet[n].pose.p_W.z() + feet[n + 1].pose.p_W.z());
  levels.push_back(z_final + com_height_m);
  return levels;
}

}  // namespace

ComHeightProfile::ComHeightProfile(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                                   double z_W_com0_m, double com_height_m, double lag_s,
                                   std::vector<double> dips_m)
    : profile_(schedule, z_W_com0_m,
               comLevels(feet, schedule.numSteps(), z_W_com0_m, com_height_m), lag_s),
      schedule_(schedule),
      dips_m_(std::move(dips_m)) {
  for (double d : dips_m_)
    if (!(d >= 0.0 && d < com_height_m))
      throw std::invalid_argument("ComHeightProfile: a COM dip must be in [0, com_height)");
}

QuinticState ComHeightProfile::at(double t_s) const {
  QuinticState z = profile_.at(t_s);
  if (dips_m_.empty()) return z;
  const int n = comDipStep(schedule_.at(t_s), schedule_.singleSupportTime());
  if (n < 1 || n > static_cast<int>(dips_m_.size()) || dips_m_[n - 1] == 0.0) return z;
  const double half = 0.5 * schedule_.stepTime();
  const double bottom_s = schedule_.doubleSupportBegin(n) + 0.5 * schedule_.doubleSupportTime();
  const double t_local = t_s - (bottom_s - half);  // in [0, step_time) of the dip
  if (t_local < 0.0 || t_local >= 2.0 * half) return z;
  const QuinticState level{0.0, 0.0, 0.0}, bottom{-dips_m_[n - 1], 0.0, 0.0};
  const QuinticState dip = t_local < half ? Quintic(half, level, bottom).evaluate(t_local)
                                          : Quintic(half, bottom, level).evaluate(t_local - half);
  z.pos += dip.pos;
  z.vel += dip.vel;
  z.acc += dip.acc;
  return z;
}

int comDipStep(const Phase& phase, double single_support_s) {
  switch (phase.kind) {
    case PhaseKind::kStart:
      return 0;
    case PhaseKind::kSingle:
      return phase.t_s < 0.5 * single_support_s ? phase.step - 1 : phase.step;
    case PhaseKind::kDouble:
      return phase.step;
    case PhaseKind::kEnd:
      return phase.t_s < 0.5 * single_support_s ? phase.step : phase.step + 1;
  }
  return 0;
}

}  // namespace lag
