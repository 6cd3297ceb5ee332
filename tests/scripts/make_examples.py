#!/usr/bin/python3
"""Writes the bundled examples of assets/examples/ (docs/examples.md lists them), so that a reader can see how
each number was made:

  /usr/bin/python3 tests/scripts/make_examples.py [OUTDIR]     (default: assets/examples of this checkout)

- circle-bessel-vs-natural: the unit circle through knots every 7.5 degrees, as two open arcs (15...165 and
  195...345 degrees), one with Bessel ends and one with natural ends, combs on at one fixed scale;
- parameterizations: one irregular data set as five interpolate curves (uniform, chordal, centripetal, Foley,
  affine);
- closed-n3: a closed interpolate curve through 3 knots;
- joint-modes: one handles curve with one joint in each mode, C0, G1, C1, G2 (C1 too, not C2), C2;
- c1-unequal: a C1 joint with intervals 1 : 2 (handles 1 : 2), beside a copy with mirrored handles (only G1);
- g2-not-c1: a G2 joint whose handle lengths (1 : 2) do not follow its intervals (1 : 1).

lecture-continuity.continuum.json is not written here: it was placed by hand (its caption too).

Everything is computed here from MATH.md, independently of the program: the parameterizations of section 6,
the C2 interpolation of section 5 as a dense solve for the knot velocities (the program solves a tridiagonal
system), the joint rules of section 3 (the A-frame for C2, the curvature condition for G2). The stored `in`,
`out` and `t` of interpolate curves are this script's; the program derives its own when it opens a file, and
tests/core/test_examples.cpp checks that the two agree. Before writing, every joint is classified here too and
printed with the curvature at the ends of the circle's arcs; a joint that is not what its design says stops
the script.

Numbers are written in the program's own form (the shortest text that reads back as the same double, as
std::to_chars gives it), and the files in the program's own layout, so that opening and saving a handles
example without an edit changes no byte.
"""
import decimal
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_OUT = os.path.normpath(os.path.join(HERE, "..", "..", "assets", "examples"))

BLUE, RED, GREEN, PURPLE, ORANGE, GREY = "#1f3a93", "#b03a2e", "#1e8449", "#7d3c98", "#d35400", "#8c8c8c"

# ---- numbers and layout, as core/io/document_io.cpp writes them ------------------------------------------------


def number(x):
    """The shortest text that reads back as x, in std::to_chars's choice of fixed or scientific form (the
    shorter; fixed on a tie); -0.0 as "-0.0", as formatNumber writes it."""
    x = float(x)
    assert math.isfinite(x) and abs(x) <= 1e15, x
    if x == 0.0:
        return "-0.0" if math.copysign(1.0, x) < 0 else "0"
    sign, digits, exponent = decimal.Decimal(repr(x)).normalize().as_tuple()
    digits = "".join(map(str, digits))
    point = len(digits) + exponent  # the decimal point sits after this many digits
    if point <= 0:
        fixed = "0." + "0" * -point + digits
    elif point >= len(digits):
        fixed = digits + "0" * (point - len(digits))
    else:
        fixed = digits[:point] + "." + digits[point:]
    e = point - 1
    scientific = digits[0] + ("." + digits[1:] if len(digits) > 1 else "") + "e" + ("-" if e < 0 else "+") + \
        "%02d" % abs(e)
    text = ("-" if sign else "") + (fixed if len(fixed) <= len(scientific) else scientific)
    assert float(text) == x, (text, x)
    return text


def vec(p):
    return "[%s, %s]" % (number(p[0]), number(p[1]))


def quote(text):
    assert all(ord(c) >= 0x20 and not 0x7F <= ord(c) <= 0x9F and c not in "\u2028\u2029" for c in text), text
    assert len(text.encode("utf-8")) <= 500, text
    return json.dumps(text, ensure_ascii=False)


def boolean(b):
    return "true" if b else "false"


