#include "skip_or_fail.hpp"

#include <cstdlib>
#include <iostream>
#include <string>

namespace continuum::test {

bool strictCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

int skipOrFail(std::string_view who, std::string_view reason) {
  if (strictCi()) {
    std::cerr << "FAILED: " << who << ": " << reason << " (CI=true: a test that cannot run fails)\n";
    return 1;
  }
  std::cerr << "SKIPPED: " << who << ": " << reason << " (set CI=true to make this a failure)\n";
  return kSkipExitCode;
}

}  // namespace continuum::test
