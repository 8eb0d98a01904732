#include "lag/control/sole_bearing.hpp"

#include <algorithm>

namespace lag {

AnkleTorqueBounds soleBearingBounds(const SoleGeometry& sole, const Eigen::Vector3d& leg_force_F,
                                    const Eigen::Vector3d& gravity_F, double margin_m) {
  const Eigen::Vector3d W = sole.foot_mass_kg * gravity_F;
  const Eigen::Vector3d F = -leg_force_F - W;  // the ground's force on the foot
  const Eigen::Vector3d& r = sole.foot_com_F;
  const double h = sole.ankle_height_m;
  const double fz = std::max(0.0, F.z());
  // τy = cx·Fz + h·Fx − rz·Wx + rx·Wz;  τx = −cy·Fz − h·Fy − ry·Wz + rz·Wy
  const double pitch_at_0 = h * F.x() - r.z() * W.x() + r.x() * W.z();
  const double roll_at_0 = -h * F.y() - r.y() * W.z() + r.z() * W.y();
  AnkleTorqueBounds b;
  b.pitch_lo = pitch_at_0 + fz * (-sole.heel_m + margin_m);
  b.pitch_hi = pitch_at_0 + fz * (sole.toe_m - margin_m);
  b.roll_lo = roll_at_0 - fz * (sole.half_width_m - margin_m);
  b.roll_hi = roll_at_0 + fz * (sole.half_width_m - margin_m);
  return b;
}

}  // namespace lag
