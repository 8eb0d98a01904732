#include "app/cli/many_run_subcommands.hpp"

#include "app/core/available_cpus.hpp"

namespace rh1 {

ManyRunSubcommands::ManyRunSubcommands(CLI::App& app) {
  const int cores = availableCpus();

  // suite
  SuiteArgs& s = suite_args_;
  suite_ = app.add_subcommand("suite", "run every scenario under DIR, each in its own process");
  suite_->add_option("DIR", s.dir, "directory searched recursively for *.xml scenarios")
      ->required()
      ->check(CLI::ExistingDirectory);
  suite_->add_option("-j,--jobs", s.jobs, "scenarios run in parallel")
      ->default_val(cores)
      ->check(CLI::Range(1, 1024));
  suite_->add_option("--junit", s.junit, "write a JUnit XML file (one testcase per scenario)");
  suite_->add_option("--out", s.out_dir,
                     "directory for NAME.json and NAME.csv per scenario, and the video and "
                     "plots of every scenario that failed or regressed");
  suite_->add_flag("--video,--videos", s.video, "with --out: NAME.mp4 for every scenario");
  suite_->add_option("--html", s.html,
                     "write a static results page (plots and videos of what failed; without "
                     "--out they go to FILE's stem + _files/)");
  suite_->add_option("--shard", s.shard, "run only shard K of N (1-based), e.g. 2/4");
  suite_->add_option("--baseline", s.baseline,
                     "compare the metrics with this baseline (e.g. scenarios/baseline.json)");
  suite_->add_flag("--update-baseline", s.update_baseline,
                   "rewrite the --baseline file from this run instead of comparing");
  suite_->add_option("--timeout", s.timeout_s, "per-scenario limit [s]; the child is killed")
      ->default_val(s.timeout_s)
      ->check(CLI::PositiveNumber);

  // merge
  MergeArgs& m = merge_args_;
  merge_ = app.add_subcommand("merge",
                              "combine the JUnit files, report directories, sweep "
                              "CSVs or envelope JSONs of shards");
  merge_
      ->add_option("IN", m.inputs,
                   "JUnit files (*.xml), report directories, sweep CSVs, envelope JSONs")
      ->required()
      ->check(CLI::ExistingPath);
  merge_->add_option("--junit", m.junit, "merged JUnit file");
  merge_->add_option("--out", m.out_dir, "directory receiving the reports of every shard");
  merge_->add_option("--csv", m.csv, "merged sweep CSV");
  merge_->add_option("--envelope", m.envelope,
                     "merged envelope JSON (*.json inputs; the polar plot goes beside it)");

  // sweep
  SweepArgs& w = sweep_args_;
  sweep_ = app.add_subcommand("sweep", "run a grid of variants of one scenario, one CSV row each");
  sweep_->add_option("FILE", w.file, "the scenario to vary")->required()->check(CLI::ExistingFile);
  sweep_
      ->add_option("--param", w.params,
                   "PATH=LO:HI:STEP (inclusive), PATH=V1,V2,... or PATH=V; PATH is "
                   "element.attribute, e.g. gait.step_time or walk.step.lx (every <step>)")
      ->required();
  sweep_->add_option("--csv", w.csv, "one row per variant")->required();
  sweep_->add_option("--out", w.out_dir, "keep each variant's XML and report JSON here");
  sweep_->add_option("--shard", w.shard, "run only shard K of N of the grid, e.g. 2/4");
  sweep_->add_option("-j,--jobs", w.jobs, "variants run in parallel")
      ->default_val(cores)
      ->check(CLI::Range(1, 1024));
  sweep_->add_option("--timeout", w.timeout_s, "per-variant limit [s]; the child is killed")
      ->default_val(w.timeout_s)
      ->check(CLI::PositiveNumber);

  // envelope
  EnvelopeArgs& e = envelope_args_;
  envelope_ = app.add_subcommand(
      "envelope",
      "measure the walking envelope of a base scenario by bisection: speed by direction, "
      "pushes, ramps, stairs (JSON + polar plot)");
  envelope_->add_option("FILE", e.file, "the base walking scenario")
      ->required()
      ->check(CLI::ExistingFile);
  envelope_->add_option("-j,--jobs", e.jobs, "probes run in parallel")
      ->default_val(cores)
      ->check(CLI::Range(1, 1024));
  envelope_->add_option("--shard", e.shard,
                        "measure only shard K of N of the quantities, e.g. 2/4");
  envelope_
      ->add_option("--out", e.out_dir,
                   "directory for envelope.json, envelope.png and every probe's XML and "
                   "report")
      ->default_val(e.out_dir);
  envelope_->add_flag("--quick", e.quick, "3 probes per quantity instead of 5");
  envelope_->add_option("--iterations", e.iterations, "probes per quantity (overrides --quick)")
      ->check(CLI::Range(1, 30));
  envelope_->add_option("--only", e.only, "measure only these quantities, e.g. speed_0,push_left")
      ->delimiter(',');
  envelope_->add_option("--walk-steps", e.walk_steps, "steps of the generated speed walks")
      ->default_val(e.walk_steps)
      ->check(CLI::Range(2, 200));
  envelope_->add_flag("!--no-plot", e.plot, "no envelope.png");
  envelope_->add_option("--timeout", e.timeout_s, "per-probe limit [s]; the child is killed")
      ->default_val(e.timeout_s)
      ->check(CLI::PositiveNumber);
}

std::optional<int> ManyRunSubcommands::run() {
  if (*suite_) return suiteCommand(suite_args_);
  if (*merge_) return mergeCommand(merge_args_);
  if (*sweep_) return sweepCommand(sweep_args_);
  if (*envelope_) return envelopeCommand(envelope_args_);
  return std::nullopt;
}

}  // namespace rh1
