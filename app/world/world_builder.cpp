#include "app/world/world_builder.hpp"

#include <tinyxml2.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "lag/math/angles.hpp"
#include "app/core/errors.hpp"
#include "app/world/model_errors.hpp"

namespace rh1 {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr double kDeg = lag::kRadPerDeg;

std::string join(std::initializer_list<double> values) {
  std::ostringstream out;
  out.precision(12);
  bool first = true;
  for (double v : values) {
    out << (first ? "" : " ") << v;
    first = false;
  }
  return out.str();
}

XMLElement* childOrNew(XMLDocument& doc, XMLElement* parent, const char* name, bool front) {
  if (XMLElement* e = parent->FirstChildElement(name)) return e;
  XMLElement* e = doc.NewElement(name);
  if (front)
    parent->InsertFirstChild(e);
  else
    parent->InsertEndChild(e);
  return e;
}

XMLElement* addTerrainGeom(XMLDocument& doc, XMLElement* world, const std::string& name,
                           const std::string& pos, const std::string& size,
                           const std::string& quat) {
  XMLElement* g = doc.NewElement("geom");
  g->SetAttribute("name", name.c_str());
  g->SetAttribute("type", "box");
  g->SetAttribute("pos", pos.c_str());
  g->SetAttribute("size", size.c_str());
  if (!quat.empty()) g->SetAttribute("quat", quat.c_str());
  g->SetAttribute("material", "rh1bench_terrain");
  g->SetAttribute("group", kTerrainGroup);
  g->SetAttribute("friction", "1 0.02 0.001");
  world->InsertEndChild(g);
  return g;
}

// Quaternion of MuJoCo's default Euler sequence "xyz" (axes that move with the frame).
std::string eulerXyzQuat(const Vec3& euler_deg) {
  double q[4] = {1, 0, 0, 0};
  for (int axis = 0; axis < 3; ++axis) {
    const double half = 0.5 * euler_deg[axis] * kDeg;
    double r[4] = {std::cos(half), 0, 0, 0};
    r[1 + axis] = std::sin(half);
    double out[4];
    mju_mulQuat(out, q, r);
    std::memcpy(q, out, sizeof(q));
  }
  return join({q[0], q[1], q[2], q[3]});
}

void addRamp(XMLDocument& doc, XMLElement* world, const RampSpec& r, int index,
             const std::string& file) {
  const double theta = r.angle_deg * kDeg;
  const double z_end = r.z + r.length * std::tan(theta);
  if (r.z < 0 || z_end < -1e-9)
    throw InputError(fileLine(file, r.line),
                     "<ramp> top would go below the ground (from z=" + std::to_string(r.z) +
                         " to " + std::to_string(z_end) + "): raise 'z'");
  // A box whose top face is the slope; thick enough that its underside is below the floor
  // everywhere, so the ramp is solid down to the ground.
  const double top_max = std::max(r.z, z_end);
  const double thickness = top_max * std::cos(theta) + 0.1;
  const double half_len = 0.5 * r.length / std::cos(theta);
  const double cx = r.x + 0.5 * r.length, cz = r.z + 0.5 * (z_end - r.z);
  // top-face normal (-sin, 0, cos); the centre sits half a thickness beneath the top face
  const double px = cx + 0.5 * thickness * std::sin(theta);
  const double pz = cz - 0.5 * thickness * std::cos(theta);
  addTerrainGeom(doc, world, "ramp" + std::to_string(index), join({px, r.y, pz}),
                 join({half_len, 0.5 * r.width, 0.5 * thickness}),
                 join({std::cos(-0.5 * theta), 0, std::sin(-0.5 * theta), 0}));
}

void addStairs(XMLDocument& doc, XMLElement* world, const StairsSpec& s, int index,
               const std::string& file) {
  for (int i = 0; i < s.count; ++i) {
    const double top = s.z + (i + 1) * s.rise;
    if (s.z < 0 || top < -1e-9)
      throw InputError(fileLine(file, s.line),
                       "<stairs> step " + std::to_string(i) +
                           " would go below the ground: raise 'z' or use fewer steps");
    if (top < 1e-6) continue;  // level with the floor: nothing to build
    addTerrainGeom(doc, world, "stairs" + std::to_string(index) + "_step" + std::to_string(i),
                   join({s.x + (i + 0.5) * s.tread, s.y, 0.5 * top}),
                   join({0.5 * s.tread, 0.5 * s.width, 0.5 * top}), "");
  }
}

void addAssets(XMLDocument& doc, XMLElement* root) {
  XMLElement* asset = childOrNew(doc, root, "asset", false);
  auto add = [&](const char* tag,
                 std::initializer_list<std::pair<const char*, const char*>> attrs) {
    XMLElement* e = doc.NewElement(tag);
    for (const auto& [k, v] : attrs) e->SetAttribute(k, v);
    asset->InsertEndChild(e);
  };
  add("texture", {{"name", "rh1bench_sky"},
                  {"type", "skybox"},
                  {"builtin", "gradient"},
                  {"rgb1", "0.55 0.7 0.85"},
                  {"rgb2", "0.1 0.12 0.15"},
                  {"width", "256"},
                  {"height", "1536"}});
  add("texture", {{"name", "rh1bench_grid"},
                  {"type", "2d"},
                  {"builtin", "checker"},
                  {"rgb1", "0.32 0.34 0.36"},
                  {"rgb2", "0.42 0.44 0.46"},
                  {"width", "512"},
                  {"height", "512"},
                  {"mark", "edge"},
                  {"markrgb", "0.55 0.57 0.6"}});
  add("material", {{"name", "rh1bench_floor"},
                   {"texture", "rh1bench_grid"},
                   {"texrepeat", "4 4"},
                   {"texuniform", "true"}});
  add("material", {{"name", "rh1bench_terrain"}, {"rgba", "0.55 0.5 0.42 1"}});
}

// Reads the robot's MJCF into `doc`; why it cannot, at the scenario's <robot> line.
void readRobotXml(const Scenario& s, XMLDocument& doc) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(s.robot_model, ec);
  if (!fs::exists(status))
    throw robotModelError(s, "cannot read " + modelAsNamed(s) + ": no such file");
  if (fs::is_directory(status))
    throw robotModelError(s, "cannot read " + modelAsNamed(s) + ": it is a directory");
  errno = 0;
  const tinyxml2::XMLError loaded = doc.LoadFile(s.robot_model.c_str());
  const int open_errno = errno;
  if (loaded == tinyxml2::XML_SUCCESS) return;
  if (loaded == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
      loaded == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
      loaded == tinyxml2::XML_ERROR_FILE_READ_ERROR)
    throw robotModelError(s, "cannot read " + modelAsNamed(s) + ": " +
                                 (open_errno ? std::strerror(open_errno) : doc.ErrorName()));
  // tinyxml2's text repeats the error id and line; keep what it saw
  const std::string text = doc.ErrorStr() ? doc.ErrorStr() : "";
  const size_t colon = text.find(": ", text.find("Line number="));
  throw robotModelError(s, modelAsNamed(s) + " is not valid XML (" + doc.ErrorName() +
                               " at its line " + std::to_string(doc.ErrorLineNum()) + ")" +
                               (colon == std::string::npos ? "" : ": " + text.substr(colon + 2)));
}

}  // namespace