def overlays_line(o):
    """The overlays on one line as writeOverlays writes them (every field; the ids only when set); nothing for
    none. `o` holds curve, t, construction and the flags that are on; the rest take their defaults."""
    if not o:
        return ""
    flags = set(o.get("on", ()))
    plots = set(o.get("plots", ()))
    assert flags <= {"particle", "decasteljau", "hodograph", "parameterizations", "influence"}, flags
    assert plots <= {"speed", "curvature", "arc_length"}, plots
    out = ' "overlays": {"curve": %d, "t": %s, ' % (o["curve"], number(o["t"]))
    out += '"particle": %s, "decasteljau": %s, "hodograph": %s, ' % tuple(
        boolean(f in flags) for f in ("particle", "decasteljau", "hodograph"))
    if o.get("construction") is not None:
        out += '"construction": %d, ' % o["construction"]
    out += '"parameterizations": %s, "influence": %s, ' % (boolean("parameterizations" in flags),
                                                          boolean("influence" in flags))
    out += '"plots": {"speed": %s, "curvature": %s, "arc_length": %s}, ' % tuple(
        boolean(p in plots) for p in ("speed", "curvature", "arc_length"))
    return out + '"velocity_scale": "auto", "acceleration_scale": "auto"},\n'


def write_document(path, caption, view, curves, overlays=None):
    out = ['{"format": "continuum-document", "version": 1,\n', ' "caption": %s,\n' % quote(caption),
           ' "view": {"x0": %s, "y0": %s, "x1": %s, "y1": %s},\n' % tuple(number(v) for v in view),
           overlays_line(overlays), ' "curves": [']
    for ci, c in enumerate(curves):
        out.append("\n" if ci == 0 else ",\n")
        out.append('  {"id": %d, "closed": %s, "kind": "%s",\n' % (c["id"], "true" if c["closed"] else "false",
                                                                    c["kind"]))
        out.append('   "knots": [')
        for ki, k in enumerate(c["knots"]):
            out.append("\n" if ki == 0 else ",\n")
            out.append('    {"id": %d, "p": %s, "in": %s, "out": %s, "t": %s, "mode": "%s"}' %
                       (k["id"], vec(k["p"]), vec(k["in"]), vec(k["out"]), number(k["t"]), k["mode"]))
        out.append("\n   ],\n")
        if c["closed"]:
            out.append('   "t_close": %s,\n' % number(c["t_close"]))
        out.append('   "interpolation": {"parameterization": "%s", "end": ["%s", "%s"], "start_tangent": null, '
                   '"end_tangent": null},\n' % (c["parameterization"], c["end"][0], c["end"][1]))
        scale = '"auto"' if c["comb_scale"] is None else number(c["comb_scale"])
        out.append('   "comb": {"on": %s, "scale": %s, "density": %d},\n' %
                   ("true" if c["comb"] else "false", scale, c["density"]))
        out.append('   "style": {"width": %s, "color": "%s"}}' % (number(c["width"]), c["color"]))
    out.append("\n ]}\n")
    with open(path, "w", encoding="utf-8") as f:
        f.write("".join(out))


# ---- curves --------------------------------------------------------------------------------------------------


class Ids:
    """Curves and knots share one id space, counted from 1 in the order they are written."""

    def __init__(self):
        self.next = 1

    def take(self):
        self.next += 1
        return self.next - 1


def curve(ids, kind, knots, closed=False, t_close=0.0, parameterization="chordal", end=("natural", "natural"),
          comb=False, comb_scale=None, density=16, width=2, color=BLUE):
    """knots: (p, in, out, t, mode) tuples; ids are given curve first, then its knots."""
    c = {"id": ids.take(), "kind": kind, "closed": closed, "t_close": t_close, "parameterization": parameterization,
         "end": end, "comb": comb, "comb_scale": comb_scale, "density": density, "width": width, "color": color}
    c["knots"] = [{"id": ids.take(), "p": p, "in": i, "out": o, "t": t, "mode": m} for (p, i, o, t, m) in knots]
    return c


