// The walking envelope: the quantities and their shards, the generated variants (parsed back
// with the scenario parser), the bisection on a fake oracle, the merge of shards, and one
// short end-to-end `rh1bench envelope --quick` run.
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "app/sweep/envelope.hpp"
#include "app/core/errors.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/world/world_builder.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using namespace rh1::testing;

const EnvelopeQuantity& quantity(const std::string& name) {
  for (const auto& q : envelopeQuantities())
    if (q.name == name) return q;
  throw std::runtime_error("no quantity " + name);
}

// A short walking base: 0.08 m steps at 0.8 s, 6 steps.
std::string shortWalk(const std::string& name, const std::string& extra = "") {
  return "<scenario name=\"" + name +
         "\" duration=\"8\" version=\"1\" expect=\"pass\">\n"
         "  <gait step_time=\"0.8\" double_support=\"0.2\" swing_height=\"0.025\"/>\n"
         "  <walk>\n"
         "    <step lx=\"0.04\" ly=\"0.18\"/>\n"
         "    <step lx=\"0.08\" ly=\"0.18\" repeat=\"4\"/>\n"
         "    <step lx=\"0\" ly=\"0.18\"/>\n"
         "  </walk>\n" +
         extra +
         "  <criteria fall=\"forbid\" min_zmp_margin=\"0.005\" joint_limits=\"strict\"\n"
         "            max_torque_ratio=\"1.0\" max_final_error=\"0.10\"/>\n"
         "</scenario>\n";
}

// The variant of `base_file` for `name` at `value`, parsed back.
Scenario variant(const std::string& base_file, const std::string& name, double value,
                 int walk_steps = 10) {
  const Scenario base = parseScenarioFile(base_file);
  VariantOptions o;
  o.walk_steps = walk_steps;
  const std::string xml = envelopeVariantXml(base_file, base, quantity(name), value, "v", o);
  return parseScenarioText(xml, base_file);
}

// The steps with repeats expanded.
std::vector<StepSpec> expanded(const Scenario& s) {
  std::vector<StepSpec> out;
  for (const auto& step : s.walk->steps)
    for (int i = 0; i < step.repeat; ++i) out.push_back(step);
  return out;
}

const std::string kWalkSlow = std::string(RH1_SOURCE_DIR) + "/scenarios/walk_slow.xml";
const std::string kPushLateral = std::string(RH1_SOURCE_DIR) + "/scenarios/push_lateral.xml";

TEST(Envelope, SixteenQuantitiesInAFixedOrder) {
  const auto& all = envelopeQuantities();
  ASSERT_EQ(all.size(), 16u);
  EXPECT_EQ(all[0].name, "speed_0");
  EXPECT_EQ(all[7].name, "speed_315");
  EXPECT_EQ(all[8].name, "push_forward");
  EXPECT_EQ(all[11].name, "push_right");
  EXPECT_EQ(all[15].name, "stairs_down");
  std::set<std::string> names;
  for (const auto& q : all) {
    names.insert(q.name);
    EXPECT_GT(q.upper, 0) << q.name;
  }
  EXPECT_EQ(names.size(), 16u);
}

TEST(Envelope, ShardsAreDisjointAndCoverTheSelection) {
  std::multiset<std::string> seen;
  for (int k = 1; k <= 3; ++k)
    for (const auto& q : selectQuantities({}, Shard{k, 3})) seen.insert(q.name);
  EXPECT_EQ(seen.size(), 16u);
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), 16u);
  const auto shard1 = selectQuantities({}, Shard{1, 3});
  ASSERT_EQ(shard1.size(), 6u);
  EXPECT_EQ(shard1[0].name, "speed_0");
  EXPECT_EQ(shard1[1].name, "speed_135");  // position 3

  // --only keeps the fixed order, then shards
  const auto only = selectQuantities({"ramp_up", "speed_90", "push_left"}, Shard{});
  ASSERT_EQ(only.size(), 3u);
  EXPECT_EQ(only[0].name, "speed_90");
  EXPECT_EQ(only[1].name, "push_left");
  EXPECT_EQ(only[2].name, "ramp_up");
  const auto part = selectQuantities({"ramp_up", "speed_90", "push_left"}, Shard{2, 2});
  ASSERT_EQ(part.size(), 1u);
  EXPECT_EQ(part[0].name, "push_left");
  try {
    selectQuantities({"speed_30"}, Shard{});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), HasSubstr("unknown quantity 'speed_30'"));
    EXPECT_THAT(e.message(), HasSubstr("stairs_down"));
  }
}

