// A crashing, a hanging and a garbage-writing scenario each become that scenario's error;
// the scenarios around them still run and are judged. Faults are injected by running the
// suite with tests/suite/fake_rh1bench instead of rh1bench (SuiteArgs::executable).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <tinyxml2.h>

#include <chrono>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/cli/suite_command.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;
using namespace rh1::testing;

struct CaseInfo {
  bool failure = false, error = false;
  std::string type, message, system_out;
};

std::map<std::string, CaseInfo> readCases(const fs::path& junit) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(junit.c_str()), tinyxml2::XML_SUCCESS) << junit;
  std::map<std::string, CaseInfo> cases;
  if (!doc.RootElement()) return cases;
  const auto* suite = doc.RootElement()->FirstChildElement("testsuite");
  for (const auto* c = suite ? suite->FirstChildElement("testcase") : nullptr; c;
       c = c->NextSiblingElement("testcase")) {
    CaseInfo info;
    const auto* problem = c->FirstChildElement("failure");
    info.failure = problem != nullptr;
    if (!problem) problem = c->FirstChildElement("error");
    info.error = c->FirstChildElement("error") != nullptr;
    if (problem) {
      info.type = problem->Attribute("type") ? problem->Attribute("type") : "";
      info.message = problem->Attribute("message") ? problem->Attribute("message") : "";
    }
    if (const auto* out = c->FirstChildElement("system-out"))
      info.system_out = out->GetText() ? out->GetText() : "";
    cases[c->Attribute("name")] = info;
  }
  return cases;
}

// Alive and not a zombie.
bool running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return false;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const size_t paren = text.rfind(')');
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] != 'Z';
}

class SuiteIsolation : public ::testing::Test {
 protected:
  void SetUp() override {
    writeFile(dir_ / "suite" / "a_stand.xml", standScenario("a_stand"));
    writeFile(dir_ / "suite" / "crash_me.xml", standScenario("crash_me"));
    writeFile(dir_ / "suite" / "garbage_report.xml", standScenario("garbage_report"));
    writeFile(dir_ / "suite" / "hang_me.xml", standScenario("hang_me"));
    writeFile(dir_ / "suite" / "z" / "z_stand.xml", standScenario("z_stand"));
    // a report left by an earlier run must not stand in for the crashed one's
    writeFile(dir_ / "out" / "crash_me.json",
              R"({"verdict_ok": true, "passed": true, "metrics": {}})");
  }

  SuiteArgs args() const {
    SuiteArgs a;
    a.dir = (dir_ / "suite").string();
    a.jobs = 2;
    a.timeout_s = 2;
    a.junit = (dir_ / "junit.xml").string();
    a.out_dir = (dir_ / "out").string();
    a.executable = RH1_FAKE_BENCH;
    return a;
  }

  TempDir temp_{"rh1-isolation-"};
  fs::path dir_ = temp_.path();
};

TEST_F(SuiteIsolation, CrashAndHangDoNotLoseTheOthersResults) {
  const auto start = std::chrono::steady_clock::now();
  const int code = suiteCommand(args());
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(code, 3);  // a crash/hang is an error of the bench, not a verdict
  EXPECT_LT(wall, 15.0);

  const auto cases = readCases(dir_ / "junit.xml");
  ASSERT_EQ(cases.size(), 5u);
  for (const char* ok : {"a_stand", "z_stand"}) {
    SCOPED_TRACE(ok);
    EXPECT_FALSE(cases.at(ok).failure);
    EXPECT_FALSE(cases.at(ok).error);
    EXPECT_THAT(cases.at(ok).system_out, HasSubstr("pass"));
    EXPECT_TRUE(fs::exists(dir_ / "out" / (std::string(ok) + ".json")));
    EXPECT_TRUE(fs::exists(dir_ / "out" / (std::string(ok) + ".csv")));
  }
  EXPECT_TRUE(cases.at("crash_me").error);
  EXPECT_EQ(cases.at("crash_me").type, "crash");
  EXPECT_THAT(cases.at("crash_me").message, HasSubstr("SIGSEGV"));
  EXPECT_TRUE(cases.at("hang_me").error);
  EXPECT_EQ(cases.at("hang_me").type, "timeout");
  EXPECT_THAT(cases.at("hang_me").message, HasSubstr("timed out after 2 s"));
  EXPECT_TRUE(cases.at("garbage_report").error);
  EXPECT_THAT(cases.at("garbage_report").message, HasSubstr("unreadable report"));
  // the stale report was removed before the crashing child started
  EXPECT_FALSE(fs::exists(dir_ / "out" / "crash_me.json"));
}

