#include "app/output/video_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <future>
#include <mutex>
#include <thread>

#include "app/world/mujoco_handles.hpp"
#include "render/camera.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/scene_markers.hpp"
#include "render/video_encoder.hpp"

namespace rh1 {
namespace {

constexpr int kSlots = 4;            // frames in flight between simulation and worker
constexpr double kChartSeconds = 5;  // [s] history in the strip chart

// Everything a frame shows, copied at capture time.
struct Frame {
  DataPtr data;
  double t = 0;
  bool zmp_valid = false;
  Eigen::Vector3d zmp = Eigen::Vector3d::Zero();
  bool zmp_ref_valid = false;
  Eigen::Vector2d zmp_ref = Eigen::Vector2d::Zero();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> hull;
  std::vector<Eigen::Vector4d> footsteps;
  double margin = 0;
  double speed_kmh = 0;
  std::string verdict;  // "OK" or "FAIL fall, torque"
  bool failing = false;
  // the first failure (NaN before it): the HUD and the strip chart keep marking it, so a
  // viewer can find the moment it all went wrong after the robot has fallen out of view
  double first_failure_t = NAN;
  std::string first_failure;
};

}  // namespace

struct VideoRecorder::Impl {
  const mjModel* m;
  const RobotModel& robot;
  std::string name;
  VideoSettings settings;
  double margin_limit;
  double frame_period;
  long next_frame = 0;
  double first_failure_t = NAN;  // simulation side: when step.failures first became non-empty
  std::string first_failure;

  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::unique_ptr<Frame>> free_slots, ready;
  bool closing = false;
  std::exception_ptr error;
  long written = 0;
  std::thread worker;

  // strip chart history, worker side
  std::deque<std::pair<double, double>> margin_history;

  Impl(const mjModel* model, const RobotModel& r, const Scenario& s, const VideoSettings& v)
      : m(model),
        robot(r),
        name(s.name),
        settings(v),
        margin_limit(s.criteria.min_zmp_margin),
        frame_period(1.0 / v.fps) {
    for (int i = 0; i < kSlots; ++i) {
      auto f = std::make_unique<Frame>();
      f->data = makeData(m);
      free_slots.push_back(std::move(f));
    }
  }

