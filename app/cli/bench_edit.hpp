// `continuum bench edit` (FORMAT.md): the time of one pointer move of a drag in the editor. Built into
// continuum_editor, since it runs the editor's controller and scene.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace continuum::app {

/// args are the verb's arguments after "bench edit". Exit codes: 0, 2 usage or input, 1 internal failure.
int runBenchEdit(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace continuum::app
