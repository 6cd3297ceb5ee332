#!/usr/bin/python3
"""The render speed figures of issue 9 in one run: `continuum render` against rsvg-convert.

The picture set (PICTURES, 100 by default, all 1600 x 1000, curves only):
  - every bundled example, assets/examples/*.json (documents; their `handles` curves as stored);
  - the rest: splines that `continuum fit` makes of generated point sets (open waves, closed roses, open
    spirals, closed Lissajous figures, in turn; parameters jittered, seeded, so every run draws the same
    pictures), of 10^2 to 10^4 segments spread evenly on a log scale.
Each picture is written twice: the input `render` reads (the example itself, or fit's spline JSON), and an
SVG for rsvg-convert with the same Bezier points as one <path> per curve (M, then C per segment, Z when
closed), in pixel coordinates of a 1600 x 1000 viewBox that maps exactly as the `--view` given to render
(pixel column c covers world x in [x0 + c (x1-x0)/W, ...], y up; the view is the control points' bounds
plus render's 5 % margin, widened to 16:10 about its centre), stroked as render draws by default (#1a1a1a,
2 px, no fill) over a white <rect>. With the comb, the SVG adds the curvature comb as `render --comb` draws
it, in the Renderer's order and colours: every curve's teeth (17 per segment: density 16; auto scale per
curve, the longest tooth 15 % of its control-bounds diagonal) as one path at opacity 0.75, the per-segment
tip envelopes as one path, the curves, then a tick across every joint. (One SVG path at opacity 0.75
composites as a whole, so rsvg's teeth look lighter where ours overlap; the shapes are the same.)

Timed, whole processes, after one untimed warm-up of each:
  1. Throughput: ONE `continuum render --jobs LIST --size 1600x1000` over all pictures (LIST: one line per
     picture, `INPUT<TAB>OUT.png<TAB>--view=...`), against `rsvg-convert -w 1600 -h 1000 IN.svg -o OUT.png`
     run once per picture, one after the other (how it is used). ROUNDS interleaved rounds, the order
     alternating; pictures per second of each and the ratio. Goal: ours >= 5x rsvg's pictures per second.
  2. The same with combs (`--comb`; the comb SVGs) for COMB_ROUNDS rounds. rsvg takes seconds per comb
     picture, so its side draws a subset, one in COMB_EVERY pictures in order of size (the spread of sizes
     kept); ours draws the same subset in a process of its own (the like-for-like ratio) and all pictures
     in another (for information). No goal.
  3. One picture: one `render` process of the largest spline (10^4 segments) against one rsvg-convert,
     SINGLE_ROUNDS interleaved pairs. No goal.
  4. With --render-bench PATH: render_bench (an offscreen 1600 x 1000 frame of a 10^4-segment spline with
     its comb, the Renderer against ImGui's draw list) RB_RUNS times. Goal: ImGui / Renderer >= 3.
Then it compares every pair of pictures drawn (ink pixels, any channel < 200, of each within 1 px of the
other's) and prints markdown tables: medians, min-max, ratios, the load average around each phase, the
command line.

A report, not a test: exits 0 whatever the numbers (1 if a program fails) unless --check is given, which
makes a missed goal exit 1; 77 if rsvg-convert, numpy or PIL (Debian: librsvg2-bin, python3-numpy,
python3-pil) is missing.

Usage: bench_render_vs_rsvg.py [CONTINUUM_EXE] [--pictures N] [--rounds R] [--comb-rounds R]
           [--comb-every K] [--single-rounds R] [--render-bench PATH] [--frames F] [--rb-runs N]
           [--rsvg EXE] [--check] [--keep DIR]
CONTINUUM_EXE defaults to build/continuum. Run it from a Release build on an otherwise idle machine.
"""
import argparse
import glob
import json
import math
import os
import platform
import random
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

