#include "app/sweep/envelope.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "lag/math/angles.hpp"
#include "app/core/errors.hpp"
#include "app/sweep/sweep.hpp"

namespace rh1 {
namespace {

using nlohmann::json;
using tinyxml2::XMLElement;


const char* kindName(QuantityKind k) {
  switch (k) {
    case QuantityKind::kSpeed:
      return "speed";
    case QuantityKind::kPush:
      return "push";
    case QuantityKind::kRamp:
      return "ramp";
    case QuantityKind::kStairs:
      break;
  }
  return "stairs";
}

// One generated step.
struct Step {
  double lx, ly;
  int repeat = 1;
};

// Terrain pieces of the ramp and stairs variants (geometry of scenarios/ramp_*_5deg.xml and
// stairs_*_6cm.xml with the angle or rise replaced).
constexpr double kRampX = 0.6, kRampLength = 1.6, kWidth = 1.6;
constexpr double kStairsTread = 0.30;
constexpr int kStairsCount = 4;

void removeChildren(XMLElement* root, const char* name) {
  while (XMLElement* e = root->FirstChildElement(name)) root->DeleteChild(e);
}

// A new child of <scenario>, placed before <criteria> (or last) so the file reads in the
// usual order.
XMLElement* newSection(XMLElement* root, const char* name) {
  XMLElement* e = root->GetDocument()->NewElement(name);
  XMLElement* anchor = root->FirstChildElement("criteria");
  if (anchor && anchor->PreviousSibling())
    root->InsertAfterChild(anchor->PreviousSibling(), e);
  else if (anchor)
    root->InsertFirstChild(e);
  else
    root->InsertEndChild(e);
  return e;
}

XMLElement* addChild(XMLElement* parent, const char* name,
                     const std::vector<std::pair<const char*, std::string>>& attributes) {
  XMLElement* e = parent->InsertNewChildElement(name);
  for (const auto& [key, value] : attributes) e->SetAttribute(key, value.c_str());
  return e;
}

// Heights: 9 significant digits, as computed.
std::string preciseNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", v);
  return text;
}

std::string vec3(double x, double y, double z) {
  return envelopeNumber(x) + " " + envelopeNumber(y) + " " + preciseNumber(z);
}

// A <walk> with `steps`; `follow`: terrain following.
double writeWalk(XMLElement* root, const std::vector<Step>& steps, lag::Side first, bool follow,
                 bool stairs) {
  removeChildren(root, "walk");
  XMLElement* walk = newSection(root, "walk");
  if (follow) walk->SetAttribute("terrain", "follow");
  if (first == lag::Side::kRight) walk->SetAttribute("first", "right");
  if (stairs) walk->SetAttribute("riser_clearance", "0.025");
  int count = 0;
  for (const Step& s : steps) {
    XMLElement* e =
        addChild(walk, "step", {{"lx", envelopeNumber(s.lx)}, {"ly", envelopeNumber(s.ly)}});
    if (s.repeat > 1) e->SetAttribute("repeat", s.repeat);
    count += s.repeat;
  }
  return count;
}

// The foot that swings in step n (1-based) of a walk whose first step is `first`.
lag::Side swingFoot(int n, lag::Side first) {
  const bool odd = n % 2 == 1;
  return odd ? first : lag::opposite(first);
}

}  // namespace

