// Videos of runs: rendering never changes the physics; the MP4 is H.264 of the right size and
// length; a missing ffmpeg or an unwritable path is a clear error that loses no verdict.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/world/mujoco_handles.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/output/video_recorder.hpp"
#include "app/sim/simulation.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(RH1_SOURCE_DIR) + "/scenarios/";

// stdout of a fixed command line (no user input reaches the shell)
std::string capture(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof(buf), p)) out += buf;
    pclose(p);
  }
  return out;
}

class VideoTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { installMujocoHandlers(); }
  Scenario shortWalk() {
    Scenario s = parseScenarioFile(kScenarios + "walk_slow.xml");
    s.duration = 2.0;
    return s;
  }
};

TEST_F(VideoTest, RenderingNeverChangesThePhysicsAndTheVideoIsH264) {
  const Scenario s = shortWalk();
  const RunResult plain = runScenario(s, {});
  RunOptions options;
  VideoSettings v;
  v.path = ::testing::TempDir() + "walk.mp4";
  v.width = 320;
  v.height = 240;
  v.fps = 25;
  VideoOutput video(v);
  options.observers.push_back(&video);
  const RunResult filmed = runScenario(s, options);
  ASSERT_TRUE(filmed.video_error.empty()) << filmed.video_error;
  EXPECT_EQ(filmed.video_frames, 50);
  EXPECT_EQ(plain.metrics.min_zmp_margin, filmed.metrics.min_zmp_margin);
  EXPECT_EQ(plain.metrics.torque_ratio, filmed.metrics.torque_ratio);
  EXPECT_EQ(plain.metrics.torque_rms_ratio, filmed.metrics.torque_rms_ratio);
  EXPECT_EQ(plain.metrics.final_error, filmed.metrics.final_error);
  EXPECT_EQ(plain.metrics.max_speed_ratio, filmed.metrics.max_speed_ratio);

  const std::string probe = capture(
      "ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height,pix_fmt "
      "-show_entries format=duration -of default=noprint_wrappers=1 '" + v.path + "'");
  EXPECT_THAT(probe, ::testing::HasSubstr("codec_name=h264"));
  EXPECT_THAT(probe, ::testing::HasSubstr("width=320"));
  EXPECT_THAT(probe, ::testing::HasSubstr("height=240"));
  EXPECT_THAT(probe, ::testing::HasSubstr("pix_fmt=yuv420p"));
  const size_t at = probe.find("duration=");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::atof(probe.c_str() + at + 9), 2.0, 1.0 / 25 + 1e-6);
}

TEST_F(VideoTest, MissingFfmpegNamesThePackageAndKeepsTheVerdict) {
  const Scenario s = shortWalk();
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  const std::string empty = ::testing::TempDir() + "empty-path";
  fs::create_directories(empty);
  setenv("PATH", empty.c_str(), 1);
  RunOptions options;
  VideoSettings v;
  v.path = ::testing::TempDir() + "none.mp4";
  VideoOutput video(v);
  options.observers.push_back(&video);
  const RunResult r = runScenario(s, options);
  setenv("PATH", saved.c_str(), 1);
  EXPECT_THAT(r.video_error, ::testing::HasSubstr("install the Debian package 'ffmpeg'"));
  EXPECT_TRUE(r.passed) << "the walk itself is judged as without a video";
  EXPECT_GT(r.metrics.sim_time, 1.9);
}

TEST_F(VideoTest, UnwritableVideoPathIsBadInputBeforeSimulating) {
  const std::string report = ::testing::TempDir() + "unwritable-report.json";
  fs::remove(report);
  const std::string out = capture(std::string(RH1BENCH) + " run --report '" + report + "' --video "
                                  "/proc/rh1bench-x.mp4 '" + kScenarios + "stand.xml' 2>&1; echo exit=$?");
  EXPECT_THAT(out, ::testing::HasSubstr("/proc/rh1bench-x.mp4"));
  EXPECT_THAT(out, ::testing::HasSubstr("exit=2"));
  EXPECT_FALSE(fs::exists(report)) << "nothing was simulated, so no report";
}

}  // namespace
}  // namespace rh1
