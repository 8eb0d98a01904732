#include "lag/model/leg_ik.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lag {
namespace {

constexpr double kGeometryTol = 1e-6;  // [m], [-]: how exactly the axes must meet

struct Line {
  Eigen::Vector3d w, p;  // unit direction, a point
};

Line axisLine(const KinematicTree& tree, int joint) {
  const Vector6d& S = tree.joint(joint).S_B;
  const Eigen::Vector3d w = S.head<3>();
  return {w, w.cross(S.tail<3>())};  // ω × v is the axis point nearest the origin
}

// The point nearest to all the lines (least squares), and its largest distance to one of them.
Eigen::Vector3d meetingPoint(const std::vector<Line>& lines, double* miss) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Line& l : lines) {
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - l.w * l.w.transpose();
    A += P;
    b += P * l.p;
  }
  const Eigen::Vector3d x = A.ldlt().solve(b);
  *miss = 0.0;
  for (const Line& l : lines)
    *miss =
        std::max(*miss, ((Eigen::Matrix3d::Identity() - l.w * l.w.transpose()) * (x - l.p)).norm());
  return x;
}

// (cos, sin) of the angle of the point (x, y); of 0 at the origin, as atan2 has it
Eigen::Vector2d unitComplex(double x, double y) {
  const double n = std::sqrt(x * x + y * y);
  return n > 0 ? Eigen::Vector2d(x / n, y / n) : Eigen::Vector2d(1.0, 0.0);
}

}  // namespace

std::array<std::string, 6> legJointNames(const std::string& prefix) {
  return {prefix + "hip_yaw",    prefix + "hip_roll",    prefix + "hip_pitch",
          prefix + "knee_pitch", prefix + "ankle_pitch", prefix + "ankle_roll"};
}

LegChain LegChain::fromTree(const KinematicTree& tree, const std::array<std::string, 6>& names,
                            const std::string& sole_site) {
  LegChain leg;
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  int parent = 0;
  for (int k = 0; k < 6; ++k) {
    const int j = tree.requireJoint(names[k]);
    leg.joints[k] = j;
    const int body = tree.joint(j).body;
    if (tree.body(body).parent != parent)
      throw std::invalid_argument("leg IK: joint '" + names[k] + "' must move the child of " +
                                  (k == 0 ? std::string("the base") : "'" + names[k - 1] + "'"));
    parent = body;
    const double c = tree.joint(j).S_B.head<3>().dot(axes[k]);
    if (std::abs(std::abs(c) - 1.0) > kGeometryTol)
      throw std::invalid_argument("leg IK: joint '" + names[k] + "' must turn about the base's " +
                                  "z, x, y, y, y, x axes in turn at q = 0");
    leg.sign[k] = c > 0 ? 1.0 : -1.0;
  }
  leg.foot_body = parent;
  leg.sole = tree.site(tree.requireSite(sole_site)).frame;
  if (leg.sole.body != leg.foot_body)
    throw std::invalid_argument("leg IK: site '" + sole_site + "' must be on the foot body");

  // hip and ankle centres: where their axes meet
  double miss = 0.0;
  leg.p_BH = meetingPoint(
      {axisLine(tree, leg.joints[0]), axisLine(tree, leg.joints[1]), axisLine(tree, leg.joints[2])},
      &miss);
  if (miss > kGeometryTol)
    throw std::invalid_argument("leg IK: the hip axes of '" + names[0] + "' do not meet");
  const Eigen::Vector3d p_BA =
      meetingPoint({axisLine(tree, leg.joints[4]), axisLine(tree, leg.joints[5])}, &miss);
  if (miss > kGeometryTol)
    throw std::invalid_argument("leg IK: the ankle axes of '" + names[4] + "' do not meet");
  // the knee axis and the ankle centre on the hip's vertical, below it
  const Line vertical{Eigen::Vector3d::UnitZ(), leg.p_BH};
  const Eigen::Vector3d p_BK = meetingPoint({vertical, axisLine(tree, leg.joints[3])}, &miss);
  if (miss > kGeometryTol || (p_BA - leg.p_BH).head<2>().norm() > kGeometryTol)
    throw std::invalid_argument("leg IK: knee and ankle of '" + names[3] +
                                "' must lie on the hip's vertical at q = 0");
  leg.thigh_m = leg.p_BH.z() - p_BK.z();
  leg.shank_m = p_BK.z() - p_BA.z();
  if (!(leg.thigh_m > 0 && leg.shank_m > 0))
    throw std::invalid_argument("leg IK: the knee must be between the hip and the ankle");
  const Eigen::Isometry3d& M_BL = tree.body(leg.foot_body).M_BL;
  leg.p_LA = M_BL.inverse() * p_BA;
  leg.R_BL0 = M_BL.linear();
  return leg;
}

