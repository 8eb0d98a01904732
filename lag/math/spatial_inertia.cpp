#include "lag/math/spatial_inertia.hpp"

namespace lag {

Matrix6d SpatialInertia::matrix() const {
  // G = [[I_C + m[c]ᵀ[c], m[c]]; [m[c]ᵀ, m·1]] (Modern Robotics eq. 8.32 moved to the origin)
  const Eigen::Matrix3d C = skew(p_LC);
  Matrix6d G;
  G.topLeftCorner<3, 3>() = I_C + mass * C.transpose() * C;
  G.topRightCorner<3, 3>() = mass * C;
  G.bottomLeftCorner<3, 3>() = mass * C.transpose();
  G.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  return G;
}

Vector6d SpatialInertia::momentum(const Vector6d& V) const {
  // the COM moves at v + ω × c; the angular momentum about the origin adds c × (m·v_C)
  const Eigen::Vector3d w = V.head<3>();
  const Eigen::Vector3d p = mass * (V.tail<3>() + w.cross(p_LC));
  Vector6d h;
  h.head<3>() = I_C * w + p_LC.cross(p);
  h.tail<3>() = p;
  return h;
}

}  // namespace lag
