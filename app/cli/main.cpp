// rh1bench: the command line (DESIGN.md, "Command line").
// Exit codes: 0 all as expected, 1 a scenario failed its criteria, 2 bad input, 3 internal.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/core/atomic_file.hpp"
#include "app/core/available_cpus.hpp"
#include "lag/math/angles.hpp"
#include "app/core/exit_codes.hpp"
#include "app/core/errors.hpp"
#include "app/suite/failed_run_artefacts.hpp"
#include "app/suite/failure_artefacts.hpp"
#include "app/shaping/gait_shaper.hpp"
#include "app/suite_report/html_report.hpp"
#include "app/world/model_info.hpp"
#include "app/shaping/nearest_fit.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/core/progress_bar.hpp"
#include "app/shaping/plan_check.hpp"
#include "app/plan_report/landings_text.hpp"
#include "app/plan/reach_text.hpp"
#include "app/output/report.hpp"
#include "app/output/telemetry_writer.hpp"
#include "app/output/video_recorder.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"
#include "app/cli/many_run_subcommands.hpp"
#include "app/cli/tune_command.hpp"
#include "app/plan/plan_threads.hpp"
#include "app/plan/walk_plan.hpp"
#include "app/world/world_builder.hpp"
#include "app/plan_report/plan_csv.hpp"
#include "render/video_encoder.hpp"

