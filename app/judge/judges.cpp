#include "app/judge/judges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "lag/math/angles.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/world/terrain_probe.hpp"

namespace rh1 {
namespace {

constexpr double kRadToDeg = lag::kDegPerRad;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// [deg] a sole contact whose normal is further than this from the sole's own bottom normal
// touches with a side face: a stubbed toe or a caught heel (stairs_up_6cm's toe against the
// first riser, before its swing lifted first: 90°). The suite's toe-off pivots (at most 27°)
// and landings on its 10° ramps all pass under it.
constexpr double kMaxSoleContactAngle_deg = 45.0;
// cos 43.9°: a sole contact whose normal is this close to the sole's is inside the limit
constexpr double kFlatSoleContactCos = 0.72;

std::string fmt(double v, int precision = 4) {
  std::ostringstream out;
  out.precision(precision);
  out << v;
  return out.str();
}

const char* warningName(int i) {
  switch (i) {
    case mjWARN_INERTIA:
      return "INERTIA";
    case mjWARN_CONTACTFULL:
      return "CONTACTFULL";
    case mjWARN_CNSTRFULL:
      return "CNSTRFULL";
    case mjWARN_VGEOMFULL:
      return "VGEOMFULL";
    case mjWARN_BADQPOS:
      return "BADQPOS";
    case mjWARN_BADQVEL:
      return "BADQVEL";
    case mjWARN_BADQACC:
      return "BADQACC";
    case mjWARN_BADCTRL:
      return "BADCTRL";
    default:
      return "UNKNOWN";
  }
}

// [m] a height no point of the terrain (the geoms the probe's ray sees) rises above: the
// world's horizontal planes at their height, any other geom its bounding sphere's top; +inf
// when a tilted plane or a terrain geom on a moving body leaves no bound
double terrainTop(const mjModel* m, const TerrainProbe& terrain) {
  double top = 0.0;  // TerrainProbe reads 0 where its ray hits nothing
  for (const int g : terrain.geoms()) {
    if (m->geom_bodyid[g] != 0) return std::numeric_limits<double>::infinity();
    const double* q = m->geom_quat + 4 * g;
    const double z = m->geom_pos[3 * g + 2];
    if (m->geom_type[g] == mjGEOM_PLANE) {
      const double normal_z = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);  // of the plane's z axis
      if (normal_z < 1.0 - 1e-12) return std::numeric_limits<double>::infinity();
      top = std::max(top, z);
    } else {
      top = std::max(top, z + m->geom_rbound[g]);
    }
  }
  return top;
}

// geoms without a name are named by their body and index
std::string geomName(const mjModel* m, int geom) {
  if (const char* name = mj_id2name(m, mjOBJ_GEOM, geom)) return name;
  const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[geom]);
  return std::string(body ? body : "body") + "#" + std::to_string(geom);
}

}  // namespace

Judges::Judges(const mjModel* m, const RobotModel& robot, const Criteria& criteria,
               double standing_base_height, const Eigen::Vector2d& start_base_xy)
    : robot_(robot),
      criteria_(criteria),
      weight_(robot.mass * std::abs(m->opt.gravity[2])),
      standing_base_height_(standing_base_height),
      terrain_(m),
      terrain_top_(terrainTop(m, terrain_)),
      start_base_xy_(start_base_xy),
      torque_sq_sum_(robot.joints.size(), 0.0),
      torque_peak_(robot.joints.size(), 0.0) {
  metrics_.min_zmp_margin = kNaN;
  metrics_.zmp_margin_p01 = kNaN;
}

bool Judges::hasFailed(Criterion criterion) const {
  return std::any_of(failures_.begin(), failures_.end(),
                     [&](const Failure& f) { return f.criterion == criterion; });
}

void Judges::fail(Criterion criterion, double value, double limit, double t,
                  const std::string& detail, const std::string& key) {
  const std::string k = key.empty() ? criterionName(criterion) : key;
  for (size_t i = 0; i < failures_.size(); ++i) {
    if (failure_keys_[i] == k) {  // keep the first time, track the worst value
      failures_[i].value = value;
      failures_[i].detail = detail;
      return;
    }
  }
  failures_.push_back({criterion, value, limit, t, detail});
  failure_keys_.push_back(k);
}

bool Judges::shouldStop(double t) const {
  return unhealthy_ || (metrics_.fell && t > metrics_.fall_time + 1.0);
}

void Judges::checkHealth(const mjModel* m, const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) {
    const int count = d->warning[i].number;
    if (count > warnings_seen_[i]) {
      metrics_.mujoco_warnings += count - warnings_seen_[i];
      warnings_seen_[i] = count;
      unhealthy_ = true;
      fail(Criterion::kMujoco, metrics_.mujoco_warnings, 0, d->time,
           std::string("MuJoCo warning ") + warningName(i) + ": " + lastMujocoWarning());
    }
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) {
      unhealthy_ = true;
      fail(Criterion::kMujoco, 1, 0, d->time, "non-finite qpos: the simulation diverged");
      return;
    }
  }
}