TEST(Envelope, BaseWalkTimesThePushAtMidSingleSupport) {
  const BaseWalk w = baseWalk(parseScenarioFile(kPushLateral));
  EXPECT_EQ(w.steps, 12);
  EXPECT_EQ(w.push_step, 5);
  EXPECT_NEAR(w.push_at, 4.30, 1e-12);  // as push_lateral.xml times its own push
  EXPECT_EQ(w.push_stance, "right");
  EXPECT_NEAR(w.cruise_lx, 0.10, 1e-12);
  EXPECT_NEAR(w.ly, 0.18, 1e-12);

  const std::string stand = std::string(RH1_SOURCE_DIR) + "/scenarios/stand.xml";
  EXPECT_THROW(baseWalk(parseScenarioFile(stand)), InputError);
}

TEST(Envelope, SpeedVariantsWalkAtTheSpeedInTheirDirection) {
  // forwards, 0.72 km/h = 0.2 m/s: 0.16 m steps at 0.8 s, half steps at either end
  Scenario s = variant(kWalkSlow, "speed_0", 0.72, 6);
  EXPECT_EQ(s.expect, Expect::kPass);
  EXPECT_TRUE(s.terrain.empty());
  EXPECT_TRUE(s.pushes.empty());
  EXPECT_EQ(s.walk->terrain, TerrainMode::kFlat);
  EXPECT_NEAR(s.gait.step_time, 0.8, 1e-12);  // the base's gait as written
  EXPECT_NEAR(s.gait.double_support, 0.2, 1e-12);
  EXPECT_EQ(s.gait.given, parseScenarioFile(kWalkSlow).gait.given);
  std::vector<StepSpec> steps = expanded(s);
  ASSERT_EQ(steps.size(), 7u);
  EXPECT_NEAR(steps[0].lx, 0.08, 1e-9);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(steps[i].lx, 0.16, 1e-9);
  EXPECT_NEAR(steps[5].lx, 0.08, 1e-9);
  EXPECT_EQ(steps[6].lx, 0);
  for (const auto& st : steps) EXPECT_NEAR(st.ly, 0.18, 1e-12);
  EXPECT_GE(s.duration, 0.8 * 8);

  // backwards
  steps = expanded(variant(kWalkSlow, "speed_180", 0.72, 6));
  EXPECT_NEAR(steps[2].lx, -0.16, 1e-9);

  // to the left, 0.36 km/h = 0.1 m/s: the left foot steps out by 2 * 0.1 * 0.8, the right
  // closes; a pair of steps (1.6 s) moves 0.16 m
  s = variant(kWalkSlow, "speed_90", 0.36, 6);
  EXPECT_EQ(s.walk->first, lag::Side::kLeft);
  steps = expanded(s);
  for (size_t i = 0; i + 1 < steps.size(); ++i) {
    EXPECT_NEAR(steps[i].lx, 0, 1e-12);
    EXPECT_NEAR(steps[i].ly, i % 2 == 0 ? 0.18 + 0.16 : 0.18, 1e-9) << i;
  }
  EXPECT_NEAR(steps.back().ly, 0.18, 1e-12);
  // to the right: the right foot steps first
  EXPECT_EQ(variant(kWalkSlow, "speed_270", 0.36, 6).walk->first, lag::Side::kRight);

  // diagonally forward-right: both components
  s = variant(kWalkSlow, "speed_315", 0.72, 6);
  EXPECT_EQ(s.walk->first, lag::Side::kRight);
  steps = expanded(s);
  const double c = 0.2 * std::cos(M_PI / 4);
  EXPECT_NEAR(steps[1].lx, c * 0.8, 1e-6);
  EXPECT_NEAR(steps[2].ly, 0.18 + 2 * c * 0.8, 1e-6);
  EXPECT_NEAR(steps[1].ly, 0.18, 1e-12);
}

