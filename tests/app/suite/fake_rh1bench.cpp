// Test-only stand-in for rh1bench that the suite tests give the runner instead of the real
// binary (SuiteArgs::executable), so faults can be injected without any hook in the product.
// It looks at the scenario file's name (the last argument):
//   crash_*    dies of SIGSEGV before writing a report;
//   hang_*     starts a grandchild (its pid written to FILE.pid), then sleeps forever;
//   garbage_*  writes a report that is not JSON and exits 0;
// anything else is handed to the real rh1bench (exec, same arguments).
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const std::string file = argv[argc - 1];
  const std::string base = file.substr(file.find_last_of('/') + 1);
  std::string report;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--report") report = argv[i + 1];

  if (base.rfind("crash_", 0) == 0) {
    std::fprintf(stderr, "fake_rh1bench: about to crash on %s\n", file.c_str());
    std::fflush(stderr);
    ::raise(SIGSEGV);
  }
  if (base.rfind("hang_", 0) == 0) {
    const pid_t grandchild = ::fork();
    if (grandchild == 0) {
      for (;;) ::pause();
    }
    std::ofstream(file + ".pid") << grandchild << '\n';
    for (;;) ::pause();
  }
  if (base.rfind("garbage_", 0) == 0) {
    std::ofstream(report) << "{ this is not JSON";
    return 0;
  }
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  ::execv(RH1BENCH, args.data());
  std::perror("fake_rh1bench: exec " RH1BENCH);
  return 127;
}
