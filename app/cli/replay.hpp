// `continuum replay DOC EVENTS -o OUT.continuum.json [--shots DIR]` (FORMAT.md): a scripted gesture run through
// the editor and its controller offscreen (OSMesa), one UI frame per event, then the document written. Built
// into continuum_editor, like `render`.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace continuum::app {

/// args are the verb's arguments (after "replay"). Exit codes: 0, 2 usage or input, 1 environment.
int runReplayVerb(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace continuum::app