WIDTH, HEIGHT = 1600, 1000
MIN_SEGMENTS, MAX_SEGMENTS = 100, 10000
VIEW_MARGIN_DIVISOR = 20  # core::withViewMargin: a twentieth of the larger side on every side.
DENSITY = 16  # Teeth intervals per segment (the document default).
COMB_FRACTION = 0.15  # render's auto comb scale: longest tooth 15 % of the control-bounds diagonal.
COINCIDENT_RELATIVE = 1e-12  # core::kCoincidentRelative: speeds below this share of a segment's extent are 0.
RETRACTED_END_INSET = 1e-3  # core's definedParameter: where a comb samples a retracted end instead.
GOAL_THROUGHPUT = 5.0  # Our pictures per second / rsvg-convert's, at least.
GOAL_IMGUI = 3.0  # ImGui draw list / Renderer frame time, at least.

# Colours and widths of app/scene_builder.cpp (render without --editor-style).
CURVE_STYLE = 'stroke="#1a1a1a" stroke-width="2"'
TEETH_STYLE = 'stroke="#c84646" stroke-opacity="0.75" stroke-width="1"'
ENVELOPE_STYLE = 'stroke="#be2828" stroke-width="1.5"'
TICK_STYLE = 'stroke="#781414" stroke-width="1.5"'

np = None  # numpy, imported in main() (exit 77 without it).


# ---- the pictures ------------------------------------------------------------------------------------------

class Curve:
    """One curve as render draws it: flat Bezier points b_0 ... b_3n (world), closed or not."""

    def __init__(self, bezier, closed):
        self.bezier = bezier
        self.closed = closed

    @property
    def segments(self):
        return (len(self.bezier) - 1) // 3


class Picture:
    def __init__(self, name, source, curves):
        self.name = name
        self.source = source  # What it is, for the report.
        self.curves = curves
        self.input = None  # The file render reads.
        self.view = None  # (x0, y0, x1, y1), 16:10.

    @property
    def segments(self):
        return sum(c.segments for c in self.curves)


def document_curves(path):
    """The curves of a document as core::toSpline makes them of its knots (p, out, next in, next p)."""
    with open(path) as f:
        doc = json.load(f)
    curves = []
    for c in doc["curves"]:
        knots = c["knots"]
        if any("in" not in k or "out" not in k for k in knots):
            sys.exit(f"bench_render_vs_rsvg: {path}: curve {c['id']} lacks stored handles")
        pairs = list(zip(knots, knots[1:])) + ([(knots[-1], knots[0])] if c.get("closed") else [])
        b = [tuple(knots[0]["p"])]
        for a, z in pairs:
            b += [tuple(a["out"]), tuple(z["in"]), tuple(z["p"])]
        curves.append(Curve(b, bool(c.get("closed"))))
    return curves


def point_set(index, segments):
    """Points (and closedness) of generated shape `index` for a fit of `segments` segments."""
    rng = random.Random(9000 + index)
    shape = index % 4
    closed = shape in (1, 3)
    n = segments if closed else segments + 1  # Closed: one segment per point; open: one fewer.
    span = n if closed else n - 1
    # Parameters in [0, 1] (closed: [0, 1)), evenly spaced and jittered by at most a quarter step.
    ts = [min(max((i + rng.uniform(-0.25, 0.25)) / span, 0.0), 1.0) if 0 < i < span else i / span
          for i in range(n)]
    if shape == 0:  # Open wave: y = sum of three sines of x.
        terms = [(rng.uniform(0.5, 2.5), rng.uniform(0.3, 2.5), rng.uniform(0, 2 * math.pi)) for _ in range(3)]
        pts = [(16 * t - 8, sum(a * math.sin(w * (16 * t - 8) + ph) for a, w, ph in terms)) for t in ts]
    elif shape == 1:  # Closed rose: r(theta) with two harmonics.
        k, j = rng.randint(3, 7), rng.randint(8, 13)
        ph, ps = rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi)
        pts = []
        for t in ts:
            th = 2 * math.pi * t
            r = 1 + 0.35 * math.sin(k * th + ph) + 0.12 * math.sin(j * th + ps)
            pts.append((1.6 * r * math.cos(th), r * math.sin(th)))
    elif shape == 2:  # Open spiral of 2 to 5 turns.
        turns = rng.uniform(2, 5)
        pts = []
        for t in ts:
            th = 2 * math.pi * turns * t
            r = 0.15 + t
            pts.append((r * math.cos(th), r * math.sin(th)))
    else:  # Closed Lissajous figure a:b.
        a, b = rng.choice([(3, 2), (5, 4), (3, 4), (5, 2), (7, 6)])
        d = rng.uniform(0.2, 1.2)
        pts = [(1.6 * math.sin(2 * math.pi * a * t + d), math.sin(2 * math.pi * b * t)) for t in ts]
    return pts, closed


