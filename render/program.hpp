// GL programs from GLSL sources: compiled and linked on the current context (glad loaded). Includes no GL
// header.
#pragma once

#include "core/result.hpp"

namespace continuum::render {

struct ProgramSource {
  const char* name = "";  ///< For messages.
  const char* vertex = "";
  const char* fragment = "";
};

/// Compiles and links `source`; the program's GL name. Fails with the compiler's or linker's log.
core::Result<unsigned int> linkProgram(const ProgramSource& source);

}  // namespace continuum::render
