#include "app/sim/sensor_reader.hpp"

namespace rh1 {

void readSensors(const mjModel* /*m*/, const mjData* d, const RobotModel& robot, SensorState& out) {
  const int n = static_cast<int>(robot.joints.size());
  out.t = d->time;
  out.q.resize(n);
  out.qd.resize(n);
  for (int i = 0; i < n; ++i) {
    out.q[i] = d->qpos[robot.joints[i].qpos_adr];
    out.qd[i] = d->qvel[robot.joints[i].dof_adr];
  }
  const double* s = d->sensordata;
  out.imu_quat = Eigen::Quaterniond(s[robot.imu_quat_adr], s[robot.imu_quat_adr + 1],
                                    s[robot.imu_quat_adr + 2], s[robot.imu_quat_adr + 3]);
  out.imu_gyro = Eigen::Map<const Eigen::Vector3d>(s + robot.imu_gyro_adr);
  out.imu_acc = Eigen::Map<const Eigen::Vector3d>(s + robot.imu_acc_adr);
  for (int f = 0; f < 2; ++f) {
    out.foot_force[f] = Eigen::Map<const Eigen::Vector3d>(s + robot.foot_force_adr[f]);
    out.foot_torque[f] = Eigen::Map<const Eigen::Vector3d>(s + robot.foot_torque_adr[f]);
    out.sole_position_W[f] =
        Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * robot.sole_sites[f]);
  }
}

}  // namespace rh1
