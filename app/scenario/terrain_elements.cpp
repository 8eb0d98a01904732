#include "app/scenario/terrain_elements.hpp"

#include "app/scenario/attribute_reader.hpp"
#include "app/scenario/child_elements.hpp"

namespace rh1 {
namespace {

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
  s.count = r.requiredInteger("count", 1, 100);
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
  s.pos = r.requiredVector3("pos", -1e3, 1e3);
  s.size = r.requiredVector3("size", 1e-4, 1e3);
  s.euler_deg = r.vector3("euler_deg", -360, 360, s.euler_deg);
  s.line = e->GetLineNum();
  r.rejectUnknown();
  noChildren(e, file);
  return s;
}

}  // namespace

TerrainSpec parseTerrain(const XMLElement* e, const std::string& file) {
  AttributeReader(e, file).rejectUnknown();
  TerrainSpec t;
  forEachChild(e, file,
               {{"ramp", [&](const XMLElement* c) { t.ramps.push_back(parseRamp(c, file)); }},
                {"stairs", [&](const XMLElement* c) { t.stairs.push_back(parseStairs(c, file)); }},
                {"box", [&](const XMLElement* c) { t.boxes.push_back(parseBox(c, file)); }}});
  return t;
}

}  // namespace rh1