void Judges::checkContacts(const mjModel* m, const mjData* d, std::vector<PointContact>& world) {
  world.clear();
  double sole_fz[2] = {0, 0};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool robot1 = robot_.isRobotGeom(m, c.geom1), robot2 = robot_.isRobotGeom(m, c.geom2);
    if (!robot1 && !robot2) continue;
    if (robot1 && robot2) {
      ++metrics_.self_collisions;
      if (first_self_collision_time_ < 0) {
        first_self_collision_time_ = d->time;
        self_collision_pair_ = geomName(m, c.geom1) + " / " + geomName(m, c.geom2);
        // recorded once; finish() writes the final tick count into its value
        if (criteria_.self_collision == Rule::kForbid) {
          fail(Criterion::kSelfCollision, metrics_.self_collisions, 0, first_self_collision_time_,
               "robot geoms in contact: " + self_collision_pair_ + " (first at t=" +
                   fmt(first_self_collision_time_) + " s; value = ticks in contact)");
        }
      }
      continue;
    }
    const int robot_geom = robot1 ? c.geom1 : c.geom2;
    if (!robot_.isSoleGeom(robot_geom) && !metrics_.fell) {
      metrics_.fell = true;
      metrics_.fall_time = d->time;
      fall_detail_ = "geom '" + geomName(m, robot_geom) + "' of body '" +
                     mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[robot_geom]) + "' touched the ground";
    }
    if (robot_.isSoleGeom(robot_geom) && !metrics_.fell) {
      // A sole touches the terrain with its bottom face; one touching it with a side (a toe
      // stubbing a riser, a heel catching a nosing) has caught an edge, which the issue counts
      // as a fall like any non-sole contact. The contact normal, turned to point out of the
      // sole, against the sole's bottom normal tells the face.
      const mjtNum* r = d->geom_xmat + 9 * robot_geom;
      const Eigen::Vector3d bottom(-r[2], -r[5], -r[8]);
      Eigen::Vector3d out(c.frame[0], c.frame[1], c.frame[2]);  // from geom1 to geom2
      if (!robot1) out = -out;
      // (the acos only when the cosine is near or past the limit's: most contacts are flat)
      const double cos_angle = std::clamp(out.dot(bottom), -1.0, 1.0);
      const double angle_deg =
          cos_angle > kFlatSoleContactCos ? 0.0 : std::acos(cos_angle) * kRadToDeg;
      if (angle_deg > kMaxSoleContactAngle_deg) {
        metrics_.fell = true;
        metrics_.fall_time = d->time;
        const char* other = mj_id2name(m, mjOBJ_GEOM, robot1 ? c.geom2 : c.geom1);
        fall_detail_ = "geom '" + geomName(m, robot_geom) + "' struck " +
                       (other ? "'" + std::string(other) + "'" : std::string("the terrain")) +
                       " with a side, not its bottom (contact normal " + fmt(angle_deg, 3) +
                       " deg from the sole's) at (" + fmt(c.pos[0], 3) + ", " + fmt(c.pos[1], 3) +
                       ", " + fmt(c.pos[2], 3) + ")";
      }
    }
    // contact force in the contact frame: normal first, acting on geom2, equal and opposite
    // on geom1
    mjtNum f_contact[6];
    mj_contactForce(m, d, i, f_contact);
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
    Eigen::Vector3d f_W =
        frame.transpose() * Eigen::Vector3d(f_contact[0], f_contact[1], f_contact[2]);
    if (robot1) f_W = -f_W;
    world.push_back({Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]), f_W});
    for (int s = 0; s < 2; ++s)
      if (robot_geom == robot_.sole_geoms[s]) sole_fz[s] += f_W.z();
  }
  const double loaded = 0.05 * weight_;
  const bool l = sole_fz[0] > loaded, r = sole_fz[1] > loaded;
  last_.support = l && r ? 'D' : l ? 'L' : r ? 'R' : '-';
}

