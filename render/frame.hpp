// Per-frame GL state the app needs without issuing GL calls itself. Includes no GL header.
#pragma once

#include "render/context.hpp"
#include "render/image.hpp"

namespace continuum::render {

/// Binds the default framebuffer, sets the viewport to `framebuffer` pixels and clears it to `colour`.
void beginFrame(Size framebuffer, Rgb colour);

}  // namespace continuum::render
