// Loading glad's process-global GL function pointers from a context's own getProcAddress.
// Internal to render/: includes no GL header.
#pragma once

#include "core/result.hpp"
#include "render/context.hpp"

namespace continuum::render {

using GlProcLoader = GlProc (*)(const char* name);

/// Loads the GL 3.3 core entry points of the current context. Fails unless the context offers GL >= 3.3.
core::Status loadGl(GlProcLoader loader);

/// glFinish() on the current context (for files that cannot include glad because they include a system GL
/// header, such as OSMesa's).
void finishGl();

/// "4.5 (Core Profile) Mesa 22.3.6" etc. of the current context; empty before loadGl succeeded.
std::string glVersionString();

}  // namespace continuum::render
