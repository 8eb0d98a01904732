#include "app/scenario/walk_elements.hpp"

#include "app/scenario/attribute_reader.hpp"
#include "app/scenario/child_elements.hpp"

namespace rh1 {

using tinyxml2::XMLElement;

GaitSpec parseGait(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  GaitSpec g;
  g.step_time = r.number("step_time", 0.2, 5.0, g.step_time);
  g.double_support = r.number("double_support", 0.0, 5.0, g.double_support);
  if (g.double_support >= g.step_time)
    r.fail("attribute 'double_support' must be shorter than 'step_time'");
  g.com_height = r.number("com_height", 0.3, 1.2);
  g.com_height_lag = r.number("com_height_lag", 0.0, g.step_time, g.com_height_lag);
  g.com_dips = r.numbers("com_dips", 0.0, 0.1);
  g.zmp_transfer_early = r.number("zmp_transfer_early", 0.0, 1.0, g.zmp_transfer_early);
  g.swing_height = r.number("swing_height", 0.0, 0.3, g.swing_height);
  g.swing_vertical = r.number("swing_vertical", 0.0, 0.45, g.swing_vertical);
  g.preview = r.number("preview", 0.2, 5.0, g.preview);
  g.toe_off_deg = r.number("toe_off_deg", 0.0, 45.0, g.toe_off_deg);
  g.toe_off_peak = r.number("toe_off_peak", 0.05, 1.0, g.toe_off_peak);
  g.toe_off_end = r.number("toe_off_end", 0.0, 1.0, g.toe_off_end);
  if (!(g.toe_off_peak < g.toe_off_end))
    r.fail("attribute 'toe_off_peak' must come before 'toe_off_end' in the swing");
  g.toe_off_lead = r.number("toe_off_lead", 0.0, 5.0, g.toe_off_lead);
  if (g.toe_off_lead > g.double_support)
    r.fail(
        "attribute 'toe_off_lead' must not be longer than 'double_support' (the heel rises "
        "while both feet stand)");
  g.zmp_offset_x = r.number("zmp_offset_x", -0.2, 0.2, g.zmp_offset_x);
  g.zmp_shift_step_down = r.number("zmp_shift_step_down", -0.2, 0.2, g.zmp_shift_step_down);
  const std::string reversed =
      r.choice("toe_off_reversed", {"on", "off", "descents", "backwards"}, "off");
  g.toe_off_reversed = reversed != "off";
  g.toe_off_reversed_down_only = reversed == "descents";
  g.toe_off_reversed_backward_only = reversed == "backwards";
  g.stance_heel_rise = r.choice("stance_heel_rise", {"on", "off"}, "off") == "on";
  g.torso_lean_up = r.number("torso_lean_up", -2.0, 2.0, g.torso_lean_up);
  g.torso_lean_down = r.number("torso_lean_down", -2.0, 2.0, g.torso_lean_down);
  g.torso_lean_stairs_deg = r.number("torso_lean_stairs_deg", -30.0, 30.0, g.torso_lean_stairs_deg);
  g.zmp_correction = r.choice("zmp_correction", {"on", "off"}, "on") == "on";
  g.shaping_auto = r.choice("shaping", {"auto", "off"}, "auto") == "auto";
  g.given = r.given();
  g.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return g;
}

void explainFootSpacing(AttributeReader& r) {
  r.explainRange("ly",
                 "ly is the side distance between the feet (0.18 stands them apart, more steps "
                 "out); to walk to the right, start with the right foot: <walk first=\"right\">");
}

namespace {

StepSpec parseStep(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  StepSpec s;
  s.lx = r.number("lx", -1.0, 1.0, s.lx);
  explainFootSpacing(r);
  s.ly = r.number("ly", 0.0, 1.0, s.ly);
  s.lz = r.number("lz", -0.5, 0.5);
  s.yaw_deg = r.number("yaw_deg", -90, 90, s.yaw_deg);
  s.roll_deg = r.number("roll_deg", -45, 45);
  s.pitch_deg = r.number("pitch_deg", -45, 45);
  s.repeat = r.integer("repeat", 1, 10000).value_or(1);
  s.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return s;
}

}  // namespace

WalkSpec parseWalk(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  WalkSpec w;
  w.terrain = r.choice("terrain", {"flat", "follow"}, "flat") == "follow" ? TerrainMode::kFollow
                                                                          : TerrainMode::kFlat;
  w.first = r.choice("first", {"left", "right"}, "left") == "right" ? lag::Side::kRight
                                                                    : lag::Side::kLeft;
  w.collision_check = r.choice("collision_check", {"on", "off"}, "on") == "on";
  w.edge_clearance = r.number("edge_clearance", 0.0, 0.1, w.edge_clearance);
  w.riser_clearance = r.number("riser_clearance", 0.0, 0.1, w.riser_clearance);
  w.given = r.given();
  w.line = e->GetLineNum();
  r.rejectUnknown();
  forEachChild(e, file,
               {{"step", [&](const XMLElement* c) { w.steps.push_back(parseStep(c, file)); }}});
  if (w.steps.empty()) r.fail("needs at least one <step>");
  return w;
}

}  // namespace rh1
