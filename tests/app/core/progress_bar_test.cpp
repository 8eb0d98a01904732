// The progress bar of long commands: what its line says, and when it is drawn at all.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include "app/core/progress_bar.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace rh1::testing;

TEST(ProgressBar, LineShowsDoneTotalElapsedAndEta) {
  const std::string line = ProgressBar::line("suite", 3, 12, 30.0, "stand");
  EXPECT_THAT(line, HasSubstr("3/12"));
  EXPECT_THAT(line, HasSubstr("30 s elapsed"));
  EXPECT_THAT(line, HasSubstr("ETA 1:30"));  // 9 left at 10 s each
  EXPECT_THAT(line, HasSubstr("stand"));
  EXPECT_THAT(ProgressBar::line("sweep", 0, 4, 1.0, ""), HasSubstr("ETA ?"));
  EXPECT_LE(ProgressBar::line("suite", 1, 2, 1, std::string(200, 'x'), 79).size(), 79u);
}

TEST(ProgressBar, NotWantedInCi) {
  // whatever stderr is, CI set means no bar
  const char* old = ::getenv("CI");
  const std::string saved = old ? old : "";
  ::setenv("CI", "true", 1);
  EXPECT_FALSE(ProgressBar::wanted());
  if (old)
    ::setenv("CI", saved.c_str(), 1);
  else
    ::unsetenv("CI");
}

// On a terminal (a pseudo-terminal here) and outside CI, `suite` draws the bar on stderr.
TEST(ProgressBar, SuiteDrawsItOnATerminal) {
  const fs::path dir = fs::temp_directory_path() / ("rh1bench-bar-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  writeFile(dir / "suite" / "a.xml", standScenario("a"));
  writeFile(dir / "suite" / "b.xml", standScenario("b"));
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string terminal = ::ptsname(master);
  const char* ci = ::getenv("CI");
  const std::string saved = ci ? ci : "";
  ::unsetenv("CI");  // CI runs the tests with CI=true
  const ExitStatus status =
      runChild(RH1BENCH, {"rh1bench", "suite", (dir / "suite").string(), "-j", "1"},
               (dir / "out.txt").string(), terminal, 120);
  if (ci) ::setenv("CI", saved.c_str(), 1);
  ASSERT_TRUE(status.exited) << status.describe(120);
  EXPECT_EQ(status.code, 0);
  std::string drawn;
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  char buffer[4096];
  for (ssize_t n; (n = ::read(master, buffer, sizeof(buffer))) > 0;) drawn.append(buffer, n);
  ::close(master);
  EXPECT_THAT(drawn, HasSubstr("suite ["));
  EXPECT_THAT(drawn, HasSubstr("2/2"));
  EXPECT_THAT(drawn, HasSubstr("ETA"));
  // the table on stdout (a file) has none of it
  EXPECT_THAT(readFile(dir / "out.txt"), Not(HasSubstr("ETA")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rh1
