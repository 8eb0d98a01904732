// Records a run as an H.264 MP4: frames taken at the video rate from simulated time,
// rendered and encoded on a worker thread while the simulation runs ahead, with overlays
// (measured and reference ZMP, COM ground projection, support polygon, upcoming footsteps),
// a HUD (scenario, time, speed, ZMP margin, live verdict) and a ZMP-margin strip chart.
// Rendering reads copies of mjData: it never changes the physics.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/world/robot_model.hpp"
#include "app/scenario/scenario.hpp"
#include "app/sim/simulation.hpp"

namespace rh1 {

struct VideoSettings {
  std::string path;
  int width = 640, height = 480, fps = 30;
  std::string camera = "follow";
  bool shadows = true;
};

class VideoRecorder {
 public:
  // Starts the worker (OSMesa context, renderer, ffmpeg). Throws std::runtime_error when that
  // fails, e.g. "ffmpeg not found: install the Debian package 'ffmpeg'".
  VideoRecorder(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                const VideoSettings& settings);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Takes a frame when one is due. Never throws: a worker failure is kept for finish().
  void onStep(const StepView& step);
  // Waits for the queued frames, closes the video; throws std::runtime_error with the
  // worker's error (ffmpeg died, ...).
  void finish();
  long framesWritten() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A run's video as an observer. A failing video never stops the run: its error reaches
// RunResult::video_error with the verdict intact. Nothing is filmed when the plan refuses it.
class VideoOutput : public RunObserver {
 public:
  explicit VideoOutput(VideoSettings settings) : settings_(std::move(settings)) {}
  void open(const mjModel* m, const RobotModel& robot, const Scenario& scenario) override;
  void beginPhysics() override;
  void step(const StepView& view) override;
  void close(RunResult& result) override;
  bool drawsSupportHull() const override { return true; }

 private:
  VideoSettings settings_;
  const mjModel* m_ = nullptr;  // the run's, valid from open() to close()
  const RobotModel* robot_ = nullptr;
  const Scenario* scenario_ = nullptr;
  std::unique_ptr<VideoRecorder> recorder_;
  std::string error_;
};

}  // namespace rh1
