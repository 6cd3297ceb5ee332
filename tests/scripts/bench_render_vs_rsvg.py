#!/usr/bin/python3
"""The render speed goals of issue 4, side by side in one run: `continuum render` against rsvg-convert.

Writes, in a temporary directory, the spline that render_bench draws (tests/render/test_scenes.cpp's
waveSpline: y = 2.5 sin(0.9 x) + sin(2.3 x + 1) on x in [-7.5, 7.5] as SEGMENTS cubic Hermite pieces, knots
t = x; 10^4 by default) three ways:
  - spline.json, in `check`'s control_points form, for `continuum render`;
  - curve.svg, the same Bezier points as ONE <path> (M x y C ... C ...), stroke only, stroke-width 2, no
    fill, over a white background <rect>, in pixel coordinates of a 1600 x 1000 viewBox, so that its pixel
    mapping is exactly render's `--view -8,-5,8,5 --size 1600x1000` (100 px per world unit, y up);
  - comb.svg, the same plus the curvature comb as three more paths, as `render --comb` draws it: 17 teeth
    per segment (density 16, auto scale: longest tooth 15 % of the control-bounds diagonal), one tip envelope
    per segment, a tick across every joint; same colours, widths and draw order. (One SVG path at opacity
    0.75 composites as a whole, so rsvg's teeth look lighter where ours overlap; the shapes are the same.)
Then, after one untimed warm-up of each, times whole processes in two phases of ROUNDS interleaved pairs
(the order alternating every round):
  1. `continuum render spline.json -o ours_curve.png --size 1600x1000 --view -8,-5,8,5` against
     `rsvg-convert -w 1600 -h 1000 curve.svg -o rsvg_curve.png`;
  2. the same two with the comb: `render ... --comb` against rsvg-convert with comb.svg (7-10 s each).
Each comparison interleaves only its two programs: on these VMs the cost of fresh memory for a process
depends on what ran just before it, and a long, memory-hungry run between the curve pairs moved their ratio
from 1.2-1.4 to 0.9-1.1 within the same hour. `render --comb` is also set beside rsvg's curve alone (the
medians of the two phases of the same run), for information: the two draw different pictures. It prints a
markdown table of medians, min-max and the per-round ratios rsvg / ours, the load average, and how alike the
pictures are (if numpy and PIL are there). With --render-bench PATH it also runs render_bench
(frames drawn by the Renderer against ImGui's draw list, one offscreen 1600 x 1000 frame of the same spline
with its comb) RB_RUNS times and adds its medians to the table.

A report, not a test: exits 0 whatever the numbers (1 if a program fails, 77 if rsvg-convert is missing)
unless --check is given, which makes a missed goal exit 1. Goals: ours faster than rsvg-convert drawing the
same picture, the curve and the curve with its comb; with --render-bench, ImGui / Renderer >= 3.

Usage: bench_render_vs_rsvg.py [CONTINUUM_EXE] [--render-bench PATH] [--frames F] [--rb-runs N]
                               [--rounds R] [--segments N] [--rsvg EXE] [--check] [--keep DIR]
CONTINUUM_EXE defaults to build/continuum. Run it from a Release build on an otherwise idle machine.
"""
import argparse
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

WIDTH, HEIGHT = 1600, 1000
VIEW = (-8.0, -5.0, 8.0, 5.0)  # render_bench's view: centre (0, 0), 100 px per world unit.
DENSITY = 16  # Teeth intervals per segment (the document default, render_bench's default).
COMB_FRACTION = 0.15  # render's auto comb scale: longest tooth 15 % of the control-bounds diagonal.
GOAL_IMGUI = 3.0  # ImGui draw list / Renderer, at least.

# Colours and widths of app/scene_builder.cpp (render without --editor-style).
CURVE_STYLE = 'stroke="#1a1a1a" stroke-width="2"'
TEETH_STYLE = 'stroke="#c84646" stroke-opacity="0.75" stroke-width="1"'
ENVELOPE_STYLE = 'stroke="#be2828" stroke-width="1.5"'
TICK_STYLE = 'stroke="#781414" stroke-width="1.5"'


# ---- the scene ---------------------------------------------------------------------------------------------

def wave_bezier(segments):
    """Knots and flat Bezier points b_0 ... b_3n of waveSpline(segments), with the same double arithmetic."""
    def point(x):
        return (x, 2.5 * math.sin(0.9 * x) + math.sin(2.3 * x + 1.0))

    def slope(x):
        return (1.0, 2.25 * math.cos(0.9 * x) + 2.3 * math.cos(2.3 * x + 1.0))

    x0, x1 = -7.5, 7.5
    h = (x1 - x0) / segments
    knots = [x0 + i * h for i in range(segments + 1)]
    b = []
    for i in range(segments):
        a, c = knots[i], knots[i + 1]
        pa, pc, sa, sc = point(a), point(c), slope(a), slope(c)
        b.append(pa)
        b.append((pa[0] + (h / 3.0) * sa[0], pa[1] + (h / 3.0) * sa[1]))
        b.append((pc[0] - (h / 3.0) * sc[0], pc[1] - (h / 3.0) * sc[1]))
    b.append(point(knots[-1]))
    return knots, b