def fitted_picture(exe, index, segments, work):
    """A picture of the spline `continuum fit` makes of point set `index`."""
    pts, closed = point_set(index, segments)
    name = f"fit{index:03d}"
    src = os.path.join(work, name + ".points.json")
    with open(src, "w") as f:
        json.dump({"points": [list(p) for p in pts], "closed": closed}, f)
    r = subprocess.run([exe, "fit", src], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"bench_render_vs_rsvg: `continuum fit {src}` failed (exit {r.returncode}): {r.stderr.strip()}")
    spline = json.loads(r.stdout)
    b = [tuple(q) for q in spline["control_points"]]
    shape = ("wave", "rose", "spiral", "Lissajous")[index % 4]
    pic = Picture(name, f"fit of a {'closed' if closed else 'open'} {shape}", [Curve(b, closed)])
    pic.input = os.path.join(work, name + ".json")
    with open(pic.input, "w") as f:
        f.write(r.stdout)
    return pic


def framing_view(curves):
    """Control points' bounds plus core::withViewMargin's margin, widened to WIDTH:HEIGHT about the centre."""
    xs = [q[0] for c in curves for q in c.bezier]
    ys = [q[1] for c in curves for q in c.bezier]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    size = max(x1 - x0, y1 - y0)
    m = size / VIEW_MARGIN_DIVISOR if size > 0 else 1.0
    x0, x1, y0, y1 = x0 - m, x1 + m, y0 - m, y1 + m
    cx, cy, w, h = (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0
    if w * HEIGHT < h * WIDTH:
        w = h * WIDTH / HEIGHT
    else:
        h = w * HEIGHT / WIDTH
    return (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)


def make_pictures(exe, count, work):
    examples = sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                             "assets", "examples", "*.json")))
    pictures = []
    for path in examples[:count]:
        pic = Picture(os.path.basename(path).split(".")[0], "bundled example", document_curves(path))
        pic.input = os.path.abspath(path)
        pictures.append(pic)
    fits = count - len(pictures)
    for i in range(fits):
        segments = round(MIN_SEGMENTS * (MAX_SEGMENTS / MIN_SEGMENTS) ** (i / max(fits - 1, 1)))
        pictures.append(fitted_picture(exe, i, segments, work))
    for pic in pictures:
        pic.view = framing_view(pic.curves)
    return pictures


# ---- the comb (core::curvatureComb with core::autoCombScale, vectorised) -----------------------------------

def comb(curve, density=DENSITY):
    """Bases and tips (arrays of shape (segments, density + 1, 2)) of the curve's comb at the auto scale."""
    b = np.asarray(curve.bezier, dtype=float)
    n = curve.segments
    idx = 3 * np.arange(n)[:, None] + np.arange(4)[None, :]
    p = b[idx]  # (n, 4, 2)
    v = 3.0 * (p[:, 1:] - p[:, :-1])  # Hodograph, (n, 3, 2).
    a = 2.0 * (v[:, 1:] - v[:, :-1])  # (n, 2, 2).
    floor = COINCIDENT_RELATIVE * np.linalg.norm(p.max(axis=1) - p.min(axis=1), axis=1)  # Per segment.

    def jet(u):  # u: (n, k) -> point, velocity, acceleration, each (n, k, 2).
        w = 1.0 - u
        x = sum(c[..., None] * p[:, None, i] for i, c in enumerate((w ** 3, 3 * w * w * u, 3 * w * u * u, u ** 3)))
        dx = sum(c[..., None] * v[:, None, i] for i, c in enumerate((w * w, 2 * w * u, u * u)))
        ddx = w[..., None] * a[:, None, 0] + u[..., None] * a[:, None, 1]
        return x, dx, ddx

    u = np.broadcast_to(np.arange(density + 1) / density, (n, density + 1)).copy()
    _, dx, _ = jet(u)
    speed = np.linalg.norm(dx, axis=2)
    undefined = (speed <= floor[:, None]) | (speed == 0.0)  # definedParameter: move to the inset.
    u[undefined] = np.where(u[undefined] < 0.5, RETRACTED_END_INSET, 1.0 - RETRACTED_END_INSET)
    x, dx, ddx = jet(u)
    vv = (dx * dx).sum(axis=2)
    ok = (np.sqrt(vv) > floor[:, None]) & (vv > 0.0)
    safe = np.where(ok, vv, 1.0)
    k = (ddx - ((ddx * dx).sum(axis=2) / safe)[..., None] * dx) / safe[..., None]
    k[~ok] = 0.0
    extent = float(np.linalg.norm(b.max(axis=0) - b.min(axis=0)))
    max_kappa = float(np.linalg.norm(k, axis=2).max())
    scale = COMB_FRACTION * extent / max_kappa if max_kappa > 0 else COMB_FRACTION * extent * extent
    return x, x - scale * k