LegIkTarget legIkTarget(const LegChain& leg, const Eigen::Isometry3d& X_WS) {
  const Eigen::Isometry3d X_WL = compose(X_WS, leg.sole.X_LF.inverse());  // foot body pose
  return {transformPoint(X_WL, leg.p_LA), X_WL.linear() * leg.R_BL0.transpose()};
}

namespace {

// The IK short of its angles: the sides and the hip rotation's entries that fix them.
struct LegIkGeometry {
  Eigen::Vector3d r;  // [m] ankle → hip in the turned foot frame
  double r_yz = 0.0;  // [m] √(r_y² + r_z²)
  double cos_knee = 1.0, sin_knee = 0.0;
  Eigen::Vector2d knee;                                          // (a cos q4 + b, a sin q4)
  double H01 = 0.0, H11 = 1.0, H21 = 0.0, H20 = 0.0, H22 = 1.0;  // of Rz(q1)·Rx(q2)·Ry(q3)
  bool reachable = true;
  double reach_error_m = 0.0;
  double hip_to_ankle_m = 0.0, reach_m = 0.0;
};

LegIkGeometry legIkGeometry(const LegChain& leg, const Eigen::Isometry3d& X_WB,
                            const LegIkTarget& target) {
  LegIkGeometry g;
  const double a = leg.thigh_m, b = leg.shank_m;

  // ankle → hip in the turned foot frame: r = Rx(−q6)·(a·Ry(−q4−q5) + b·Ry(−q5))·z, where the
  // foot's turn in the base frame is R = R_WBᵀ·R_WL0 = Rz(q1)·Rx(q2)·Ry(q3 + q4 + q5)·Rx(q6)
  const Eigen::Vector3d p_WH = transformPoint(X_WB, leg.p_BH);
  g.r = target.R_WL0.transpose() * (p_WH - target.p_WA);
  const Eigen::Vector3d& r = g.r;
  const double c = r.norm();
  g.hip_to_ankle_m = c;

  // knee from the triangle hip-knee-ankle (flexion positive)
  g.cos_knee = (c * c - a * a - b * b) / (2 * a * b);
  if (std::abs(g.cos_knee) > 1.0) {
    g.reachable = false;
    g.cos_knee = std::clamp(g.cos_knee, -1.0, 1.0);
    g.reach_m = g.cos_knee > 0 ? a + b : std::abs(a - b);
    g.reach_error_m = std::abs(c - g.reach_m);
  }
  g.sin_knee = std::sqrt((1.0 - g.cos_knee) * (1.0 + g.cos_knee));  // q4 is in [0, π]
  // ankle: (r_z' + i·(−r_x)) = (a cos q4 + b + i·a sin q4)·e^{i q5} with r_z' = √(r_y² + r_z²),
  // so q5 = α − β for α the angle of the left side and β that of the knee's factor
  g.r_yz = std::hypot(r.y(), r.z());
  g.knee = Eigen::Vector2d(a * g.cos_knee + b, a * g.sin_knee);

  // hip: H = Rz(q1)·Rx(q2)·Ry(q3) = R·Rx(q6)ᵀ·Ry(q4 + q5)ᵀ. The cosines and sines of q6 and
  // of q4 + q5 = q4 + α − β come from the sides at hand, as unit complex numbers multiplied,
  // rather than from four more trigonometric calls; only the five entries of H that the angles
  // read are formed.
  const Eigen::Vector2d e6 = unitComplex(r.z(), r.y());                    // e^{i q6}
  const Eigen::Vector2d e_alpha = unitComplex(g.r_yz, -r.x());             // e^{iα}
  const Eigen::Vector2d e_beta = unitComplex(g.knee.x(), g.knee.y());      // e^{iβ}
  const double c4a = g.cos_knee * e_alpha.x() - g.sin_knee * e_alpha.y();  // e^{i(q4 + α)}
  const double s4a = g.cos_knee * e_alpha.y() + g.sin_knee * e_alpha.x();
  const double c45 = c4a * e_beta.x() + s4a * e_beta.y();  // e^{i(q4 + q5)} = e^{i(q4 + α)}·e^{−iβ}
  const double s45 = s4a * e_beta.x() - c4a * e_beta.y();
  const Eigen::Vector3d R_col1 = rotateBack(X_WB, target.R_WL0.col(1));
  const Eigen::Vector3d R_col2 = rotateBack(X_WB, target.R_WL0.col(2));
  const double R20 = X_WB.linear().col(2).dot(target.R_WL0.col(0));
  const Eigen::Vector3d H_col1 = e6.x() * R_col1 - e6.y() * R_col2;
  const double M22 = e6.y() * R_col1.z() + e6.x() * R_col2.z();  // (R·Rx(q6)ᵀ)(2, 2)
  g.H01 = H_col1.x();
  g.H11 = H_col1.y();
  g.H21 = H_col1.z();
  g.H20 = c45 * R20 + s45 * M22;
  g.H22 = -s45 * R20 + c45 * M22;
  return g;
}

}  // namespace

