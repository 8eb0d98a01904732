// Records a run as an H.264 MP4: frames taken at the video rate from simulated time,
// rendered and encoded on a worker thread while the simulation runs ahead, with overlays
// (measured and reference ZMP, COM ground projection, support polygon, upcoming footsteps),
// a HUD (scenario, time, speed, ZMP margin, live verdict) and a ZMP-margin strip chart.
// Rendering reads copies of mjData: it never changes the physics.
#pragma once

#include <memory>
#include <string>

#include "app/scenario/robot_model.hpp"
#include "app/scenario/scenario.hpp"
#include "app/sim/simulation.hpp"

namespace rh1 {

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

}  // namespace rh1
