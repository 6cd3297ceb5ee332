#version 330 core
// Knot and handle glyphs: one instance per glyph, a screen-aligned quad around its centre drawn as a
// 4-vertex triangle strip; glyph.frag.glsl shades the shape from a signed distance. Attributes match the
// instance layout in render/renderer.cpp.

layout(location = 0) in vec2 aCentre;   // Framebuffer pixels, y down.
layout(location = 1) in float aRadius;  // Pixels: half the glyph's size.
layout(location = 2) in vec4 aFill;     // Straight alpha.
layout(location = 3) in vec4 aOutline;  // Straight alpha.
layout(location = 4) in uint aFlags;    // Bits 0-7: shape (render::GlyphShape); bit 8 selected; bit 9 hovered.

uniform vec2 uFramebufferSize;  // Pixels.
uniform float uPixelRatio;      // Framebuffer pixels per screen coordinate.

out vec2 vLocal;  // Pixels from the centre, y up.
flat out float vRadius;
flat out vec4 vFill;
flat out vec4 vOutline;
flat out uint vFlags;

const vec2 kCorners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));

void main() {
  // How far the shape reaches from its centre along x or y (glyph.frag.glsl's shapes): the square 0.82 r, the
  // diamond 1.2 r, the triangle 1.3 r (its circumradius), the circle, ring and handle dot r; the outer halo of a
  // selected or hovered glyph 7 px beyond its edges, which at a polygon's sharp corner is up to 14 px beyond the
  // corner (the triangle's apex: 7 px from both edges that meet at 60°); 1 px of fringe. Other glyphs get no halo margin, and each quad
  // is as small as its shape: most of a dense canvas's glyphs are neither, and a looser quad would be several
  // times the area the shape covers (fragments llvmpipe shades).
  uint shape = aFlags & 255u;
  float reach = shape == 0u ? 0.82 : (shape == 1u ? 1.2 : (shape == 3u ? 1.3 : 1.0));
  float halo = (aFlags & 768u) != 0u ? 14.0 * uPixelRatio : 0.0;
  float extent = reach * aRadius + halo + 1.0;
  vec2 corner = kCorners[gl_VertexID];
  vec2 position = aCentre + corner * extent;
  vLocal = vec2(corner.x, -corner.y) * extent;
  vRadius = aRadius;
  vFill = aFill;
  vOutline = aOutline;
  vFlags = aFlags;
  vec2 ndc = vec2(position.x / uFramebufferSize.x * 2.0 - 1.0, 1.0 - position.y / uFramebufferSize.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