TEST(Envelope, PushVariantsReplaceTheBasePushWithOneAtMidSingleSupport) {
  const Scenario base = parseScenarioFile(kPushLateral);
  const Scenario s = variant(kPushLateral, "push_left", 3.0);
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].body, "torso");
  EXPECT_NEAR(s.pushes[0].at, 4.30, 1e-9);
  EXPECT_NEAR(s.pushes[0].duration, 0.1, 1e-12);
  EXPECT_NEAR(s.pushes[0].force[0], 0, 1e-9);
  EXPECT_NEAR(s.pushes[0].force[1], 30, 1e-9);  // 3 N s over 0.1 s
  EXPECT_NEAR(s.duration, base.duration, 1e-12);
  ASSERT_EQ(expanded(s).size(), expanded(base).size());  // the base walk as it is
  EXPECT_NEAR(expanded(s)[3].lx, expanded(base)[3].lx, 1e-12);
  EXPECT_TRUE(s.gait.given == base.gait.given);

  const Scenario back = variant(kPushLateral, "push_backward", 6.0);
  ASSERT_EQ(back.pushes.size(), 1u);
  EXPECT_NEAR(back.pushes[0].force[0], -60, 1e-9);
  EXPECT_NEAR(back.pushes[0].force[1], 0, 1e-9);
  const Scenario right = variant(kPushLateral, "push_right", 2.0);
  EXPECT_NEAR(right.pushes[0].force[1], -20, 1e-9);
  // a base without events gets them
  EXPECT_EQ(variant(kWalkSlow, "push_forward", 1.0).pushes.size(), 1u);
}

TEST(Envelope, RampAndStairsVariantsFollowTheGeneratedTerrain) {
  const double tan7 = std::tan(7 * M_PI / 180);
  Scenario s = variant(kWalkSlow, "ramp_up", 7);
  EXPECT_EQ(s.walk->terrain, TerrainMode::kFollow);
  ASSERT_EQ(s.terrain.ramps.size(), 1u);
  EXPECT_NEAR(s.terrain.ramps[0].angle_deg, 7, 1e-9);
  EXPECT_NEAR(s.terrain.ramps[0].z, 0, 1e-12);
  ASSERT_EQ(s.terrain.boxes.size(), 1u);  // the plateau at the top
  EXPECT_NEAR(s.terrain.boxes[0].pos[2] + s.terrain.boxes[0].size[2], 1.6 * tan7, 1e-5);
  EXPECT_NEAR(s.terrain.boxes[0].pos[0] - s.terrain.boxes[0].size[0], 0.6 + 1.6, 1e-9);
  std::vector<StepSpec> steps = expanded(s);
  double x = 0;
  for (const auto& st : steps) x += st.lx;
  EXPECT_GT(x, 2.2 + 0.3);                // over the top edge and onto the plateau
  EXPECT_NEAR(steps[1].lx, 0.08, 1e-12);  // the base's cruise step

  s = variant(kWalkSlow, "ramp_down", 7);
  ASSERT_EQ(s.terrain.ramps.size(), 1u);
  EXPECT_NEAR(s.terrain.ramps[0].angle_deg, -7, 1e-9);
  EXPECT_NEAR(s.terrain.ramps[0].z, 1.6 * tan7, 1e-5);
  ASSERT_EQ(s.terrain.boxes.size(), 1u);  // the start, raised to the ramp's top
  EXPECT_NEAR(s.terrain.boxes[0].pos[2] + s.terrain.boxes[0].size[2], 1.6 * tan7, 1e-5);
  EXPECT_LT(s.terrain.boxes[0].pos[0] - s.terrain.boxes[0].size[0], 0);
  EXPECT_NEAR(s.terrain.boxes[0].pos[0] + s.terrain.boxes[0].size[0], 0.6, 1e-9);

  // the ramp down ends on the floor, never below it, whatever the digits written
  for (double angle : {7.0, 8.0, 5.15625, 15.5})
    EXPECT_NO_THROW(buildWorld(variant(kWalkSlow, "ramp_down", angle))) << angle;
  EXPECT_NO_THROW(buildWorld(variant(kWalkSlow, "ramp_up", 15.5)));

  s = variant(kWalkSlow, "stairs_up", 0.08);
  ASSERT_EQ(s.terrain.stairs.size(), 1u);
  EXPECT_EQ(s.terrain.stairs[0].count, 4);
  EXPECT_NEAR(s.terrain.stairs[0].rise, 0.08, 1e-12);
  EXPECT_NEAR(s.terrain.stairs[0].tread, 0.30, 1e-12);
  EXPECT_NEAR(s.terrain.boxes.at(0).pos[2] + s.terrain.boxes[0].size[2], 0.32, 1e-9);
  EXPECT_EQ(s.walk->terrain, TerrainMode::kFollow);
  EXPECT_NEAR(s.walk->riser_clearance, 0.025, 1e-12);
  steps = expanded(s);
  x = 0;
  for (const auto& st : steps) x += st.lx;
  EXPECT_GT(x, 0.6 + 4 * 0.30);  // onto the landing

  s = variant(kWalkSlow, "stairs_down", 0.08);
  ASSERT_EQ(s.terrain.stairs.size(), 1u);
  EXPECT_NEAR(s.terrain.boxes.at(0).pos[2] + s.terrain.boxes[0].size[2], 0.32, 1e-9);
  steps = expanded(s);
  x = 0;
  for (const auto& st : steps) x += st.lx;
  EXPECT_LT(x, s.terrain.stairs[0].x);  // backwards off the bottom step
  EXPECT_GT(s.terrain.boxes[0].pos[0] - s.terrain.boxes[0].size[0], -0.01);  // starts on top
  EXPECT_NO_THROW(buildWorld(s));
}

