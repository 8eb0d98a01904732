// Height of the COM plane, following the support foot over stairs and ramps.
#pragma once

#include <vector>

#include "lag/footsteps/footsteps.hpp"
#include "lag/gait/gait_schedule.hpp"
#include "lag/math/quintic.hpp"
#include "lag/gait/support_profile.hpp"

namespace lag {

// The cart-table model keeps the COM at Zc above the support (eqs. 16-17). When the support
// height changes from P^{n-1} to P^n (Lz ≠ 0), the COM height moves by the same amount along a
// quintic with zero velocity and acceleration at both ends, over one step_time centred on the
// double support of step n: from mid single support on the old foot to mid single support on
// the new one (a SupportProfile). Spreading the change over a whole step keeps the vertical
// acceleration small (a 6 cm stair in 0.8 s peaks at 0.5 m/s²), so the table's constant-Zc
// assumption nearly holds; the price is that the COM is up to half a rise below or above Zc
// around the landing. At the start the height moves from the given COM height to Zc above the
// first support; at the end it settles at Zc above the mean height of the final feet.
//
// lag_s > 0 moves a rise later and a descent earlier by lag_s (SupportProfile). Why: centred on
// the double support, half of a stair's rise happens before the trailing foot lifts, and that
// foot, still on the lower tread, must reach down to the ground from a hip already 3 cm higher
// (on 6 cm stairs it ran out of reach). Stepping down, the lead foot must reach the lower
// tread, so the COM goes down before it lands.
//
// dips_m[n − 1] > 0 lowers the COM by that much at the middle of step n's double support, in a
// dip from the middle of step n's single support to the middle of step n + 1's: a quintic down
// and one back up, with zero rate and acceleration at both ends and at the bottom (missing
// entries are 0). Why: a long step stretches the lead leg forward at its landing and the
// trailing leg back at its lift-off, both in or near that double support, while the COM is
// still over the other foot; a hip lowered there keeps both feet in reach without bending
// every other step's knees as a lower com_height would (GaitParams::com_dip_m).
class ComHeightProfile {
 public:
  ComHeightProfile(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                   double z_W_com0_m, double com_height_m, double lag_s = 0.0,
                   std::vector<double> dips_m = {});

  // z, ż, z̈ of the COM at t_s [m, m/s, m/s²]
  QuinticState at(double t_s) const;

 private:
  SupportProfile profile_;
  GaitSchedule schedule_;
  std::vector<double> dips_m_;
};

// The step n whose COM dip covers `phase` (ComHeightProfile): from the middle of step n's
// single support to the middle of step n + 1's (for the last step N, half a single support
// into the end); 0 before the middle of step 1's single support, N + 1 after the last dip.
int comDipStep(const Phase& phase, double single_support_s);

}  // namespace lag
