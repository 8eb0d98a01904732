// Shared helpers for the render tests and benchmark: inline models, a fixture that fails
// on MuJoCo warnings, temporary directories, child processes and image statistics.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace render::testing {

// A floor, a light that casts shadows and a blue box (slides along x) in front of the
// camera. offwidth/offheight are deliberately smaller than any frame the tests ask for.
inline constexpr char kBoxSceneXml[] = R"(
<mujoco model="render_test_box">
  <visual>
    <global offwidth="64" offheight="64"/>
    <quality shadowsize="1024"/>
  </visual>
  <worldbody>
    <light name="lamp" pos="1 -1 4" dir="-0.25 0.25 -1" castshadow="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.6 0.6 0.6 1"/>
    <body name="box" pos="0 0 0.6">
      <joint name="slide_x" type="slide" axis="1 0 0"/>
      <geom name="box" type="box" size="0.25 0.25 0.25" rgba="0.1 0.2 0.9 1"/>
    </body>
  </worldbody>
</mujoco>
)";

// The same world without the box.
inline constexpr char kEmptySceneXml[] = R"(
<mujoco model="render_test_empty">
  <visual>
    <global offwidth="64" offheight="64"/>
    <quality shadowsize="1024"/>
  </visual>
  <worldbody>
    <light name="lamp" pos="1 -1 4" dir="-0.25 0.25 -1" castshadow="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.6 0.6 0.6 1"/>
  </worldbody>
</mujoco>
)";

using ModelPtr = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;
using DataPtr = std::unique_ptr<mjData, decltype(&mj_deleteData)>;

// Compiles an MJCF string; throws std::runtime_error with MuJoCo's message on failure.
ModelPtr loadModel(const char* xml);
DataPtr makeData(const mjModel* model);

// The camera every image test uses: level-ish, looking at the box's centre.
mjvCamera testCamera();

// Fails the test on any MuJoCo warning or error message.
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
};

// A fresh directory under $TMPDIR or /tmp, removed with its contents at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Sets an environment variable for the lifetime of the object, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value);
  ~ScopedEnv();
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  bool had_value_;
  std::string old_value_;
};

struct CommandResult {
  int exit_status = -1;  // -1 if it did not exit normally
  std::string output;    // stdout
};

// Runs argv[0] (searched on PATH) with argv: no shell involved.
CommandResult runCommand(const std::vector<std::string>& argv);

// Image statistics over RGB24 frames, top row first.
struct Image {
  const std::vector<std::uint8_t>& rgb;
  int width;
  int height;
  const std::uint8_t* at(int row, int col) const { return &rgb[(row * width + col) * 3]; }
};
double lumaVariance(const Image& image);
double meanLuma(const Image& image, int first_row, int last_row);  // rows [first, last)
int countPixels(const Image& image, int first_row, int last_row,
                const std::function<bool(const std::uint8_t*)>& predicate);

}  // namespace render::testing