def cubic_at(p, u):
    """Point, first and second derivative (in u) of the cubic p[0..3] at u."""
    v = 1.0 - u
    x = tuple(v * v * v * p[0][k] + 3 * v * v * u * p[1][k] + 3 * v * u * u * p[2][k] + u * u * u * p[3][k]
              for k in range(2))
    d1 = tuple(3 * (v * v * (p[1][k] - p[0][k]) + 2 * v * u * (p[2][k] - p[1][k]) + u * u * (p[3][k] - p[2][k]))
               for k in range(2))
    d2 = tuple(6 * (v * (p[2][k] - 2 * p[1][k] + p[0][k]) + u * (p[3][k] - 2 * p[2][k] + p[1][k])) for k in range(2))
    return x, d1, d2


def comb(b, density):
    """Teeth bases, tips and per-segment start indices of the curvature comb, as core::curvatureComb with
    core::autoCombScale(spline, density, 0.15): tip = x - scale * K, K the curvature vector."""
    xs = [q[0] for q in b]
    ys = [q[1] for q in b]
    extent = math.hypot(max(xs) - min(xs), max(ys) - min(ys))
    base, kvec, start = [], [], []
    for i in range(0, len(b) - 3, 3):
        p = b[i:i + 4]
        start.append(len(base))
        for j in range(density + 1):
            x, v, a = cubic_at(p, j / density)
            vv = v[0] * v[0] + v[1] * v[1]
            if vv == 0.0 or math.sqrt(vv) <= 1e-12 * extent:  # No curvature defined (not met by the wave).
                k = (0.0, 0.0)
            else:
                av = (a[0] * v[0] + a[1] * v[1]) / vv
                k = ((a[0] - av * v[0]) / vv, (a[1] - av * v[1]) / vv)
            base.append(x)
            kvec.append(k)
    start.append(len(base))
    max_kappa = max(math.hypot(*k) for k in kvec)
    scale = COMB_FRACTION * extent / max_kappa if max_kappa > 0 else COMB_FRACTION * extent * extent
    tip = [(x[0] - scale * k[0], x[1] - scale * k[1]) for x, k in zip(base, kvec)]
    return base, tip, start, scale


def write_spline_json(path, knots, b):
    with open(path, "w") as f:  # Python floats are written in shortest round-trip form.
        json.dump({"degree": 3, "knots": knots, "control_points": [list(q) for q in b], "closed": False}, f)


def px(q):
    """World point -> SVG pixel coordinates (the --view mapping: x0 at 0, x1 at W, y1 at the top), to 0.01 px.
    (Short numbers keep comb.svg under libxml2's 10 MB limit, beyond which rsvg-convert refuses it.)"""
    sx = WIDTH / (VIEW[2] - VIEW[0])
    sy = HEIGHT / (VIEW[3] - VIEW[1])
    return f"{(q[0] - VIEW[0]) * sx:.2f} {(VIEW[3] - q[1]) * sy:.2f}"


def write_svg(path, b, comb_parts=None):
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" '
           f'viewBox="0 0 {WIDTH} {HEIGHT}">\n',
           f'<rect x="0" y="0" width="{WIDTH}" height="{HEIGHT}" fill="#ffffff"/>\n']
    curve = ["M", px(b[0])]
    for i in range(1, len(b), 3):
        curve += ["C", px(b[i]), px(b[i + 1]), px(b[i + 2])]
    curve_path = f'<path fill="none" {CURVE_STYLE} d="{" ".join(curve)}"/>\n'
    if comb_parts is None:
        out.append(curve_path)
    else:
        base, tip, start = comb_parts
        # The Renderer's order: teeth, envelopes, curve, ticks.
        teeth = " ".join(f"M{px(a)}L{px(t)}" for a, t in zip(base, tip))
        out.append(f'<path fill="none" {TEETH_STYLE} d="{teeth}"/>\n')
        envelopes = " ".join("M" + "L".join(px(t) for t in tip[start[s]:start[s + 1]])
                             for s in range(len(start) - 1))
        out.append(f'<path fill="none" {ENVELOPE_STYLE} d="{envelopes}"/>\n')
        out.append(curve_path)
        ticks = " ".join(f"M{px(tip[start[s] - 1])}L{px(tip[start[s]])}" for s in range(1, len(start) - 1))
        out.append(f'<path fill="none" {TICK_STYLE} d="{ticks}"/>\n')
    out.append("</svg>\n")
    with open(path, "w") as f:
        f.write("".join(out))