def segments(c):
    """The cubic segments of a curve as ((b0, b1, b2, b3), dt), closing segment last."""
    k = c["knots"]
    out = []
    n = len(k)
    for j in range(n if c["closed"] else n - 1):
        a, b = k[j], k[(j + 1) % n]
        t1 = b["t"] if j + 1 < n else c["t_close"]
        out.append(((np.array(a["p"]), np.array(a["out"]), np.array(b["in"]), np.array(b["p"])), t1 - a["t"]))
    return out


def end_derivatives(seg, dt, at_end):
    """Position, velocity and acceleration in global t at u = 0 or u = 1 (MATH.md section 2)."""
    b0, b1, b2, b3 = seg
    if at_end:
        return b3, 3 * (b3 - b2) / dt, 6 * (b3 - 2 * b2 + b1) / dt**2
    return b0, 3 * (b1 - b0) / dt, 6 * (b2 - 2 * b1 + b0) / dt**2


def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def curvature(v, a):
    return cross(v, a) / np.linalg.norm(v)**3


def classify(left, dl, right, dr, tol=1e-9):
    """(C, G) of a joint by the derivative definitions of MATH.md section 1, relative tolerance `tol` (this
    script's own check; the program's rule is in FORMAT.md `check`)."""
    x0, v0, a0 = end_derivatives(left, dl, True)
    x1, v1, a1 = end_derivatives(right, dr, False)
    scale = max(np.linalg.norm(p) for p in left + right) + 1.0
    if np.linalg.norm(x1 - x0) > tol * scale:
        return -1, -1
    C = 0
    if np.linalg.norm(v1 - v0) <= tol * max(np.linalg.norm(v0), np.linalg.norm(v1)):
        C = 2 if np.linalg.norm(a1 - a0) <= tol * max(np.linalg.norm(a0), np.linalg.norm(a1), 1.0) else 1
    T0, T1 = v0 / np.linalg.norm(v0), v1 / np.linalg.norm(v1)
    G = 0
    if math.atan2(abs(cross(T0, T1)), float(np.dot(T0, T1))) <= tol:  # acos near 1 would lose half the digits
        K0 = (a0 - np.dot(a0, T0) * T0) / np.dot(v0, v0)
        K1 = (a1 - np.dot(a1, T1) * T1) / np.dot(v1, v1)
        G = 2 if np.linalg.norm(K1 - K0) <= tol * max(np.linalg.norm(K0), np.linalg.norm(K1), 1.0) else 1
    return C, max(G, C)


def joints(c):
    """[(knot index, C, G)] for the interior joints (and the closing one, index 0, first)."""
    segs = segments(c)
    n = len(segs)
    out = []
    for j in range(1, n) if not c["closed"] else [0] + list(range(1, n)):
        (left, dl), (right, dr) = segs[j - 1], segs[j]
        out.append((j,) + classify(left, dl, right, dr))
    return out


def end_curvatures(c):
    (first, d0), (last, d1) = segments(c)[0], segments(c)[-1]
    _, v0, a0 = end_derivatives(first, d0, False)
    _, v1, a1 = end_derivatives(last, d1, True)
    return curvature(v0, a0), curvature(v1, a1)


def comb_tips(c, per_segment=64):
    """Points of the curve and the tips of its comb (MATH.md section 7) at a fixed scale, for framing."""
    pts = []
    for (b0, b1, b2, b3), _ in segments(c):
        for u in np.linspace(0.0, 1.0, per_segment + 1):
            w = 1 - u
            x = w**3 * b0 + 3 * w * w * u * b1 + 3 * w * u * u * b2 + u**3 * b3
            v = 3 * (w * w * (b1 - b0) + 2 * w * u * (b2 - b1) + u * u * (b3 - b2))
            a = 6 * (w * (b2 - 2 * b1 + b0) + u * (b3 - 2 * b2 + b1))
            pts.append(x)
            if c["comb"] and c["comb_scale"] is not None:
                n = np.array([-v[1], v[0]]) / np.linalg.norm(v)
                pts.append(x - c["comb_scale"] * curvature(v, a) * n)
    return pts


