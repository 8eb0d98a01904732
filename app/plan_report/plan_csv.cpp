#include "app/plan_report/plan_csv.hpp"

#include <cstdio>

#include "app/core/atomic_file.hpp"
#include "lag/planning/com_height.hpp"

namespace rh1 {

void writePlanCsv(const std::string& path, const WalkPlan& plan, const RobotModel& robot,
                  const std::vector<GaitValue>& gait, const std::vector<double>& com_dips) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << "t,support,zmp_ref_x,zmp_ref_y,com_x,com_y,com_z,com_ddx,com_ddy,lfoot_x,lfoot_y,"
         "lfoot_z,lfoot_roll,lfoot_pitch,lfoot_yaw,rfoot_x,rfoot_y,rfoot_z,rfoot_roll,"
         "rfoot_pitch,rfoot_yaw";
  for (const char* prefix : {",q_", ",qd_", ",tau_"})
    for (const auto& j : robot.joints) out << prefix << j.name;
  out << ",zmp_dyn_x,zmp_dyn_y,step";
  for (const GaitValue& g : gait) out << ",shape_" << g.attribute;
  if (!com_dips.empty()) out << ",shape_com_dip";
  out << '\n';
  // the single support's length, for which step's dip a row lies in (any single support's
  // phase has it)
  double single_support_s = 0.0;
  for (const lag::GaitSample& s : plan.samples)
    if (s.phase.kind == lag::PhaseKind::kSingle) {
      single_support_s = s.phase.duration_s;
      break;
    }
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof(buf), ",%.7g", v);
    out << buf;
  };
  for (size_t i = 0; i < plan.samples.size(); ++i) {
    const lag::GaitSample& s = plan.samples[i];
    std::snprintf(buf, sizeof(buf), "%.4f", s.t_s);
    out << buf << ','
        << (s.support == lag::SupportPhase::kDouble ? 'D'
            : s.support == lag::SupportPhase::kLeft ? 'L'
                                                    : 'R');
    put(s.zmp_ref_W.x());
    put(s.zmp_ref_W.y());
    for (int k = 0; k < 3; ++k) put(s.p_W_com[k]);
    put(s.a_W_com.x());
    put(s.a_W_com.y());
    for (const lag::FootState* foot : {&s.left, &s.right}) {
      for (int k = 0; k < 3; ++k) put(foot->pose.p_W[k]);
      for (int k = 0; k < 3; ++k) put(foot->pose.rpy[k]);
    }
    // q from the configs; q̇ and predicted τ from the checked joints (absent: too short a plan)
    for (long j = 0; j < plan.configs[i].q.size(); ++j) put(plan.configs[i].q[j]);
    const long n = static_cast<long>(robot.joints.size());
    const bool checked = i < plan.joints.size();
    for (long j = 0; j < n; ++j) put(checked ? plan.joints[i].qd[j] : std::nan(""));
    for (long j = 0; j < n; ++j)
      put(checked && plan.joints[i].tau.size() == n ? plan.joints[i].tau[j] : std::nan(""));
    for (int k = 0; k < 2; ++k) put(checked ? plan.zmp_dynamics[i][k] : std::nan(""));
    out << ',' << s.phase.step;
    for (const GaitValue& g : gait) put(g.value);
    if (!com_dips.empty()) {
      const int dip = lag::comDipStep(s.phase, single_support_s);
      put(dip >= 1 && dip <= static_cast<int>(com_dips.size())
              ? com_dips[static_cast<size_t>(dip - 1)]
              : 0.0);
    }
    out << '\n';
  }
  file.commit();
}

}  // namespace rh1
