#version 330 core
// Strokes (curves, polylines, comb teeth, ticks, grid lines) as triangles in framebuffer pixels (y down).
// The tessellator (render/flatten.cpp) gives every vertex its distances to the stroke's centre line, so the
// fragment shader can measure coverage analytically. Attributes match render::StrokeVertex.

layout(location = 0) in vec2 aPosition;  // Framebuffer pixels, y down.
layout(location = 1) in vec2 aDistance;  // Pixels: (along, across) the piece, see stroke.frag.glsl.
layout(location = 2) in vec2 aShape;     // Pixels: (length of a capped segment or 0, half width).
layout(location = 3) in vec4 aColour;    // Straight alpha.

uniform vec2 uFramebufferSize;  // Pixels.

out vec2 vDistance;
flat out vec2 vShape;
flat out vec4 vColour;

void main() {
  vDistance = aDistance;
  vShape = aShape;
  vColour = aColour;
  vec2 ndc = vec2(aPosition.x / uFramebufferSize.x * 2.0 - 1.0, 1.0 - aPosition.y / uFramebufferSize.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
