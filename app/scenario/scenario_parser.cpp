#include "app/scenario/scenario_parser.hpp"

#include <tinyxml2.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/core/errors.hpp"
#include "app/core/shared_files.hpp"
#include "app/scenario/attribute_reader.hpp"
#include "app/scenario/child_elements.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

RampSpec parseRamp(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  RampSpec s;
  s.x = r.requiredNumber("x", -1e3, 1e3);
  s.y = r.number("y", -1e3, 1e3, 0.0);
  s.z = r.number("z", -10, 10, 0.0);
  s.length = r.requiredNumber("length", 0.01, 100);
  s.width = r.number("width", 0.1, 100, 1.6);
  s.angle_deg = r.requiredNumber("angle_deg", -30, 30);
  s.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return s;
}

StairsSpec parseStairs(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  StairsSpec s;
  s.x = r.requiredNumber("x", -1e3, 1e3);
  s.y = r.number("y", -1e3, 1e3, 0.0);
  s.z = r.number("z", -10, 10, 0.0);
  if (!r.has("count")) r.fail("is missing the required attribute 'count'");
  s.count = *r.integer("count", 1, 100);
  s.rise = r.requiredNumber("rise", -0.5, 0.5);
  if (s.rise == 0) r.fail("attribute 'rise' must not be 0 (use a box for a flat platform)");
  s.tread = r.requiredNumber("tread", 0.05, 10);
  s.width = r.number("width", 0.1, 100, 1.6);
  s.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return s;
}

BoxSpec parseBox(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  BoxSpec s;
  if (!r.has("pos")) r.fail("is missing the required attribute 'pos'");
  if (!r.has("size")) r.fail("is missing the required attribute 'size'");
  s.pos = r.vector3("pos", -1e3, 1e3, s.pos);
  s.size = r.vector3("size", 1e-4, 1e3, s.size);
  s.euler_deg = r.vector3("euler_deg", -360, 360, s.euler_deg);
  s.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return s;
}

