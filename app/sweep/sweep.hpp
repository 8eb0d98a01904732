// Parameter sweeps: the grid of scenario variants spanned by `--param PATH=SPEC` options
// (cartesian product, the first parameter varying slowest), each variant a modified copy of
// the scenario XML, and the CSV with one row of metrics per variant.
//
// PATH is `element.attribute`, element names descending from <scenario> (`scenario.duration`
// is the root's own attribute); every element matching the path is set, so `walk.step.lx`
// sets lx on every <step>. <gait>, <criteria> and <video> are created when absent.
// SPEC is `LO:HI:STEP` (inclusive; computed on integer counts of STEP, so 0.7:1.0:0.05 is
// exactly 0.7, 0.75, ..., 1), a list `V1,V2,...`, or one value.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/suite/suite_runner.hpp"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace rh1 {

struct SweepParam {
  std::string path;                 // e.g. "gait.step_time"
  std::vector<std::string> values;  // as written into the XML, e.g. "0.75"
};

// Parses "PATH=SPEC"; throws InputError naming the option.
SweepParam parseSweepParam(const std::string& option);

// The values of an inclusive range given as text: "0.7", "1.0", "0.05" -> 0.7 ... 1.
// Throws InputError for a non-number, STEP <= 0, LO > HI or more than a million values.
std::vector<std::string> rangeValues(const std::string& lo, const std::string& hi,
                                     const std::string& step);

// Number of grid points; throws InputError beyond `limit`.
size_t gridSize(const std::vector<SweepParam>& params, size_t limit = 1000000);

// The values of grid point `index` (mixed radix, the first parameter slowest).
std::vector<std::string> gridPoint(const std::vector<SweepParam>& params, size_t index);

// The variant's XML text: the scenario `file` with each parameter set, its name changed to
// `variant_name` and a relative <robot model> made absolute (the variant lives elsewhere).
// Throws InputError when a path matches no element. The caller validates the result.
std::string variantXml(const std::string& file, const std::vector<SweepParam>& params,
                       const std::vector<std::string>& values, const std::string& variant_name);

// Loads the scenario `file` into `doc` for a variant written elsewhere: its name becomes
// `variant_name` and a relative <robot model> is made absolute. Returns the <scenario>
// element; throws InputError when the file cannot be read or is not a scenario.
tinyxml2::XMLElement* loadVariantDocument(tinyxml2::XMLDocument& doc, const std::string& file,
                                          const std::string& variant_name);

// CSV: `variant, <param paths>, outcome, passed, verdict_ok, min_zmp_margin, zmp_margin_p01,
// max_torque_ratio, worst_torque_joint, max_speed_ratio, max_joint_limit_excess_deg,
// mean_speed_kmh, final_error, fell, realtime_factor, failed_criteria, error`.
// Booleans are 1/0, unknown numbers empty, failed_criteria names joined by ';'.
std::string sweepCsvHeader(const std::vector<SweepParam>& params);
std::string sweepCsvRow(const std::string& variant, const std::vector<std::string>& values,
                        const ScenarioResult& result);

// Concatenates shard CSVs (identical headers) sorted by variant; throws InputError for a
// header mismatch or a variant found twice.
std::string mergeSweepCsv(const std::vector<std::string>& paths);

}  // namespace rh1
