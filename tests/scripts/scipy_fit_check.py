#!/usr/bin/python3
"""Compares `continuum fit` with scipy's CubicSpline, an independent implementation.

For natural, clamped, not-a-knot and periodic conditions, on random and very unevenly spaced data in 2D
and 3D, the Bezier points of `fit` must equal those derived from scipy's spline: b_{3i} = k_i,
b_{3i+1} = k_i + Delta_i/3 x'(t_i), b_{3i+2} = k_{i+1} - Delta_i/3 x'(t_{i+1}), to 1e-12 x extent of the control
polygon (or the row-equilibrated system's condition number x 1e-16 where larger). Knots are given explicitly so both use the same t.

Usage: scipy_fit_check.py CONTINUUM_EXE. Exit 0 pass, 1 fail, 77 cannot run (scipy missing); ctest runs it
through tests/scripts/skip_or_fail.sh, which makes 77 a failure under CI=true.
"""
import json
import subprocess
import sys

try:
    import numpy as np
    from scipy.interpolate import CubicSpline
except ImportError as e:  # pragma: no cover
    print(f"scipy_fit_check: scipy is not installed (Debian: python3-scipy): {e}", file=sys.stderr)
    sys.exit(77)

exe = sys.argv[1]
rng = np.random.default_rng(20261214)
failures = 0
checked = 0


def run_fit(doc, *flags):
    r = subprocess.run([exe, "fit", "-", *flags], input=json.dumps(doc), capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"fit failed ({r.returncode}): {r.stderr}")
    return json.loads(r.stdout)


def expected_bezier(t, k, bc, periodic):
    cs = CubicSpline(t, k, bc_type=("periodic" if periodic else bc), axis=0)
    m = cs(t, 1)
    n = len(t) - 1
    b = np.zeros((3 * n + 1, k.shape[1]))
    for i in range(n):
        d = t[i + 1] - t[i]
        b[3 * i] = k[i]
        b[3 * i + 1] = k[i] + d / 3 * m[i]
        b[3 * i + 2] = k[i + 1] - d / 3 * m[i + 1]
    b[3 * n] = k[n]
    return b


def condition_number(t, end, periodic):
    """Condition number of the row-equilibrated velocity system (MATH.md §5) that both programs solve."""
    d = np.diff(t)
    n = len(d)
    size = n if periodic else n + 1
    a = np.zeros((size, size))
    for i in range(1, n if not periodic else n + 1):
        row = i % size
        a[row, (i - 1) % size] += d[i % n]
        a[row, row] += 2 * (d[i - 1] + d[i % n])
        a[row, (i + 1) % size] += d[i - 1]
    if not periodic:
        if end == "not-a-knot":
            a[0, 0], a[0, 1] = d[1], d[0] + d[1]
            a[n, n - 1], a[n, n] = d[-2] + d[-1], d[-2]
        elif end == "clamped":
            a[0, 0] = a[n, n] = 1
        else:
            a[0, 0], a[0, 1] = 2, 1
            a[n, n - 1], a[n, n] = 1, 2
    a /= np.abs(a).max(axis=1, keepdims=True)
    return np.linalg.cond(a)


def case(name, t, k, end, periodic=False, tangents=None):
    global failures, checked
    pts = k[:-1] if periodic else k
    doc = {"points": pts.tolist(), "knots": list(map(float, t)), "closed": periodic}
    bc = "natural"
    if not periodic:
        if end == "clamped":
            doc["end"] = "clamped"
            doc["start_tangent"] = tangents[0].tolist()
            doc["end_tangent"] = tangents[1].tolist()
            bc = ((1, tangents[0]), (1, tangents[1]))
        else:
            doc["end"] = end
            bc = end
    out = run_fit(doc)
    got = np.array(out["control_points"], dtype=float)
    want = expected_bezier(np.array(t), k, bc, periodic)
    # The extent of the control polygon: with very uneven spacing a long interval next to a short one puts
    # handles far beyond the knots' bounding box, and rounding scales with them.
    extent = np.linalg.norm(want.max(axis=0) - want.min(axis=0))
    # 1e-12 x extent, or the system's condition number x 1e-16 x extent where that is larger (DESIGN.md).
    cond = condition_number(np.array(t), end, periodic)
    tol = max(1e-12, 1e-16 * cond) * extent
    err = np.abs(got - want).max()
    checked += 1
    ok = out["knots"] == list(map(float, t)) and got.shape == want.shape and err <= tol
    status = "ok  " if ok else "FAIL"
    print(f"{status} {name:34s} n={len(t) - 1:4d} max|diff|={err:.3e} tol={tol:.3e} (cond {cond:.1e})")
    if not ok:
        failures += 1


for dim in (2, 3):
    for n in (3, 4, 7, 50, 400):
        t = np.cumsum(np.concatenate([[0.0], rng.uniform(0.2, 2.0, n)]))
        k = rng.uniform(-5, 5, (n + 1, dim))
        for end in ("natural", "not-a-knot"):
            if end == "not-a-knot" and n < 3:
                continue
            case(f"{dim}D {end} random", t, k, end)
        case(f"{dim}D clamped random", t, k, "clamped", tangents=rng.uniform(-3, 3, (2, dim)))
        kp = k.copy()
        kp[-1] = kp[0]
        case(f"{dim}D periodic random", t, kp, None, periodic=True)
    # Very uneven spacing: intervals spanning six orders of magnitude.
    n = 60
    t = np.cumsum(np.concatenate([[0.0], 10.0 ** rng.uniform(-3, 3, n)]))
    k = rng.uniform(-5, 5, (n + 1, dim))
    case(f"{dim}D natural uneven 1e6", t, k, "natural")
    case(f"{dim}D not-a-knot uneven 1e6", t, k, "not-a-knot")
    case(f"{dim}D clamped uneven 1e6", t, k, "clamped", tangents=rng.uniform(-3, 3, (2, dim)))
    kp = k.copy()
    kp[-1] = kp[0]
    case(f"{dim}D periodic uneven 1e6", t, kp, None, periodic=True)

print(f"{checked - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