namespace {

namespace fs = std::filesystem;
using namespace rh1;

using namespace exit_code;  // NOLINT: the codes read as words here

void printError(const std::string& where, const std::string& message) {
  std::cerr << "rh1bench: " << (where.empty() ? "" : where + ": ") << message << std::endl;
}

int worse(int a, int b) {
  return std::max(a, b);
}

// Runs one command body; every error becomes its exit code and a `rh1bench: WHERE: message`
// line, so one bad file cannot take the others' results with it. `said` receives the line.
template <typename Body>
int guardedSaying(const std::string& file, std::string* said, Body body) {
  try {
    return body();
  } catch (const InputError& e) {
    printError(e.where(), e.message());
    if (said) *said = (e.where().empty() ? "" : e.where() + ": ") + e.message();
    return kBadInput;
  } catch (const std::exception& e) {
    printError(file, std::string("internal error: ") + e.what());
    if (said) *said = file + ": internal error: " + e.what();
    return kInternal;
  }
}

template <typename Body>
int guarded(const std::string& file, Body body) {
  return guardedSaying(file, nullptr, body);
}

struct RunArgs {
  std::vector<std::string> files;
  std::string report, telemetry, out_dir, video;
  std::string html;     // the static results page (artefacts in --out, or beside it)
  bool videos = false;  // with --out: NAME.mp4 per scenario
  std::optional<int> width, height, fps;
  std::optional<std::string> camera;
  bool no_shadows = false;
  bool force = false;
  bool no_nearest_fit = false;
  bool quiet = false;
  std::optional<int> plan_threads;  // app/plan/plan_threads.hpp; default: the machine's
};

// Runs one file; never throws (see guarded). `record` receives the paths used, the report
// and the error line.
int simulateOne(const std::string& file, const RunArgs& args, ScenarioResult& record) {
  return guardedSaying(file, &record.error, [&] {
    const Scenario scenario = parseScenarioFile(file);
    record.job.name = scenario.name;
    std::string report = args.report, telemetry = args.telemetry;
    if (!args.out_dir.empty()) {
      report = (fs::path(args.out_dir) / (scenario.name + ".json")).string();
      telemetry = (fs::path(args.out_dir) / (scenario.name + ".csv")).string();
    }
    std::string video = args.video;
    if (!args.out_dir.empty() && args.videos)
      video = (fs::path(args.out_dir) / (scenario.name + ".mp4")).string();
    // missing output directories are made; an unwritable path fails now, not after minutes
    // of simulation
    for (const std::string* path : {&report, &telemetry, &video}) {
      const fs::path parent = fs::path(*path).parent_path();
      std::error_code ec;
      if (!path->empty() && !parent.empty()) fs::create_directories(parent, ec);
      if (ec) throw InputError(*path, "cannot create its directory: " + ec.message());
    }
    // (the report file is opened before simulating)
    std::optional<AtomicFile> report_file;
    if (!report.empty()) report_file.emplace(report);

    RunOptions options;
    std::optional<TelemetryWriter> telemetry_writer;
    if (!telemetry.empty()) options.observers.push_back(&telemetry_writer.emplace(telemetry));
    std::optional<VideoOutput> video_output;
    options.progress = !args.quiet && ProgressBar::wanted();
    options.force = args.force;
    options.nearest_fit = !args.no_nearest_fit;
    if (!video.empty()) {
      try {
        render::VideoEncoder::checkOutputWritable(video);
      } catch (const std::exception& e) {
        throw InputError(video, e.what());
      }
      VideoSettings v;
      v.path = video;
      v.width = args.width.value_or(scenario.video.width);
      v.height = args.height.value_or(scenario.video.height);
      v.fps = args.fps.value_or(scenario.video.fps);
      v.camera = args.camera.value_or(scenario.video.camera);
      v.shadows = !args.no_shadows;
      if (v.width % 2 || v.height % 2) throw InputError("", "--width and --height must be even");
      options.observers.push_back(&video_output.emplace(v));
    }
    record.job.report_path = report;
    record.job.telemetry_path = telemetry;
    record.job.video_path = video;
    const RunResult result = runScenario(scenario, options);
    record.report = reportJson(scenario, result);
    if (report_file) {
      report_file->stream() << record.report.dump(2) << '\n';
      report_file->commit();
    }
    if (!args.quiet) std::cout << summaryText(scenario, result) << std::flush;
    if (!result.video_error.empty()) {
      // the verdict and report stand; the missing video is an environment failure
      printError(video, "video not written: " + result.video_error);
      return kInternal;
    }
    if (!video.empty() && !args.quiet)
      std::cout << "  video " << video << " (" << result.video_frames << " frames)\n";
    return result.verdict_ok ? kOk : kFailed;
  });
}

// Runs one file; `record` receives what the page and the failure artefacts need.
int runOne(const std::string& file, const RunArgs& args, ScenarioResult& record) {
  record.job.key = record.job.file = file;
  record.job.name = fs::path(file).stem().string();
  const int code = simulateOne(file, args, record);
  record.outcome = code == kOk         ? Outcome::kAsExpected
                   : code == kFailed   ? Outcome::kNotAsExpected
                   : code == kBadInput ? Outcome::kBadInput
                                       : Outcome::kError;
  record.status.exited = true;
  record.status.code = code;
  return code;
}

// The video and plots of every run that was not as expected (the suite's rule), into `dir`.
std::vector<Artefacts> runArtefacts(const std::vector<ScenarioResult>& records,
                                    const std::string& dir) {
  std::vector<bool> failed;
  for (const auto& r : records) failed.push_back(r.outcome != Outcome::kAsExpected);
  ArtefactMessages messages;
  messages.line_start = "  artefacts of ";  // under the scenario's summary
  messages.warn = [](const std::string& name, const std::string& warning) {
    printError(name, "warning: " + warning);
  };
  return failedRunArtefacts(records, failed,
                            artefactOptions(dir, "/proc/self/exe", availableCpus(), 600, ""),
                            messages);
}

int runCommand(const RunArgs& args) {
  if (args.files.size() > 1 &&
      (!args.report.empty() || !args.telemetry.empty() || !args.video.empty())) {
    printError("",
               "--report, --telemetry and --video take one scenario; use --out DIR "
               "(and --videos) for several");
    return kBadInput;
  }
  RunArgs a = args;
  // a page without --out keeps its reports, telemetry and artefacts in a folder beside it
  if (!a.html.empty() && a.out_dir.empty()) a.out_dir = defaultArtefactDir(a.html);
  if (a.videos && a.out_dir.empty()) {
    printError("", "--videos needs --out DIR");
    return kBadInput;
  }
  if (!a.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(a.out_dir, ec);
    if (ec) {
      printError(a.out_dir, "cannot create the output directory: " + ec.message());
      return kBadInput;
    }
  }
  std::optional<AtomicFile> html_file;
  if (!a.html.empty()) {
    const int code = guarded(a.html, [&] {
      std::error_code ec;
      const fs::path parent = fs::path(a.html).parent_path();
      if (!parent.empty()) fs::create_directories(parent, ec);
      html_file.emplace(a.html);  // an unwritable page fails before any simulation
      return kOk;
    });
    if (code != kOk) return code;
  }
  int code = kOk;
  std::vector<ScenarioResult> records(a.files.size());
  for (size_t i = 0; i < a.files.size(); ++i) code = worse(code, runOne(a.files[i], a, records[i]));
  // unasked, as the suite does: what failed gets its video and plots
  if (a.out_dir.empty()) return code;
  const int artefact_code = guarded(a.out_dir, [&] {
    const std::vector<Artefacts> artefacts = runArtefacts(records, a.out_dir);
    if (!html_file) return kOk;
    HtmlPage page;
    page.title = "rh1bench run";
    int ok = 0;
    for (size_t i = 0; i < records.size(); ++i) {
      page.scenarios.push_back(htmlScenario(records[i], {}, artefacts[i]));
      ok += records[i].outcome == Outcome::kAsExpected;
    }
    page.summary = std::to_string(records.size()) + " scenarios: " + std::to_string(ok) +
                   " as expected, " + std::to_string(records.size() - ok) + " not";
    page.artefact_prefix = relativeUrlPrefix(a.html, a.out_dir);
    html_file->stream() << htmlReport(page);
    html_file->commit();
    if (!a.quiet) std::cout << "html " << a.html << '\n' << std::flush;
    return kOk;
  });
  return worse(code, artefact_code);
}

// How near the plan comes to each kind of limit, so a gait can be tuned by numbers.
void printPeakUsage(const WalkPlan& plan, const RobotModel& robot, const LagModel& lag_model) {
  if (plan.joints.empty()) return;
  const lag::PeakUsage u = lag::peakUsage(plan.joints, lagJointLimits(lag_model, robot));
  constexpr double kDeg = lag::kDegPerRad;
  std::printf("  nearest a bound: %s %.2f deg (bound %.1f, margin %.2f deg) at t = %.3f s\n",
              u.range.what.c_str(), u.range.value * kDeg, u.range.limit * kDeg,
              u.range_margin_rad * kDeg, u.range.t_s);
  std::printf("  peak speed:      %s %.3f rad/s = %.3f x its limit at t = %.3f s\n",
              u.speed.what.c_str(), u.speed.value, u.speed_ratio, u.speed.t_s);
  if (u.has_torque)
    std::printf("  peak torque:     %s %.2f N.m = %.3f x nominal at t = %.3f s\n",
                u.torque.what.c_str(), u.torque.value, u.torque_ratio, u.torque.t_s);
  // at lift-off and landing a sole lies on the ground, so only a sole inside it is news
  if (plan.terrain_clearance.clearance_m < -0.0005) {
    const lag::TerrainClearance& c = plan.terrain_clearance;
    std::printf(
        "  swing sole:      %s %.1f mm inside the terrain at worst, t = %.3f s, at (%.3f, %.3f, "
        "%.3f)\n",
        c.sole.c_str(), -c.clearance_m * 1000, c.t_s, c.point_W.x(), c.point_W.y(), c.point_W.z());
  }
  if (!std::isnan(plan.min_dynamic_zmp_margin))
    std::printf("  dynamic ZMP:     %.1f mm inside the planned support at worst, t = %.3f s\n",
                plan.min_dynamic_zmp_margin * 1000, plan.min_dynamic_zmp_margin_t);
  if (!std::isnan(plan.min_toe_bearing_margin))
    std::printf("  toe bearing:     %.1f mm inside the other sole at worst, t = %.3f s\n",
                plan.min_toe_bearing_margin * 1000, plan.min_toe_bearing_margin_t);
  if (!std::isnan(plan.min_leg_reach_margin_m))
    std::printf("  leg reach:       %.2f mm short of a straight knee at worst, t = %.3f s\n",
                plan.min_leg_reach_margin_m * 1000, plan.min_leg_reach_margin_t);
  if (plan.terrain_moves.followed) {
    std::printf("  terrain follow:  %s (plan --csv gives the feet)\n",
                terrainMovesText(plan.terrain_moves).c_str());
  }
  const std::string toe_first = toeFirstLandingsText(plan);
  if (!toe_first.empty()) std::printf("  landings:        %s\n", toe_first.c_str());
  std::cout << std::flush;
}

// A refused plan's findings on stderr, each with its FILE:LINE (a foot out of reach first,
// then the first break of each kind), and the nearest change that fits. kFailed if any.
int printPlanFindings(const PlanCheck& check) {
  if (!check.refused()) return kOk;
  const WalkPlan& plan = check.plan;
  if (plan.unreachable) printError("", unreachableText(*plan.unreachable, plan.unreachable_where));
  for (size_t i = 0; i < plan.violations.size(); ++i)
    printError(plan.violations_where[i], plan.violations[i].message());
  printError(plan.unreachable ? plan.unreachable_where : plan.violations_where.front(),
             "nearest change that fits: " + check.nearest_fit);
  return kFailed;
}

// What the plan's figures cover: all of the walk, or the part before a foot goes out of reach.
std::string planVerdictText(const WalkPlan& plan) {
  if (plan.unreachable) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  ", puts a foot out of reach at t = %.3f s: the figures below stop before it\n",
                  plan.unreachable->t_s);
    return buf;
  }
  if (!plan.violations.empty()) return ", breaks a limit\n";
  return ", within every joint range, speed and nominal torque; swing feet clear of each other "
         "and of the terrain\n";
}