def a_frame(c, index):
    """The C2 A-frame's apexes d- and d+ at knot `index` (MATH.md section 3): d- = b-_2 + (D+/D-)(b-_2 - b-_1),
    d+ = b+_1 - (D-/D+)(b+_2 - b+_1)."""
    segs = segments(c)
    ((_, b1, b2, _), d_before), ((_, a1, a2, _), d_after) = segs[index - 1], segs[index]
    return b2 + d_after / d_before * (b2 - b1), a1 - d_before / d_after * (a2 - a1)


def framing(curves, margin=0.08, step=0.25, overlays=None):
    """The view: the box of every curve, knot, handle and fixed-scale comb tip, with a margin of `margin` of
    its larger side, and of the A-frame of a joint construction the overlays show, with a margin of 0.1,
    rounded outwards to multiples of `step`."""
    pts, extra = [], []
    if overlays and overlays.get("construction") is not None:
        for c in curves:
            for i, k in enumerate(c["knots"]):
                if k["id"] == overlays["construction"]:
                    extra += list(a_frame(c, i))
    for c in curves:
        pts += comb_tips(c)
        for k in c["knots"]:
            pts += [np.array(k["p"]), np.array(k["in"]), np.array(k["out"])]
    lo, hi = np.min(pts, axis=0), np.max(pts, axis=0)
    m = margin * max(hi - lo)
    lo, hi = lo - m, hi + m
    if extra:
        lo, hi = np.minimum(lo, np.min(extra, axis=0) - 0.1), np.maximum(hi, np.max(extra, axis=0) + 0.1)
    return (math.floor(lo[0] / step) * step, math.floor(lo[1] / step) * step, math.ceil(hi[0] / step) * step,
            math.ceil(hi[1] / step) * step)


# ---- MATH.md section 6: parameterizations ------------------------------------------------------------------------


def intervals(points, name, closed=False):
    P = np.array(points, dtype=float)
    m = len(P)
    count = m if closed else m - 1
    d = [np.linalg.norm(P[(i + 1) % m] - P[i]) for i in range(count)]
    if name == "uniform":
        return [1.0] * count
    if name == "chordal":
        return d
    if name == "centripetal":
        return [math.sqrt(x) for x in d]
    if name == "affine":
        centred = P - P.mean(axis=0)
        sigma = centred.T @ centred / m
        M = np.linalg.inv(sigma)
        return [math.sqrt(float((P[(i + 1) % m] - P[i]) @ M @ (P[(i + 1) % m] - P[i]))) for i in range(count)]
    assert name == "foley"

    def alpha_hat(i):  # min(pi - interior angle at k_i, pi / 2); 0 at the ends of an open curve
        if not closed and (i == 0 or i == m - 1):
            return 0.0
        a, b = P[(i - 1) % m] - P[i], P[(i + 1) % m] - P[i]
        angle = math.acos(max(-1.0, min(1.0, float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b))))))
        return min(math.pi - angle, math.pi / 2)

    out = []
    for i in range(count):
        f = 1.0
        if closed or i > 0:
            f += 1.5 * alpha_hat(i) * d[(i - 1) % count] / (d[(i - 1) % count] + d[i])
        if closed or i + 1 < count:
            f += 1.5 * alpha_hat(i + 1) * d[(i + 1) % count] / (d[i] + d[(i + 1) % count])
        out.append(d[i] * f)
    return out


# ---- MATH.md section 5: C2 cubic interpolation, a dense solve for the knot velocities -------------------------------


