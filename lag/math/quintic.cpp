#include "lag/math/quintic.hpp"

#include <algorithm>
#include <stdexcept>

namespace lag {

Quintic::Quintic(double duration_s, const QuinticState& start, const QuinticState& end)
    : duration_s_(duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("Quintic: duration must be > 0");

  // closed form from DESIGN.md with h = x_f − x_i and zone length τ
  const double tau = duration_s;
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;
  const double h = end.pos - start.pos;
  const double vi = start.vel, vf = end.vel;
  const double ai = start.acc, af = end.acc;
  w_[0] = start.pos;
  w_[1] = vi;
  w_[2] = 0.5 * ai;
  w_[3] = (20.0 * h - (8.0 * vf + 12.0 * vi) * tau - (3.0 * ai - af) * tau2) / (2.0 * tau3);
  w_[4] = (-30.0 * h + (14.0 * vf + 16.0 * vi) * tau + (3.0 * ai - 2.0 * af) * tau2) /
          (2.0 * tau3 * tau);
  w_[5] = (12.0 * h - 6.0 * (vf + vi) * tau - (ai - af) * tau2) / (2.0 * tau3 * tau2);
}

double Quintic::clamp(double t_s) const {
  return std::clamp(t_s, 0.0, duration_s_);
}

QuinticState Quintic::evaluate(double t_s) const {
  const double t = clamp(t_s);
  // Horner form of the polynomial and its first two derivatives
  QuinticState s;
  s.pos = w_[0] + t * (w_[1] + t * (w_[2] + t * (w_[3] + t * (w_[4] + t * w_[5]))));
  s.vel = w_[1] + t * (2.0 * w_[2] + t * (3.0 * w_[3] + t * (4.0 * w_[4] + t * 5.0 * w_[5])));
  s.acc = 2.0 * w_[2] + t * (6.0 * w_[3] + t * (12.0 * w_[4] + t * 20.0 * w_[5]));
  return s;
}

double Quintic::jerk(double t_s) const {
  const double t = clamp(t_s);
  return 6.0 * w_[3] + t * (24.0 * w_[4] + t * 60.0 * w_[5]);
}

TwoZoneQuintic::TwoZoneQuintic(double duration_s, const QuinticState& start,
                               const QuinticState& mid, const QuinticState& end)
    : first_(0.5 * duration_s, start, mid), second_(0.5 * duration_s, mid, end) {}

QuinticState TwoZoneQuintic::evaluate(double t_s) const {
  const double half = first_.duration();
  if (t_s < half) return first_.evaluate(t_s);
  return second_.evaluate(t_s - half);
}

}  // namespace lag
