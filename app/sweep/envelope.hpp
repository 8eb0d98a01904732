// The walking envelope of a base scenario (`rh1bench envelope`): for each quantity (speed in
// 8 directions, push impulse in 4, ramp angle and stair rise up and down) a bisection over
// closed-loop runs of generated variants finds the largest value that passes every criterion
// of the base scenario. This file holds the parts without processes: the quantities, the
// variant XML, the bisection, the JSON and the merge of shards (app/envelope_command.cpp runs
// the probes).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "app/suite/shard.hpp"
#include "lag/footsteps/foot_pose.hpp"

namespace rh1 {

enum class QuantityKind { kSpeed, kPush, kRamp, kStairs };

struct EnvelopeQuantity {
  std::string name;  // "speed_45", "push_left", "ramp_up", ...
  QuantityKind kind = QuantityKind::kSpeed;
  std::string unit;       // "km/h", "N*s", "deg", "m"
  std::string direction;  // "45 deg", "left", "up", ...
  // speed: heading of the walk relative to forward, counter-clockwise (90: to the left);
  // push: direction of the force in the horizontal plane (0 forwards, 90 to the left)
  double angle_deg = 0;
  int sense = 1;     // ramp and stairs: +1 up, -1 down
  double upper = 0;  // default upper end of the bisection
};

// The 16 quantities in their fixed order: speed_0 ... speed_315, push_forward, push_backward,
// push_left, push_right, ramp_up, ramp_down, stairs_up, stairs_down.
const std::vector<EnvelopeQuantity>& envelopeQuantities();

// The quantities to measure: those named in `only` (all when empty; an unknown name is an
// InputError listing the known ones), then this shard's part of them (round-robin over that
// list, as suite and sweep shard).
std::vector<EnvelopeQuantity> selectQuantities(const std::vector<std::string>& only,
                                               const Shard& shard);

// What the variants take from the base walk.
struct BaseWalk {
  double step_time = 0.8, double_support = 0.2;  // [s]
  double ly = 0.18;                              // [m] nominal feet distance (of the cruise step)
  double cruise_lx = 0;  // [m] |lx| of the most repeated step (>= 0.04; else 0.08)
  int steps = 0;         // steps of the base walk, repeats expanded
  lag::Side first = lag::Side::kLeft;
  // the push: centred on mid single support of step `push_step` (1-based)
  int push_step = 0;
  double push_at = 0;       // [s] start of the 0.1 s push
  std::string push_stance;  // "left" / "right": the foot standing during the push
};

// Throws InputError (naming the base file) when the base has no <walk> or fewer than 4 steps.
BaseWalk baseWalk(const Scenario& base);

constexpr double kPushDuration = 0.1;  // [s]

struct VariantOptions {
  int walk_steps = 10;  // steps of the generated speed walks (before the closing step)
};

// The variant of `base` (parsed from `base_file`) for `q` at `value` (in q.unit), named
// `variant_name`: the base's <gait>, <criteria>, <video> and robot are kept; the terrain,
// walk and events are generated for the quantity (see README, "Envelope"); expect="pass".
std::string envelopeVariantXml(const std::string& base_file, const Scenario& base,
                               const EnvelopeQuantity& q, double value,
                               const std::string& variant_name, const VariantOptions& options = {});

// One closed-loop run of a variant.
struct Probe {
  double value = 0;
  bool passed = false;
  std::string outcome;  // "passed", "failed", or "error" (crash, hang, bad report)
  nlohmann::json failures = nlohmann::json::array();  // the report's failures[]
  std::string error;                                  // outcome "error": what happened
  nlohmann::json metrics = nlohmann::json::object();  // a few of the report's metrics
  std::string variant;  // the variant's name (its XML and JSON are in --out)
};

// Bisection with a fixed number of probes between a low end taken to pass and an upper end:
// each probe halves the interval; a pass raises the low end, a failure (or error) lowers the
// upper one. After n probes the largest pass is within (upper - lower) / 2^n of the boundary
// (when pass/fail is monotonic in the value).
class Bisection {
 public:
  Bisection(double lower, double upper, int iterations);

  bool done() const { return static_cast<int>(probes_.size()) >= iterations_; }
  double next() const { return 0.5 * (lo_ + hi_); }  // the value to probe now
  void record(const Probe& probe);                   // the result of probing next()

  double lower() const { return lower_; }
  double upper() const { return upper_; }
  int iterations() const { return iterations_; }
  double largestPass() const { return lo_; }  // lower() when nothing probed passed
  // the failed probe just above the largest pass; none when every probe passed
  const Probe* firstFail() const;
  const std::vector<Probe>& probes() const { return probes_; }

 private:
  double lower_, upper_;
  int iterations_;
  double lo_, hi_;
  std::vector<Probe> probes_;
};

// The criterion that binds at a failed probe: the earliest failure in time (the one that
// broke first), or an "error" entry for a run that could not be judged. Null when passed.
nlohmann::json bindingCriterion(const Probe& probe);

// One quantity's result: name, kind, unit, direction, lower, upper, iterations, largest_pass,
// first_fail (null when every probe passed), binding {criterion, value, limit, time, detail}
// (null likewise), failing_criteria[] at first_fail, probes[].
nlohmann::json quantityJson(const EnvelopeQuantity& q, const Bisection& b, const BaseWalk& walk);

// Combines shard envelope.json documents: same base and settings, no quantity twice; the
// quantities in their fixed order. Throws InputError naming the offending input.
nlohmann::json mergeEnvelopeJson(const std::vector<nlohmann::json>& parts,
                                 const std::vector<std::string>& names);

// Formats a number for XML attributes and tables: at most 6 significant digits.
std::string envelopeNumber(double v);

}  // namespace rh1
