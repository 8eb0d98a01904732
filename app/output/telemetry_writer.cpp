#include "app/output/telemetry_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rh1 {
namespace {

// roll, pitch, yaw (z-y-x) of a row-major rotation matrix
void rpy(const double* R, double out[3]) {
  out[0] = std::atan2(R[7], R[8]);
  out[1] = std::asin(std::clamp(-R[6], -1.0, 1.0));
  out[2] = std::atan2(R[3], R[0]);
}

void put(std::ostream& out, double v) {
  if (std::isnan(v)) {
    out << ",nan";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), ",%.6g", v);
  out << buf;
}

}  // namespace

void TelemetryWriter::open(const mjModel* /*m*/, const RobotModel& robot,
                           const Scenario& /*scenario*/) {
  robot_ = &robot;
  file_.emplace(path_);
  std::ostream& out = file_->stream();
  out << "t,support,zmp_x,zmp_y,zmp_ref_x,zmp_ref_y,com_x,com_y,com_z,base_x,base_y,base_z,"
         "base_roll,base_pitch,base_yaw,zmp_margin";
  for (const auto& j : robot.joints)
    out << ",q_" << j.name << ",qref_" << j.name << ",qd_" << j.name << ",tau_" << j.name;
  // beyond DESIGN's columns: where the soles really are (slip, early or late landings)
  out << ",lsole_x,lsole_y,lsole_z,rsole_x,rsole_y,rsole_z";
  // the legs' measured push on the feet (force sensors, along the sole's normal) against the
  // plan's normal load on each sole, and the force-split control's foot height offset
  out << ",lload,rload,lload_ref,rload_ref,foot_height_split";
  // the plan's COM as the controller holds it now (re-fitted steps included) and the
  // controller's own estimate of the COM: their difference is the error balance acts on
  out << ",com_ref_x,com_ref_y,com_ref_z,com_est_x,com_est_y,com_est_z\n";
}

void TelemetryWriter::step(const StepView& view) { row(view.d, view.sample, view.reference); }

// a plan that refused the walk leaves the header alone: the columns say what was asked
void TelemetryWriter::close(RunResult& /*result*/) {
  if (file_) file_->commit();
}

void TelemetryWriter::row(const mjData* d, const TickSample& s, const ControlReference& ref) {
  std::ostream& out = file_->stream();
  char t[32];
  std::snprintf(t, sizeof(t), "%.4f", d->time);
  out << t << ',' << s.support;
  const double nan = std::nan("");
  put(out, s.zmp.valid ? s.zmp.p.x() : nan);
  put(out, s.zmp.valid ? s.zmp.p.y() : nan);
  put(out, ref.zmp ? ref.zmp->x() : nan);
  put(out, ref.zmp ? ref.zmp->y() : nan);
  for (int i = 0; i < 3; ++i) put(out, s.com[i]);
  const int b = robot_->root_body;
  for (int i = 0; i < 3; ++i) put(out, d->xpos[3 * b + i]);
  double angles[3];
  rpy(d->xmat + 9 * b, angles);
  for (double a : angles) put(out, a);
  put(out, s.zmp_margin);
  for (size_t i = 0; i < robot_->joints.size(); ++i) {
    const JointInfo& j = robot_->joints[i];
    put(out, d->qpos[j.qpos_adr]);
    put(out, ref.q.size() > static_cast<long>(i) ? ref.q[static_cast<long>(i)] : nan);
    put(out, d->qvel[j.dof_adr]);
    put(out, d->actuator_force[j.actuator_id]);
  }
  for (int site : robot_->sole_sites)
    for (int i = 0; i < 3; ++i) put(out, site >= 0 ? d->site_xpos[3 * site + i] : nan);
  for (int adr : robot_->foot_force_adr) put(out, adr >= 0 ? -d->sensordata[adr + 2] : nan);
  put(out, ref.load_ref_left);
  put(out, ref.load_ref_right);
  put(out, ref.foot_height_split);
  for (int i = 0; i < 3; ++i) put(out, ref.com_ref[i]);
  for (int i = 0; i < 3; ++i) put(out, ref.com_estimate[i]);
  out << '\n';
}

}  // namespace rh1
