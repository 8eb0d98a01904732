// Video cameras: where the virtual camera looks from, and how it follows the robot.
//
// All modes are MuJoCo free cameras (mjCAMERA_FREE) placed by look-at point, azimuth,
// elevation and distance. Tracking modes low-pass the look-at point in simulated time, so
// the video neither shakes with the gait's sway and bounce nor depends on the frame rate.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <string_view>

namespace render {

enum class CameraMode {
  kFollow,  // three-quarter view from the front right, tracking the body
  kSide,    // from the robot's right (walking left to right in the picture), tracking
  kFront,   // facing the robot (it walks towards the camera), tracking
  kFixed,   // three-quarter view of where the body starts, never moves
};

// "follow", "side", "front", "fixed"; throws std::invalid_argument naming the choices.
CameraMode parseCameraMode(std::string_view name);
const char* cameraModeName(CameraMode mode);

struct CameraParams {
  double azimuth_deg;      // direction the camera looks along, from +x towards +y
  double elevation_deg;    // negative: looking down
  double distance_m;       // from the look-at point
  double height_offset_m;  // look-at point above the tracked body's origin
  double smoothing_s;      // time constant of the look-at low-pass [s]; 0 tracks rigidly
};

// Framing for the Rh-1 (about 1.45 m tall) walking along +x, tracking its torso.
CameraParams defaultCameraParams(CameraMode mode);

class VideoCamera {
 public:
  // Tracks body `body_id` of `model` (the torso, say). Throws std::invalid_argument if the
  // id is not a body of the model.
  VideoCamera(const mjModel* model, int body_id, CameraMode mode);
  VideoCamera(const mjModel* model, int body_id, CameraMode mode, const CameraParams& params);

  // Moves the camera for the state in `data` (positions must be current, e.g. after
  // mj_step or mj_forward) and returns it for OffscreenRenderer::render. Snaps to the body
  // on the first call and whenever simulated time goes backwards (a reset).
  mjvCamera& update(const mjData* data);

  const mjvCamera& camera() const { return camera_; }
  CameraMode mode() const { return mode_; }

 private:
  int body_id_;
  CameraMode mode_;
  CameraParams params_;
  mjvCamera camera_;
  bool started_ = false;
  double last_time_s_ = 0;  // simulated time of the last update [s]
};

}  // namespace render