def interpolate(points, delta, end=("natural", "natural"), closed=False):
    """Velocities m_i with C2 at every interior knot (every knot when closed): on segment i (Hermite form) the
    acceleration is 6(k_{i+1} - k_i)/D^2 - (4m_i + 2m_{i+1})/D at its start and -6(k_{i+1} - k_i)/D^2 +
    (2m_i + 4m_{i+1})/D at its end. Returns the Bezier handles (out_i, in_{i+1}) of each segment."""
    K = np.array(points, dtype=float)
    m = len(K)
    n = len(delta)  # segments
    A = np.zeros((m, m))
    rhs = np.zeros((m, 2))

    def start_acc(i):  # coefficients of (m_i, m_{i+1}) and the constant, for the acceleration at t_i+
        D = delta[i]
        return {i: -4 / D, (i + 1) % m: -2 / D}, 6 * (K[(i + 1) % m] - K[i]) / D**2

    def end_acc(i):  # at t_{i+1}-
        D = delta[i]
        return {i: 2 / D, (i + 1) % m: 4 / D}, -6 * (K[(i + 1) % m] - K[i]) / D**2

    def row(r, terms, const):  # sum(terms) + const = 0 for the left side minus the right side
        for j, a in terms.items():
            A[r, j] += a
        rhs[r] -= const

    for j in range(m):
        if not closed and j in (0, m - 1):
            continue
        (lt, lc), (rt, rc) = end_acc((j - 1) % n), start_acc(j % n)
        row(j, lt, lc)
        row(j, {k: -a for k, a in rt.items()}, -rc)
    if not closed:
        for j, side in ((0, 0), (m - 1, 1)):
            if end[side] == "natural":
                terms, const = start_acc(0) if side == 0 else end_acc(n - 1)
                row(j, terms, const)
            else:
                assert end[side] == "bessel"
                A[j, j] = 1.0
                rhs[j] = bessel_tangent(K, delta, side)
    vel = np.linalg.solve(A, rhs)
    return [(K[i] + delta[i] * vel[i] / 3, K[(i + 1) % m] - delta[i] * vel[(i + 1) % m] / 3) for i in range(n)]


def bessel_tangent(K, delta, side):
    """The tangent at an end of the parabola through the first (last) three knots (MATH.md section 5)."""
    if side == 0:
        t0, t1, t2 = 0.0, delta[0], delta[0] + delta[1]
        k0, k1, k2 = K[0], K[1], K[2]
        return (-((t2 - t0) + (t1 - t0)) / ((t2 - t0) * (t1 - t0)) * k0 + (t2 - t0) / ((t2 - t1) * (t1 - t0)) * k1 -
                (t1 - t0) / ((t2 - t1) * (t2 - t0)) * k2)
    tn, tn1, tn2 = 0.0, -delta[-1], -delta[-1] - delta[-2]
    kn, kn1, kn2 = K[-1], K[-2], K[-3]
    return (((tn - tn1) + (tn - tn2)) / ((tn - tn1) * (tn - tn2)) * kn - (tn - tn2) / ((tn - tn1) * (tn1 - tn2)) * kn1 +
            (tn - tn1) / ((tn1 - tn2) * (tn - tn2)) * kn2)


def interpolate_curve(ids, points, parameterization="chordal", end=("natural", "natural"), closed=False, **style):
    """An `interpolate` curve with this script's t (t_0 = 0) and handles; an open curve's unused end handles sit
    on their knots, as the program puts them."""
    delta = intervals(points, parameterization, closed)
    handles = interpolate(points, delta, end, closed)
    t = np.concatenate([[0.0], np.cumsum(delta)])
    m, n = len(points), len(delta)
    knots = []
    for i, p in enumerate(points):
        out = handles[i][0] if i < n else p
        into = handles[i - 1][1] if i > 0 else (handles[n - 1][1] if closed else p)
        knots.append((tuple(p), tuple(into), tuple(out), float(t[i]), "c2"))
    return curve(ids, "interpolate", knots, closed=closed, t_close=float(t[m]) if closed else 0.0,
                 parameterization=parameterization, end=end, **style)


# ---- MATH.md section 3: joints by their rules ------------------------------------------------------------------


def unit(angle_degrees):
    a = math.radians(angle_degrees)
    return np.array([math.cos(a), math.sin(a)])


