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
#include "app/scenario/event_elements.hpp"
#include "app/scenario/terrain_elements.hpp"
#include "app/scenario/walk_elements.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

// The <scenario> element of `text`, parsed into `doc`.
const XMLElement* scenarioRoot(tinyxml2::XMLDocument& doc, const std::string& text,
                               const std::string& file) {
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
  return root;
}

// name, duration, version, expect and expect_reason
void readScenarioAttributes(const XMLElement* root, const std::string& file, Scenario& s) {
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
}

std::string parseDescription(const XMLElement* e, const std::string& file) {
  AttributeReader(e, file).rejectUnknown();
  noChildren(e, file);
  return e->GetText() ? e->GetText() : "";
}

// <robot model="...">: the path relative to the scenario file, and as written for messages
void readRobot(const XMLElement* e, const std::string& file, Scenario& s) {
  AttributeReader r(e, file);
  const std::string model = r.requiredText("model");
  r.rejectUnknown();
  noChildren(e, file);
  const fs::path path(model);
  const fs::path base = fs::path(file).parent_path();
  s.robot_model = (path.is_absolute() ? path : base / path).lexically_normal().string();
  s.robot_model_written = model;
  s.robot_line = e->GetLineNum();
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

// The sections in file order, each at most once, each read by its own function.
void readSections(const XMLElement* root, const std::string& file, Scenario& s) {
  std::set<std::string> seen;
  auto once = [&](std::function<void(const XMLElement*)> read) {
    return [&seen, &file, read](const XMLElement* e) {
      onlyOnce(e, file, seen);
      read(e);
    };
  };
  forEachChild(root, file,
               {{"description", once([&](auto e) { s.description = parseDescription(e, file); })},
                {"robot", once([&](auto e) { readRobot(e, file, s); })},
                {"terrain", once([&](auto e) { s.terrain = parseTerrain(e, file); })},
                {"gait", once([&](auto e) { s.gait = parseGait(e, file); })},
                {"walk", once([&](auto e) { s.walk = parseWalk(e, file); })},
                {"events", once([&](auto e) {
                   ScenarioEvents events = parseEvents(e, file, s.duration);
                   s.commands = std::move(events.commands);
                   s.pushes = std::move(events.pushes);
                 })},
                {"criteria", once([&](auto e) { s.criteria = parseCriteria(e, file); })},
                {"video", once([&](auto e) { s.video = parseVideo(e, file); })}});
}

// What no single section can check: a <command> changes the steps of a <walk>.
void checkAcrossSections(const Scenario& s, const std::string& file) {
  if (!s.commands.empty() && !s.walk) {
    throw InputError(fileLine(file, s.commands.front().line),
                     "<command> changes steps, but the scenario has no <walk>");
  }
  // one COM dip per step of the walk, its repeats counted
  if (!s.gait.com_dips.empty()) {
    size_t steps = 0;
    if (s.walk)
      for (const StepSpec& step : s.walk->steps) steps += static_cast<size_t>(step.repeat);
    if (s.gait.com_dips.size() != steps)
      throw InputError(fileLine(file, s.gait.line),
                       "<gait> attribute 'com_dips' gives " + std::to_string(s.gait.com_dips.size()) +
                           " dips for a walk of " + std::to_string(steps) +
                           " steps: one per step, repeats counted");
  }
}

}  // namespace

std::string defaultRobotModelPath() {
  if (const char* env = std::getenv("RH1_MODEL")) return env;
  return sharedFile("mjcf/rh1.xml");
}

Scenario parseScenarioText(const std::string& text, const std::string& file) {
  tinyxml2::XMLDocument doc;
  const XMLElement* root = scenarioRoot(doc, text, file);
  Scenario s;
  s.file = file;
  readScenarioAttributes(root, file, s);
  s.robot_model = defaultRobotModelPath();  // until a <robot> names another
  readSections(root, file, s);
  checkAcrossSections(s, file);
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