// A fake closed loop: passes iff value <= 0.37.
Probe oracle(double value) {
  Probe p;
  p.value = value;
  p.passed = value <= 0.37;
  p.outcome = p.passed ? "passed" : "failed";
  if (!p.passed)
    p.failures =
        json::array({{{"criterion", "torque"}, {"value", 1.2}, {"limit", 1.0}, {"time", 5.0}},
                     {{"criterion", "fall"}, {"value", 1}, {"limit", 0}, {"time", 3.0}}});
  return p;
}

TEST(Envelope, BisectionFindsTheBoundaryWithinItsResolution) {
  Bisection b(0, 1, 5);
  while (!b.done()) b.record(oracle(b.next()));
  ASSERT_EQ(b.probes().size(), 5u);
  EXPECT_DOUBLE_EQ(b.probes()[0].value, 0.5);
  EXPECT_DOUBLE_EQ(b.probes()[1].value, 0.25);
  EXPECT_DOUBLE_EQ(b.probes()[2].value, 0.375);
  EXPECT_LE(b.largestPass(), 0.37);
  EXPECT_GE(b.largestPass(), 0.37 - 1.0 / 32);
  ASSERT_NE(b.firstFail(), nullptr);
  EXPECT_GT(b.firstFail()->value, 0.37);
  EXPECT_LE(b.firstFail()->value - b.largestPass(), 1.0 / 32 + 1e-12);
  // the earliest failure binds
  const json binding = bindingCriterion(*b.firstFail());
  EXPECT_EQ(binding["criterion"], "fall");
  EXPECT_EQ(binding["time"], 3.0);

  const json j = quantityJson(quantity("speed_0"), b, BaseWalk{});
  EXPECT_EQ(j["name"], "speed_0");
  EXPECT_EQ(j["unit"], "km/h");
  EXPECT_EQ(j["largest_pass"], b.largestPass());
  EXPECT_EQ(j["first_fail"], b.firstFail()->value);
  EXPECT_EQ(j["binding"]["criterion"], "fall");
  EXPECT_EQ(j["failing_criteria"], json::array({"torque", "fall"}));
  EXPECT_EQ(j["probes"].size(), 5u);
  EXPECT_EQ(j["lower_assumed"], false);
  EXPECT_NEAR(j["resolution"].get<double>(), 1.0 / 32, 1e-12);

  // 3 probes (--quick): within 1/8
  Bisection q(0, 1, 3);
  while (!q.done()) q.record(oracle(q.next()));
  EXPECT_LE(0.37 - q.largestPass(), 1.0 / 8);

  // everything passes: no first failure; everything fails: the low end, assumed
  Bisection all(0, 0.2, 4);
  while (!all.done()) all.record(oracle(all.next()));
  EXPECT_EQ(all.firstFail(), nullptr);
  EXPECT_NEAR(all.largestPass(), 0.2 * 15 / 16, 1e-12);
  EXPECT_TRUE(quantityJson(quantity("ramp_up"), all, BaseWalk{})["binding"].is_null());
  Bisection none(0.5, 2, 3);
  while (!none.done()) none.record(oracle(none.next()));
  EXPECT_EQ(none.largestPass(), 0.5);
  EXPECT_NEAR(none.firstFail()->value, 0.5 + 1.5 / 8, 1e-12);
  EXPECT_EQ(quantityJson(quantity("ramp_up"), none, BaseWalk{})["lower_assumed"], true);

  // a run that could not be judged counts as a failure and binds as "error"
  Probe crashed;
  crashed.value = 1;
  crashed.outcome = "error";
  crashed.error = "crashed: signal 11";
  EXPECT_EQ(bindingCriterion(crashed)["criterion"], "error");
}

