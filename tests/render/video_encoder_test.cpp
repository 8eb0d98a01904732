#include "render/video_encoder.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace render {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kFps = 30;

// a moving gradient, so the encoder has something to encode
std::vector<std::uint8_t> testFrame(int index) {
  std::vector<std::uint8_t> rgb(kWidth * kHeight * 3);
  for (int row = 0; row < kHeight; ++row) {
    for (int col = 0; col < kWidth; ++col) {
      std::uint8_t* pixel = &rgb[(row * kWidth + col) * 3];
      pixel[0] = static_cast<std::uint8_t>(col + index * 4);
      pixel[1] = static_cast<std::uint8_t>(row);
      pixel[2] = static_cast<std::uint8_t>(index * 8);
    }
  }
  return rgb;
}

// ffprobe's key=value report on the first video stream and the container
std::map<std::string, std::string> probe(const std::string& path) {
  const testing::CommandResult result =
      testing::runCommand({"ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                           "stream=codec_name,pix_fmt,width,height,nb_frames:format=duration",
                           "-of", "default=noprint_wrappers=1", path});
  EXPECT_EQ(result.exit_status, 0) << "ffprobe failed on " << path;
  std::map<std::string, std::string> values;
  std::istringstream lines(result.output);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t equals = line.find('=');
    if (equals != std::string::npos) values[line.substr(0, equals)] = line.substr(equals + 1);
  }
  return values;
}