# ---- timing ------------------------------------------------------------------------------------------------

def run_timed(argv):
    t0 = time.perf_counter()
    r = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    elapsed = time.perf_counter() - t0
    if r.returncode != 0:
        sys.stderr.write(f"bench_render_vs_rsvg: `{' '.join(argv)}` failed (exit {r.returncode}): "
                         f"{r.stderr.strip()}\n")
        sys.exit(1)
    return elapsed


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


# ---- pictures ----------------------------------------------------------------------------------------------

def compare_pictures(a_path, b_path):
    """Ink pixels (any channel < 200) of each, and the share of each one's ink within 1 px of the other's."""
    try:
        import numpy as np
        from PIL import Image
    except ImportError:
        return None

    def ink(path):
        rgb = np.asarray(Image.open(path).convert("RGB"))
        return rgb.min(axis=2) < 200

    def near(m):  # Dilation by a 3 x 3 square.
        d = m.copy()
        d[1:, :] |= m[:-1, :]
        d[:-1, :] |= m[1:, :]
        e = d.copy()
        e[:, 1:] |= d[:, :-1]
        e[:, :-1] |= d[:, 1:]
        return e

    a, b = ink(a_path), ink(b_path)
    if a.shape != b.shape:
        return f"sizes differ: {a.shape[1]}x{a.shape[0]} against {b.shape[1]}x{b.shape[0]}"
    na, nb = int(a.sum()), int(b.sum())
    a_in_b = (a & near(b)).sum() / max(na, 1)
    b_in_a = (b & near(a)).sum() / max(nb, 1)
    return f"ink pixels {na} / {nb}; {100 * a_in_b:.2f} % / {100 * b_in_a:.2f} % of them within 1 px of the other's ink"


# ---- main --------------------------------------------------------------------------------------------------

