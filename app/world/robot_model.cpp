#include "app/world/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "app/core/errors.hpp"

namespace rh1 {

const std::vector<std::string>& rh1JointNames() {
  static const std::vector<std::string> names = {
      "l_hip_yaw",     "l_hip_roll",   "l_hip_pitch",      "l_knee_pitch",     "l_ankle_pitch",
      "l_ankle_roll",  "r_hip_yaw",    "r_hip_roll",       "r_hip_pitch",      "r_knee_pitch",
      "r_ankle_pitch", "r_ankle_roll", "waist_yaw",        "l_shoulder_pitch", "l_shoulder_roll",
      "l_elbow_pitch", "l_wrist_roll", "r_shoulder_pitch", "r_shoulder_roll",  "r_elbow_pitch",
      "r_wrist_roll"};
  return names;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

bool RobotModel::isRobotGeom(const mjModel* m, int geom) const {
  return m->body_rootid[m->geom_bodyid[geom]] == root_body;
}

namespace {

int requireId(const mjModel* m, mjtObj type, const std::string& name, const char* what,
              const std::string& file) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw InputError(file, std::string("the model has no ") + what + " '" + name + "'");
  return id;
}

int sensorAdr(const mjModel* m, const std::string& name, const std::string& file) {
  return m->sensor_adr[requireId(m, mjOBJ_SENSOR, name, "sensor", file)];
}

}  // namespace

RobotModel readRobotModel(const mjModel* m, const std::string& file) {
  RobotModel r;
  r.root_body = requireId(m, mjOBJ_BODY, "pelvis", "body", file);
  if (m->body_jntnum[r.root_body] < 1 || m->jnt_type[m->body_jntadr[r.root_body]] != mjJNT_FREE)
    throw InputError(file, "body 'pelvis' must carry the free joint of the floating base");
  r.torso_body = requireId(m, mjOBJ_BODY, "torso", "body", file);
  if (m->nuser_actuator < 2)
    throw InputError(file,
                     "actuators need user data (nominal torque, speed limit): "
                     "<size nuser_actuator=\"2\"/>");

  for (const auto& name : rh1JointNames()) {
    JointInfo j;
    j.name = name;
    j.joint_id = requireId(m, mjOBJ_JOINT, name, "joint", file);
    if (m->jnt_type[j.joint_id] != mjJNT_HINGE)
      throw InputError(file, "joint '" + name + "' must be a hinge");
    if (!m->jnt_limited[j.joint_id])
      throw InputError(file, "joint '" + name + "' needs a range (limited=\"true\")");
    j.qpos_adr = m->jnt_qposadr[j.joint_id];
    j.dof_adr = m->jnt_dofadr[j.joint_id];
    j.range_lo = m->jnt_range[2 * j.joint_id];
    j.range_hi = m->jnt_range[2 * j.joint_id + 1];
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j.joint_id) {
        if (j.actuator_id >= 0) throw InputError(file, "joint '" + name + "' has two actuators");
        j.actuator_id = a;
      }
    }
    if (j.actuator_id < 0) throw InputError(file, "joint '" + name + "' has no actuator");
    const int a = j.actuator_id;
    if (!m->actuator_ctrllimited[a])
      throw InputError(file, "actuator of '" + name + "' needs a ctrlrange (its peak torque)");
    const double gear = m->actuator_gear[6 * a];
    j.peak_torque = std::min(std::abs(m->actuator_ctrlrange[2 * a]),
                             std::abs(m->actuator_ctrlrange[2 * a + 1])) *
                    std::abs(gear);
    j.nominal_torque = m->actuator_user[a * m->nuser_actuator + 0];
    j.max_speed = m->actuator_user[a * m->nuser_actuator + 1];
    if (!(j.nominal_torque > 0) || !(j.max_speed > 0))
      throw InputError(
          file, "actuator of '" + name + "' needs user=\"nominal_torque max_speed\" (both > 0)");
    r.joints.push_back(j);
  }

  const char* sides[2] = {"l", "r"};
  for (int s = 0; s < 2; ++s) {
    const std::string p = sides[s];
    r.sole_geoms[s] = requireId(m, mjOBJ_GEOM, p + "_sole", "geom", file);
    r.sole_sites[s] = requireId(m, mjOBJ_SITE, p + "_sole", "site", file);
    r.foot_bodies[s] = requireId(m, mjOBJ_BODY, p + "_foot", "body", file);
    r.foot_force_adr[s] = sensorAdr(m, p + "_foot_force", file);
    r.foot_torque_adr[s] = sensorAdr(m, p + "_foot_torque", file);
  }
  r.imu_quat_adr = sensorAdr(m, "imu_quat", file);
  r.imu_gyro_adr = sensorAdr(m, "imu_gyro", file);
  r.imu_acc_adr = sensorAdr(m, "imu_acc", file);
  r.home_key = requireId(m, mjOBJ_KEY, "home", "keyframe", file);
  r.mass = mj_getTotalmass(m);
  return r;
}

double standingHeight(const mjModel* m) {
  std::unique_ptr<mjData, decltype(&mj_deleteData)> d(mj_makeData(m), mj_deleteData);
  mj_forward(m, d.get());
  const int root = mj_name2id(m, mjOBJ_BODY, "pelvis");
  double top = -1e9, bottom = 1e9;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_rootid[m->geom_bodyid[g]] != root) continue;
    // vertical half-extent of the geom's axis-aligned box in the world
    const double* size = m->geom_size + 3 * g;
    const double* R = d->geom_xmat + 9 * g;
    double half = 0;
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        half = size[0];
        break;
      case mjGEOM_CAPSULE:
        half = size[0] + size[1] * std::abs(R[8]);
        break;
      case mjGEOM_CYLINDER:
        half = size[1] * std::abs(R[8]) + size[0] * std::sqrt(std::max(0.0, 1 - R[8] * R[8]));
        break;
      case mjGEOM_BOX:
        half = size[0] * std::abs(R[6]) + size[1] * std::abs(R[7]) + size[2] * std::abs(R[8]);
        break;
      default:
        half = m->geom_rbound[g];
    }
    top = std::max(top, d->geom_xpos[3 * g + 2] + half);
    bottom = std::min(bottom, d->geom_xpos[3 * g + 2] - half);
  }
  return top - bottom;
}

}  // namespace rh1