# ---- SVG ---------------------------------------------------------------------------------------------------

def to_pixels(view, q):
    """World points (..., 2) -> SVG pixel coordinates of the view's mapping (y down)."""
    q = np.asarray(q, dtype=float)
    s = WIDTH / (view[2] - view[0])
    return np.stack([(q[..., 0] - view[0]) * s, (view[3] - q[..., 1]) * s], axis=-1)


def coords(pts):
    """Pixel points (k, 2) -> "x y x y ..." to 0.01 px (short numbers keep comb SVGs under libxml2's 10 MB
    limit, beyond which rsvg-convert refuses them)."""
    return " ".join(f"{x:.2f} {y:.2f}" for x, y in pts.tolist())


def write_svg(path, pic, with_comb):
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
           f'viewBox="0 0 {WIDTH} {HEIGHT}">\n',
           f'<rect x="0" y="0" width="{WIDTH}" height="{HEIGHT}" fill="#ffffff"/>\n']
    curve_paths = []
    for c in pic.curves:
        q = to_pixels(pic.view, c.bezier)
        d = [f"M{coords(q[:1])}"] + [f"C{coords(q[i:i + 3])}" for i in range(1, len(q), 3)]
        curve_paths.append(f'<path fill="none" {CURVE_STYLE} d="{"".join(d)}{"Z" if c.closed else ""}"/>\n')
    if with_comb:
        teeth, envelopes, ticks = [], [], []
        for c in pic.curves:
            base, tip = comb(c)
            base, tip = to_pixels(pic.view, base), to_pixels(pic.view, tip)
            teeth += [f"M{x0:.2f} {y0:.2f}L{x1:.2f} {y1:.2f}"
                      for (x0, y0), (x1, y1) in zip(base.reshape(-1, 2).tolist(), tip.reshape(-1, 2).tolist())]
            envelopes += ["M" + "L".join(f"{x:.2f} {y:.2f}" for x, y in seg.tolist()) for seg in tip]
            joints = range(0 if c.closed else 1, len(tip))  # Segment s starts at a joint; 0 only when closed.
            ticks += [f"M{tip[s - 1, -1, 0]:.2f} {tip[s - 1, -1, 1]:.2f}L{tip[s, 0, 0]:.2f} {tip[s, 0, 1]:.2f}"
                      for s in joints]
        out.append(f'<path fill="none" {TEETH_STYLE} d="{"".join(teeth)}"/>\n')
        out.append(f'<path fill="none" {ENVELOPE_STYLE} d="{"".join(envelopes)}"/>\n')
        out += curve_paths
        if ticks:
            out.append(f'<path fill="none" {TICK_STYLE} d="{"".join(ticks)}"/>\n')
    else:
        out += curve_paths
    out.append("</svg>\n")
    with open(path, "w") as f:
        f.write("".join(out))


# ---- timing ------------------------------------------------------------------------------------------------

