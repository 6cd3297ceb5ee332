// The headless verbs of the one executable (FORMAT.md): `check` (later `fit`, `render`, `bench`). They read
// files or stdin and write stdout / stderr; they never touch GLFW or the display.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace continuum::cli {

/// True when `arg` names a headless verb handled by runVerb.
bool isVerb(std::string_view arg);

/// Run the verb args[0] with its arguments args[1...]. Returns the process exit code: 0 success, 2 usage or
/// input error (one line on err beginning with the verb, nothing on out), 1 environment or internal failure.
int runVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

/// The top-level usage text (`continuum --help`).
std::string topLevelUsage();

}  // namespace continuum::cli
