// Mass properties of a rigid body as the 6×6 spatial inertia G acting on twists (ω, v).
#pragma once

#include <Eigen/Core>

#include "lag/math/se3.hpp"

namespace lag {

struct SpatialInertia {
  double mass = 0.0;                               // [kg]
  Eigen::Vector3d p_LC = Eigen::Vector3d::Zero();  // [m] COM C in the body frame L
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();   // [kg·m²] about C, body-frame axes

  // G_L for body twists at L's origin: kinetic energy ½ Vᵀ G V, momentum G V.
  Matrix6d matrix() const;
  // G·V without the 6×6: the momentum (angular about L's origin, linear) of the twist V.
  Vector6d momentum(const Vector6d& V) const;
};

}  // namespace lag