TEST_F(SuiteIsolation, TimeoutKillsTheWholeProcessGroup) {
  suiteCommand(args());
  std::ifstream pid_file(dir_ / "suite" / "hang_me.xml.pid");
  pid_t grandchild = 0;
  ASSERT_TRUE(pid_file >> grandchild);
  // the hung child's own child went with it (reaped by init shortly after)
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = !running(grandchild);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "pid " << grandchild << " survived the timeout";
  if (!gone) ::kill(grandchild, SIGKILL);
}

TEST(SuiteRunner, ChildArgvIsTheRunCommandWithoutAShell) {
  ScenarioJob job{"k.xml", "dir/k.xml", "k", "out/k.json", "out/k.csv", ""};
  EXPECT_EQ(childArgv(job),
            (std::vector<std::string>{"rh1bench", "run", "--quiet", "--report", "out/k.json",
                                      "--telemetry", "out/k.csv", "dir/k.xml"}));
  // children that fill the cores plan on one thread each
  EXPECT_EQ(childArgv(job, 1),
            (std::vector<std::string>{"rh1bench", "run", "--quiet", "--report", "out/k.json",
                                      "--plan-threads", "1", "--telemetry", "out/k.csv",
                                      "dir/k.xml"}));
  // a walk expected to fail is not searched for its nearest fit
  job.no_nearest_fit = true;
  EXPECT_EQ(childArgv(job),
            (std::vector<std::string>{"rh1bench", "run", "--quiet", "--report", "out/k.json",
                                      "--telemetry", "out/k.csv", "--no-nearest-fit",
                                      "dir/k.xml"}));
}

// The real bench on two walks its plan check refuses (0.6 m steps): the one written
// expect="fail" is not searched for its nearest fit, the one expected to pass is.
TEST(SuiteRunner, OnlyAWalkExpectedToFailSkipsTheNearestFitsSearch) {
  TempDir temp("rh1-nearest-fit-");
  const fs::path dir = temp.path();
  auto refused = [](const std::string& name, const std::string& expect) {
    return "<scenario name=\"" + name + "\" duration=\"6\" version=\"1\" expect=\"" + expect +
           "\"><gait step_time=\"0.8\" double_support=\"0.2\"/><walk><step lx=\"0.3\" "
           "ly=\"0.18\"/><step lx=\"0.6\" ly=\"0.18\" repeat=\"2\"/><step lx=\"0\" "
           "ly=\"0.18\"/></walk></scenario>";
  };
  writeFile(dir / "suite" / "expected.xml", refused("expected", "fail"));
  writeFile(dir / "suite" / "unexpected.xml", refused("unexpected", "pass"));
  SuiteArgs a;
  a.dir = (dir / "suite").string();
  a.jobs = 2;
  a.out_dir = (dir / "out").string();
  a.executable = RH1BENCH;
  EXPECT_EQ(suiteCommand(a), 1);  // the walk expected to pass failed
  auto detail = [&](const std::string& name) {
    std::ifstream in(dir / "out" / (name + ".json"));
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    if (report.is_discarded() || report["failures"].empty()) return std::string("no report");
    return report["failures"][0]["detail"].get<std::string>();
  };
  EXPECT_THAT(detail("expected"), HasSubstr("the nearest change that fits was not searched"));
  EXPECT_THAT(detail("unexpected"), HasSubstr("nearest change that fits: "));
}

TEST(SuiteRunner, ChildrenPlanOnOneThreadWhereTwoEachWouldOutnumberTheCpus) {
  EXPECT_EQ(childPlanThreads(2, 74, 2), 1);  // the suite's -j 2 on two cores
  EXPECT_EQ(childPlanThreads(1, 74, 2), 0);  // one child: its own default (two threads)
  EXPECT_EQ(childPlanThreads(1, 74, 1), 1);  // a Slurm task of one CPU
  EXPECT_EQ(childPlanThreads(3, 74, 4), 1);  // six threads on four CPUs
  EXPECT_EQ(childPlanThreads(8, 2, 4), 0);   // only two jobs: four threads on four CPUs
}

TEST(SuiteRunner, MissingReportIsAnErrorWithTheChildsStderr) {
  ExitStatus status;
  status.exited = true;
  status.code = 3;
  ScenarioJob job{"w.xml", "w.xml", "w", "/nonexistent/w.json", "", ""};
  const ScenarioResult r = classifyResult(
      job, status, 0.1, "rh1bench: w.xml: internal error: walking controller not built yet", 300);
  EXPECT_EQ(r.outcome, Outcome::kError);
  EXPECT_THAT(r.error, HasSubstr("exit 3"));
  EXPECT_THAT(r.error, HasSubstr("walking controller not built yet"));
  status.code = 2;
  EXPECT_EQ(classifyResult(job, status, 0.1, "", 300).outcome, Outcome::kBadInput);
}

}  // namespace
}  // namespace rh1
