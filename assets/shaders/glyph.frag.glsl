#version 330 core
// A glyph from the signed distance sd (pixels, negative inside) of its shape: fill inside, a 1 px (times the
// pixel ratio) outline band along the edge, coverage ramp over the last pixel; a selected glyph gets a solid
// ring, a hovered one a soft ring further out. Output is premultiplied (blend ONE, ONE_MINUS_SRC_ALPHA).

in vec2 vLocal;
flat in float vRadius;
flat in vec4 vFill;
flat in vec4 vOutline;
flat in uint vFlags;

uniform float uPixelRatio;
uniform vec4 uSelection;  // Straight alpha.
uniform vec4 uHover;      // Straight alpha.

out vec4 fragColour;

const uint kSquare = 0u;
const uint kDiamond = 1u;
const uint kCircle = 2u;
const uint kTriangle = 3u;
const uint kRing = 4u;

// Signed distance to the shape, pixels. Polygons use the largest distance to their edge lines: exact inside
// and along the edges, and it keeps corners sharp in the halos.
float shapeDistance(uint shape, vec2 p, float r) {
  vec2 a = abs(p);
  if (shape == kSquare) return max(a.x, a.y) - 0.82 * r;
  if (shape == kDiamond) return (a.x + a.y - 1.2 * r) * 0.70710678;
  if (shape == kTriangle) {
    float R = 1.3 * r;  // Circumradius; the centroid sits on the knot, one vertex up.
    return max(-p.y - 0.5 * R, dot(vec2(0.8660254, 0.5), vec2(a.x, p.y)) - 0.5 * R);
  }
  return length(p) - r;  // Circle, ring (outer edge) and handle dot.
}

// Premultiplied colour of a band lo <= sd <= hi, anti-aliased.
vec4 band(float sd, float lo, float hi, vec4 colour) {
  float c = clamp(0.5 - max(lo - sd, sd - hi), 0.0, 1.0) * colour.a;
  return vec4(colour.rgb * c, c);
}

vec4 over(vec4 top, vec4 bottom) {
  return top + bottom * (1.0 - top.a);
}

void main() {
  uint shape = vFlags & 255u;
  bool selected = (vFlags & 256u) != 0u;
  bool hovered = (vFlags & 512u) != 0u;
  float px = uPixelRatio;
  float outlineWidth = px;
  float sd = shapeDistance(shape, vLocal, vRadius);

  vec4 body = mix(vFill, vOutline, clamp(sd + outlineWidth + 0.5, 0.0, 1.0));
  if (shape == kRing) {
    float hole = length(vLocal) - 0.45 * vRadius;  // Negative inside the hole.
    body = mix(body, vOutline, clamp(outlineWidth + 0.5 - hole, 0.0, 1.0));
    body = mix(body, vec4(1.0), clamp(0.5 - hole, 0.0, 1.0));
  }
  float coverage = clamp(0.5 - sd, 0.0, 1.0) * body.a;
  vec4 colour = vec4(body.rgb * coverage, coverage);

  vec4 halo = vec4(0.0);
  if (hovered) halo = selected ? band(sd, 3.5 * px, 7.0 * px, uHover) : band(sd, 0.0, 4.0 * px, uHover);
  if (selected) halo = over(band(sd, 1.0 * px, 3.5 * px, uSelection), halo);
  colour = over(colour, halo);
  if (colour.a <= 0.0) discard;
  fragColour = colour;
}