def run(argv):
    r = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.stderr.write(f"bench_render_vs_rsvg: `{shlex.join(argv)}` failed (exit {r.returncode}): "
                         f"{r.stderr.strip()}\n")
        sys.exit(1)


def timed(commands):
    """Wall time of running the commands one after the other, in seconds."""
    t0 = time.perf_counter()
    for argv in commands:
        run(argv)
    return time.perf_counter() - t0


def interleaved(sides, rounds):
    """{name: [seconds per round]} of `rounds` rounds over the sides {name: [commands]}, after one untimed
    warm-up of each (page cache, dynamic loading); the order turns by one every round."""
    names = list(sides)
    for name in names:
        timed(sides[name])
    times = {name: [] for name in names}
    for r in range(rounds):
        for name in names[r % len(names):] + names[:r % len(names)]:
            times[name].append(timed(sides[name]))
    return times


def render_bench(exe, frames):
    r = subprocess.run([exe, str(frames)], capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(f"bench_render_vs_rsvg: render_bench failed (exit {r.returncode}): {r.stderr.strip()}\n")
        sys.exit(1)
    ours = re.search(r"^renderer: median (\S+) ms per frame \(CPU geometry (\S+) ms\)", r.stdout, re.M)
    imgui = re.search(r"^ImGui draw list: median (\S+) ms per frame", r.stdout, re.M)
    scene = re.search(r"^scene: (.*)$", r.stdout, re.M)
    if not ours or not imgui:
        sys.exit(f"bench_render_vs_rsvg: unexpected render_bench output: {r.stdout!r}")
    return float(ours.group(1)), float(ours.group(2)), float(imgui.group(1)), scene.group(1) if scene else "?"


# ---- comparing pictures ------------------------------------------------------------------------------------

def ink(path):
    from PIL import Image
    rgb = np.asarray(Image.open(path).convert("RGB"))
    return rgb.min(axis=2) < 200


def near(m):
    """Dilation by a 3 x 3 square: pixels within 1 px (Chebyshev) of m."""
    d = m.copy()
    d[1:, :] |= m[:-1, :]
    d[:-1, :] |= m[1:, :]
    e = d.copy()
    e[:, 1:] |= d[:, :-1]
    e[:, :-1] |= d[:, 1:]
    return e


def alike(ours_path, rsvg_path):
    """(ink pixels of ours, of rsvg's, share of ours within 1 px of rsvg's ink, share of rsvg's near ours)."""
    a, b = ink(ours_path), ink(rsvg_path)
    if a.shape != b.shape:
        sys.exit(f"bench_render_vs_rsvg: {ours_path} is {a.shape[1]}x{a.shape[0]}, {rsvg_path} "
                 f"{b.shape[1]}x{b.shape[0]}")
    na, nb = int(a.sum()), int(b.sum())
    return na, nb, (a & near(b)).sum() / max(na, 1), (b & near(a)).sum() / max(nb, 1)


def similarity_line(what, pairs):
    """One markdown line: the worst and median shares over the pairs [(name, ours.png, rsvg.png)]."""
    res = [(name, *alike(o, r)) for name, o, r in pairs]
    worst = min(res, key=lambda x: min(x[3], x[4]))
    share = lambda k: statistics.median(x[k] for x in res)
    return (f"| {what} | {len(res)} | {100 * share(3):.2f} % / {100 * share(4):.2f} % | "
            f"{100 * min(x[3] for x in res):.2f} % / {100 * min(x[4] for x in res):.2f} % | "
            f"{worst[0]}: {worst[1]} / {worst[2]} ink px |")


# ---- main --------------------------------------------------------------------------------------------------

def fmt_s(s):
    return f"{s * 1000:.0f} ms" if s < 10 else f"{s:.1f} s"


def load():
    return f"{os.getloadavg()[0]:.2f}"


def main():
    global np
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("exe", nargs="?", default="build/continuum", help="the continuum executable")
    ap.add_argument("--rsvg", default="rsvg-convert", help="the rsvg-convert executable")
    ap.add_argument("--pictures", type=int, default=100, help="pictures in the set (default 100)")
    ap.add_argument("--rounds", type=int, default=5, help="throughput rounds (default 5, at least 3)")
    ap.add_argument("--comb-rounds", type=int, default=3, help="rounds with combs (default 3; 0 skips them)")
    ap.add_argument("--comb-every", type=int, default=10,
                    help="rsvg's comb side draws every K-th picture in order of size (default 10; 1 = all)")
    ap.add_argument("--single-rounds", type=int, default=7, help="one-picture pairs (default 7; 0 skips)")
    ap.add_argument("--render-bench", metavar="PATH", help="also run this render_bench")
    ap.add_argument("--frames", type=int, default=15, help="render_bench frames (default 15)")
    ap.add_argument("--rb-runs", type=int, default=3, help="render_bench runs (default 3)")
    ap.add_argument("--check", action="store_true", help="exit 1 when a goal is missed")
    ap.add_argument("--keep", metavar="DIR", help="write the inputs and pictures to DIR and keep them")
    args = ap.parse_args()
    if args.rounds < 3:
        ap.error("--rounds must be at least 3")
    if args.pictures < 2 or args.comb_every < 1:
        ap.error("--pictures must be at least 2 and --comb-every at least 1")
    rsvg = shutil.which(args.rsvg)
    if rsvg is None:
        print(f"bench_render_vs_rsvg: SKIPPED, {args.rsvg} not found (Debian: librsvg2-bin)", file=sys.stderr)
        return 77
    try:
        import numpy
        import PIL  # noqa: F401 (used by ink())
        np = numpy
    except ImportError as e:
        print(f"bench_render_vs_rsvg: SKIPPED, {e.name} missing (Debian: python3-numpy, python3-pil)",
              file=sys.stderr)
        return 77
    exe = os.path.abspath(args.exe)
    if not os.access(exe, os.X_OK):
        sys.exit(f"bench_render_vs_rsvg: {args.exe} is not an executable; build the `continuum` target first")
    bench_exe = os.path.abspath(args.render_bench) if args.render_bench else None

    tmp = None
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        work = os.path.abspath(args.keep)
    else:
        tmp = tempfile.TemporaryDirectory(prefix="bench_render_")
        work = tmp.name
    path = lambda name: os.path.join(work, name)

    # The pictures, their SVGs and the job lists (not timed).
    pictures = make_pictures(exe, args.pictures, work)
    by_size = sorted(pictures, key=lambda p: p.segments)
    subset = by_size[args.comb_every // 2::args.comb_every] if args.comb_every > 1 else by_size
    for pic in pictures:
        write_svg(path(pic.name + ".svg"), pic, False)
    if args.comb_rounds:
        for pic in subset:
            write_svg(path(pic.name + ".comb.svg"), pic, True)

    def jobs_file(name, pics, kind):
        with open(path(name), "w") as f:
            for pic in pics:
                view = ",".join(repr(v) for v in pic.view)
                f.write(f"{pic.input}\t{path(f'ours_{kind}_{pic.name}.png')}\t--view={view}\n")
        return path(name)

    size = ["--size", f"{WIDTH}x{HEIGHT}"]
    ours_jobs = [exe, "render", "--jobs", jobs_file("jobs.txt", pictures, "curve"), *size]
    ours_comb = [exe, "render", "--jobs", jobs_file("jobs_comb.txt", pictures, "comb"), *size, "--comb"]
    ours_comb_subset = [exe, "render", "--jobs", jobs_file("jobs_comb_subset.txt", subset, "comb"), *size, "--comb"]

    def rsvg_cmds(pics, kind, svg_suffix):
        return [[rsvg, "-w", str(WIDTH), "-h", str(HEIGHT), path(p.name + svg_suffix), "-o",
                 path(f"rsvg_{kind}_{p.name}.png")] for p in pics]

    rsvg_version = subprocess.run([rsvg, "--version"], capture_output=True, text=True).stdout.strip()
    n = len(pictures)

    # 1. Throughput.
    load1 = load()
    tp = interleaved({"ours": [ours_jobs], "rsvg": rsvg_cmds(pictures, "curve", ".svg")}, args.rounds)
    load1 += f"–{load()}"
    # 2. Combs.
    if args.comb_rounds:
        load2 = load()
        cb = interleaved({"ours_all": [ours_comb], "ours_subset": [ours_comb_subset],
                          "rsvg_subset": rsvg_cmds(subset, "comb", ".comb.svg")}, args.comb_rounds)
        load2 += f"–{load()}"
    # 3. One picture.
    big = by_size[-1]
    if args.single_rounds:
        load3 = load()
        one = interleaved({
            "ours": [[exe, "render", big.input, "-o", path("one_ours.png"), *size,
                      "--view=" + ",".join(repr(v) for v in big.view)]],
            "rsvg": [[rsvg, "-w", str(WIDTH), "-h", str(HEIGHT), path(big.name + ".svg"), "-o",
                      path("one_rsvg.png")]]}, args.single_rounds)
        load3 += f"–{load()}"
    # 4. render_bench.
    rb = []
    if bench_exe:
        load4 = load()
        rb = [render_bench(bench_exe, args.frames) for _ in range(args.rb_runs)]
        load4 += f"–{load()}"

    # The report.
    goals = []
    segs = sorted(p.segments for p in pictures)
    print(f"Command: `{shlex.join([os.path.basename(sys.argv[0])] + sys.argv[1:])}`; {rsvg_version}; "
          f"{platform.machine()}, {os.cpu_count()} cores.")
    print()
    print(f"Pictures: {n}, {WIDTH}x{HEIGHT}, curves only: "
          f"{sum(1 for p in pictures if p.source == 'bundled example')} bundled example(s) and "
          f"{sum(1 for p in pictures if p.source != 'bundled example')} fitted splines (open waves, closed roses, "
          f"open spirals, closed Lissajous figures); {segs[0]}–{segs[-1]} segments per picture, median "
          f"{statistics.median(segs):g}, {sum(segs)} in all; SVGs "
          f"{sum(os.path.getsize(path(p.name + '.svg')) for p in pictures) / 1e6:.1f} MB in all.")
    print()

    def pps(count, seconds):
        return count / seconds

    def table_row(label, count, t, note=""):
        m = statistics.median(t)
        return (f"| {label} | {count} | {fmt_s(m)} | {fmt_s(min(t))}–{fmt_s(max(t))} | "
                f"{pps(count, m):.1f} | {note} |")

    def ratio(ours_t, ours_n, base_t, base_n):
        """Median and per-round min-max of (our pictures/s) / (baseline's pictures/s)."""
        per_round = [pps(ours_n, o) / pps(base_n, b) for o, b in zip(ours_t, base_t)]
        med = pps(ours_n, statistics.median(ours_t)) / pps(base_n, statistics.median(base_t))
        return med, min(per_round), max(per_round)

    print(f"Throughput, curves only ({args.rounds} interleaved rounds after one warm-up each; "
          f"load average {load1}):")
    print()
    print("| run | pictures | median time | min–max | pictures/s | ours / rsvg (per round) |")
    print("| --- | --- | --- | --- | --- | --- |")
    m, lo, hi = ratio(tp["ours"], n, tp["rsvg"], n)
    print(table_row(f"`rsvg-convert`, one process per picture", n, tp["rsvg"]))
    print(table_row(f"`continuum render --jobs`, one process", n, tp["ours"],
                    f"**{m:.2f}×** ({lo:.2f}–{hi:.2f}); goal ≥ {GOAL_THROUGHPUT:g}×"))
    goals.append((f"throughput: ours / rsvg pictures per second = {m:.2f} >= {GOAL_THROUGHPUT:g}",
                  m >= GOAL_THROUGHPUT))
    print()

    if args.comb_rounds:
        k = len(subset)
        print(f"With combs ({args.comb_rounds} interleaved rounds after one warm-up each; load average {load2}). "
              f"rsvg-convert draws {k} of the {n} pictures (one in {args.comb_every} in order of size, "
              f"{subset[0].segments}–{subset[-1].segments} segments), ours the same {k} in one process and all "
              f"{n} in another; no goal:")
        print()
        print("| run | pictures | median time | min–max | pictures/s | ours / rsvg (per round) |")
        print("| --- | --- | --- | --- | --- | --- |")
        m, lo, hi = ratio(cb["ours_subset"], k, cb["rsvg_subset"], k)
        m2, lo2, hi2 = ratio(cb["ours_all"], n, cb["rsvg_subset"], k)
        print(table_row("`rsvg-convert`, comb as SVG paths, one process per picture", k, cb["rsvg_subset"]))
        print(table_row("`continuum render --jobs --comb`, the same pictures", k, cb["ours_subset"],
                        f"{m:.0f}× ({lo:.0f}–{hi:.0f})"))
        print(table_row("`continuum render --jobs --comb`, all pictures", n, cb["ours_all"],
                        f"{m2:.0f}× ({lo2:.0f}–{hi2:.0f}) against rsvg's subset"))
        print()

    if args.single_rounds or rb:
        print("One picture, whole processes, and render_bench's frame; no goal for the processes:")
        print()
        print("| run | median | min–max | ratio | goal |")
        print("| --- | --- | --- | --- | --- |")
    if args.single_rounds:
        spread = lambda t: f"{fmt_s(min(t))}–{fmt_s(max(t))}"
        per = [r / o for r, o in zip(one["rsvg"], one["ours"])]
        m = statistics.median(one["rsvg"]) / statistics.median(one["ours"])
        print(f"| `rsvg-convert`, {big.name} ({big.segments} segments) | {fmt_s(statistics.median(one['rsvg']))} | "
              f"{spread(one['rsvg'])} | | |")
        print(f"| `continuum render`, the same, one process | {fmt_s(statistics.median(one['ours']))} | "
              f"{spread(one['ours'])} | rsvg / ours = {m:.2f} (per pair {min(per):.2f}–{max(per):.2f}) | "
              f"information ({args.single_rounds} pairs, load average {load3}) |")
    if rb:
        ours_ms = statistics.median(x[0] for x in rb)
        cpu_ms = statistics.median(x[1] for x in rb)
        imgui_ms = statistics.median(x[2] for x in rb)
        per_run = [x[2] / x[0] for x in rb]
        m = imgui_ms / ours_ms
        goals.append((f"render_bench: ImGui / Renderer = {m:.2f} >= {GOAL_IMGUI:g}", m >= GOAL_IMGUI))
        print(f"| render_bench: ImGui draw list frame (AddBezierCubic) | {imgui_ms:.1f} ms | "
              f"{min(x[2] for x in rb):.1f}–{max(x[2] for x in rb):.1f} ms | | |")
        print(f"| render_bench: Renderer frame (CPU geometry {cpu_ms:.1f} ms) | {ours_ms:.1f} ms | "
              f"{min(x[0] for x in rb):.1f}–{max(x[0] for x in rb):.1f} ms | ImGui / ours = {m:.2f} "
              f"(per run {min(per_run):.2f}–{max(per_run):.2f}) | ≥ {GOAL_IMGUI:g} ({len(rb)} runs of "
              f"{args.frames} frames, load average {load4}) |")
    if args.single_rounds or rb:
        print()
        if rb:
            print(f"render_bench scene: {rb[0][3]}")
            print()

    print("Pictures alike? Ink pixels (any channel < 200) of each picture within 1 px of the other's ink:")
    print()
    print("| pictures | pairs | median share, ours / rsvg's | lowest share, ours / rsvg's | least alike pair "
          "(ink px ours / rsvg's) |")
    print("| --- | --- | --- | --- | --- |")
    print(similarity_line("curves only", [(p.name, path(f"ours_curve_{p.name}.png"), path(f"rsvg_curve_{p.name}.png"))
                                          for p in pictures]))
    if args.comb_rounds:
        print(similarity_line("with combs", [(p.name, path(f"ours_comb_{p.name}.png"),
                                              path(f"rsvg_comb_{p.name}.png")) for p in subset]))
    if args.keep:
        print()
        print(f"Inputs and pictures kept in {work}")
    print()
    for text, ok in goals:
        print(f"{'PASS' if ok else 'FAIL'} {text}")
    if tmp:
        tmp.cleanup()
    if args.check and not all(ok for _, ok in goals):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