  void run(std::promise<void>& started) {
    std::unique_ptr<render::OffscreenRenderer> renderer;
    std::unique_ptr<render::VideoEncoder> encoder;
    std::unique_ptr<render::VideoCamera> camera;
    try {
      render::RenderOptions options;
      options.shadows = settings.shadows;
      // measured on llvmpipe at 640x480 with the Rh-1 scene: 4x MSAA doubles the frame time
      // (60 -> 31 ms), a 1024 px shadow map costs 17 ms where 4096 costs 3x more; together
      // these keep shadows at about 30 frames/s
      options.multisamples = 0;
      options.shadow_size = 1024;
      renderer =
          std::make_unique<render::OffscreenRenderer>(m, settings.width, settings.height, options);
      camera = std::make_unique<render::VideoCamera>(m, robot.torso_body,
                                                     render::parseCameraMode(settings.camera));
      encoder = std::make_unique<render::VideoEncoder>(settings.path, settings.width,
                                                       settings.height, settings.fps);
      started.set_value();
    } catch (...) {
      started.set_exception(std::current_exception());
      return;
    }
    auto figure = std::make_unique<mjvFigure>();
    for (;;) {
      std::unique_ptr<Frame> frame;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return closing || !ready.empty(); });
        if (ready.empty()) break;
        frame = std::move(ready.front());
        ready.pop_front();
      }
      try {
        if (!error) {
          render::RenderHooks hooks;
          hooks.add_geoms = [&](mjvScene& scene) { addMarkers(scene, *frame); };
          hooks.overlay = [&](const mjrRect& viewport, const mjrContext& context) {
            drawHud(viewport, context, *frame, *figure);
          };
          const auto& rgb =
              renderer->render(frame->data.get(), camera->update(frame->data.get()), hooks);
          encoder->writeFrame(rgb.data());
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) ++written;
      free_slots.push_back(std::move(frame));
      changed.notify_all();
    }
    try {
      if (!error) encoder->finish();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      error = std::current_exception();
    }
  }

  void addMarkers(mjvScene& scene, const Frame& f) {
    const float red[4] = {0.95f, 0.15f, 0.1f, 1}, green[4] = {0.1f, 0.85f, 0.2f, 0.9f},
                blue[4] = {0.15f, 0.35f, 1.0f, 0.9f}, yellow[4] = {1.0f, 0.85f, 0.1f, 1},
                foot[4] = {0.9f, 0.9f, 0.95f, 0.35f};
    const double ground = f.zmp_valid ? f.zmp.z() : 0.0;
    const mjtNum disc[3] = {0.025, 0.002, 0};
    if (f.zmp_valid) {
      const mjtNum p[3] = {f.zmp.x(), f.zmp.y(), ground + 0.004};
      render::addMarker(scene, mjGEOM_CYLINDER, disc, p, red);
    }
    if (f.zmp_ref_valid) {
      const mjtNum p[3] = {f.zmp_ref.x(), f.zmp_ref.y(), ground + 0.006};
      const mjtNum ring[3] = {0.018, 0.003, 0};
      render::addMarker(scene, mjGEOM_CYLINDER, ring, p, green);
    }
    {
      const mjtNum p[3] = {f.com.x(), f.com.y(), ground + 0.008};
      const mjtNum s[3] = {0.015, 0, 0};
      render::addMarker(scene, mjGEOM_SPHERE, s, p, blue);
      const mjtNum top[3] = {f.com.x(), f.com.y(), f.com.z()};
      render::addConnector(scene, mjGEOM_LINE, 1.5, p, top, blue);
    }
    for (size_t i = 0; f.hull.size() >= 2 && i < f.hull.size(); ++i) {
      const auto& a = f.hull[i];
      const auto& b = f.hull[(i + 1) % f.hull.size()];
      const mjtNum pa[3] = {a.x(), a.y(), ground + 0.003}, pb[3] = {b.x(), b.y(), ground + 0.003};
      render::addConnector(scene, mjGEOM_LINE, 3, pa, pb, yellow);
    }
    // pushes: an arrow along the applied force that ends 30 cm short of the body's centre of
    // mass (clear of the torso and arms), 1 cm per 2 N (at most 0.8 m): when and where a
    // shove lands
    const float orange[4] = {1.0f, 0.45f, 0.0f, 1};
    for (int b = 1; b < m->nbody; ++b) {
      const mjtNum* force = f.data->xfrc_applied + 6 * b;
      const double magnitude = mju_norm3(force);
      if (magnitude < 1e-9) continue;
      const double length = std::min(0.8, magnitude / 200.0), gap = 0.3;
      const mjtNum* com = f.data->xipos + 3 * b;
      mjtNum from[3], to[3];
      for (int k = 0; k < 3; ++k) {
        to[k] = com[k] - force[k] / magnitude * gap;
        from[k] = to[k] - force[k] / magnitude * length;
      }
      render::addConnector(scene, mjGEOM_ARROW, 0.03, from, to, orange);
    }
    for (const auto& s : f.footsteps) {
      const mjtNum p[3] = {s[0], s[1], s[2] + 0.002};
      const mjtNum half[3] = {0.11, 0.065, 0.001};
      const double c = std::cos(s[3]), sn = std::sin(s[3]);
      const mjtNum R[9] = {c, -sn, 0, sn, c, 0, 0, 0, 1};
      render::addMarker(scene, mjGEOM_BOX, half, p, foot, R);
    }
  }

  void drawHud(const mjrRect& viewport, const mjrContext& con, const Frame& f, mjvFigure& fig) {
    char left[256], right[384];
    std::snprintf(left, sizeof(left), "%s\ntime\nspeed\nZMP margin\nverdict%s", name.c_str(),
                  std::isfinite(f.first_failure_t) ? "\nfirst failure" : "");
    char margin[32];
    if (std::isfinite(f.margin))
      std::snprintf(margin, sizeof(margin), "%.1f mm", f.margin * 1000);
    else
      std::snprintf(margin, sizeof(margin), "-");
    char first[96] = "";
    if (std::isfinite(f.first_failure_t))
      std::snprintf(first, sizeof(first), "\n%s at %.3f s", f.first_failure.c_str(),
                    f.first_failure_t);
    std::snprintf(right, sizeof(right), " \n%.2f s\n%.2f km/h\n%s\n%s%s", f.t, f.speed_kmh, margin,
                  f.verdict.c_str(), first);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, left, right, &con);
    if (f.failing) {
      mjr_text(mjFONT_BIG, f.verdict.c_str(), &con, 0.5f, 0.92f, 1.0f, 0.2f, 0.15f);
    }

    // strip chart: ZMP margin [mm] over the last seconds, against its limit
    if (std::isfinite(f.margin)) margin_history.emplace_back(f.t, f.margin * 1000);
    while (!margin_history.empty() && margin_history.front().first < f.t - kChartSeconds)
      margin_history.pop_front();
    mjv_defaultFigure(&fig);
    std::snprintf(fig.title, sizeof(fig.title), "ZMP margin [mm]");
    std::snprintf(fig.linename[0], sizeof(fig.linename[0]), "margin");
    std::snprintf(fig.linename[1], sizeof(fig.linename[1]), "limit");
    std::snprintf(fig.linename[2], sizeof(fig.linename[2]), "1st failure");
    fig.flg_legend = 1;
    fig.figurergba[3] = 0.5f;
    fig.linergb[0][0] = 1.0f, fig.linergb[0][1] = 0.3f, fig.linergb[0][2] = 0.2f;
    fig.linergb[1][0] = 1.0f, fig.linergb[1][1] = 0.9f, fig.linergb[1][2] = 0.2f;
    fig.range[0][0] = f.t - kChartSeconds;
    fig.range[0][1] = f.t;
    fig.flg_extend = 1;
    int n = 0;
    for (const auto& [t, v] : margin_history) {
      if (n >= mjMAXLINEPNT) break;
      fig.linedata[0][2 * n] = static_cast<float>(t);
      fig.linedata[0][2 * n + 1] = static_cast<float>(v);
      ++n;
    }
    fig.linepnt[0] = n;
    fig.linedata[1][0] = static_cast<float>(f.t - kChartSeconds);
    fig.linedata[1][1] = static_cast<float>(margin_limit * 1000);
    fig.linedata[1][2] = static_cast<float>(f.t);
    fig.linedata[1][3] = static_cast<float>(margin_limit * 1000);
    fig.linepnt[1] = 2;
    // the first failure as a vertical line across the plotted values, while in the window
    if (std::isfinite(f.first_failure_t) && f.first_failure_t >= f.t - kChartSeconds) {
      float lo = static_cast<float>(margin_limit * 1000), hi = lo;
      for (const auto& [t, v] : margin_history) {
        lo = std::min(lo, static_cast<float>(v));
        hi = std::max(hi, static_cast<float>(v));
      }
      fig.linergb[2][0] = 1.0f, fig.linergb[2][1] = 0.0f, fig.linergb[2][2] = 1.0f;
      fig.linedata[2][0] = fig.linedata[2][2] = static_cast<float>(f.first_failure_t);
      fig.linedata[2][1] = lo - 1;
      fig.linedata[2][3] = hi + 1;
      fig.linepnt[2] = 2;
    }
    const int w = viewport.width * 2 / 5, h = viewport.height / 4;
    const mjrRect chart = {viewport.left + viewport.width - w, viewport.bottom, w, h};
    mjr_figure(chart, &fig, &con);
  }
};