std::string envelopeNumber(double v) {
  if (std::fabs(v) < 5e-13) v = 0;  // no "-0" or "1e-17"
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

const std::vector<EnvelopeQuantity>& envelopeQuantities() {
  static const std::vector<EnvelopeQuantity> kAll = [] {
    std::vector<EnvelopeQuantity> q;
    // upper ends: 1.6 km/h forwards (the paper's 1 km/h in simulation and headroom), less
    // backwards and diagonally, least sideways (side steps widen the stance)
    const double speed_upper[8] = {1.6, 1.2, 0.6, 1.0, 1.2, 1.0, 0.6, 1.2};
    for (int i = 0; i < 8; ++i) {
      const int deg = 45 * i;
      q.push_back({"speed_" + std::to_string(deg), QuantityKind::kSpeed, "km/h",
                   std::to_string(deg) + " deg", static_cast<double>(deg), 1, speed_upper[i]});
    }
    const std::pair<const char*, double> pushes[4] = {
        {"forward", 0}, {"backward", 180}, {"left", 90}, {"right", 270}};
    for (const auto& [dir, angle] : pushes)
      q.push_back({std::string("push_") + dir, QuantityKind::kPush, "N*s", dir, angle, 1, 20.0});
    q.push_back({"ramp_up", QuantityKind::kRamp, "deg", "up", 0, 1, 16.0});
    q.push_back({"ramp_down", QuantityKind::kRamp, "deg", "down", 0, -1, 16.0});
    q.push_back({"stairs_up", QuantityKind::kStairs, "m", "up", 0, 1, 0.20});
    q.push_back({"stairs_down", QuantityKind::kStairs, "m", "down", 0, -1, 0.20});
    return q;
  }();
  return kAll;
}

std::vector<EnvelopeQuantity> selectQuantities(const std::vector<std::string>& only,
                                               const Shard& shard) {
  const auto& all = envelopeQuantities();
  std::vector<EnvelopeQuantity> chosen;
  if (only.empty()) {
    chosen = all;
  } else {
    std::set<std::string> wanted;
    for (const auto& name : only) {
      const bool known = std::any_of(all.begin(), all.end(),
                                     [&](const EnvelopeQuantity& q) { return q.name == name; });
      if (!known) {
        std::string names;
        for (const auto& q : all) names += (names.empty() ? "" : ", ") + q.name;
        throw InputError("", "--only: unknown quantity '" + name + "' (known: " + names + ")");
      }
      wanted.insert(name);
    }
    for (const auto& q : all)
      if (wanted.count(q.name)) chosen.push_back(q);
  }
  std::vector<EnvelopeQuantity> mine;
  for (size_t i : shardPositions(chosen.size(), shard)) mine.push_back(chosen[i]);
  return mine;
}

BaseWalk baseWalk(const Scenario& base) {
  if (!base.walk || base.walk->steps.empty())
    throw InputError(base.file, "the envelope needs a walking base scenario (it has no <walk>)");
  BaseWalk w;
  w.step_time = base.gait.step_time;
  w.double_support = base.gait.double_support;
  w.first = base.walk->first;
  const StepSpec* cruise = &base.walk->steps.front();
  for (const StepSpec& s : base.walk->steps) {
    w.steps += s.repeat;
    if (s.repeat > cruise->repeat) cruise = &s;
  }
  w.ly = cruise->ly;
  w.cruise_lx = std::fabs(cruise->lx) >= 0.04 ? std::fabs(cruise->lx) : 0.08;
  if (w.steps < 4)
    throw InputError(fileLine(base.file, base.walk->line),
                     "the envelope needs a base walk of at least 4 steps (it has " +
                         std::to_string(w.steps) + ") to push it in mid walk");
  // mid single support of a step before the middle of the walk, so that the walk goes on for
  // several steps after the push (push_lateral.xml: step 5 of 12, at 4.30 s)
  w.push_step = std::max(1, w.steps / 2 - 1);
  const double single = w.step_time - w.double_support;
  w.push_at = w.step_time * w.push_step + 0.5 * single - 0.5 * kPushDuration;
  const lag::Side swing = swingFoot(w.push_step, w.first);
  w.push_stance = swing == lag::Side::kLeft ? "right" : "left";
  return w;
}

std::string envelopeVariantXml(const std::string& base_file, const Scenario& base,
                               const EnvelopeQuantity& q, double value,
                               const std::string& variant_name, const VariantOptions& options) {
  const BaseWalk w = baseWalk(base);
  const double T = w.step_time;
  tinyxml2::XMLDocument doc;
  XMLElement* root = loadVariantDocument(doc, base_file, variant_name);
  root->SetAttribute("expect", "pass");
  root->DeleteAttribute("expect_reason");
  removeChildren(root, "description");
  XMLElement* description = root->GetDocument()->NewElement("description");
  root->InsertFirstChild(description);
  description->SetText(("Envelope probe of " + base.name + ": " + q.name + " = " +
                        envelopeNumber(value) + " " + q.unit + " (generated by rh1bench envelope)")
                           .c_str());

  double duration = base.duration;
  if (q.kind == QuantityKind::kSpeed) {
    // flat ground, no events: `walk_steps` steps at the speed, half steps at either end
    removeChildren(root, "terrain");
    removeChildren(root, "events");
    const double v = value / 3.6, th = lag::degToRad(q.angle_deg);
    double lx = v * std::cos(th) * T;
    const double s = v * std::sin(th);
    // side steps: the stepping side's foot steps out by d, the other closes; a pair (2 T)
    // moves the body d sideways, so d = 2 |v sin| T for a mean lateral speed of v sin
    const double d = std::fabs(s) * 2 * T;
    const bool lateral = d > 1e-9;
    const lag::Side first = !lateral ? w.first : (s > 0 ? lag::Side::kLeft : lag::Side::kRight);
    if (std::fabs(lx) < 1e-12) lx = 0;
    std::vector<Step> steps;
    const int n = std::max(2, options.walk_steps);
    for (int i = 1; i <= n; ++i) {
      const double lxi = (i == 1 || i == n) ? 0.5 * lx : lx;
      const double lyi = lateral && i % 2 == 1 ? w.ly + d : w.ly;
      steps.push_back({lxi, lyi});
    }
    steps.push_back({0, w.ly});
    const double count = writeWalk(root, steps, first, false, false);
    duration = T * (count + 1) + 3;
  } else if (q.kind == QuantityKind::kPush) {
    // the base walk as it is, its own pushes replaced by this one
    XMLElement* events = root->FirstChildElement("events");
    if (!events) events = newSection(root, "events");
    removeChildren(events, "push");
    const double force = value / kPushDuration, a = lag::degToRad(q.angle_deg);
    double fx = force * std::cos(a), fy = force * std::sin(a);
    if (std::fabs(fx) < 1e-9 * force) fx = 0;
    if (std::fabs(fy) < 1e-9 * force) fy = 0;
    addChild(events, "push",
             {{"at", envelopeNumber(w.push_at)},
              {"body", "torso"},
              {"force", vec3(fx, fy, 0)},
              {"duration", envelopeNumber(kPushDuration)}});
  } else {
    removeChildren(root, "terrain");
    removeChildren(root, "events");
    XMLElement* terrain = newSection(root, "terrain");
    std::vector<Step> steps;
    if (q.kind == QuantityKind::kRamp) {
      // up: flat, the ramp from x 0.6 (1.6 m long), a plateau at its top; down: from a
      // plateau at the ramp's height, down it onto the floor. Walked with the base's cruise
      // step to 2.8 m, terrain following
      // the height rounded up to a micrometre, so that a ramp down from it never ends below
      // the floor (the world builder refuses that) for the digits written
      const double h = std::ceil(kRampLength * std::tan(lag::degToRad(value)) * 1e6) / 1e6;
      if (q.sense > 0) {
        addChild(terrain, "ramp",
                 {{"x", envelopeNumber(kRampX)},
                  {"length", envelopeNumber(kRampLength)},
                  {"width", envelopeNumber(kWidth)},
                  {"angle_deg", envelopeNumber(value)}});
        addChild(terrain, "box",
                 {{"pos", vec3(kRampX + kRampLength + 1.0, 0, 0.5 * h)},
                  {"size", vec3(1.0, 0.8, 0.5 * h)}});
      } else {
        addChild(terrain, "box",
                 {{"pos", vec3(kRampX - 1.2, 0, 0.5 * h)}, {"size", vec3(1.2, 0.8, 0.5 * h)}});
        addChild(terrain, "ramp",
                 {{"x", envelopeNumber(kRampX)},
                  {"z", preciseNumber(h)},
                  {"length", envelopeNumber(kRampLength)},
                  {"width", envelopeNumber(kWidth)},
                  {"angle_deg", envelopeNumber(-value)}});
      }
      const double c = w.cruise_lx;
      const int n = static_cast<int>(std::ceil((2.8 - 0.5 * c) / c));
      steps.push_back({0.5 * c, w.ly});
      steps.push_back({c, w.ly, n});
      steps.push_back({0, w.ly});
    } else {
      // 4 stairs, 0.30 m treads, with the footholds of stairs_up_6cm.xml (a tread at a time:
      // the lead foot 0.265 m onto each tread, the other following 0.035 m) and, down, of
      // stairs_down_6cm.xml (backwards, the climb in reverse: facing down them Rh-1's legs do
      // not reach, README). The landing at the top is a box at the stairs' height.
      const double r = value, top = kStairsCount * r;
      if (q.sense > 0) {
        addChild(terrain, "stairs",
                 {{"x", envelopeNumber(0.6)},
                  {"count", std::to_string(kStairsCount)},
                  {"rise", envelopeNumber(r)},
                  {"tread", envelopeNumber(kStairsTread)},
                  {"width", envelopeNumber(kWidth)}});
        addChild(terrain, "box",
                 {{"pos", vec3(2.4, 0, 0.5 * top)}, {"size", vec3(0.6, 0.8, 0.5 * top)}});
        steps.push_back({0.1, w.ly, 4});
        steps.push_back({0.02, w.ly});
        steps.push_back({0, w.ly});
        for (int i = 0; i < kStairsCount; ++i) {
          steps.push_back({0.265, w.ly});
          steps.push_back({0.035, w.ly});
        }
        steps.push_back({0.1, w.ly, 2});
        steps.push_back({0, w.ly});
      } else {
        addChild(terrain, "stairs",
                 {{"x", envelopeNumber(-1.195)},
                  {"count", std::to_string(kStairsCount)},
                  {"rise", envelopeNumber(r)},
                  {"tread", envelopeNumber(kStairsTread)},
                  {"width", envelopeNumber(kWidth)}});
        addChild(terrain, "box",
                 {{"pos", vec3(0.605, 0, 0.5 * top)}, {"size", vec3(0.6, 0.8, 0.5 * top)}});
        steps.push_back({-0.1, w.ly, 2});
        for (int i = 0; i < kStairsCount; ++i) {
          steps.push_back({-0.035, w.ly});
          steps.push_back({-0.265, w.ly});
        }
        steps.push_back({0, w.ly});
        steps.push_back({-0.02, w.ly});
        steps.push_back({-0.1, w.ly, 4});
        steps.push_back({0, w.ly});
      }
    }
    const double count =
        writeWalk(root, steps, lag::Side::kLeft, true, q.kind == QuantityKind::kStairs);
    duration = T * (count + 1) + 4;
  }
  root->SetAttribute("duration", envelopeNumber(std::ceil(duration)).c_str());
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

Bisection::Bisection(double lower, double upper, int iterations)
    : lower_(lower), upper_(upper), iterations_(iterations), lo_(lower), hi_(upper) {}

void Bisection::record(const Probe& probe) {
  probes_.push_back(probe);
  if (probe.passed)
    lo_ = std::max(lo_, probe.value);
  else
    hi_ = std::min(hi_, probe.value);
}

const Probe* Bisection::firstFail() const {
  const Probe* best = nullptr;
  for (const Probe& p : probes_)
    if (!p.passed && p.value > lo_ && (!best || p.value < best->value)) best = &p;
  return best;
}

json bindingCriterion(const Probe& probe) {
  if (probe.passed) return nullptr;
  if (probe.outcome == "error" || !probe.failures.is_array() || probe.failures.empty())
    return {{"criterion", "error"},
            {"value", nullptr},
            {"limit", nullptr},
            {"time", nullptr},
            {"detail", probe.error}};
  const json* first = nullptr;
  for (const json& f : probe.failures) {
    const bool timed = f.contains("time") && f["time"].is_number();
    if (!first) {
      first = &f;
      continue;
    }
    const bool first_timed = first->contains("time") && (*first)["time"].is_number();
    if (timed && (!first_timed || f["time"].get<double>() < (*first)["time"].get<double>()))
      first = &f;
  }
  json b = json::object();
  for (const char* key : {"criterion", "value", "limit", "time", "detail"})
    b[key] = first->contains(key) ? (*first)[key] : json(nullptr);
  return b;
}

json quantityJson(const EnvelopeQuantity& q, const Bisection& b, const BaseWalk& walk) {
  json j;
  j["name"] = q.name;
  j["kind"] = kindName(q.kind);
  j["unit"] = q.unit;
  j["direction"] = q.direction;
  if (q.kind == QuantityKind::kSpeed) j["heading_deg"] = q.angle_deg;
  if (q.kind == QuantityKind::kPush) {
    j["force_direction_deg"] = q.angle_deg;
    j["push_at"] = walk.push_at;
    j["push_step"] = walk.push_step;
    j["stance_foot"] = walk.push_stance;
    j["push_duration"] = kPushDuration;
  }
  j["lower"] = b.lower();
  j["upper"] = b.upper();
  j["iterations"] = b.iterations();
  j["resolution"] = (b.upper() - b.lower()) / std::pow(2.0, b.iterations());
  j["largest_pass"] = b.largestPass();
  j["lower_assumed"] =
      std::none_of(b.probes().begin(), b.probes().end(), [](const Probe& p) { return p.passed; });
  const Probe* fail = b.firstFail();
  j["first_fail"] = fail ? json(fail->value) : json(nullptr);
  j["binding"] = fail ? bindingCriterion(*fail) : json(nullptr);
  json failing = json::array();
  if (fail) {
    std::set<std::string> seen;
    for (const json& f : fail->failures)
      if (f.contains("criterion") && seen.insert(f["criterion"].get<std::string>()).second)
        failing.push_back(f["criterion"]);
    if (fail->outcome == "error") failing.push_back("error");
  }
  j["failing_criteria"] = failing;
  json probes = json::array();
  for (const Probe& p : b.probes())
    probes.push_back({{"value", p.value},
                      {"passed", p.passed},
                      {"outcome", p.outcome},
                      {"failures", p.failures},
                      {"error", p.error},
                      {"metrics", p.metrics},
                      {"variant", p.variant}});
  j["probes"] = probes;
  return j;
}

json mergeEnvelopeJson(const std::vector<json>& parts, const std::vector<std::string>& names) {
  if (parts.empty()) throw InputError("", "no envelope inputs");
  std::map<std::string, size_t> order;
  const auto& all = envelopeQuantities();
  for (size_t i = 0; i < all.size(); ++i) order[all[i].name] = i;

  json merged = json::object();
  const char* const kSame[] = {"base_name", "iterations", "walk_steps"};
  std::map<size_t, json> quantities;
  std::map<std::string, std::string> from;
  json shards = json::array();
  double wall = 0;
  for (size_t k = 0; k < parts.size(); ++k) {
    const json& p = parts[k];
    const std::string& name = names.at(k);
    if (!p.is_object() || !p.contains("quantities") || !p["quantities"].is_array() ||
        !p.contains("base_name"))
      throw InputError(name, "not an envelope.json (no base_name or quantities[])");
    if (k == 0) {
      merged = p;
      merged.erase("quantities");
      merged.erase("shard");
    } else {
      for (const char* key : kSame)
        if (p.value(key, json()) != merged.value(key, json()))
          throw InputError(name, std::string("its ") + key + " " + p.value(key, json()).dump() +
                                     " differs from " + names[0] + "'s " +
                                     merged.value(key, json()).dump());
    }
    shards.push_back(p.value("shard", json()));
    if (p.contains("wall_time_s") && p["wall_time_s"].is_number())
      wall += p["wall_time_s"].get<double>();
    for (const json& q : p["quantities"]) {
      const std::string qn = q.value("name", "");
      auto it = order.find(qn);
      if (it == order.end()) throw InputError(name, "unknown quantity '" + qn + "'");
      auto [pos, inserted] = from.emplace(qn, name);
      if (!inserted)
        throw InputError(
            name, "quantity " + qn + " is also in " + pos->second + " (do the shards overlap?)");
      quantities[it->second] = q;
    }
  }
  json list = json::array();
  for (auto& [i, q] : quantities) list.push_back(q);
  merged["quantities"] = list;
  merged["shards"] = shards;
  merged["wall_time_s"] = wall;
  return merged;
}

}  // namespace rh1