def fmt_s(s):
    return f"{s * 1000:.0f} ms" if s < 10 else f"{s:.1f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("exe", nargs="?", default="build/continuum", help="the continuum executable")
    ap.add_argument("--rsvg", default="rsvg-convert", help="the rsvg-convert executable")
    ap.add_argument("--render-bench", metavar="PATH", help="also run this render_bench")
    ap.add_argument("--frames", type=int, default=15, help="render_bench frames (default 15)")
    ap.add_argument("--rb-runs", type=int, default=3, help="render_bench runs, after the process rounds")
    ap.add_argument("--rounds", type=int, default=7, help="interleaved rounds (default 7, at least 5)")
    ap.add_argument("--segments", type=int, default=10000)
    ap.add_argument("--check", action="store_true", help="exit 1 when a goal is missed")
    ap.add_argument("--keep", metavar="DIR", help="write the inputs and pictures to DIR and keep them")
    args = ap.parse_args()
    if args.rounds < 5:
        ap.error("--rounds must be at least 5")
    rsvg = shutil.which(args.rsvg)
    if rsvg is None:
        print(f"bench_render_vs_rsvg: SKIPPED, {args.rsvg} not found (Debian: librsvg2-bin)", file=sys.stderr)
        return 77
    exe = os.path.abspath(args.exe)
    if not os.access(exe, os.X_OK):
        sys.exit(f"bench_render_vs_rsvg: {args.exe} is not an executable; build the `continuum` target first")
    bench_exe = os.path.abspath(args.render_bench) if args.render_bench else None

    tmp = None
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        work = args.keep
    else:
        tmp = tempfile.TemporaryDirectory(prefix="bench_render_")
        work = tmp.name
    path = lambda name: os.path.join(work, name)

    knots, b = wave_bezier(args.segments)
    base, tip, start, comb_scale = comb(b, DENSITY)
    write_spline_json(path("spline.json"), knots, b)
    write_svg(path("curve.svg"), b)
    write_svg(path("comb.svg"), b, (base, tip, start))

    view = ",".join(f"{v:g}" for v in VIEW)
    common = ["render", path("spline.json"), "--size", f"{WIDTH}x{HEIGHT}", "--view", view]
    commands = {
        "ours_curve": [exe, *common, "-o", path("ours_curve.png")],
        "ours_comb": [exe, *common, "--comb", "-o", path("ours_comb.png")],
        "rsvg_curve": [rsvg, "-w", str(WIDTH), "-h", str(HEIGHT), path("curve.svg"), "-o", path("rsvg_curve.png")],
        "rsvg_comb": [rsvg, "-w", str(WIDTH), "-h", str(HEIGHT), path("comb.svg"), "-o", path("rsvg_comb.png")],
    }
    names = list(commands)
    rsvg_version = subprocess.run([rsvg, "--version"], capture_output=True, text=True).stdout.strip()
    load_before = os.getloadavg()
    for name in names:  # Warm-up: page cache, dynamic loading; not counted.
        run_timed(commands[name])
    times = {name: [] for name in names}
    rb = []
    for pair in (("ours_curve", "rsvg_curve"), ("ours_comb", "rsvg_comb")):  # See the module's docstring.
        for r in range(args.rounds):
            for name in (pair if r % 2 == 0 else pair[::-1]):
                times[name].append(run_timed(commands[name]))
    for _ in range(args.rb_runs if bench_exe else 0):
        rb.append(render_bench(bench_exe, args.frames))
    load_after = os.getloadavg()

    med = {name: statistics.median(t) for name, t in times.items()}

    def spread(name):
        t = times[name]
        return f"{fmt_s(min(t))}–{fmt_s(max(t))}"

    def ratio(slow, fast):
        per_round = [s / f for s, f in zip(times[slow], times[fast])]
        return med[slow] / med[fast], min(per_round), max(per_round)

    print(f"Scene: waveSpline({args.segments}), {len(base)} comb teeth, {len(start) - 1} envelopes, "
          f"{len(start) - 2} ticks; comb scale {comb_scale:.6g}; {WIDTH}x{HEIGHT}, --view {view}. "
          f"{args.rounds} interleaved pairs of whole processes per comparison after one warm-up each; "
          f"{rsvg_version}; "
          f"{platform.machine()}, "
          f"{os.cpu_count()} cores, load average {load_before[0]:.2f} before, {load_after[0]:.2f} after; "
          f"SVG {os.path.getsize(path('curve.svg')) / 1e6:.1f} MB (curve), "
          f"{os.path.getsize(path('comb.svg')) / 1e6:.1f} MB (with comb).")
    print()
    print("| run | median | min–max | ratio (baseline / ours) | per-round ratio min–max | goal |")
    print("| --- | --- | --- | --- | --- | --- |")
    print(f"| `rsvg-convert` curve (1 path) | {fmt_s(med['rsvg_curve'])} | {spread('rsvg_curve')} | | | |")
    print(f"| `rsvg-convert` curve + comb (4 paths) | {fmt_s(med['rsvg_comb'])} | {spread('rsvg_comb')} | | | |")
    goals = []
    for ours, base_name, label, is_goal in (
            ("ours_curve", "rsvg_curve", "`continuum render` curve", True),
            ("ours_comb", "rsvg_comb", "`continuum render --comb` vs rsvg with comb", True),
            ("ours_comb", "rsvg_curve", "`continuum render --comb` vs rsvg's curve alone (other pictures)", False)):
        m, lo, hi = ratio(base_name, ours)
        if is_goal:
            goals.append((f"{label}: rsvg / ours = {m:.2f} > 1", m > 1.0))
        against = "curve" if base_name == "rsvg_curve" else "curve + comb"
        print(f"| {label} | {fmt_s(med[ours])} | {spread(ours)} | rsvg {against} / ours = {m:.2f} | "
              f"{lo:.2f}–{hi:.2f} | {'> 1' if is_goal else 'information'} |")
    if rb:
        ours_ms = statistics.median(x[0] for x in rb)
        cpu_ms = statistics.median(x[1] for x in rb)
        imgui_ms = statistics.median(x[2] for x in rb)
        per_run = [x[2] / x[0] for x in rb]
        m = imgui_ms / ours_ms
        goals.append((f"render_bench: ImGui / Renderer = {m:.2f} >= {GOAL_IMGUI:g}", m >= GOAL_IMGUI))
        print(f"| render_bench: ImGui draw list frame (AddBezierCubic) | {imgui_ms:.1f} ms | "
              f"{min(x[2] for x in rb):.1f}–{max(x[2] for x in rb):.1f} ms | | | |")
        print(f"| render_bench: Renderer frame (CPU geometry {cpu_ms:.1f} ms) | {ours_ms:.1f} ms | "
              f"{min(x[0] for x in rb):.1f}–{max(x[0] for x in rb):.1f} ms | ImGui / ours = {m:.2f} | "
              f"{min(per_run):.2f}–{max(per_run):.2f} | ≥ {GOAL_IMGUI:g} |")
        print()
        print(f"render_bench: {len(rb)} runs of {args.frames} frames each (medians of the per-run medians); "
              f"scene {rb[0][3]}")
    print()
    for a, b_, what in (("ours_curve", "rsvg_curve", "curve"), ("ours_comb", "rsvg_comb", "curve + comb")):
        similarity = compare_pictures(path(a + ".png"), path(b_ + ".png"))
        if similarity:
            print(f"Pictures, {what} (ours / rsvg): {similarity}")
    if args.keep:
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
