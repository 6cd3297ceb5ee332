#!/usr/bin/python3
"""Writes a large `fit` input (docs/cli.md "fit"): N points (default 10^6), seeded, so every run writes the
same file. Used to measure `render --comb --knots` and the editor's offscreen frame of a 10^6-point fit
(docs/performance.md, "Large inputs").

  /usr/bin/python3 tests/scripts/make_big_fit_input.py OUT.json [N] [spiral|sine]

spiral (the default): 40 turns, the radius growing from 1 to 41, with noise of 0.01 % of the radius on every
point (about a third of the spacing of the points), centripetal parameterization. A 1600 x 1000 picture then
holds about 15 segments per pixel of arc length, and the comb, whose curvature follows the noise, is dense
everywhere.
sine: y = sin(x) over 200 periods with noise of 0.1 % of the amplitude, chordal.
"""
import math
import random
import sys


def main() -> int:
    if not 2 <= len(sys.argv) <= 4 or sys.argv[1].startswith("-"):  # -h, --help, or an option it does not have
        print("usage: make_big_fit_input.py OUT.json [N] [spiral|sine]", file=sys.stderr)
        return 0 if sys.argv[1:] in (["-h"], ["--help"]) else 2
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) >= 3 else 10**6
    shape = sys.argv[3] if len(sys.argv) >= 4 else "spiral"
    if shape not in ("spiral", "sine") or n < 4:
        print("make_big_fit_input.py: N >= 4 points of a spiral or a sine", file=sys.stderr)
        return 2
    rng = random.Random(20240610)
    with open(out, "w") as f:
        f.write('{"points": [')
        for i in range(n):
            s = i / (n - 1)
            if shape == "spiral":
                angle = 2.0 * math.pi * 40.0 * s
                radius = (1.0 + 40.0 * s) * (1.0 + 1e-4 * rng.uniform(-1.0, 1.0))
                x, y = radius * math.cos(angle), radius * math.sin(angle)
            else:
                x = 2.0 * math.pi * 200.0 * s
                y = math.sin(x) + 1e-3 * rng.uniform(-1.0, 1.0)
            f.write("%s[%.9g,%.9g]" % ("," if i else "", x, y))
        parameterization = "centripetal" if shape == "spiral" else "chordal"
        f.write('], "parameterization": "%s"}\n' % parameterization)
    return 0


if __name__ == "__main__":
    sys.exit(main())