def c2_handles(k, far_left, far_right, d_left, d_right):
    """in, out at k that make the joint C2 given the far points b-_1 (the previous knot's out) and b+_2 (the
    next knot's in): with in = k - d_left v/3 and out = k + d_right v/3 (C1), equal accelerations
    (k - 2 in + b-_1)/d_left^2 = (b+_2 - 2 out + k)/d_right^2 give
    (2/3) v (1/d_left + 1/d_right) = (b+_2 - k)/d_right^2 - (b-_1 - k)/d_left^2."""
    v = ((far_right - k) / d_right**2 - (far_left - k) / d_left**2) / (2 / 3 * (1 / d_left + 1 / d_right))
    return k - d_left * v / 3, k + d_right * v / 3


def tup(p):
    return (float(p[0]), float(p[1]))


def joint_modes(ids):
    """Seven knots one unit of t apart on a wave (peaks and troughs), ends C0; interior joints C0, G1, C1, G2
    (with C1), C2. The C1 knot's tangent is tilted so that its far points lie at different distances from the
    tangent line: its curvature jumps."""
    x = [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0]
    y = [-0.25, 0.35, -0.25, 0.35, -0.25, 0.35, -0.25]
    P = [np.array([a, b]) for a, b in zip(x, y)]
    h = 0.35  # a usual handle length for a chord of about 1
    ins, outs = [None] * 7, [None] * 7
    ins[0], outs[0] = P[0], P[0] + h * unit(70)
    ins[1], outs[1] = P[1] - h * unit(30), P[1] + h * unit(-60)  # C0: a corner of 90 degrees
    ins[2], outs[2] = P[2] - 0.25 * unit(0), P[2] + 0.45 * unit(0)  # G1: aligned, lengths 0.25 : 0.45
    ins[3], outs[3] = P[3] - h * unit(-20), P[3] + h * unit(-20)  # C1: mirrored (equal intervals)
    ins[4], outs[4] = P[4] - h * unit(0), P[4] + h * unit(0)  # G2 and C1: mirrored, curvature matched below
    ins[6], outs[6] = None, P[6]
    # K6's in handle (a curve end, free) is placed so that K5 is C2 (the A-frame) and K4 then G2: K5's in is
    # linear in K6's in, and K4's curvature on the right linear in K5's in, so two trials give the line.
    _, v4, a4 = end_derivatives((P[3], outs[3], ins[4], P[4]), 1.0, True)
    target = curvature(v4, a4)
    base, direction = P[6] - h * unit(-60), np.array([0.0, 1.0])

    def right_curvature(s):
        ins[6] = base + s * direction
        ins[5], outs[5] = c2_handles(P[5], outs[4], ins[6], 1.0, 1.0)
        _, v, a = end_derivatives((P[4], outs[4], ins[5], P[5]), 1.0, False)
        return curvature(v, a)

    k0, k1 = right_curvature(0.0), right_curvature(1.0)
    right_curvature((target - k0) / (k1 - k0))
    modes = ["c0", "c0", "g1", "c1", "g2", "c2", "c0"]
    knots = [(tup(P[i]), tup(ins[i]), tup(outs[i]), float(i), modes[i]) for i in range(7)]
    return curve(ids, "handles", knots, comb=True, comb_scale=0.08, density=16, color=BLUE)


def c1_unequal(ids):
    """k1 between intervals 1 and 2: handles 1/3 and 2/3 of one velocity (C1); and a copy 1.25 below whose
    handles are mirror images (equal lengths), which with these intervals is only G1."""
    P = [np.array([-1.5, -0.25]), np.array([-0.5, 0.5]), np.array([1.5, 0.0])]
    t = [0.0, 1.0, 3.0]
    v = 1.2 * unit(-5)  # the velocity at k1, world units per unit of t
    first = [(tup(P[0]), tup(P[0]), tup(P[0] + 0.4 * unit(80)), t[0], "c0"),
             (tup(P[1]), tup(P[1] - v * (t[1] - t[0]) / 3), tup(P[1] + v * (t[2] - t[1]) / 3), t[1], "c1"),
             (tup(P[2]), tup(P[2] - 0.5 * unit(-40)), tup(P[2]), t[2], "c0")]
    down = np.array([0.0, -1.25])
    mirrored_length = 0.6  # equal handles, as the lecture notes' "symmetric vectors" would have them
    second = [(tup(P[0] + down), tup(P[0] + down), tup(P[0] + down + 0.4 * unit(80)), t[0], "c0"),
              (tup(P[1] + down), tup(P[1] + down - mirrored_length * unit(-5)),
               tup(P[1] + down + mirrored_length * unit(-5)), t[1], "g1"),
              (tup(P[2] + down), tup(P[2] + down - 0.5 * unit(-40)), tup(P[2] + down), t[2], "c0")]
    return [curve(ids, "handles", first, color=BLUE), curve(ids, "handles", second, color=GREY)]