std::string composeWorldXml(const Scenario& scenario) {
  XMLDocument doc;
  readRobotXml(scenario, doc);
  XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "mujoco") != 0)
    throw robotModelError(scenario, modelAsNamed(scenario) + " is not MJCF: its root element is <" +
                                        (root ? root->Name() : "") + ">, not <mujoco>");
  XMLElement* world = childOrNew(doc, root, "worldbody", false);

  addAssets(doc, root);

  // floor first so that it is geom 0; lights for shadows
  XMLElement* floor = doc.NewElement("geom");
  floor->SetAttribute("name", "floor");
  floor->SetAttribute("type", "plane");
  floor->SetAttribute("size", "20 20 0.05");
  floor->SetAttribute("material", "rh1bench_floor");
  floor->SetAttribute("group", kTerrainGroup);
  floor->SetAttribute("friction", "1 0.02 0.001");
  world->InsertFirstChild(floor);
  XMLElement* sun = doc.NewElement("light");
  sun->SetAttribute("name", "sun");
  sun->SetAttribute("directional", "true");
  sun->SetAttribute("pos", "0 0 5");
  sun->SetAttribute("dir", "-0.3 0.2 -1");
  sun->SetAttribute("diffuse", "0.5 0.5 0.5");
  sun->SetAttribute("castshadow", "false");
  world->InsertAfterChild(floor, sun);

  for (size_t i = 0; i < scenario.terrain.ramps.size(); ++i)
    addRamp(doc, world, scenario.terrain.ramps[i], static_cast<int>(i), scenario.file);
  for (size_t i = 0; i < scenario.terrain.stairs.size(); ++i)
    addStairs(doc, world, scenario.terrain.stairs[i], static_cast<int>(i), scenario.file);
  for (size_t i = 0; i < scenario.terrain.boxes.size(); ++i) {
    const BoxSpec& b = scenario.terrain.boxes[i];
    addTerrainGeom(doc, world, "box" + std::to_string(i), join({b.pos[0], b.pos[1], b.pos[2]}),
                   join({b.size[0], b.size[1], b.size[2]}), eulerXyzQuat(b.euler_deg));
  }

  // a shadow-casting spot light that follows the robot's centre of mass
  if (XMLElement* pelvis = world->FirstChildElement("body")) {
    XMLElement* spot = doc.NewElement("light");
    spot->SetAttribute("name", "key");
    spot->SetAttribute("mode", "trackcom");
    spot->SetAttribute("pos", "-1.0 -1.5 3.5");
    spot->SetAttribute("dir", "0.28 0.42 -1");
    spot->SetAttribute("diffuse", "0.7 0.7 0.7");
    spot->SetAttribute("cutoff", "60");
    spot->SetAttribute("castshadow", "true");
    pelvis->InsertFirstChild(spot);
  }

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

namespace {

ModelPtr compileXml(const std::string& xml, const Scenario& scenario) {
  // mjVFS holds 2000 file names inline: far too large for the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "rh1bench_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("cannot create the in-memory MJCF file");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) {
    // MuJoCo's line numbers count in the composed world, not in the model file: hence
    // "the world built on" it
    std::string why = error;
    while (!why.empty() && why.back() == '\n') why.pop_back();
    for (char& c : why)
      if (c == '\n') c = ' ';
    throw robotModelError(scenario, "MuJoCo cannot compile the world built on " +
                                        modelAsNamed(scenario) + ": " + why);
  }
  return ModelPtr(m);
}

}  // namespace

ModelPtr buildWorld(const Scenario& scenario) {
  return compileXml(composeWorldXml(scenario), scenario);
}

ModelPtr loadModelFile(const std::string& path) {
  Scenario bare;
  bare.file = path;
  bare.robot_model = path;
  return buildWorld(bare);
}

}  // namespace rh1
