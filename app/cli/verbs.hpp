// Internal: the verbs behind cli::runVerb and what they share. Each returns the exit code of FORMAT.md.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace continuum::cli {

/// The whole input: FILE, or stdin when path is empty or "-".
core::Result<std::string> readInput(const std::string& path, std::istream& in);

int runBench(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

int runFit(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

int runCheck(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace continuum::cli