// runs `body`, which must throw std::runtime_error, and returns the message
std::string runtimeErrorOf(const std::function<void()>& body) {
  try {
    body();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected std::runtime_error";
  return "";
}

bool isReaped(pid_t pid) {
  int status = 0;
  return waitpid(pid, &status, WNOHANG) < 0 && errno == ECHILD;
}

class VideoEncoderTest : public ::testing::Test {
 protected:
  // a dying ffmpeg must give EPIPE, not a SIGPIPE that kills the test process
  void SetUp() override { previous_sigpipe_ = signal(SIGPIPE, SIG_DFL); }
  void TearDown() override { signal(SIGPIPE, previous_sigpipe_); }
  TempDir dir_;
  sighandler_t previous_sigpipe_ = SIG_DFL;
};

TEST_F(VideoEncoderTest, WritesAnH264Yuv420pVideoOfTheRightSizeAndLength) {
  const std::string path = dir_.path() + "/one second.mp4";  // a space: no shell involved
  VideoEncoder encoder(path, kWidth, kHeight, kFps);
  for (int frame = 0; frame < kFps; ++frame) encoder.writeFrame(testFrame(frame).data());
  encoder.finish();
  EXPECT_EQ(encoder.framesWritten(), kFps);

  std::map<std::string, std::string> video = probe(path);
  EXPECT_EQ(video["codec_name"], "h264");
  EXPECT_EQ(video["pix_fmt"], "yuv420p");
  EXPECT_EQ(video["width"], std::to_string(kWidth));
  EXPECT_EQ(video["height"], std::to_string(kHeight));
  EXPECT_EQ(video["nb_frames"], std::to_string(kFps));
  ASSERT_FALSE(video["duration"].empty());
  EXPECT_NEAR(std::stod(video["duration"]), 1.0, 1.0 / kFps);
}

TEST_F(VideoEncoderTest, OverwritesAnExistingFile) {
  const std::string path = dir_.path() + "/old.mp4";
  std::ofstream(path) << "not a video";
  VideoEncoder encoder(path, kWidth, kHeight, kFps);
  encoder.writeFrame(testFrame(0).data());
  encoder.finish();
  EXPECT_EQ(probe(path)["codec_name"], "h264");
}

TEST_F(VideoEncoderTest, MissingFfmpegGivesAClearError) {
  TempDir empty_bin;
  testing::ScopedEnv path_without_ffmpeg("PATH", empty_bin.path());
  const std::string message =
      runtimeErrorOf([&] { VideoEncoder encoder(dir_.path() + "/x.mp4", kWidth, kHeight, kFps); });
  EXPECT_THAT(message, HasSubstr("ffmpeg not found: install the Debian package 'ffmpeg'"));
}

TEST_F(VideoEncoderTest, CheckOutputWritableAcceptsAWritableDirectory) {
  EXPECT_NO_THROW(VideoEncoder::checkOutputWritable(dir_.path() + "/video.mp4"));
  std::ofstream(dir_.path() + "/existing.mp4") << "old";
  EXPECT_NO_THROW(VideoEncoder::checkOutputWritable(dir_.path() + "/existing.mp4"));
  // and leaves nothing behind
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
}

TEST_F(VideoEncoderTest, CheckOutputWritableRejectsAMissingDirectory) {
  EXPECT_THAT(runtimeErrorOf([] { VideoEncoder::checkOutputWritable("/nonexistent-dir/x.mp4"); }),
              HasSubstr("'/nonexistent-dir' does not exist"));
  const std::string file = dir_.path() + "/file";
  std::ofstream(file) << "x";
  EXPECT_THAT(runtimeErrorOf([&] { VideoEncoder::checkOutputWritable(file + "/x.mp4"); }),
              HasSubstr("is not a directory"));
  EXPECT_THAT(runtimeErrorOf([&] { VideoEncoder::checkOutputWritable(dir_.path()); }),
              HasSubstr("is a directory"));
}

TEST_F(VideoEncoderTest, CheckOutputWritableRejectsAReadOnlyDirectory) {
  // /proc takes no new files, even from root
  EXPECT_THAT(runtimeErrorOf([] { VideoEncoder::checkOutputWritable("/proc/x.mp4"); }),
              HasSubstr("is not writable"));
  // a 0555 directory stops everyone but root, who may write anywhere
  if (geteuid() != 0) {
    const std::string read_only = dir_.path() + "/read-only";
    ASSERT_EQ(mkdir(read_only.c_str(), 0555), 0);
    EXPECT_THAT(runtimeErrorOf([&] { VideoEncoder::checkOutputWritable(read_only + "/x.mp4"); }),
                HasSubstr("is not writable"));
  }
}

TEST_F(VideoEncoderTest, KilledFfmpegMakesWriteFrameThrowInsteadOfHanging) {
  VideoEncoder encoder(dir_.path() + "/killed.mp4", kWidth, kHeight, kFps);
  const std::vector<std::uint8_t> frame = testFrame(0);
  encoder.writeFrame(frame.data());
  const pid_t pid = encoder.ffmpegPid();
  ASSERT_GT(pid, 0);
  ASSERT_EQ(kill(pid, SIGKILL), 0);

  // the pipe may still hold a frame or two; after that every write must fail
  const std::string message = runtimeErrorOf([&] {
    for (int i = 0; i < 100; ++i) encoder.writeFrame(frame.data());
  });
  EXPECT_THAT(message, HasSubstr("ffmpeg stopped reading frames"));
  EXPECT_THAT(message, HasSubstr("signal 9"));
  EXPECT_TRUE(isReaped(pid));
  EXPECT_THROW(encoder.writeFrame(frame.data()), std::logic_error);
}

TEST_F(VideoEncoderTest, FfmpegRefusingTheOutputReportsItsOwnMessage) {
  // ffmpeg knows no container for this extension and exits at once
  const std::string message = runtimeErrorOf([&] {
    VideoEncoder encoder(dir_.path() + "/video.notacontainer", kWidth, kHeight, kFps);
    const std::vector<std::uint8_t> frame = testFrame(0);
    for (int i = 0; i < 100; ++i) encoder.writeFrame(frame.data());
    encoder.finish();
  });
  EXPECT_THAT(message, HasSubstr("ffmpeg exited with status 1"));
  EXPECT_THAT(message, HasSubstr("Unable to find a suitable output format"));
}

TEST_F(VideoEncoderTest, FinishWithoutFramesThrows) {
  VideoEncoder encoder(dir_.path() + "/empty.mp4", kWidth, kHeight, kFps);
  EXPECT_THAT(runtimeErrorOf([&] { encoder.finish(); }), HasSubstr("no frames"));
  EXPECT_NO_THROW(encoder.finish());  // idempotent
}

TEST_F(VideoEncoderTest, DestructorWithoutFinishReapsFfmpegPromptly) {
  const std::string path = dir_.path() + "/abandoned.mp4";
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  {
    VideoEncoder encoder(path, kWidth, kHeight, kFps);
    encoder.writeFrame(testFrame(0).data());
    pid = encoder.ffmpegPid();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_TRUE(isReaped(pid));
  // ffmpeg got an end of input, so what was sent is a playable video
  EXPECT_EQ(probe(path)["codec_name"], "h264");
}

TEST_F(VideoEncoderTest, DestructorKillsAnFfmpegThatDoesNotExit) {
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  {
    VideoEncoder encoder(dir_.path() + "/stuck.mp4", kWidth, kHeight, kFps);
    encoder.writeFrame(testFrame(0).data());
    pid = encoder.ffmpegPid();
    ASSERT_EQ(kill(pid, SIGSTOP), 0);  // a stopped process ignores EOF and SIGTERM
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));
  EXPECT_TRUE(isReaped(pid));
}

TEST_F(VideoEncoderTest, RejectsSizesAndRatesYuv420pCannotTake) {
  EXPECT_THROW(VideoEncoder(dir_.path() + "/x.mp4", 321, 240, kFps), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(dir_.path() + "/x.mp4", 320, 0, kFps), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(dir_.path() + "/x.mp4", 320, 240, 0), std::invalid_argument);
  EXPECT_THROW(VideoEncoder("", 320, 240, kFps), std::invalid_argument);
}

}  // namespace
}  // namespace render
