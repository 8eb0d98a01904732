#include "app/output/telemetry_writer.hpp"

#include <algorithm>
#include <charconv>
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

// ",%.6g" of v: std::to_chars with a precision is specified as printf's %.6g in the C locale
// (the same characters), without printf's format parsing and locale; the row's cost was
// mostly these
void put(std::string& out, double v) {
  if (std::isnan(v)) {
    out += ",nan";
    return;
  }
  char buf[32];
  buf[0] = ',';
  const std::to_chars_result r =
      std::to_chars(buf + 1, buf + sizeof(buf), v, std::chars_format::general, 6);
  out.append(buf, r.ptr);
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
  std::string& out = line_;
  char t[32];
  const int t_len = std::snprintf(t, sizeof(t), "%.4f", d->time);
  out.assign(t, static_cast<size_t>(t_len));
  out += ',';
  out += s.support;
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
  out += '\n';
  file_->stream().write(out.data(), static_cast<std::streamsize>(out.size()));
}

}  // namespace rh1