LegIkResult solveLegIk(const KinematicTree& tree, const LegChain& leg,
                       const Eigen::Isometry3d& X_WB, const LegIkTarget& target) {
  const LegIkGeometry g = legIkGeometry(leg, X_WB, target);
  LegIkResult out;
  out.reachable = g.reachable;
  out.reach_error_m = g.reach_error_m;
  out.hip_to_ankle_m = g.hip_to_ankle_m;
  out.reach_m = g.reach_m;
  const double q1 = std::atan2(-g.H01, g.H11);
  const double q2 = std::atan2(g.H21, std::hypot(g.H01, g.H11));
  const double q3 = std::atan2(-g.H20, g.H22);
  const double q4 = std::acos(g.cos_knee);
  const double q5 = std::atan2(-g.r.x(), g.r_yz) - std::atan2(g.knee.y(), g.knee.x());
  const double q6 = std::atan2(g.r.y(), g.r.z());

  const double theta[6] = {q1, q2, q3, q4, q5, q6};
  for (int k = 0; k < 6; ++k) {
    out.q[k] = leg.sign[k] * theta[k];
    const RevoluteJoint& j = tree.joint(leg.joints[k]);
    if (out.out_of_range < 0 && (out.q[k] < j.range_lo || out.q[k] > j.range_hi))
      out.out_of_range = k;
  }
  return out;
}

void legJointCosSin(const LegChain& leg, const Eigen::Isometry3d& X_WB, const LegIkTarget& target,
                    std::vector<Eigen::Vector2d>& cos_sin) {
  const LegIkGeometry g = legIkGeometry(leg, X_WB, target);
  // e^{iθ} of each angle solveLegIk takes the atan2 of, and e^{i(α − β)} for the ankle pitch
  const Eigen::Vector2d e_alpha = unitComplex(g.r_yz, -g.r.x());
  const Eigen::Vector2d e_beta = unitComplex(g.knee.x(), g.knee.y());
  const Eigen::Vector2d e[6] = {unitComplex(g.H11, -g.H01),
                                unitComplex(std::sqrt(g.H01 * g.H01 + g.H11 * g.H11), g.H21),
                                unitComplex(g.H22, -g.H20),
                                {g.cos_knee, g.sin_knee},
                                {e_alpha.x() * e_beta.x() + e_alpha.y() * e_beta.y(),
                                 e_alpha.y() * e_beta.x() - e_alpha.x() * e_beta.y()},
                                unitComplex(g.r.z(), g.r.y())};
  for (int k = 0; k < 6; ++k)
    cos_sin[static_cast<size_t>(leg.joints[k])] = {e[k].x(), leg.sign[k] * e[k].y()};
}

void setLegAngles(const LegChain& leg, const LegIkResult& ik, Eigen::VectorXd& q) {
  for (int k = 0; k < 6; ++k) q[leg.joints[k]] = ik.q[k];
}

}  // namespace lag
