#include "app/suite/command_guard.hpp"

#include <exception>
#include <iostream>

#include "app/core/errors.hpp"
#include "app/core/exit_codes.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {

int guardCommand(const std::string& unwritten, const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& e) {
    std::cerr << "rh1bench: " << e.what() << std::endl;
    return exit_code::kBadInput;
  } catch (const Interrupted& i) {
    std::cerr << "rh1bench: interrupted (signal " << i.signal << "); " << unwritten << std::endl;
    return 128 + i.signal;
  } catch (const std::exception& e) {
    std::cerr << "rh1bench: internal error: " << e.what() << std::endl;
    return exit_code::kInternal;
  }
}

}  // namespace rh1