void Judges::checkFall(const mjData* d) {
  if (metrics_.fell) return;
  const double tilt_deg =
      std::acos(std::clamp(d->xmat[9 * robot_.torso_body + 8], -1.0, 1.0)) * kRadToDeg;
  const double* base = d->xpos + 3 * robot_.root_body;
  if (tilt_deg > kFallTilt) {
    metrics_.fell = true;
    metrics_.fall_time = d->time;
    fall_detail_ = "torso tilt " + fmt(tilt_deg, 4) + " deg > " + fmt(kFallTilt) + " deg";
    return;
  }
  // the terrain's ray (most of the judges' tick) only when the base may be that low: the
  // terrain under it is no higher than terrain_top_, so a base higher than the fall height
  // above that has not fallen (the same verdict as with the ray, rounding included)
  if (base[2] - terrain_top_ >= kFallHeightFraction * standing_base_height_) return;
  const double height = base[2] - terrain_.height(d, base[0], base[1]);
  if (height < kFallHeightFraction * standing_base_height_) {
    metrics_.fell = true;
    metrics_.fall_time = d->time;
    fall_detail_ = "base height " + fmt(height, 3) + " m < " + fmt(kFallHeightFraction * 100, 3) +
                   " % of standing (" + fmt(standing_base_height_, 3) + " m)";
  }
}

void Judges::checkJoints(const mjModel* /*m*/, const mjData* d) {
  const double t = d->time;
  // a failure's text is rebuilt only when its worst value grew, not on every tick
  bool excess_grew = false, speed_grew = false, torque_grew = false;
  for (size_t i = 0; i < robot_.joints.size(); ++i) {
    const JointInfo& j = robot_.joints[i];
    const double q = d->qpos[j.qpos_adr];
    const double excess_deg = std::max({j.range_lo - q, q - j.range_hi, 0.0}) * kRadToDeg;
    if (excess_deg > metrics_.max_joint_limit_excess_deg) {
      metrics_.max_joint_limit_excess_deg = excess_deg;
      excess_grew = true;
      worst_excess_joint_ = j.name;
      worst_excess_time_ = t;
    }
    const double speed_ratio = std::abs(d->qvel[j.dof_adr]) / j.max_speed;
    if (speed_ratio > metrics_.max_speed_ratio) {
      metrics_.max_speed_ratio = speed_ratio;
      speed_grew = true;
      worst_speed_joint_ = j.name;
      worst_speed_time_ = t;
    }
    const double torque_ratio = std::abs(d->actuator_force[j.actuator_id]) / j.nominal_torque;
    torque_sq_sum_[i] += torque_ratio * torque_ratio;
    torque_peak_[i] = std::max(torque_peak_[i], torque_ratio);
    if (torque_ratio > metrics_.max_torque_ratio) {
      metrics_.max_torque_ratio = torque_ratio;
      torque_grew = true;
      metrics_.worst_torque_joint = j.name;
      worst_torque_time_ = t;
    }
  }
  if (criteria_.joint_limits_strict) {
    if (excess_grew && metrics_.max_joint_limit_excess_deg > kJointRangeTolerance) {
      fail(Criterion::kJointLimits, metrics_.max_joint_limit_excess_deg, kJointRangeTolerance, t,
           "joint '" + worst_excess_joint_ + "' " + fmt(metrics_.max_joint_limit_excess_deg) +
               " deg outside its range at t=" + fmt(worst_excess_time_) + " s (value in deg)");
    }
    if (speed_grew && metrics_.max_speed_ratio > 1.0) {
      fail(Criterion::kJointLimits, metrics_.max_speed_ratio, 1.0, t,
           "joint '" + worst_speed_joint_ + "' at " + fmt(metrics_.max_speed_ratio) +
               " x its speed limit at t=" + fmt(worst_speed_time_) + " s (value: speed ratio)",
           "joint_speed");
    }
  }
  if (torque_grew && metrics_.max_torque_ratio > criteria_.max_torque_ratio) {
    fail(Criterion::kTorque, metrics_.max_torque_ratio, criteria_.max_torque_ratio, t,
         "joint '" + metrics_.worst_torque_joint + "' peak |tau| = " +
             fmt(metrics_.max_torque_ratio) + " x nominal at t=" + fmt(worst_torque_time_) + " s");
  }
}

