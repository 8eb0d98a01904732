#include "app/walk/walk_request.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "lag/math/angles.hpp"
#include "app/core/errors.hpp"

namespace rh1 {
namespace {
constexpr double kDeg = lag::kRadPerDeg;

// [m] how far either way the refusal of a landing across an edge looks for one that rests
constexpr double kRestingSearch_m = 0.25;

// The refusal of step `n` (1-based), whose landing `p` rests nowhere within the foothold fit's
// shifts: how high the ground under the sole differs, and the nearest lengths of the step either
// way that the fit would take as they are (the change that fits, not a canned hint).
std::string acrossAnEdge(int n, const lag::FootPose& support, const lag::StepParams& p,
                         lag::Side side, const lag::GroundHeight& terrain,
                         const lag::FootholdOptions& sole) {
  const lag::FootPose landing = lag::landingPose(support, p, side);
  const Eigen::Vector2d fwd(std::cos(landing.yaw()), std::sin(landing.yaw()));
  double lowest = 1e9, highest = -1e9;  // along the sole's centre line, every 1 cm
  for (double u = -sole.half_length_m; u <= sole.half_length_m + 1e-9; u += 0.01) {
    const Eigen::Vector2d q = landing.p_W.head<2>() + u * fwd;
    const double h = terrain(q.x(), q.y());
    lowest = std::min(lowest, h);
    highest = std::max(highest, h);
  }
  // a length whose landing the fit would accept on the spot: its sole rests there and, where
  // landings keep their ZMP point off edges, that point is clear of them and no riser is near
  // (the spot alone: the whole fit tries some fifty around it, and this refusal is also what
  // plans of a shaping search meet)
  auto takenAsItIs = [&](const lag::StepParams& moved) {
    const lag::FootPose at = lag::landingPose(support, moved, side);
    const lag::SoleGround g = lag::groundUnderSole(at.p_W.head<2>(), at.yaw(), terrain, sole);
    return g.plane.rests() && lag::clearOfEdges(g, sole);
  };
  std::optional<double> longer, shorter;
  const int steps = static_cast<int>(std::lround(kRestingSearch_m * 100));
  for (int cm = 1; cm <= steps && !(longer && shorter); ++cm) {
    for (const int sign : {+1, -1}) {
      std::optional<double>& found = sign > 0 ? longer : shorter;
      if (found) continue;
      lag::StepParams moved = p;
      moved.lx += sign * 0.01 * cm;
      if (takenAsItIs(moved)) found = moved.lx;
    }
  }
  char buf[320];
  std::snprintf(buf, sizeof(buf),
                "step %d lands across a terrain edge (the ground under its sole %.0f mm apart "
                "in height at lx %.2f m",
                n, 1000 * (highest - lowest), p.lx);
  std::string out = buf;
  if (longer || shorter) {
    out += "): it would rest at ";
    if (longer) {
      std::snprintf(buf, sizeof(buf), "lx %.2f m (%.2f m longer)", *longer, *longer - p.lx);
      out += buf;
    }
    if (longer && shorter) out += " or ";
    if (shorter) {
      std::snprintf(buf, sizeof(buf), "lx %.2f m (%.2f m shorter)", *shorter, p.lx - *shorter);
      out += buf;
    }
    out += "; or give its lz";
  } else {
    std::snprintf(buf, sizeof(buf), "; no length within %.2f m either way rests): give its lz",
                  kRestingSearch_m);
    out += buf;
  }
  return out;
}

}  // namespace

lag::GaitParams gaitParams(const GaitSpec& gait, double home_com_height, double dt,
                           double toe_offset) {
  lag::GaitParams p;
  p.step_time_s = gait.step_time;
  p.double_support_s = gait.double_support;
  p.com_height_m = gait.com_height.value_or(home_com_height);
  p.swing_height_m = gait.swing_height;
  p.swing_vertical_fraction = gait.swing_vertical;
  p.preview_s = gait.preview;
  p.dt_s = dt;
  p.toe_off.max_pitch_rad = gait.toe_off_deg * kDeg;
  p.toe_off.toe_offset_m = toe_offset;
  p.toe_off.peak_fraction = gait.toe_off_peak;
  p.toe_off.end_fraction = gait.toe_off_end;
  p.toe_off.lead_s = gait.toe_off_lead;
  p.toe_off.reversed = gait.toe_off_reversed;
  p.toe_off.reversed_only_down = gait.toe_off_reversed_down_only;
  p.toe_off.reversed_only_backward = gait.toe_off_reversed_backward_only;
  p.toe_off.stance_heel_rise = gait.stance_heel_rise;
  p.zmp_offset_x_m = gait.zmp_offset_x;
  p.zmp_shift_step_down_m = gait.zmp_shift_step_down;
  p.com_height_lag_s = gait.com_height_lag;
  p.com_dip_m = gait.com_dips;
  p.zmp_transfer_early = gait.zmp_transfer_early;
  p.torso_lean.up = gait.torso_lean_up;
  p.torso_lean.down = gait.torso_lean_down;
  p.torso_lean.stairs = gait.torso_lean_stairs_deg * kDeg;
  return p;
}

std::vector<PlannedStep> expandSteps(const WalkSpec& walk) {
  std::vector<PlannedStep> out;
  for (const StepSpec& s : walk.steps) {
    PlannedStep p;
    p.params.lx = s.lx;
    p.params.ly = s.ly;
    p.params.lz = s.lz.value_or(0.0);
    p.params.yaw = s.yaw_deg * kDeg;
    p.params.roll = s.roll_deg.value_or(0.0) * kDeg;
    p.params.pitch = -s.pitch_deg.value_or(0.0) * kDeg;
    p.lz_given = s.lz.has_value();
    p.roll_given = s.roll_deg.has_value();
    p.pitch_given = s.pitch_deg.has_value();
    p.line = s.line;
    for (int r = 0; r < s.repeat; ++r) out.push_back(p);
  }
  return out;
}

void followTerrain(std::vector<PlannedStep>& steps, size_t first, const lag::FootPose& left0,
                   const lag::FootPose& right0, lag::Side first_swing,
                   const lag::GroundHeight& terrain, const lag::FootholdOptions& sole,
                   const std::string& file) {
  // feet[0]: the first swing foot standing, feet[1]: the first support foot (lag's layout)
  std::vector<lag::FootPose> feet = {first_swing == lag::Side::kLeft ? left0 : right0,
                                     first_swing == lag::Side::kLeft ? right0 : left0};
  lag::Side side = first_swing;
  for (size_t n = 0; n < steps.size(); ++n) {
    lag::FootPose support = feet.back();
    lag::StepParams& p = steps[n].params;
    // A re-fit lays the started steps out as planned, moved by where the feet really are; the
    // foot the first new step leaves from stands on the ground there, not at the height an
    // earlier fit gave it before it crept on down a slope. Up the 10 deg ramp that height was
    // 1.8 mm above the foot, the landing on the plateau beyond the top was aimed 1.8 mm into
    // it, and the swing knee straightened against its stop to reach it. The rise is taken
    // from the ground under the support sole instead.
    if (n == first && first > 0)
      support.p_W.z() =
          lag::groundUnderSole(support.p_W.head<2>(), support.yaw(), terrain, sole).plane.height_m;
    if (n >= first) {
      // where the sole lands on level ground, then the plane it rests on there
      const lag::Foothold foothold = lag::fitFoothold(support, p, side, terrain, sole);
      p.lx += foothold.lx_shift_m;
      const lag::RestingPlane& plane = foothold.plane;
      if (!foothold.rests())
        throw InputError(fileLine(file, steps[n].line),
                         acrossAnEdge(static_cast<int>(n) + 1, support, p, side, terrain, sole));
      if (!steps[n].lz_given) p.lz = plane.height_m - support.p_W.z();
      if (!steps[n].pitch_given) p.pitch = -std::atan(plane.rise_fwd);
      if (!steps[n].roll_given) p.roll = std::atan(plane.rise_left);
    }
    feet.push_back(lag::landingPose(support, p, side));
    side = lag::opposite(side);
  }
}

lag::StepCommand stepCommand(const CommandEvent& c) {
  lag::StepCommand out;
  out.lx = c.lx;
  out.ly = c.ly;
  out.lz = c.lz;
  if (c.yaw_deg) out.yaw = *c.yaw_deg * kDeg;
  if (c.roll_deg) out.roll = *c.roll_deg * kDeg;
  if (c.pitch_deg) out.pitch = -*c.pitch_deg * kDeg;
  return out;
}

bool isClosingStep(const std::vector<PlannedStep>& steps, size_t index) {
  return index + 1 == steps.size() && steps[index].params.lx == 0 && steps[index].params.yaw == 0;
}

}  // namespace rh1
