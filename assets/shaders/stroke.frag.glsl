#version 330 core
// Analytic anti-aliasing: the distance d from the pixel centre to the centre line is
//   d = length(vec2(max(-along, along - length, 0), across))
// (across: signed distance from the piece's line; along: position along a capped segment of that length,
// or past a cap when length = 0), and the coverage of a stroke of half width h is the box-filtered ramp
// clamp(h + 0.5 - d, 0, 1). Strokes thinner than 1 px are drawn 1 px wide at proportionally lower alpha.
// Output is premultiplied (blend ONE, ONE_MINUS_SRC_ALPHA).

in vec2 vDistance;
flat in vec2 vShape;
flat in vec4 vColour;

out vec4 fragColour;

void main() {
  float along = max(max(-vDistance.x, vDistance.x - vShape.x), 0.0);
  float d = length(vec2(along, vDistance.y));
  float halfWidth = max(vShape.y, 0.5);
  float coverage = clamp(halfWidth + 0.5 - d, 0.0, 1.0) * min(2.0 * vShape.y, 1.0);
  if (coverage <= 0.0) discard;
  float alpha = vColour.a * coverage;
  fragColour = vec4(vColour.rgb * alpha, alpha);
}
