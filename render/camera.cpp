#include "render/camera.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace render {

CameraMode parseCameraMode(std::string_view name) {
  if (name == "follow") return CameraMode::kFollow;
  if (name == "side") return CameraMode::kSide;
  if (name == "front") return CameraMode::kFront;
  if (name == "fixed") return CameraMode::kFixed;
  throw std::invalid_argument("unknown camera '" + std::string(name) +
                              "' (expected follow, side, front or fixed)");
}

const char* cameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::kFollow:
      return "follow";
    case CameraMode::kSide:
      return "side";
    case CameraMode::kFront:
      return "front";
    case CameraMode::kFixed:
      return "fixed";
  }
  return "?";
}

CameraParams defaultCameraParams(CameraMode mode) {
  // MuJoCo's camera sits at lookat - distance * (cos el cos az, cos el sin az, sin el):
  // azimuth 90 puts it on -y looking towards +y, with +x to the right of the picture
  switch (mode) {
    case CameraMode::kFollow:
      return {120.0, -15.0, 3.0, 0.0, 0.5};
    case CameraMode::kSide:
      return {90.0, -5.0, 3.5, 0.0, 0.5};
    case CameraMode::kFront:
      return {180.0, -10.0, 3.5, 0.0, 0.5};
    case CameraMode::kFixed:
      return {120.0, -20.0, 5.0, 0.0, 0.0};
  }
  throw std::invalid_argument("unknown camera mode");
}

VideoCamera::VideoCamera(const mjModel* model, int body_id, CameraMode mode)
    : VideoCamera(model, body_id, mode, defaultCameraParams(mode)) {}

VideoCamera::VideoCamera(const mjModel* model, int body_id, CameraMode mode,
                         const CameraParams& params)
    : body_id_(body_id), mode_(mode), params_(params) {
  if (!model || body_id < 0 || body_id >= model->nbody) {
    throw std::invalid_argument("camera: body id " + std::to_string(body_id) +
                                " is not a body of the model");
  }
  if (params.smoothing_s < 0 || params.distance_m <= 0) {
    throw std::invalid_argument("camera: smoothing must be >= 0 and distance > 0");
  }
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;
  camera_.azimuth = params_.azimuth_deg;
  camera_.elevation = params_.elevation_deg;
  camera_.distance = params_.distance_m;
}

mjvCamera& VideoCamera::update(const mjData* data) {
  const mjtNum* body = data->xpos + 3 * body_id_;
  const double target[3] = {body[0], body[1], body[2] + params_.height_offset_m};

  // first frame, or the simulation was reset: no history to smooth against
  const double dt_s = data->time - last_time_s_;
  if (!started_ || dt_s < 0) {
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = target[i];
    started_ = true;
    last_time_s_ = data->time;
    return camera_;
  }
  last_time_s_ = data->time;
  if (mode_ == CameraMode::kFixed) {
    return camera_;
  }

  // first-order low-pass, exact for any step: the same video at any frame rate
  const double blend = params_.smoothing_s > 0 ? 1.0 - std::exp(-dt_s / params_.smoothing_s) : 1.0;
  for (int i = 0; i < 3; ++i) {
    camera_.lookat[i] += blend * (target[i] - camera_.lookat[i]);
  }
  return camera_;
}

}  // namespace render