// Plans a walk without physics, writes the plan CSV, checks it against the limits.
int planCommand(const std::string& file, const std::string& csv) {
  return guarded(file, [&] {
    const Scenario as_written = parseScenarioFile(file);
    Scenario s = as_written;
    if (!s.walk) throw InputError(file, "the scenario has no <walk> to plan");
    std::optional<AtomicFile> probe;  // an unwritable path fails before planning
    if (!csv.empty()) probe.emplace(csv);
    probe.reset();
    const PlacedScenario world = placeScenario(s);
    const RobotModel& robot = world.robot;
    const PlanCheck check =
        checkPlan(s, as_written, world.m(), robot, world.data.get(), world.lag_model,
                  /*suggest_fit=*/true, /*fit_progress=*/true);
    const WalkPlan& plan = check.plan;
    if (!csv.empty()) {
      std::vector<GaitValue> gait;
      for (const ShapedValue& v : check.shaping.values) gait.push_back({v.attribute, v.value});
      writePlanCsv(csv, plan, robot, gait, s.gait.com_dips);
    }
    const double t_end = plan.samples.empty() ? 0 : plan.samples.back().t_s;
    std::cout << s.name << ": planned " << plan.samples.size() << " ticks (" << t_end << " s)"
              << planVerdictText(plan);
    printPeakUsage(plan, robot, world.lag_model);
    std::cout << shapingSummary(check.shaping) << std::flush;
    return printPlanFindings(check);
  });
}

