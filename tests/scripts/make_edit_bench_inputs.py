#!/usr/bin/python3
"""Writes the inputs of `continuum bench edit` (docs/performance.md, "Editing") and prints the commands that
measure them:

- edit-spiral-10000.json: a spiral of 10^4 points, point i at radius 1 + i/10^4 and angle i/100 (16 turns),
  measured with all of it visible (its own view);
- edit-sine-N.json for N = 10^4 and 10^6 (or the N given): make_big_fit_input.py's seeded sine (200 periods,
  noise of 0.1 % of the amplitude), measured with all of it visible and zoomed so that about 50 segments
  around the dragged knot n/2 are visible.

  /usr/bin/python3 tests/scripts/make_edit_bench_inputs.py OUTDIR [N ...]

The zoomed view is the box of knots n/2 - 25 ... n/2 + 25 (the points of a fit input are the knots of its
interpolate curve), which bench edit fits to its 1200 x 800 canvas (enlarged about its centre along one axis);
the script prints how many knots then lie in the view.
"""
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CANVAS = (1200.0, 800.0)
VISIBLE = 50


def fitted(box):
    """The world box bench edit shows for `box` on its canvas (render::View::fitting)."""
    (x0, y0), (x1, y1) = box
    w, h = x1 - x0, y1 - y0
    scale = min(CANVAS[0] / w, CANVAS[1] / h)
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    hw, hh = 0.5 * CANVAS[0] / scale, 0.5 * CANVAS[1] / scale
    return (cx - hw, cy - hh), (cx + hw, cy + hh)


def write_spiral(path, n):
    points = []
    for i in range(n):
        r, a = 1 + i / n, 0.01 * i
        points.append([r * math.cos(a), r * math.sin(a)])
    with open(path, "w") as f:
        json.dump({"points": points}, f)


def main() -> int:
    usage = "usage: make_edit_bench_inputs.py OUTDIR [N ...]"
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):  # -h, --help, or an option it does not have
        print(usage, file=sys.stderr)
        return 0 if sys.argv[1:2] in (["-h"], ["--help"]) else 2
    out = sys.argv[1]
    try:
        sizes = [int(a) for a in sys.argv[2:]] or [10**4, 10**6]
    except ValueError:
        print(usage + " (N: a whole number of points)", file=sys.stderr)
        return 2
    os.makedirs(out, exist_ok=True)
    spiral = os.path.join(out, "edit-spiral-10000.json")
    write_spiral(spiral, 10**4)
    print("# spiral of 10000 points, all visible")
    print("continuum bench edit %s --comb" % spiral)
    for n in sizes:
        path = os.path.join(out, "edit-sine-%d.json" % n)
        subprocess.run([sys.executable, os.path.join(HERE, "make_big_fit_input.py"), path, str(n), "sine"], check=True)
        with open(path) as f:
            points = json.load(f)["points"]
        j = n // 2
        near = points[max(0, j - VISIBLE // 2) : j + VISIBLE // 2 + 1]
        box = ((min(p[0] for p in near), min(p[1] for p in near)), (max(p[0] for p in near), max(p[1] for p in near)))
        (x0, y0), (x1, y1) = fitted(box)
        inside = sum(1 for p in points if x0 <= p[0] <= x1 and y0 <= p[1] <= y1)
        view = "%.12g,%.12g,%.12g,%.12g" % (box[0][0], box[0][1], box[1][0], box[1][1])
        print("# sine of %d points: all visible, then zoomed (%d knots in the view)" % (n, inside))
        print("continuum bench edit %s --comb" % path)
        print("continuum bench edit %s --comb --view %s" % (path, view))
    return 0


if __name__ == "__main__":
    sys.exit(main())