GaitSpec parseGait(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  GaitSpec g;
  g.step_time = r.number("step_time", 0.2, 5.0, g.step_time);
  g.double_support = r.number("double_support", 0.0, 5.0, g.double_support);
  if (g.double_support >= g.step_time)
    r.fail("attribute 'double_support' must be shorter than 'step_time'");
  g.com_height = r.number("com_height", 0.3, 1.2);
  g.com_height_lag = r.number("com_height_lag", 0.0, g.step_time, g.com_height_lag);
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
  g.toe_off_reversed = r.choice("toe_off_reversed", {"on", "off"}, "off") == "on";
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

StepSpec parseStep(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  StepSpec s;
  s.lx = r.number("lx", -1.0, 1.0, s.lx);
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

WalkSpec parseWalk(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  WalkSpec w;
  w.terrain = r.choice("terrain", {"flat", "follow"}, "flat") == "follow" ? TerrainMode::kFollow
                                                                          : TerrainMode::kFlat;
  w.first = r.choice("first", {"left", "right"}, "left") == "right" ? Foot::kRight : Foot::kLeft;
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

CommandEvent parseCommand(const XMLElement* e, const std::string& file, double duration) {
  AttributeReader r(e, file);
  CommandEvent c;
  c.at = r.requiredNumber("at", 0.0, duration);
  c.lx = r.number("lx", -1.0, 1.0);
  c.ly = r.number("ly", 0.0, 1.0);
  c.lz = r.number("lz", -0.5, 0.5);
  c.yaw_deg = r.number("yaw_deg", -90, 90);
  c.roll_deg = r.number("roll_deg", -45, 45);
  c.pitch_deg = r.number("pitch_deg", -45, 45);
  c.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  if (!c.lx && !c.ly && !c.lz && !c.yaw_deg && !c.roll_deg && !c.pitch_deg)
    r.fail("changes nothing: give at least one of lx, ly, lz, yaw_deg, roll_deg, pitch_deg");
  return c;
}

PushEvent parsePush(const XMLElement* e, const std::string& file, double duration) {
  AttributeReader r(e, file);
  PushEvent p;
  p.at = r.requiredNumber("at", 0.0, duration);
  p.body = r.requiredText("body");
  if (!r.has("force")) r.fail("is missing the required attribute 'force'");
  p.force = r.vector3("force", -1e5, 1e5, p.force);
  p.duration = r.requiredNumber("duration", 1e-3, 60);
  p.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return p;
}

Criteria parseCriteria(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  Criteria c;
  c.fall =
      r.choice("fall", {"forbid", "allow"}, "forbid") == "allow" ? Rule::kAllow : Rule::kForbid;
  c.min_zmp_margin = r.number("min_zmp_margin", -1.0, 1.0, c.min_zmp_margin);
  c.joint_limits_strict = r.choice("joint_limits", {"strict", "off"}, "strict") == "strict";
  c.max_torque_ratio = r.number("max_torque_ratio", 1e-3, 100, c.max_torque_ratio);
  c.max_final_error = r.number("max_final_error", 1e-4, 1e3, c.max_final_error);
  c.self_collision = r.choice("self_collision", {"forbid", "allow"}, "forbid") == "allow"
                         ? Rule::kAllow
                         : Rule::kForbid;
  c.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return c;
}

VideoSpec parseVideo(const XMLElement* e, const std::string& file) {
  AttributeReader r(e, file);
  VideoSpec v;
  v.width = r.integer("width", 16, 3840).value_or(v.width);
  v.height = r.integer("height", 16, 2160).value_or(v.height);
  if (v.width % 2 || v.height % 2) r.fail("width and height must be even (H.264 yuv420p)");
  v.fps = r.integer("fps", 1, 240).value_or(v.fps);
  v.camera = r.choice("camera", {"follow", "side", "front", "fixed"}, v.camera);
  r.rejectUnknown();
  noChildren(e, file);
  return v;
}

}  // namespace

std::string defaultRobotModelPath() {
  if (const char* env = std::getenv("RH1_MODEL")) return env;
  return sharedFile("mjcf/rh1.xml");
}

Scenario parseScenarioText(const std::string& text, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    // tinyxml2's text repeats the error id and line; keep the name and what it saw
    std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
    const size_t colon = detail.find(": ", detail.find("Line number="));
    detail = colon == std::string::npos ? "" : ": " + detail.substr(colon + 2);
    throw InputError(fileLine(file, doc.ErrorLineNum()),
                     std::string("malformed XML (") + doc.ErrorName() + ")" + detail);
  }
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "scenario") {
    throw InputError(fileLine(file, root ? root->GetLineNum() : 0),
                     "the root element must be <scenario>");
  }

  Scenario s;
  s.file = file;
  AttributeReader r(root, file);
  s.name = r.requiredText("name");
  if (s.name.empty() || s.name.find_first_of("/\\ \t\n") != std::string::npos)
    r.fail("attribute 'name' must be a non-empty word without spaces or slashes");
  s.duration = r.requiredNumber("duration", 0.01, 3600);
  const std::string version = r.requiredText("version");
  if (version != "1")
    r.fail("attribute 'version': only version 1 is supported, got '" + version + "'");
  s.expect = r.choice("expect", {"pass", "fail"}, "pass") == "pass" ? Expect::kPass : Expect::kFail;
  if (auto reason = r.text("expect_reason")) {
    // every criterion but the simulation's own health, which no walk is written to fail
    s.expect_reason = criterionNamed(*reason);
    if (!s.expect_reason || *s.expect_reason == Criterion::kMujoco) {
      r.fail("attribute 'expect_reason': '" + *reason +
             "' is not one of joint_limits|fall|zmp_margin|torque|self_collision|final_error");
    }
    if (s.expect != Expect::kFail) r.fail("attribute 'expect_reason' needs expect=\"fail\"");
  }
  r.rejectUnknown();

  const fs::path base = fs::path(file).parent_path();
  s.robot_model = defaultRobotModelPath();
  std::set<std::string> seen;
  forEachChild(
      root, file,
      {{"description",
        [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          AttributeReader(e, file).rejectUnknown();
          noChildren(e, file);
          s.description = e->GetText() ? e->GetText() : "";
        }},
       {"robot",
        [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          AttributeReader a(e, file);
          const std::string model = a.requiredText("model");
          a.rejectUnknown();
          noChildren(e, file);
          fs::path p(model);
          s.robot_model = (p.is_absolute() ? p : base / p).lexically_normal().string();
          s.robot_model_written = model;
          s.robot_line = e->GetLineNum();
        }},
       {"terrain",
        [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          AttributeReader(e, file).rejectUnknown();
          forEachChild(
              e, file,
              {{"ramp",
                [&](const XMLElement* c) { s.terrain.ramps.push_back(parseRamp(c, file)); }},
               {"stairs",
                [&](const XMLElement* c) { s.terrain.stairs.push_back(parseStairs(c, file)); }},
               {"box",
                [&](const XMLElement* c) { s.terrain.boxes.push_back(parseBox(c, file)); }}});
        }},
       {"gait",
        [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          s.gait = parseGait(e, file);
        }},
       {"walk",
        [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          s.walk = parseWalk(e, file);
        }},
       {"events",
        [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          AttributeReader(e, file).rejectUnknown();
          forEachChild(e, file,
                       {{"command",
                         [&](const XMLElement* c) {
                           s.commands.push_back(parseCommand(c, file, s.duration));
                         }},
                        {"push", [&](const XMLElement* c) {
                           s.pushes.push_back(parsePush(c, file, s.duration));
                         }}});
        }},
       {"criteria",
        [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          s.criteria = parseCriteria(e, file);
        }},
       {"video", [&](const XMLElement* e) {
          onlyOnce(e, file, seen);
          s.video = parseVideo(e, file);
        }}});

  if (!s.commands.empty() && !s.walk) {
    throw InputError(fileLine(file, s.commands.front().line),
                     "<command> changes steps, but the scenario has no <walk>");
  }
  return s;
}

Scenario parseScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "error while reading the scenario file");
  return parseScenarioText(text.str(), path);
}

}  // namespace rh1