// Every check `run` makes before its first tick (and with `with_plan`, its plan check too),
// without simulating: 0 valid, 2 bad input, 1 a plan `run` would refuse.
int validateCommand(const std::vector<std::string>& files, bool with_plan) {
  int code = kOk;
  for (const auto& file : files) {
    code = worse(code, guarded(file, [&] {
                   const Scenario as_written = parseScenarioFile(file);
                   const PlacedScenario world = placeAndCheckScenario(as_written);
                   if (with_plan && as_written.walk) {
                     Scenario s = as_written;
                     const PlanCheck check =
                         checkPlan(s, as_written, world.m(), world.robot, world.data.get(),
                                   world.lag_model, /*suggest_fit=*/true,
                                   /*fit_progress=*/true);
                     if (check.refused()) {
                       std::cout << file << ": the plan is refused (" << s.name << ")\n"
                                 << std::flush;
                       return printPlanFindings(check);
                     }
                   }
                   std::cout << file << ": ok (" << as_written.name << ")\n";
                   return kOk;
                 }));
  }
  return code;
}

int infoCommand(const std::string& model_path, bool json) {
  return guarded(model_path, [&] {
    ModelPtr m = loadModelFile(model_path);
    const RobotModel robot = readRobotModel(m.get(), model_path);
    if (json)
      std::cout << modelInfoJson(m.get(), robot, model_path).dump(2) << '\n';
    else
      std::cout << modelInfoText(m.get(), robot, model_path);
    return kOk;
  });
}

}  // namespace

