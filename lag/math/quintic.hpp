// Fifth-order polynomial with position, velocity and acceleration given at both ends
// (paper eqs. 3-10; eq. 10 as fixed in DESIGN.md).
#pragma once

namespace lag {

// position, velocity and acceleration of one coordinate at one instant
struct QuinticState {
  double pos = 0.0;
  double vel = 0.0;
  double acc = 0.0;
};

// φ(t) = w1 + w2·t + w3·t² + w4·t³ + w5·t⁴ + w6·t⁵ on [0, duration], t local to the zone.
class Quintic {
 public:
  // the quintic that leaves `start` at t = 0 and reaches `end` at t = duration_s (> 0)
  Quintic(double duration_s, const QuinticState& start, const QuinticState& end);

  double duration() const { return duration_s_; }

  // t_s is clamped to [0, duration]: the polynomial is not meant to be extrapolated
  QuinticState evaluate(double t_s) const;
  double jerk(double t_s) const;

  // coefficient w_k, k = 1..6, as the paper numbers them
  double coefficient(int k) const { return w_[k - 1]; }

 private:
  double clamp(double t_s) const;

  double duration_s_;  // [s]
  double w_[6];
};

// Two quintics joined at T/2 (paper eq. 4): zone 1 on [0, T/2), zone 2 on [T/2, T]. Both zones
// share the state `mid` at T/2, so the curve is C2 there (eqs. 11-13) by construction.
class TwoZoneQuintic {
 public:
  TwoZoneQuintic(double duration_s, const QuinticState& start, const QuinticState& mid,
                 const QuinticState& end);

  double duration() const { return 2.0 * first_.duration(); }

  // t_s in [0, T], clamped
  QuinticState evaluate(double t_s) const;

  const Quintic& zone(int j) const { return j == 1 ? first_ : second_; }

 private:
  Quintic first_;
  Quintic second_;
};

}  // namespace lag
