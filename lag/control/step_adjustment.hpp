// Stepping strategy: where the flying foot should land to catch the robot after a push.
//
// The ankles alone can move the ZMP only inside the stance sole, and Rh-1's ankle roll is
// rated 17.6 N·m: a 5 N·s shove saturates them. The divergent component of motion (DCM,
// ξ = c + ċ/ω) of a linear inverted pendulum grows as e^{ωt} about a fixed ZMP, so an error
// e of ξ against the plan now is e·e^{ωt} at touchdown, t from now. Moving the landing (and
// with it the next ZMP reference) by that much lets the next support absorb it, as in
// capture-point stepping (Pratt et al. 2006; Englsberger et al. 2011).
#pragma once

#include <optional>

#include <Eigen/Core>

namespace lag {

struct StepAdjustmentGains {
  // [m] DCM error (now) that moves a landing: above what walking itself leaves (a few mm,
  // which e^{ωt} would blow up twelve-fold at lift-off), below a 5 N·s push's (about 3 cm)
  double trigger_m = 0.012;
  // share of the predicted error the landing moves by: the replanned COM reference also
  // heads for the moved foot, so the whole error would overcorrect
  double gain = 0.6;
  double resolution_m = 0.01;   // [m] a landing moves in changes no finer than this
  double min_time_s = 0.15;     // [s] no change this close to touchdown
  double max_forward_m = 0.10;  // [m] along the heading, either way
  double max_outward_m = 0.10;  // [m] away from the stance foot
  double max_inward_m = 0.03;   // [m] towards it (the soles must not meet)
};

// The further horizontal shift (world) to give the flying foot's landing, or nothing.
// `dcm_error_W`: ξ − ξ_ref now; `t_to_landing_s`: time left in the swing; `heading`: of the
// walk [rad]; `applied_W`: the shift already given to this landing; `swing_is_left`: which
// foot flies (its outward side is +y of the heading for the left foot).
// `keep_backward_move`: a landing already moved back along the heading is not brought forward
// again. The prediction e·e^{ωt} shrinks with the time left once the stance ankle holds the
// error, though the error itself stays: pushed backwards 10 N·s, the landing moved back 9 cm
// by 4.40 s and came forward again to 7 cm by 4.50 s; the foot landed 4 cm ahead of the stance
// foot with the DCM at the landed sole's heel (a fall). Only for the step a push comes in: kept in the steps after it, a push
// from the left met 0 mm of ZMP margin two steps later.
std::optional<Eigen::Vector2d> landingAdjustment(const StepAdjustmentGains& g, double omega,
                                                 const Eigen::Vector2d& dcm_error_W,
                                                 double t_to_landing_s, double heading,
                                                 const Eigen::Vector2d& applied_W,
                                                 bool swing_is_left,
                                                 bool keep_backward_move = false);

}  // namespace lag
