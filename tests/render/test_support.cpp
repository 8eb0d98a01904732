#include "test_support.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace render::testing {
namespace {

std::string& mujocoMessages() {
  static std::string messages;
  return messages;
}

void recordMujocoMessage(const char* message) {
  mujocoMessages() += message;
  mujocoMessages() += '\n';
}

double luma(const std::uint8_t* pixel) {
  return 0.299 * pixel[0] + 0.587 * pixel[1] + 0.114 * pixel[2];
}

}  // namespace

ModelPtr loadModel(const char* xml) {
  // through a virtual file system: nothing on disk (on the heap: an mjVFS is 2 MB)
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const int size = static_cast<int>(std::strlen(xml));
  if (mj_makeEmptyFileVFS(vfs.get(), "model.xml", size) != 0) {
    throw std::runtime_error("cannot add the model to the VFS");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "model.xml")], xml, size);
  char error[1024] = "";
  mjModel* model = mj_loadXML("model.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model) {
    throw std::runtime_error(std::string("cannot load the test model: ") + error);
  }
  return ModelPtr(model, mj_deleteModel);
}

DataPtr makeData(const mjModel* model) {
  DataPtr data(mj_makeData(model), mj_deleteData);
  mj_forward(model, data.get());
  return data;
}

mjvCamera testCamera() {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  camera.lookat[0] = 0;
  camera.lookat[1] = 0;
  camera.lookat[2] = 0.6;
  camera.distance = 3.0;
  camera.azimuth = 90;
  camera.elevation = -10;
  return camera;
}

void MujocoTest::SetUp() {
  mujocoMessages().clear();
  mju_user_warning = recordMujocoMessage;
}

void MujocoTest::TearDown() {
  mju_user_warning = nullptr;
  EXPECT_EQ(mujocoMessages(), "") << "MuJoCo warned";
}

TempDir::TempDir() {
  const char* tmpdir = std::getenv("TMPDIR");
  std::string pattern =
      std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/rh1bench-render-test-XXXXXX";
  if (!mkdtemp(pattern.data())) {
    throw std::runtime_error("mkdtemp failed: " + std::string(std::strerror(errno)));
  }
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                               std::filesystem::perm_options::add, ignored);
  std::filesystem::remove_all(path_, ignored);
}

ScopedEnv::ScopedEnv(const char* name, const std::string& value) : name_(name) {
  const char* old = std::getenv(name);
  had_value_ = old != nullptr;
  if (had_value_) old_value_ = old;
  setenv(name, value.c_str(), 1);
}

ScopedEnv::~ScopedEnv() {
  if (had_value_) {
    setenv(name_.c_str(), old_value_.c_str(), 1);
  } else {
    unsetenv(name_.c_str());
  }
}

CommandResult runCommand(const std::vector<std::string>& argv) {
  int output[2];
  if (pipe2(output, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe failed");
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, output[1], STDOUT_FILENO);
  std::vector<std::string> arguments = argv;
  std::vector<char*> raw;
  for (std::string& argument : arguments) raw.push_back(argument.data());
  raw.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(output[1]);
  CommandResult result;
  if (error != 0) {
    close(output[0]);
    return result;
  }
  char buffer[4096];
  ssize_t got;
  while ((got = read(output[0], buffer, sizeof(buffer))) != 0) {
    if (got > 0) {
      result.output.append(buffer, static_cast<std::size_t>(got));
    } else if (errno != EINTR) {
      break;
    }
  }
  close(output[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

double lumaVariance(const Image& image) {
  double sum = 0;
  double sum_squares = 0;
  const int count = image.width * image.height;
  for (int i = 0; i < count; ++i) {
    const double y = luma(&image.rgb[i * 3]);
    sum += y;
    sum_squares += y * y;
  }
  const double mean = sum / count;
  return sum_squares / count - mean * mean;
}

double meanLuma(const Image& image, int first_row, int last_row) {
  double sum = 0;
  for (int row = first_row; row < last_row; ++row) {
    for (int col = 0; col < image.width; ++col) sum += luma(image.at(row, col));
  }
  return sum / ((last_row - first_row) * image.width);
}

int countPixels(const Image& image, int first_row, int last_row,
                const std::function<bool(const std::uint8_t*)>& predicate) {
  int count = 0;
  for (int row = first_row; row < last_row; ++row) {
    for (int col = 0; col < image.width; ++col) count += predicate(image.at(row, col)) ? 1 : 0;
  }
  return count;
}

}  // namespace render::testing