int main(int argc, char** argv) {
  installMujocoHandlers();
  CLI::App app{"rh1bench: MuJoCo test bench for the Local Axis Gait on the Rh-1 humanoid"};
  app.require_subcommand(1);

  RunArgs run_args;
  auto* run = app.add_subcommand("run", "simulate scenarios and judge them");
  run->add_option("FILE", run_args.files, "scenario files")->required()->check(CLI::ExistingFile);
  run->add_option("--report", run_args.report, "report JSON of the (single) scenario");
  run->add_option("--telemetry", run_args.telemetry, "telemetry CSV of the (single) scenario");
  run->add_option("--out", run_args.out_dir,
                  "directory for NAME.json and NAME.csv per scenario, and the video and plots "
                  "of every scenario not as expected");
  run->add_option("--html", run_args.html,
                  "write a static results page (without --out, outputs go to FILE's stem + "
                  "_files/)");
  run->add_option("--video", run_args.video, "render the (single) scenario to this MP4");
  run->add_flag("--videos", run_args.videos, "with --out: NAME.mp4 for every scenario");
  run->add_option("--width", run_args.width, "video width [px] (scenario's <video> default)");
  run->add_option("--height", run_args.height, "video height [px]");
  run->add_option("--fps", run_args.fps, "video frame rate")->check(CLI::Range(1, 240));
  run->add_option("--camera", run_args.camera, "follow | side | front | fixed")
      ->check(CLI::IsMember({"follow", "side", "front", "fixed"}));
  run->add_flag("--no-shadows", run_args.no_shadows, "faster video, no shadow mapping");
  run->add_flag("--force", run_args.force,
                "simulate a walk even when its plan breaks a limit (to watch the failure)");
  run->add_flag("--no-nearest-fit", run_args.no_nearest_fit,
                "a refused plan without the search for the nearest change that fits (the "
                "suite's walks expected to fail)");
  run->add_flag("-q,--quiet", run_args.quiet, "no summary, no progress");
  run->add_option("--plan-threads", run_args.plan_threads,
                  "threads for the plan check and gait shaping: 2 (default with two cores or "
                  "more) overlaps each tick's inverse dynamics with the plan; the same figures")
      ->check(CLI::Range(1, 2));

  std::string plan_file, plan_csv;
  auto* plan =
      app.add_subcommand("plan", "the LAG plan alone, no physics, checked against the limits");
  plan->add_option("FILE", plan_file, "scenario file")->required()->check(CLI::ExistingFile);
  plan->add_option("--csv", plan_csv, "plan CSV, one row per control tick");

  std::vector<std::string> validate_files;
  bool validate_plan = false;
  auto* validate = app.add_subcommand(
      "validate", "every check `run` makes before simulating (model, world, pushes), no physics");
  validate->add_option("FILE", validate_files, "scenario files")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_flag("--plan", validate_plan,
                     "the plan check too, shaped as `run` shapes it (exit 1 for a refused plan)");

  TuneArgs tune_args;
  auto* tune = app.add_subcommand(
      "tune", "search the shaping (NLopt) for the widest margins; write them out as attributes");
  tune->add_option("FILE", tune_args.file, "scenario file")->required()->check(CLI::ExistingFile);
  tune->add_option("--out", tune_args.out, "the tuned scenario file")->required();
  tune->add_flag("--closed-loop", tune_args.closed_loop,
                 "judge each candidate in simulation too (ZMP margin, torque ratio)");
  tune->add_option("--budget", tune_args.budget,
                   "plans (runs with --closed-loop) at most [150; 40 closed loop]")
      ->check(CLI::Range(2, 100000));
  tune->add_option("--seed", tune_args.seed, "seed of the global search [1]");

  bool info_json = false;
  std::string model_path = defaultRobotModelPath();
  auto* info = app.add_subcommand("info", "the model: joints, ranges, limits, masses");
  info->add_flag("--json", info_json, "as JSON");
  info->add_option("--model", model_path, "MJCF file")->check(CLI::ExistingFile);

  ManyRunSubcommands many_run_subcommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    printError("", e.what());
    return kBadInput;
  }
  if (*run) {
    if (run_args.plan_threads) setPlanThreads(*run_args.plan_threads);
    return runCommand(run_args);
  }
  if (*validate) return validateCommand(validate_files, validate_plan);
  if (*plan) return planCommand(plan_file, plan_csv);
  if (*tune) return tuneCommand(tune_args);
  if (*info) return infoCommand(model_path, info_json);
  if (auto code = many_run_subcommands.run()) return *code;
  return kBadInput;
}