json shardDoc(const std::vector<std::string>& names, const std::string& shard,
              const std::string& base = "walk") {
  json doc = {{"base_name", base},
              {"iterations", 3},
              {"walk_steps", 10},
              {"shard", shard},
              {"wall_time_s", 1.5}};
  json list = json::array();
  for (const auto& n : names) {
    Bisection b(0, quantity(n).upper, 3);
    while (!b.done()) b.record(oracle(b.next()));
    list.push_back(quantityJson(quantity(n), b, BaseWalk{}));
  }
  doc["quantities"] = list;
  return doc;
}

TEST(Envelope, MergeCombinesShardsInTheFixedOrder) {
  const json merged = mergeEnvelopeJson(
      {shardDoc({"push_left", "speed_90"}, "2/2"), shardDoc({"speed_0", "ramp_up"}, "1/2")},
      {"b.json", "a.json"});
  ASSERT_EQ(merged["quantities"].size(), 4u);
  EXPECT_EQ(merged["quantities"][0]["name"], "speed_0");
  EXPECT_EQ(merged["quantities"][1]["name"], "speed_90");
  EXPECT_EQ(merged["quantities"][2]["name"], "push_left");
  EXPECT_EQ(merged["quantities"][3]["name"], "ramp_up");
  EXPECT_EQ(merged["shards"], json::array({"2/2", "1/2"}));
  EXPECT_DOUBLE_EQ(merged["wall_time_s"].get<double>(), 3.0);
  EXPECT_FALSE(merged.contains("shard"));

  try {
    mergeEnvelopeJson({shardDoc({"speed_0"}, "1/2"), shardDoc({"speed_0"}, "2/2")},
                      {"a.json", "b.json"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "b.json");
    EXPECT_THAT(e.message(), HasSubstr("also in a.json"));
  }
  EXPECT_THROW(mergeEnvelopeJson({shardDoc({"speed_0"}, "1/2"), shardDoc({"ramp_up"}, "2/2", "x")},
                                 {"a.json", "b.json"}),
               InputError);
  EXPECT_THROW(mergeEnvelopeJson({json::object()}, {"a.json"}), InputError);
}

TEST(Envelope, MergeCommandWritesTheEnvelope) {
  TempDir scratch("rh1-envelope-merge-");
  const fs::path dir(scratch.path());
  writeFile(dir / "a" / "envelope.json", shardDoc({"speed_0", "push_left"}, "1/2").dump());
  writeFile(dir / "b" / "envelope.json", shardDoc({"speed_90"}, "2/2").dump());
  const BenchRun r =
      runBench({"merge", "--envelope", (dir / "all.json").string(),
                (dir / "a" / "envelope.json").string(), (dir / "b" / "envelope.json").string()},
               dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json merged = json::parse(readFile(dir / "all.json"));
  EXPECT_EQ(merged["quantities"].size(), 3u);
  EXPECT_EQ(merged["quantities"][1]["name"], "speed_90");
  // an overlap is bad input
  const BenchRun twice =
      runBench({"merge", "--envelope", (dir / "x.json").string(),
                (dir / "a" / "envelope.json").string(), (dir / "a" / "envelope.json").string()},
               dir);
  EXPECT_EQ(twice.code, 2);
  EXPECT_THAT(twice.err, HasSubstr("also in"));
}

TEST(Envelope, BadInputIsExitTwoNamingTheFile) {
  TempDir scratch("rh1-envelope-bad-");
  const fs::path dir(scratch.path());
  writeFile(dir / "stand.xml", standScenario("stand"));
  BenchRun r =
      runBench({"envelope", (dir / "stand.xml").string(), "--out", (dir / "o").string()}, dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("rh1bench: " + (dir / "stand.xml").string() + ": "));
  EXPECT_THAT(r.err, HasSubstr("walking base"));

  writeFile(dir / "walk.xml", shortWalk("walk"));
  r = runBench({"envelope", (dir / "walk.xml").string(), "--only", "speed_7"}, dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown quantity 'speed_7'"));
  r = runBench({"envelope", (dir / "walk.xml").string(), "--shard", "3/2"}, dir);
  EXPECT_EQ(r.code, 2);

  writeFile(dir / "broken.xml", "<scenario name=\"b\" duration=\"x\" version=\"1\"/>\n");
  r = runBench({"envelope", (dir / "broken.xml").string()}, dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("rh1bench: " + (dir / "broken.xml").string() + ":1: "));
}

bool haveMatplotlib(const fs::path& scratch) {
  if (::access("/usr/bin/python3", X_OK) != 0) return false;
  const ExitStatus s = runChild("/usr/bin/python3", {"python3", "-c", "import matplotlib"}, "",
                                (scratch / "py.err").string(), 60);
  return s.exited && s.code == 0;
}

TEST(Envelope, QuickEndToEndRunWritesTheJsonAndThePlot) {
  TempDir scratch("rh1-envelope-e2e-");
  const fs::path dir(scratch.path());
  writeFile(dir / "walk.xml", shortWalk("walk"));
  const fs::path out = dir / "out";
  const BenchRun r =
      runBench({"envelope", (dir / "walk.xml").string(), "--quick", "--only",
                "speed_0,push_forward", "--walk-steps", "4", "-j", "2", "--out", out.string()},
               dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("speed_0"));
  EXPECT_THAT(r.out, HasSubstr("push_forward"));
  const json doc = json::parse(readFile(out / "envelope.json"));
  EXPECT_EQ(doc["base_name"], "walk");
  EXPECT_EQ(doc["iterations"], 3);
  EXPECT_EQ(doc["probe_errors"], 0);
  ASSERT_EQ(doc["quantities"].size(), 2u);
  for (const json& q : doc["quantities"]) {
    SCOPED_TRACE(q["name"].get<std::string>());
    ASSERT_EQ(q["probes"].size(), 3u);
    const double upper = q["upper"];
    // the probes follow the bisection: the midpoint first, then half way to the side left
    EXPECT_DOUBLE_EQ(q["probes"][0]["value"].get<double>(), upper / 2);
    const bool first_passed = q["probes"][0]["passed"];
    EXPECT_DOUBLE_EQ(q["probes"][1]["value"].get<double>(), upper * (first_passed ? 0.75 : 0.25));
    double largest = 0;
    for (const json& p : q["probes"]) {
      EXPECT_NE(p["outcome"], "error") << p.dump();
      EXPECT_TRUE(fs::exists(out / (p["variant"].get<std::string>() + ".json")));
      if (p["passed"].get<bool>())
        largest = std::max(largest, p["value"].get<double>());
      else
        EXPECT_FALSE(p["failures"].empty());
    }
    EXPECT_DOUBLE_EQ(q["largest_pass"].get<double>(), largest);
    if (!q["first_fail"].is_null()) {
      EXPECT_GT(q["first_fail"].get<double>(), largest);
      EXPECT_TRUE(q["binding"]["criterion"].is_string());
    }
  }
  EXPECT_EQ(doc["quantities"][0]["name"], "speed_0");
  EXPECT_EQ(doc["quantities"][1]["name"], "push_forward");
  EXPECT_EQ(doc["quantities"][1]["stance_foot"], "left");  // step 2 of 6: the right foot swings
  if (haveMatplotlib(dir))
    EXPECT_TRUE(fs::exists(out / "envelope.png")) << r.err;
  else
    EXPECT_THAT(r.err, HasSubstr("warning: no plot"));
}

TEST(Envelope, WithoutPythonThePlotIsAWarningAndTheJsonStands) {
  TempDir scratch("rh1-envelope-noplot-");
  const fs::path dir(scratch.path());
  writeFile(dir / "walk.xml", shortWalk("walk"));
  ::setenv("RH1_PYTHON", (dir / "no-python3").c_str(), 1);  // inherited by the child
  const BenchRun r =
      runBench({"envelope", (dir / "walk.xml").string(), "--iterations", "1", "--only", "speed_0",
                "--walk-steps", "2", "--out", (dir / "out").string()},
               dir);
  ::unsetenv("RH1_PYTHON");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: no plot"));
  EXPECT_THAT(r.err, HasSubstr("python3-matplotlib"));
  EXPECT_TRUE(fs::exists(dir / "out" / "envelope.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "envelope.png"));
}

}  // namespace
}  // namespace rh1