def g2_not_c1(ids):
    """k1 between equal intervals with aligned handles of lengths 0.4 and 0.8 (so not C1), and the far points
    placed so that the curvature on the right equals the one on the left: for a cubic, kappa = (2/3) e / h^2
    with e the far point's distance from the tangent line (same side), so e+ = e- (h+ / h-)^2."""
    P = [np.array([-1.5, -0.4]), np.array([0.0, 0.3]), np.array([1.8, -0.45])]
    tangent = unit(5)
    normal = np.array([-tangent[1], tangent[0]])
    h_left, h_right = 0.4, 0.8
    into, out = P[1] - h_left * tangent, P[1] + h_right * tangent
    # k0's out handle: 1 back along the tangent line and 0.1 below it; k2's in handle 1.3 along it and below it
    # by e+ (so the areas have one sign, as MATH.md section 3 requires).
    e_left = -0.1
    far_left = P[1] - 1.0 * tangent + e_left * normal
    e_right = e_left * (h_right / h_left)**2
    far_right = P[1] + 1.3 * tangent + e_right * normal
    knots = [(tup(P[0]), tup(P[0]), tup(far_left), 0.0, "c0"), (tup(P[1]), tup(into), tup(out), 1.0, "g2"),
             (tup(P[2]), tup(far_right), tup(P[2]), 2.0, "c0")]
    return curve(ids, "handles", knots, comb=True, comb_scale=0.3, density=16, color=BLUE)


# ---- the examples ------------------------------------------------------------------------------------------------

STEP_DEGREES = 7.5
PARAMETERIZATION_POINTS = [(-1.6, -0.6), (-1.2, 0.5), (-1.1, 0.55), (0.1, 0.75), (0.3, -0.45), (0.4, -0.5), (1.6, 0.5)]
PARAMETERIZATION_COLOURS = [("uniform", RED), ("chordal", BLUE), ("centripetal", GREEN), ("foley", PURPLE),
                            ("affine", ORANGE)]


def circle_point(degrees):
    a = math.radians(degrees)
    return (math.cos(a), math.sin(a))


def at_joint(c, index, plots=()):
    """Overlays with the particle exactly at knot `index` of curve c (so both one-sided sets show) and that
    knot's joint constructions."""
    k = c["knots"][index]
    return {"curve": c["id"], "t": k["t"], "construction": k["id"], "on": ["particle"], "plots": list(plots)}


