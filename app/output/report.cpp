#include "app/output/report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rh1 {
namespace {

// JSON has no NaN: unknown values are null
nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

nlohmann::json reportJson(const Scenario& s, const RunResult& r) {
  const Metrics& m = r.metrics;
  nlohmann::json failures = nlohmann::json::array();
  for (const auto& f : r.failures) {
    failures.push_back({{"criterion", criterionName(f.criterion)},
                        {"value", number(f.value)},
                        {"limit", number(f.limit)},
                        {"time", number(f.time)},
                        {"detail", f.detail}});
  }
  nlohmann::json terrain_follow;  // null: the walk does not follow the terrain
  if (r.terrain_moves.followed) {
    const TerrainMoves& t = r.terrain_moves;
    terrain_follow = {{"steps", t.steps},
                      {"moved", t.moved},
                      {"largest_move", number(t.largest_m)},
                      {"marking_time", t.marking_time}};
  }
  nlohmann::json warnings = nlohmann::json::array();
  if (const std::string w = terrainMovesWarning(r.terrain_moves); !w.empty()) warnings.push_back(w);
  nlohmann::json torque_ratio = nlohmann::json::object(), torque_rms = nlohmann::json::object();
  for (const auto& [joint, v] : m.torque_ratio) torque_ratio[joint] = number(v);
  for (const auto& [joint, v] : m.torque_rms_ratio) torque_rms[joint] = number(v);
  return {
      {"scenario", s.name},
      {"file", s.file},
      {"passed", r.passed},
      {"expected", expectName(s.expect)},
      {"expect_reason",
       s.expect_reason ? nlohmann::json(criterionName(*s.expect_reason)) : nlohmann::json()},
      {"verdict_ok", r.verdict_ok},
      {"failures", failures},
      {"warnings", warnings},
      {"terrain_follow", terrain_follow},
      {"controller", r.controller},
      {"estimator", r.estimator},
      {"metrics",
       {{"fell", m.fell},
        {"fall_time", m.fell ? number(m.fall_time) : nlohmann::json()},
        {"min_zmp_margin", number(m.min_zmp_margin)},
        {"min_zmp_margin_time", number(m.min_zmp_margin_time)},
        {"zmp_margin_p01", number(m.zmp_margin_p01)},
        {"max_joint_limit_excess_deg", number(m.max_joint_limit_excess_deg)},
        {"max_speed_ratio", number(m.max_speed_ratio)},
        {"max_torque_ratio", number(m.max_torque_ratio)},
        {"worst_torque_joint", m.worst_torque_joint},
        {"torque_ratio", torque_ratio},
        {"torque_rms_ratio", torque_rms},
        {"distance", number(m.distance)},
        {"mean_speed_kmh", number(m.mean_speed_kmh)},
        {"final_error", number(m.final_error)},
        {"mujoco_warnings", m.mujoco_warnings},
        {"self_collisions", m.self_collisions},
        {"sim_time", number(m.sim_time)},
        {"wall_time", number(m.wall_time)},
        {"realtime_factor", number(m.realtime_factor)}}},
  };
}

std::string summaryText(const Scenario& s, const RunResult& r) {
  const Metrics& m = r.metrics;
  char line[512];
  std::ostringstream out;
  const char* verdict = r.passed ? "PASS" : "FAIL";
  std::snprintf(line, sizeof(line), "%s: %s (expected %s%s%s) -> %s\n", s.name.c_str(), verdict,
                expectName(s.expect), s.expect_reason ? ": " : "",
                s.expect_reason ? criterionName(*s.expect_reason) : "",
                r.verdict_ok ? "ok" : "NOT AS EXPECTED");
  out << line;
  std::snprintf(line, sizeof(line),
                "  min ZMP margin %.1f mm (p01 %.1f mm), torque %.2f x nominal (%s), "
                "speed ratio %.2f, range excess %.2f deg\n"
                "  distance %.3f m, %.2f km/h, final error %.3f m, %.1f s simulated, "
                "real-time factor %.1f\n",
                m.min_zmp_margin * 1000, m.zmp_margin_p01 * 1000, m.max_torque_ratio,
                m.worst_torque_joint.c_str(), m.max_speed_ratio, m.max_joint_limit_excess_deg,
                m.distance, m.mean_speed_kmh, m.final_error, m.sim_time, m.realtime_factor);
  out << line;
  if (r.terrain_moves.followed)
    out << "  terrain follow: " << terrainMovesText(r.terrain_moves) << '\n';
  if (const std::string w = terrainMovesWarning(r.terrain_moves); !w.empty())
    out << "  warning: " << w << '\n';
  for (const auto& f : r.failures) {
    std::snprintf(line, sizeof(line),
                  "  failed %s: value %.4g, limit %.4g, t=%.3f s: ", criterionName(f.criterion), f.value,
                  f.limit, f.time);
    out << line << f.detail << '\n';
  }
  return out.str();
}

}  // namespace rh1
