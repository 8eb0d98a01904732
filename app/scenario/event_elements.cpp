#include "app/scenario/event_elements.hpp"

#include "app/scenario/attribute_reader.hpp"
#include "app/scenario/child_elements.hpp"
#include "app/scenario/walk_elements.hpp"

namespace rh1 {
namespace {

using tinyxml2::XMLElement;

CommandEvent parseCommand(const XMLElement* e, const std::string& file, double duration) {
  AttributeReader r(e, file);
  CommandEvent c;
  c.at = r.requiredNumber("at", 0.0, duration);
  c.lx = r.number("lx", -1.0, 1.0);
  explainFootSpacing(r);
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
  p.force = r.requiredVector3("force", -1e5, 1e5);
  p.duration = r.requiredNumber("duration", 1e-3, 60);
  p.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return p;
}

}  // namespace

ScenarioEvents parseEvents(const XMLElement* e, const std::string& file, double duration) {
  AttributeReader(e, file).rejectUnknown();
  ScenarioEvents events;
  forEachChild(
      e, file,
      {{"command",
        [&](const XMLElement* c) { events.commands.push_back(parseCommand(c, file, duration)); }},
       {"push",
        [&](const XMLElement* c) { events.pushes.push_back(parsePush(c, file, duration)); }}});
  return events;
}

}  // namespace rh1