def examples():
    """(file name, caption, curves, overlays) of every example."""
    out = []

    ids = Ids()
    upper = [circle_point(15 + STEP_DEGREES * i) for i in range(21)]  # 15 ... 165 degrees
    lower = [circle_point(195 + STEP_DEGREES * i) for i in range(21)]  # 195 ... 345 degrees
    style = dict(comb=True, comb_scale=0.25, density=8)
    bessel = interpolate_curve(ids, upper, end=("bessel", "bessel"), color=BLUE, **style)
    natural = interpolate_curve(ids, lower, end=("natural", "natural"), color=RED, **style)
    kappa = min(abs(k) for k in end_curvatures(bessel))
    out.append(("circle-bessel-vs-natural",
                "Circle of radius 1, knots every 7.5°: Bessel ends (blue, above) keep the curvature near 1 at the "
                "end knots (κ = %.3f), natural ends (red, below) force κ = 0 there, as the plots of the red "
                "curve's κ show" % kappa, [bessel, natural],
                {"curve": natural["id"], "t": natural["knots"][0]["t"], "plots": ["curvature", "arc_length"]}))

    ids = Ids()
    curves = [interpolate_curve(ids, PARAMETERIZATION_POINTS, parameterization=p, color=colour)
              for p, colour in PARAMETERIZATION_COLOURS]
    chordal = curves[1]
    assert chordal["parameterization"] == "chordal"
    out.append(("parameterizations",
                "One data set, five parameterizations: uniform (red), chordal (blue), centripetal (green), "
                "Foley (purple), affine invariant (orange) — the same knots, five C² curves; the plots show "
                "the chordal curve's κ", curves,
                {"curve": chordal["id"], "t": chordal["knots"][0]["t"], "on": ["parameterizations"],
                 "plots": ["curvature", "arc_length"]}))

    ids = Ids()
    closed = interpolate_curve(ids, [(-1.0, -0.6), (1.1, -0.35), (0.05, 0.85)], closed=True, comb=True,
                               comb_scale=0.15)
    out.append(("closed-n3",
                "A closed C² cubic spline through n = 3 knots: a closed curve needs no end condition; the "
                "particle at the closing joint has one velocity and one acceleration, and the A-frame closes",
                [closed], at_joint(closed, 0)))

    ids = Ids()
    modes = joint_modes(ids)
    out.append(("joint-modes",
                "One joint in each mode, left to right: C⁰ corner, G¹ aligned handles of free lengths, C¹ equal "
                "handles (equal Δ), G² equal curvature too (C¹, not C²), C² the A-frame; at the G² joint the "
                "particle has one velocity, the A-frame stays open and the triangles' areas are 1 : 1 = a³ : b³",
                [modes], at_joint(modes, 4)))

    ids = Ids()
    unequal = c1_unequal(ids)
    out.append(("c1-unequal",
                "C¹ with Δ₀ : Δ₁ = 1 : 2 — the handles are in the ratio of the intervals, so not "
                "mirror-symmetric, and the particle at the joint has one velocity; the grey copy below with "
                "mirrored handles is only G¹", unequal, at_joint(unequal[0], 1, plots=["speed"])))

    ids = Ids()
    g2 = g2_not_c1(ids)
    out.append(("g2-not-c1",
                "G² without C¹: aligned handles 1 : 2 over equal intervals, so the particle's speed doubles at "
                "the joint, yet the curvature is continuous, the comb has no step and the triangles' areas are "
                "1 : 8 = a³ : b³", [g2], at_joint(g2, 1, plots=["speed", "curvature"])))
    return out


# What each design says its joints are, in the order joints() lists them, per curve.
EXPECTED = {
    "joint-modes": [[(1, 0, 0), (2, 0, 1), (3, 1, 1), (4, 1, 2), (5, 2, 2)]],
    "c1-unequal": [[(1, 1, 1)], [(1, 0, 1)]],
    "g2-not-c1": [[(1, 0, 2)]],
}


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_OUT
    os.makedirs(out, exist_ok=True)
    for name, caption, curves, overlays in examples():
        measured = [joints(c) for c in curves]
        for c, js in zip(curves, measured):
            print("%s, curve %d: %s" % (name, c["id"], " ".join("k%d(C%d,G%d)" % j for j in js)))
            if c["kind"] == "interpolate":
                assert all(C == 2 for _, C, _ in js), (name, js)
                if not c["closed"]:
                    print("  end curvatures %.6f %.6f" % end_curvatures(c))
        if name in EXPECTED:
            assert measured == EXPECTED[name], (name, measured)
        view = framing(curves, overlays=overlays)
        print("  view", view)
        write_document(os.path.join(out, name + ".continuum.json"), caption, view, curves, overlays)
    return 0


if __name__ == "__main__":
    sys.exit(main())