void Judges::sample(const mjModel* m, const mjData* d, const ControlReference& reference) {
  ++ticks_;
  if (reference.walk_begin_s >= 0 && reference.stride_s > 0 && d->time >= reference.walk_begin_s &&
      d->time <= reference.walk_end_s + 1e-9) {
    const double next =
        first_stride_t_ < 0
            ? reference.walk_begin_s
            : first_stride_t_ + reference.stride_s * static_cast<double>(stride_xy_.size());
    if (d->time + 1e-9 >= next) {
      stride_xy_.emplace_back(d->xpos[3 * robot_.root_body], d->xpos[3 * robot_.root_body + 1]);
      if (first_stride_t_ < 0) first_stride_t_ = d->time;
      last_stride_t_ = d->time;
    }
  }
  checkHealth(m, d);
  if (unhealthy_) return;  // nothing else about a diverged state is meaningful
  // before the contacts: a non-sole contact or a sole's side strike is a fall found there
  const bool fell_before = metrics_.fell;
  checkContacts(m, d, contacts_);
  checkFall(d);
  if (metrics_.fell && !fell_before && criteria_.fall == Rule::kForbid)
    fail(Criterion::kFall, metrics_.fall_time, 0, metrics_.fall_time, fall_detail_);
  checkJoints(m, d);

  last_.com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * robot_.root_body);
  last_.zmp = computeZmp(contacts_);
  last_.zmp_margin = kNaN;
  // the support polygon (a sort of the contacts and the hull) only when the ZMP is judged
  // against it, or for an observer that draws it: it was most of the judges' tick
  const bool judged =
      last_.zmp.valid && last_.zmp.fz > kLoadedFraction * weight_ && d->time >= kSettleTime;
  if (judged || hull_every_tick_) {
    points_.clear();
    for (const auto& c : contacts_) points_.emplace_back(c.p_W.x(), c.p_W.y());
    convexHull(points_, last_.support_hull);  // into the reused storage
  } else {
    last_.support_hull.clear();
  }
  if (judged) {
    last_.zmp_margin = signedDistance(last_.support_hull, last_.zmp.p);
    margins_.push_back(last_.zmp_margin);
    bool new_min = false;
    if (!(last_.zmp_margin >= metrics_.min_zmp_margin)) {  // also replaces the initial NaN
      metrics_.min_zmp_margin = last_.zmp_margin;
      metrics_.min_zmp_margin_time = d->time;
      new_min = true;
    }
    if (new_min && last_.zmp_margin < criteria_.min_zmp_margin) {
      fail(Criterion::kZmpMargin, metrics_.min_zmp_margin, criteria_.min_zmp_margin, d->time,
           "ZMP " + fmt(metrics_.min_zmp_margin * 1000, 3) +
               " mm from the support polygon's "
               "edge (negative: outside) at t=" +
               fmt(metrics_.min_zmp_margin_time) + " s");
    }
  }
}

Metrics Judges::finish(const mjData* d, const Eigen::Vector2d& planned_base_xy, double wall_time) {
  Metrics out = metrics_;
  for (auto& f : failures_)
    if (f.criterion == Criterion::kSelfCollision) f.value = metrics_.self_collisions;
  out.sim_time = d->time;
  out.wall_time = wall_time;
  out.realtime_factor = wall_time > 0 ? d->time / wall_time : 0;
  const Eigen::Vector2d base(d->xpos[3 * robot_.root_body], d->xpos[3 * robot_.root_body + 1]);
  out.distance = (base - start_base_xy_).norm();
  // a walk's speed is the distance along its path (the base once a stride) over the time of its
  // walking phase, so neither the standing start nor the settling at the end dilutes it, and
  // a circle walked back to its start still has a speed; standing: displacement over the run
  if (stride_xy_.size() >= 2 && last_stride_t_ > first_stride_t_) {
    double path = 0;
    for (size_t i = 1; i < stride_xy_.size(); ++i)
      path += (stride_xy_[i] - stride_xy_[i - 1]).norm();
    out.mean_speed_kmh = path / (last_stride_t_ - first_stride_t_) * 3.6;
  } else {
    out.mean_speed_kmh = d->time > 0 ? out.distance / d->time * 3.6 : 0;
  }
  out.final_error = (base - planned_base_xy).norm();
  for (size_t i = 0; i < robot_.joints.size(); ++i) {
    out.torque_ratio[robot_.joints[i].name] = torque_peak_[i];
    out.torque_rms_ratio[robot_.joints[i].name] =
        ticks_ > 0 ? std::sqrt(torque_sq_sum_[i] / static_cast<double>(ticks_)) : 0;
  }
  if (!margins_.empty()) {
    std::vector<double> sorted = margins_;
    const size_t k = static_cast<size_t>(0.01 * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
    out.zmp_margin_p01 = sorted[k];
  } else if (!unhealthy_ && !hasFailed(Criterion::kZmpMargin)) {
    fail(Criterion::kZmpMargin, kNaN, criteria_.min_zmp_margin, d->time,
         "the ZMP was never evaluated: the soles never carried 10 % of the weight after the "
         "settle time");
  }
  if (!unhealthy_ && out.final_error > criteria_.max_final_error) {
    fail(Criterion::kFinalError, out.final_error, criteria_.max_final_error, d->time,
         "base ends " + fmt(out.final_error, 3) + " m from the plan's final position");
  }
  if (unhealthy_ && !hasFailed(Criterion::kFinalError)) {
    // a diverged (possibly auto-reset) run must never look like it ended where planned
    fail(Criterion::kFinalError, kNaN, criteria_.max_final_error, d->time,
         "not judged: the simulation diverged");
  }
  return out;
}

}  // namespace rh1
