#!/usr/bin/python3
"""The speed goals of issue 3, side by side in one run: `continuum bench fit` / `bench drag` against scipy.

Generates deterministic random walks (steps of length 0.5 ... 1.5 in uniformly random directions) of N points
in 2D and 3D as fit inputs in a temporary directory, then, for ROUNDS interleaved rounds, times
  - scipy.interpolate.CubicSpline(t, k, bc_type="natural", axis=0) on the 2D data, with the chordal knots t
    computed by numpy inside the timing (median of >= 5 runs and >= 0.5 s),
  - `continuum bench fit` on the same data: chordal; natural, bessel, clamped (unit chord tangents),
    not-a-knot, quadratic, closed; and natural on the 3D data,
  - `continuum bench drag` on the first DRAG_N points of the 2D walk (chordal, natural),
and prints a markdown table of the medians over the rounds with the ratios of the goals, then one PASS/FAIL
line per goal. A report, not a test: exits 0 whatever the numbers (1 if a program fails, 77 if numpy or scipy
is missing) unless --check is given, which makes a missed goal exit 1.

Usage: bench_vs_scipy.py [CONTINUUM_EXE] [--check] [--n N] [--drag-n N] [--rounds R] [--keep DIR]
CONTINUUM_EXE defaults to build/continuum. Run it from a Release build on an otherwise idle machine.
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import scipy
    from scipy.interpolate import CubicSpline
except ImportError as e:  # pragma: no cover
    print(f"bench_vs_scipy: SKIPPED, numpy/scipy not available ({e})", file=sys.stderr)
    sys.exit(77)

SEED = 20261214

# (label, extra `bench fit` flags, file key). The goals compare each open end condition with natural, the
# closed fit with natural and the 3D fit with the 2D one.
FIT_CONFIGS = [
    ("natural", ["--end", "natural"], "2d"),
    ("bessel", ["--end", "bessel"], "2d"),
    ("clamped", ["--end", "clamped"], "2d"),
    ("not-a-knot", ["--end", "not-a-knot"], "2d"),
    ("quadratic", ["--end", "quadratic"], "2d"),
    ("closed", ["--closed"], "2d"),
    ("3D natural", ["--end", "natural"], "3d"),
]

GOAL_SCIPY = 15.0  # scipy / ours, at least
GOAL_END = 1.1  # other end condition / natural, at most
GOAL_CLOSED = 1.5  # closed / natural, at most
GOAL_3D = 1.5  # 3D / 2D, at most
GOAL_DRAG = 500.0  # full re-solve / drag, at least


def random_walk(n, dim, rng):
    lengths = 0.5 + rng.random(n - 1)
    if dim == 2:
        a = 2.0 * np.pi * rng.random(n - 1)
        steps = np.stack([np.cos(a), np.sin(a)], axis=1)
    else:
        z = 2.0 * rng.random(n - 1) - 1.0
        a = 2.0 * np.pi * rng.random(n - 1)
        r = np.sqrt(1.0 - z * z)
        steps = np.stack([r * np.cos(a), r * np.sin(a), z], axis=1)
    k = np.zeros((n, dim))
    k[1:] = np.cumsum(lengths[:, None] * steps, axis=0)
    return k


def write_input(path, k):
    """A fit input with unit chord tangents at both ends (dx/dt under chordal knots; used only if clamped)."""
    t0 = (k[1] - k[0]) / np.linalg.norm(k[1] - k[0])
    t1 = (k[-1] - k[-2]) / np.linalg.norm(k[-1] - k[-2])
    doc = {"points": k.tolist(), "parameterization": "chordal", "start_tangent": t0.tolist(),
           "end_tangent": t1.tolist()}
    with open(path, "w") as f:
        json.dump(doc, f)  # Python floats are written in shortest round-trip form.


def run(exe, args):
    r = subprocess.run([exe, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(f"bench_vs_scipy: `{' '.join([os.path.basename(exe), *args])}` failed "
                         f"(exit {r.returncode}): {r.stderr.strip()}\n")
        sys.exit(1)
    return r.stdout


def bench_fit(exe, path, flags):
    out = run(exe, ["bench", "fit", path, "--param", "chordal", *flags])
    m = re.search(r"^fit n=(\d+) median_s=(\S+)$", out, re.M)
    if not m:
        sys.exit(f"bench_vs_scipy: unexpected `bench fit` output: {out!r}")
    return float(m.group(2))


def bench_drag(exe, path):
    out = run(exe, ["bench", "drag", path, "--param", "chordal", "--end", "natural"])
    m = re.search(r"^drag n=(\d+) median_s=(\S+) full_s=(\S+)$", out, re.M)
    if not m:
        sys.exit(f"bench_vs_scipy: unexpected `bench drag` output: {out!r}")
    return float(m.group(2)), float(m.group(3))


def scipy_fit(k):
    """What `bench fit` times, the scipy way: chordal knots from the points, then the natural spline."""
    d = np.linalg.norm(np.diff(k, axis=0), axis=1)
    t = np.concatenate(([0.0], np.cumsum(d)))
    return CubicSpline(t, k, bc_type="natural", axis=0)


def time_scipy(k, min_runs=5, min_seconds=0.5):
    scipy_fit(k)  # Warm-up.
    times = []
    begin = time.perf_counter()
    while len(times) < min_runs or time.perf_counter() - begin < min_seconds:
        t0 = time.perf_counter()
        scipy_fit(k)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def ms(s):
    return f"{s * 1e3:.3f} ms" if s >= 1e-3 else f"{s * 1e6:.3f} µs"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("exe", nargs="?", default="build/continuum", help="the continuum executable")
    ap.add_argument("--check", action="store_true", help="exit 1 when a goal is missed")
    ap.add_argument("--n", type=int, default=1_000_000, help="points of the fit data (default 1e6)")
    ap.add_argument("--drag-n", type=int, default=100_000, help="points of the drag data (default 1e5)")
    ap.add_argument("--rounds", type=int, default=5, help="interleaved rounds; medians over rounds (default 5)")
    ap.add_argument("--keep", metavar="DIR", help="write the inputs to DIR and keep them")
    a = ap.parse_args()
    if not os.path.isfile(a.exe) or not os.access(a.exe, os.X_OK):
        sys.exit(f"bench_vs_scipy: {a.exe} is not an executable (build it first, or pass its path)")
    if a.n < 3 or a.drag_n < 3 or a.drag_n > a.n or a.rounds < 1:
        sys.exit("bench_vs_scipy: need 3 <= --drag-n <= --n and --rounds >= 1")

    rng = np.random.default_rng(SEED)
    k2 = random_walk(a.n, 2, rng)
    k3 = random_walk(a.n, 3, rng)

    tmp = None if a.keep else tempfile.TemporaryDirectory(prefix="continuum-bench-")
    directory = a.keep or tmp.name
    os.makedirs(directory, exist_ok=True)
    files = {"2d": os.path.join(directory, "walk2d.json"), "3d": os.path.join(directory, "walk3d.json")}
    drag_file = os.path.join(directory, "walk2d-drag.json")
    print(f"writing inputs to {directory} ...", file=sys.stderr)
    write_input(files["2d"], k2)
    write_input(files["3d"], k3)
    write_input(drag_file, k2[: a.drag_n])

    fit = {label: [] for label, _, _ in FIT_CONFIGS}
    scipy_s, drag_s, full_s = [], [], []
    # One job per measurement; each round runs them all, starting one job later than the round before, so that
    # no configuration always runs first (or right after scipy) while the machine's load drifts.
    jobs = [("scipy", lambda: scipy_s.append(time_scipy(k2)))]
    for label, flags, key in FIT_CONFIGS:
        jobs.append((label, lambda label=label, flags=flags, key=key:
                     fit[label].append(bench_fit(a.exe, files[key], flags))))

    def drag_job():
        d, f = bench_drag(a.exe, drag_file)
        drag_s.append(d)
        full_s.append(f)

    jobs.append(("drag", drag_job))
    for r in range(a.rounds):
        print(f"round {r + 1}/{a.rounds} ...", file=sys.stderr)
        for i in range(len(jobs)):
            jobs[(i + r) % len(jobs)][1]()
    if tmp:
        tmp.cleanup()

    med = {label: statistics.median(v) for label, v in fit.items()}
    sp = statistics.median(scipy_s)
    drag, full = statistics.median(drag_s), statistics.median(full_s)
    nat = med["natural"]

    goals = []  # (name, value, goal text, passed)
    rows = [f"| scipy `CubicSpline` natural, 2D (numpy chordal knots included) | {ms(sp)} | | | |"]

    def row(what, seconds, ratio_name, ratio, goal, passed):
        verdict = "PASS" if passed else "FAIL"
        rows.append(f"| {what} | {ms(seconds)} | {ratio_name} = {ratio:.2f} | {goal} | {verdict} |")
        goals.append((what, ratio_name, ratio, goal, passed))

    row("`bench fit` 2D natural", nat, "scipy/ours", sp / nat, f"≥ {GOAL_SCIPY:g}", sp / nat >= GOAL_SCIPY)
    for label in ["bessel", "clamped", "not-a-knot", "quadratic"]:
        q = med[label] / nat
        row(f"`bench fit` 2D {label}", med[label], f"{label}/natural", q, f"≤ {GOAL_END:g}", q <= GOAL_END)
    q = med["closed"] / nat
    row("`bench fit` 2D closed", med["closed"], "closed/natural", q, f"≤ {GOAL_CLOSED:g}", q <= GOAL_CLOSED)
    q = med["3D natural"] / nat
    row("`bench fit` 3D natural", med["3D natural"], "3D/2D", q, f"≤ {GOAL_3D:g}", q <= GOAL_3D)
    q = full / drag
    row(f"`bench drag` 2D natural, n = {a.drag_n:g} (full re-solve {ms(full)})", drag, "full/drag", q,
        f"≥ {GOAL_DRAG:g}", q >= GOAL_DRAG)

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"n = {a.n:g} chordal (drag n = {a.drag_n:g}); medians over {a.rounds} interleaved rounds; "
          f"{cpu_model()}, {os.cpu_count()} CPUs, load {load:.2f}; numpy {np.__version__}, scipy {scipy.__version__}")
    print()
    print("| what | median | ratio | goal | |")
    print("|---|---|---|---|---|")
    print("\n".join(rows))
    print()
    spread = max(max(v) / min(v) for v in [*fit.values(), scipy_s, drag_s, full_s])
    print(f"largest max/min over rounds of one measurement: {spread:.2f} (the noise of this run)")
    print()
    print("per round (ms): " + "; ".join(
        f"{name} " + "/".join(f"{x * 1e3:.3g}" for x in v)
        for name, v in [("scipy", scipy_s), *fit.items(), ("drag", drag_s), ("full", full_s)]))
    print()
    for what, ratio_name, ratio, goal, passed in goals:
        print(f"{'PASS' if passed else 'FAIL'}: {what}: {ratio_name} = {ratio:.2f} (goal {goal})")
    missed = sum(not g[4] for g in goals)
    return 1 if a.check and missed else 0


if __name__ == "__main__":
    sys.exit(main())
