// The ankle torques a flat stance sole bears: past them its centre of pressure would leave
// the sole (less a margin), the foot would roll onto an edge, and the ZMP with it.
//
// The foot's statics about the ankle (the force/torque sensor's point), in the foot frame:
// the leg's torque τ, the ground's force F at the centre of pressure c = (cx, cy, −h) and the
// foot's weight W at its centre of mass r balance, τ + c × F + r × W = 0, with F = −f − W
// from the leg's measured force f on the foot. So
//   cx = (τy − h·Fx + rz·Wx − rx·Wz) / Fz,   cy = −(τx + h·Fy + ry·Wz − rz·Wy) / Fz,
// and bounds on cx, cy are bounds on τ. The ground's shear enters through h: on a 5° slope
// it moves the centre of pressure 1 cm back for the same ankle torque.
#pragma once

#include <Eigen/Core>

namespace lag {

struct SoleGeometry {
  double ankle_height_m = 0.11;   // [m] the sole below the ankle
  double heel_m = 0.065;          // [m] the heel behind the ankle axis
  double toe_m = 0.155;           // [m] the toe ahead of it
  double half_width_m = 0.065;    // [m] the sole's edges either side of it
  double foot_mass_kg = 2.8;
  Eigen::Vector3d foot_com_F = Eigen::Vector3d(0.03, 0, -0.07);  // [m] foot frame
};

// [N·m] bounds on the ankle's pitch (toe-down +) and roll (right edge down +) torques on the
// foot.
struct AnkleTorqueBounds {
  double pitch_lo = 0, pitch_hi = 0, roll_lo = 0, roll_hi = 0;
};

// `leg_force_F`: the leg's force on the foot [N], `gravity_F` [m/s²], both in the foot frame;
// `margin_m`: kept from the sole's edges. A sole bearing no load (Fz ≤ 0) bears no torque.
AnkleTorqueBounds soleBearingBounds(const SoleGeometry& sole, const Eigen::Vector3d& leg_force_F,
                                    const Eigen::Vector3d& gravity_F, double margin_m);

}  // namespace lag