VideoRecorder::VideoRecorder(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                             const VideoSettings& settings)
    : impl_(std::make_unique<Impl>(m, robot, scenario, settings)) {
  std::promise<void> started;
  std::future<void> ready = started.get_future();
  impl_->worker = std::thread([this, &started] { impl_->run(started); });
  try {
    ready.get();
  } catch (...) {
    impl_->worker.join();
    throw;
  }
}

VideoRecorder::~VideoRecorder() {
  if (impl_->worker.joinable()) {
    {
      std::lock_guard<std::mutex> lock(impl_->mutex);
      impl_->closing = true;
    }
    impl_->changed.notify_all();
    impl_->worker.join();
  }
}

void VideoRecorder::onStep(const StepView& step) {
  Impl& s = *impl_;
  // frame k shows the first tick after k / fps: a T-second run gives T * fps frames
  if (step.d->time <= s.next_frame * s.frame_period + 1e-9) return;
  ++s.next_frame;
  std::unique_ptr<Frame> f;
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    if (s.error) return;  // the worker failed: finish() reports it
    s.changed.wait(lock, [&] { return !s.free_slots.empty(); });
    f = std::move(s.free_slots.front());
    s.free_slots.pop_front();
  }
  mj_copyData(f->data.get(), s.m, step.d);
  f->t = step.d->time;
  f->zmp_valid = step.sample.zmp.valid;
  f->zmp = {step.sample.zmp.p.x(), step.sample.zmp.p.y(), step.sample.zmp.height};
  f->zmp_ref_valid = step.reference.zmp.has_value();
  if (f->zmp_ref_valid) f->zmp_ref = *step.reference.zmp;
  f->com = step.sample.com;
  f->hull = step.sample.support_hull;
  f->footsteps = step.reference.upcoming_footsteps;
  f->margin = step.sample.zmp_margin;
  const double* base = step.d->xpos + 3 * s.robot.root_body;
  const double distance = (Eigen::Vector2d(base[0], base[1]) - step.start_base_xy).norm();
  f->speed_kmh = step.d->time > 0 ? distance / step.d->time * 3.6 : 0;
  f->failing = !step.failures.empty();
  f->verdict = f->failing ? "FAIL" : "OK";
  for (size_t i = 0; i < step.failures.size(); ++i)
    f->verdict += std::string(i ? ", " : " ") + criterionName(step.failures[i].criterion);
  if (f->failing && !std::isfinite(s.first_failure_t)) {
    s.first_failure_t = step.failures.front().time;  // the judge's tick, not this frame's
    s.first_failure = criterionName(step.failures.front().criterion);
  }
  f->first_failure_t = s.first_failure_t;
  f->first_failure = s.first_failure;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.ready.push_back(std::move(f));
  }
  s.changed.notify_all();
}

void VideoRecorder::finish() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closing = true;
  }
  impl_->changed.notify_all();
  if (impl_->worker.joinable()) impl_->worker.join();
  if (impl_->error) std::rethrow_exception(impl_->error);
}

long VideoRecorder::framesWritten() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->written;
}

void VideoOutput::open(const mjModel* m, const RobotModel& robot, const Scenario& scenario) {
  m_ = m;
  robot_ = &robot;
  scenario_ = &scenario;
}

void VideoOutput::beginPhysics() {
  try {
    recorder_ = std::make_unique<VideoRecorder>(m_, *robot_, *scenario_, settings_);
  } catch (const std::exception& e) {
    error_ = e.what();
  }
}

void VideoOutput::step(const StepView& view) {
  if (recorder_) recorder_->onStep(view);
}

void VideoOutput::close(RunResult& result) {
  if (recorder_) {
    try {
      recorder_->finish();
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  result.video_error = error_;
  result.video_frames = recorder_ ? recorder_->framesWritten() : 0;
}

}  // namespace rh1
