// `continuum fit` from outside (FORMAT.md "One executable", "Numbers", `fit`, `check`; MATH.md §5-6): the real
// binary run as a subprocess. The output's exact shape, hand-derived values (derivations beside each test), the
// end conditions and parameterizations re-derived here from MATH.md's formulas (not from the code), `fit | check`
// reporting C = 2 for every parameterization x end condition, open and closed, 2D and 3D, very uneven spacing,
// the precedence flag > file > default, and every input error: exit 2, nothing on stdout, exactly one line on
// stderr beginning with "fit:".
//
// Each process start costs ~0.1 s, so independent runs go through runAll (two at a time) and the full open
// product of parameterizations x end conditions is classified by one `check` run per dimension (the fitted
// splines laid end to end in `segments` form; the seams are gaps) besides the literal pipes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_process.hpp"

namespace continuum::test {
namespace {

using nlohmann::json;

constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// Hand-derived values are O(1) with a few operations of rounding: 1e-12 relative is far above that.
constexpr double kNum = 1e-12;
// Relative tolerance of the C¹/C² and end-condition oracles, the same as check's default (FORMAT.md `check`).
constexpr double kRel = 1e-8;

// ---------------------------------------------------------------------------------------------------------
// Running the binary.

std::string dataFile(const std::string& name) {
  return std::string(CONTINUUM_TEST_DATA_DIR) + "/fit/" + name;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f.good()) << "cannot open " << path;
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

struct Job {
  std::vector<std::string> args;  ///< argv[1...], the verb first.
  std::string input;              ///< stdin.
};

std::string describe(const ProcessResult& r) {
  return "exit " + std::to_string(r.exitCode) + "\n--- stdout ---\n" + r.out + "--- stderr ---\n" + r.err;
}

std::string describe(const Job& j) {
  std::string s = "continuum";
  for (const auto& a : j.args) s += " " + a;
  if (!j.input.empty()) s += " <<< " + j.input;
  return s;
}

/// Runs the jobs two at a time (the machine has two cores); results in the order of the jobs.
std::vector<ProcessResult> runAll(const std::vector<Job>& jobs) {
  std::vector<ProcessResult> results(jobs.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++)
      results[i] = runProcess(CONTINUUM_EXE, jobs[i].args, jobs[i].input);
  };
  std::thread helper(worker);
  worker();
  helper.join();
  for (size_t i = 0; i < jobs.size(); ++i) EXPECT_FALSE(results[i].timedOut) << describe(jobs[i]);
  return results;
}

ProcessResult run(const std::vector<std::string>& args, const std::string& input = "") {
  return runAll({Job{args, input}})[0];
}

Job fitJob(std::vector<std::string> args, const std::string& input = "") {
  args.insert(args.begin(), "fit");
  return Job{args, input};
}

ProcessResult fit(const std::vector<std::string>& args, const std::string& input = "") {
  return runAll({fitJob(args, input)})[0];
}

// ---------------------------------------------------------------------------------------------------------
// Points, inputs and the parsed output.

struct V {
  double x = 0, y = 0, z = 0;
};
V operator+(V a, V b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V operator-(V a, V b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V operator*(double s, V a) {
  return {s * a.x, s * a.y, s * a.z};
}
double dot(V a, V b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V cross(V a, V b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double norm(V a) {
  return std::sqrt(dot(a, a));
}
double maxAbs(V a) {
  return std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)});
}
bool same(V a, V b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
std::string str(V a) {
  std::string s = "(";
  s += json(a.x).dump();
  s += ", ";
  s += json(a.y).dump();
  s += ", ";
  s += json(a.z).dump();
  s += ")";
  return s;
}

/// A point as JSON; nullopt (after a failure) unless it is an array of `dim` numbers.
std::optional<V> readPoint(const json& j, int dim) {
  if (!j.is_array() || static_cast<int>(j.size()) != dim) return std::nullopt;
  double c[3] = {0, 0, 0};
  for (int k = 0; k < dim; ++k) {
    if (!j[k].is_number()) return std::nullopt;
    c[k] = j[k].get<double>();
    if (!std::isfinite(c[k])) return std::nullopt;
  }
  return V{c[0], c[1], c[2]};
}

/// A fit input as the test sees it (its own parse of the file, not the program's).
struct Data {
  std::string text;
  int dim = 2;
  std::vector<V> points;
  std::optional<V> startTangent, endTangent;
};

Data parseData(const std::string& text) {
  Data d;
  d.text = text;
  const json j = json::parse(text);
  d.dim = static_cast<int>(j["points"][0].size());
  for (const auto& p : j["points"]) d.points.push_back(*readPoint(p, d.dim));
  if (j.contains("start_tangent")) d.startTangent = readPoint(j["start_tangent"], d.dim);
  if (j.contains("end_tangent")) d.endTangent = readPoint(j["end_tangent"], d.dim);
  return d;
}

Data loadData(const std::string& name) {
  return parseData(readFile(dataFile(name)));
}

/// fit's output: {"degree": 3, "knots": [...], "control_points": [...], "closed": ...}.
struct Spline {
  int dim = 2;
  std::vector<double> t;
  std::vector<V> b;
  bool closed = false;
  int segments() const { return static_cast<int>(t.size()) - 1; }
  double delta(int i) const { return t[i + 1] - t[i]; }
};

/// A successful fit of `points`: exit 0, nothing on stderr, one JSON object of exactly FORMAT.md's shape with
/// m - 1 segments (open) or m (closed), 3n + 1 control points, strictly increasing knots starting at 0 (unless
/// `zeroStart` is false: explicit knots), b_{3i} = point i exactly and, closed, b_{3m} = b_0 exactly.
std::optional<Spline> expectSpline(const ProcessResult& r, const std::vector<V>& points, int dim, bool closed,
                                   const std::string& what, bool zeroStart = true) {
  SCOPED_TRACE(what);
  EXPECT_EQ(r.exitCode, 0) << describe(r);
  EXPECT_EQ(r.err, "") << describe(r);
  if (r.exitCode != 0) return std::nullopt;
  EXPECT_TRUE(!r.out.empty() && r.out.back() == '\n') << "output ends with a newline\n" << describe(r);
  json j;
  try {
    j = json::parse(r.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "stdout is not JSON: " << e.what() << "\n" << describe(r);
    return std::nullopt;
  }
  if (!j.is_object()) {
    ADD_FAILURE() << "stdout is not a JSON object\n" << describe(r);
    return std::nullopt;
  }
  std::set<std::string> keys;
  for (const auto& item : j.items()) keys.insert(item.key());
  EXPECT_EQ(keys, (std::set<std::string>{"degree", "knots", "control_points", "closed"})) << r.out;
  EXPECT_TRUE(j["degree"].is_number_integer() && j["degree"] == 3) << r.out;
  EXPECT_TRUE(j["closed"].is_boolean() && j["closed"] == closed) << r.out;
  if (!j["knots"].is_array() || !j["control_points"].is_array()) {
    ADD_FAILURE() << "knots and control_points must be arrays\n" << r.out;
    return std::nullopt;
  }
  Spline s;
  s.dim = dim;
  s.closed = closed;
  for (const auto& k : j["knots"]) {
    if (!k.is_number() || !std::isfinite(k.get<double>())) {
      ADD_FAILURE() << "a knot is not a finite number: " << k.dump();
      return std::nullopt;
    }
    s.t.push_back(k.get<double>());
  }
  for (const auto& p : j["control_points"]) {
    auto v = readPoint(p, dim);
    if (!v) {
      ADD_FAILURE() << "control point " << p.dump() << " is not " << dim << " finite numbers";
      return std::nullopt;
    }
    s.b.push_back(*v);
  }
  const size_t m = points.size(), n = closed ? m : m - 1;
  if (s.t.size() != n + 1 || s.b.size() != 3 * n + 1) {
    ADD_FAILURE() << m << " points, " << (closed ? "closed" : "open") << ": expected " << n + 1 << " knots and "
                  << 3 * n + 1 << " control points, got " << s.t.size() << " and " << s.b.size() << "\n"
                  << r.out;
    return std::nullopt;
  }
  if (zeroStart) {
    EXPECT_EQ(s.t[0], 0.0) << "t0 = 0";
  }
  for (size_t i = 1; i < s.t.size(); ++i) EXPECT_GT(s.t[i], s.t[i - 1]) << "knots increase strictly: " << r.out;
  for (size_t i = 0; i < m; ++i)
    EXPECT_TRUE(same(s.b[3 * i], points[i]))
        << "b_" << 3 * i << " = " << str(s.b[3 * i]) << " is not point " << i << " = " << str(points[i]) << " exactly";
  if (closed) {
    EXPECT_TRUE(same(s.b[3 * n], s.b[0])) << "closed: b_3m = b_0 exactly";
  }
  return s;
}

void expectNear(V got, V want, double tol, const std::string& what) {
  EXPECT_LE(norm(got - want), tol) << what << ": got " << str(got) << ", want " << str(want);
}

void expectPoints(const Spline& s, const std::vector<V>& want, const std::string& what) {
  ASSERT_EQ(s.b.size(), want.size()) << what;
  for (size_t i = 0; i < want.size(); ++i)
    expectNear(s.b[i], want[i], kNum * (1 + maxAbs(want[i])), what + ": b_" + std::to_string(i));
}

void expectKnots(const Spline& s, const std::vector<double>& want, const std::string& what) {
  ASSERT_EQ(s.t.size(), want.size()) << what;
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(s.t[i], want[i], kNum * (1 + want.back())) << what << " t" << i;
}

// ---------------------------------------------------------------------------------------------------------
// Oracles re-derived from MATH.md (independent of the code under test).

/// Δᵢ of MATH.md §6 for `p` (uniform, chordal, centripetal, foley, affine / nielson).
std::vector<double> expectedIntervals(const std::vector<V>& k, const std::string& p, bool closed, int dim) {
  const int m = static_cast<int>(k.size()), n = closed ? m : m - 1;
  auto chord = [&](int i) { return norm(k[(i + 1) % m] - k[i]); };
  std::vector<double> delta(n);
  if (p == "uniform") {
    std::fill(delta.begin(), delta.end(), 1.0);
  } else if (p == "chordal") {
    for (int i = 0; i < n; ++i) delta[i] = chord(i);
  } else if (p == "centripetal") {
    for (int i = 0; i < n; ++i) delta[i] = std::sqrt(chord(i));
  } else if (p == "foley") {
    // α̂ᵢ = min(π − αᵢ, π/2) with αᵢ the interior angle at kᵢ (atan2 form here); 0 at open ends.
    auto alphaHat = [&](int i) {
      if (!closed && (i == 0 || i == m - 1)) return 0.0;
      const V u = k[(i + m - 1) % m] - k[i], w = k[(i + 1) % m] - k[i];
      const double alpha = std::atan2(norm(cross(u, w)), dot(u, w));
      return std::min(kPi - alpha, kPi / 2);
    };
    for (int i = 0; i < n; ++i) {
      const double d = chord(i);
      double f = 1.0;
      if (closed || i > 0) {
        const double dp = chord((i + n - 1) % n);
        f += 1.5 * alphaHat(i) * dp / (dp + d);
      }
      if (closed || i + 1 < n) {
        const double dn = chord((i + 1) % n);
        f += 1.5 * alphaHat((i + 1) % m) * dn / (d + dn);
      }
      delta[i] = d * f;
    }
  } else {  // affine / nielson: ‖v‖²_M = vᵀΣ⁻¹v, Σ the covariance of the points as listed (nonsingular here).
    V mean;
    for (const V& q : k) mean = mean + q;
    mean = (1.0 / m) * mean;
    double c[3][3] = {};
    for (const V& q : k) {
      const V e = q - mean;
      const double a[3] = {e.x, e.y, e.z};
      for (int r = 0; r < 3; ++r)
        for (int s = 0; s < 3; ++s) c[r][s] += a[r] * a[s] / m;
    }
    auto metric = [&](V v) {
      if (dim == 2) {  // MATH.md's closed form.
        const double vx = c[0][0], vy = c[1][1], vxy = c[0][1];
        return (v.x * v.x * vy - 2 * v.x * v.y * vxy + v.y * v.y * vx) / (vx * vy - vxy * vxy);
      }
      // Σ⁻¹ = adj(Σ)/det(Σ); Σ is symmetric, so the adjugate is the cofactor matrix.
      const V r0{c[0][0], c[0][1], c[0][2]}, r1{c[1][0], c[1][1], c[1][2]}, r2{c[2][0], c[2][1], c[2][2]};
      const V c0 = cross(r1, r2), c1 = cross(r2, r0), c2 = cross(r0, r1);
      const double det = dot(r0, c0);
      const V inv{dot(c0, v), dot(c1, v), dot(c2, v)};
      return dot(v, inv) / det;
    };
    for (int i = 0; i < n; ++i) delta[i] = std::sqrt(metric(k[(i + 1) % m] - k[i]));
  }
  return delta;
}

std::vector<double> knotsFrom(const std::vector<double>& delta) {
  std::vector<double> t(delta.size() + 1, 0.0);
  for (size_t i = 0; i < delta.size(); ++i) t[i + 1] = t[i] + delta[i];
  return t;
}

/// Extent (bounding-box diagonal) of control points lo...hi.
double extent(const Spline& s, int lo, int hi) {
  V a = s.b[lo], c = s.b[lo];
  for (int i = lo; i <= hi; ++i) {
    a = {std::min(a.x, s.b[i].x), std::min(a.y, s.b[i].y), std::min(a.z, s.b[i].z)};
    c = {std::max(c.x, s.b[i].x), std::max(c.y, s.b[i].y), std::max(c.z, s.b[i].z)};
  }
  return norm(c - a);
}

double maxCoordinate(const Spline& s, int lo, int hi) {
  double m = 0;
  for (int i = lo; i <= hi; ++i) m = std::max(m, maxAbs(s.b[i]));
  return m;
}

/// C¹ and C² at every joint (and the closing joint 0 when closed), from MATH.md §2-3: x' = 3(b₁−b₀)/Δ,
/// x'' = 6(b₂−2b₁+b₀)/Δ². Residuals count relative to max(|x⁽ᵏ⁾⁻|, |x⁽ᵏ⁾⁺|, S/hᵏ) as check does, plus the
/// rounding already in the written coordinates (ε·|b|/Δᵏ terms; it matters with very uneven spacing).
void expectC2Oracle(const Spline& s, const std::string& what) {
  const int n = s.segments();
  std::vector<V> b = s.b;
  for (int j = s.closed ? 0 : 1; j < n; ++j) {
    const int left = j == 0 ? n - 1 : j - 1;
    const int c = j == 0 ? 3 * n : 3 * j;  // b_c ends the left segment, b_{3j} starts the right one.
    const double dl = s.delta(left), dr = s.delta(j);
    const V vl = (3.0 / dl) * (b[c] - b[c - 1]), vr = (3.0 / dr) * (b[3 * j + 1] - b[3 * j]);
    const V al = (6.0 / (dl * dl)) * (b[c] - 2.0 * b[c - 1] + b[c - 2]);
    const V ar = (6.0 / (dr * dr)) * (b[3 * j + 2] - 2.0 * b[3 * j + 1] + b[3 * j]);
    // S: the extent of both control polygons; M: their largest coordinate.
    V lo = b[3 * j], hi = b[3 * j];
    double M = 0;
    for (int q = 0; q < 4; ++q)
      for (const V& p : {b[c - q], b[3 * j + q]}) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        M = std::max(M, maxAbs(p));
      }
    const double S = norm(hi - lo);
    const double h = std::sqrt(dl * dr);
    const double tol1 = kRel * std::max({norm(vl), norm(vr), S / h}) + 8 * kEps * M * (1 / dl + 1 / dr);
    const double tol2 =
        kRel * std::max({norm(al), norm(ar), S / (h * h)}) + 32 * kEps * M * (1 / (dl * dl) + 1 / (dr * dr));
    EXPECT_LE(norm(vl - vr), tol1) << what << ": not C¹ at joint " << j << ": " << str(vl) << " vs " << str(vr);
    EXPECT_LE(norm(al - ar), tol2) << what << ": not C² at joint " << j << ": " << str(al) << " vs " << str(ar);
  }
}

/// Bessel's tangent at t₀ (MATH.md §5, written out as printed there) from t₀, t₁, t₂ and k₀, k₁, k₂.
V besselStart(double t0, double t1, double t2, V k0, V k1, V k2) {
  return (-((t2 - t0) + (t1 - t0)) / ((t2 - t0) * (t1 - t0))) * k0 + ((t2 - t0) / ((t2 - t1) * (t1 - t0))) * k1 -
         ((t1 - t0) / ((t2 - t1) * (t2 - t0))) * k2;
}
V besselEnd(double tn2, double tn1, double tn, V kn2, V kn1, V kn) {
  return (((tn - tn1) + (tn - tn2)) / ((tn - tn1) * (tn - tn2))) * kn -
         ((tn - tn2) / ((tn - tn1) * (tn1 - tn2))) * kn1 + ((tn - tn1) / ((tn1 - tn2) * (tn - tn2))) * kn2;
}

/// The end condition `name` at one end (0 start, 1 end) of an open spline with n >= 2 segments (MATH.md §5).
void expectEnd(const Spline& s, int side, const std::string& name, const std::optional<V>& tangent,
               const std::string& what) {
  SCOPED_TRACE(what + ", " + (side == 0 ? "start" : "end") + " " + name);
  const int n = s.segments();
  // Work at the start: at the end, mirror the indices (b'_i = b_{3n-i}, Δ'_i = Δ_{n-1-i}).
  auto b = [&](int i) { return side == 0 ? s.b[i] : s.b[3 * n - i]; };
  auto d = [&](int i) { return side == 0 ? s.delta(i) : s.delta(n - 1 - i); };
  const double S = extent(s, side == 0 ? 0 : 3 * n - 6, side == 0 ? 6 : 3 * n);
  const double M = maxCoordinate(s, side == 0 ? 0 : 3 * n - 6, side == 0 ? 6 : 3 * n);
  const double tol = kRel * S + 16 * kEps * M;
  if (name == "natural") {
    expectNear(b(1), 0.5 * (b(0) + b(2)), tol, "b1 = (b0+b2)/2");
  } else if (name == "clamped") {
    ASSERT_TRUE(tangent.has_value());
    // b₁ = k₀ + Δ₀/3·ẋ(t₀); at the end b₃ₙ₋₁ = kₙ − Δₙ₋₁/3·ẋ(tₙ): mirrored, the tangent changes sign.
    expectNear(b(1), b(0) + ((side == 0 ? 1 : -1) * d(0) / 3) * *tangent, tol, "clamped handle");
  } else if (name == "bessel") {
    const V p = side == 0 ? besselStart(s.t[0], s.t[1], s.t[2], s.b[0], s.b[3], s.b[6])
                          : besselEnd(s.t[n - 2], s.t[n - 1], s.t[n], s.b[3 * n - 6], s.b[3 * n - 3], s.b[3 * n]);
    expectNear(b(1), b(0) + ((side == 0 ? 1 : -1) * d(0) / 3) * p, tol, "Bessel handle");
  } else if (name == "quadratic") {
    expectNear(b(0) - 3.0 * b(1) + 3.0 * b(2) - b(3), V{}, tol, "b0 - 3b1 + 3b2 - b3 = 0");
  } else if (name == "not-a-knot") {
    // x''' continuous at t₁: (b₃ − 3b₂ + 3b₁ − b₀)/Δ₀³ = (b₆ − 3b₅ + 3b₄ − b₃)/Δ₁³ (the factor 6 cancels).
    const double d0 = d(0), d1 = d(1);
    const V l = (1 / (d0 * d0 * d0)) * (b(3) - 3.0 * b(2) + 3.0 * b(1) - b(0));
    const V r = (1 / (d1 * d1 * d1)) * (b(6) - 3.0 * b(5) + 3.0 * b(4) - b(3));
    const double h3 = std::pow(d0 * d1, 1.5);
    expectNear(l, r,
               kRel * std::max({norm(l), norm(r), S / h3}) + 64 * kEps * M * (1 / (d0 * d0 * d0) + 1 / (d1 * d1 * d1)),
               "x''' continuous at the first interior knot");
  } else {
    ADD_FAILURE() << "unknown end condition in the test: " << name;
  }
}

/// The two end conditions of an `--end` value ("bessel" or "bessel,clamped"), aliases resolved.
std::pair<std::string, std::string> ends(const std::string& e) {
  auto canonical = [](std::string s) { return s == "not_a_knot" ? std::string("not-a-knot") : s; };
  const auto comma = e.find(',');
  if (comma == std::string::npos) return {canonical(e), canonical(e)};
  return {canonical(e.substr(0, comma)), canonical(e.substr(comma + 1))};
}

/// Everything checkable on one fit of `data` under (param, end, closed): shape, knots, end conditions, C².
std::optional<Spline> expectFit(const ProcessResult& r, const Data& data, const std::string& param,
                                const std::string& end, bool closed, const std::string& what) {
  auto s = expectSpline(r, data.points, data.dim, closed, what);
  if (!s) return s;
  expectKnots(*s, knotsFrom(expectedIntervals(data.points, param, closed, data.dim)), what + ": knots of " + param);
  if (!closed) {
    const auto [e0, e1] = ends(end);
    expectEnd(*s, 0, e0, data.startTangent, what);
    expectEnd(*s, 1, e1, data.endTangent, what);
  }
  expectC2Oracle(*s, what);
  return s;
}

/// check's report on a spline: exit 0 and C = 2 (and G = 2) at every joint listed, C = G = −1 at `gaps`.
void expectCheckReport(const ProcessResult& r, const std::vector<int>& joints, const std::set<int>& gaps,
                       const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(r.exitCode, 0) << describe(r);
  EXPECT_EQ(r.err, "") << describe(r);
  json report;
  try {
    report = json::parse(r.out);
  } catch (const json::exception& e) {
    FAIL() << "check's output is not JSON: " << e.what() << "\n" << describe(r);
  }
  ASSERT_TRUE(report.is_object() && report.contains("joints") && report["joints"].is_array()) << r.out;
  const json& js = report["joints"];
  ASSERT_EQ(js.size(), joints.size()) << r.out;
  for (size_t i = 0; i < joints.size(); ++i) {
    EXPECT_EQ(js[i]["index"], joints[i]) << js[i].dump();
    const int want = gaps.count(joints[i]) ? -1 : 2;
    EXPECT_EQ(js[i]["C"], want) << js[i].dump();
    EXPECT_EQ(js[i]["G"], want) << js[i].dump();
  }
}

std::vector<int> jointIndices(int segments, bool closed) {
  std::vector<int> j;
  for (int i = closed ? 0 : 1; i < segments; ++i) j.push_back(i);
  return j;
}

/// An input or usage error: exit 2, stdout empty, exactly one line on stderr beginning with "fit:" (and
/// containing `needle` when given).
void expectFitError(const ProcessResult& r, const std::string& what, const std::string& needle = "") {
  EXPECT_EQ(r.exitCode, 2) << what << "\n" << describe(r);
  EXPECT_EQ(r.out, "") << what << "\n" << describe(r);
  EXPECT_EQ(r.err.rfind("fit:", 0), 0u) << what << "\n" << describe(r);
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << what << "\n" << describe(r);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << "\n" << describe(r);
  if (!needle.empty()) {
    EXPECT_NE(r.err.find(needle), std::string::npos) << what << ": wants '" << needle << "'\n" << describe(r);
  }
}

const std::vector<std::string> kParams = {"uniform", "chordal", "centripetal", "foley", "affine", "nielson"};
const std::vector<std::string> kEnds = {"natural",    "bessel",    "clamped",       "not-a-knot",
                                        "not_a_knot", "quadratic", "bessel,clamped"};

// ---------------------------------------------------------------------------------------------------------
// Help.

TEST(FitCliHelp, VerbHelpPrintsUsageOnStdout) {
  const auto results = runAll({fitJob({dataFile("pts_2d.json"), "--help"})});
  for (const auto& r : results) {
    EXPECT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_EQ(r.err, "") << describe(r);
    EXPECT_EQ(r.out.rfind("usage: continuum fit", 0), 0u) << describe(r);
    for (const char* word : {"--param", "--end", "--closed", "--open"})
      EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << describe(r);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Shape and hand-derived values.

TEST(FitCliShape, OpenDefaultFromFileDashAndStdin) {
  // Chords |(3,4)| = 5, |(0,6)| = 6, |(8,6)| = 10: chordal knots 0, 5, 11, 21 (cumulative chord lengths, exact).
  // 4 points, open: 3 segments, 10 control points. Default end: natural, b1 = (b0+b2)/2 and b8 = (b7+b9)/2.
  // FILE, `-` and no FILE (stdin) give the same bytes.
  const std::string text = readFile(dataFile("pts_2d.json"));
  const Data d = parseData(text);
  const auto results = runAll({fitJob({dataFile("pts_2d.json")}), fitJob({"-"}, text), fitJob({}, text)});
  const auto s = expectSpline(results[0], d.points, 2, false, "default fit");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->t, (std::vector<double>{0, 5, 11, 21}));
  expectEnd(*s, 0, "natural", std::nullopt, "default");
  expectEnd(*s, 1, "natural", std::nullopt, "default");
  expectC2Oracle(*s, "default");
  EXPECT_EQ(results[1].out, results[0].out) << "FILE -\n" << describe(results[1]);
  EXPECT_EQ(results[2].out, results[0].out) << "no FILE\n" << describe(results[2]);
}

TEST(FitCliShape, ClosedThreeDimensional) {
  // A rectangle in 3D: chords 5, 12, 5 and the closing chord 12: knots 0, 5, 17, 22, 34 (t_m closes the curve).
  // 4 points closed: 4 segments, 13 control points, b12 = b0.
  const std::string in = R"({"points": [[0, 0, 0], [3, 4, 0], [3, 4, 12], [0, 0, 12]], "closed": true})";
  const Data d = parseData(in);
  const auto r = fit({"-"}, in);
  const auto s = expectSpline(r, d.points, 3, true, "closed 3D");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->t, (std::vector<double>{0, 5, 17, 22, 34}));
  expectC2Oracle(*s, "closed 3D");
}

TEST(FitCliValues, TwoPoints) {
  // k0 = (1,2), k1 = (4,6), chord 5, knots 0, 5.
  // Natural (default): the straight segment b1 = (2k0+k1)/3 = (2, 10/3), b2 = (k0+2k1)/3 = (3, 14/3); Bessel,
  // not-a-knot and quadratic give that same segment by convention (MATH.md §5).
  // Clamped, v0 = (3,0), v1 = (0,3) on k0 = (0,0), k1 = (3,4), Δ = 5: the Hermite cubic b1 = k0 + 5/3·v0 = (5,0),
  // b2 = k1 − 5/3·v1 = (3,−1). Clamped start, natural end: b1 = (5,0) and x''(t1) = 0 ⇔ b2 = (b1+b3)/2 = (4,2).
  const std::string line = R"({"points": [[1, 2], [4, 6]]})";
  const std::string hermite = R"({"points": [[0, 0], [3, 4]], "start_tangent": [3, 0], "end_tangent": [0, 3]})";
  const auto results =
      runAll({fitJob({}, line), fitJob({"--end", "bessel,quadratic"}, line), fitJob({"--end", "not-a-knot"}, line),
              fitJob({"--end", "clamped"}, hermite), fitJob({"--end", "clamped,natural"}, hermite)});
  const std::vector<V> straight = {{1, 2}, {2, 10.0 / 3}, {3, 14.0 / 3}, {4, 6}};
  for (int i = 0; i < 3; ++i) {
    const auto s = expectSpline(results[i], {{1, 2}, {4, 6}}, 2, false, "two points #" + std::to_string(i));
    ASSERT_TRUE(s);
    EXPECT_EQ(s->t, (std::vector<double>{0, 5}));
    expectPoints(*s, straight, "straight segment #" + std::to_string(i));
  }
  const auto h = expectSpline(results[3], {{0, 0}, {3, 4}}, 2, false, "Hermite");
  ASSERT_TRUE(h);
  expectPoints(*h, {{0, 0}, {5, 0}, {3, -1}, {3, 4}}, "Hermite cubic");
  const auto hn = expectSpline(results[4], {{0, 0}, {3, 4}}, 2, false, "clamped,natural");
  ASSERT_TRUE(hn);
  expectPoints(*hn, {{0, 0}, {5, 0}, {4, 2}, {3, 4}}, "clamped start, natural end");
}

TEST(FitCliValues, ThreePointsBesselQuadraticNotAKnotGiveTheParabola) {
  // (0,0), (1,1), (2,4) on uniform knots 0, 1, 2 lie on x = t, y = t². Its Bezier points (b = k ± 1/3·x'):
  // [0,1]: (0,0), (1/3,0), (2/3,1/3), (1,1); [1,2]: (4/3,5/3), (5/3,8/3), (2,4). Bessel and quadratic ends give
  // the parabola by themselves, not-a-knot by convention (MATH.md §5).
  const std::string in = R"({"points": [[0, 0], [1, 1], [2, 4]], "parameterization": "uniform"})";
  const auto results = runAll({fitJob({"--end", "bessel,quadratic"}, in), fitJob({"--end", "not-a-knot"}, in)});
  const std::vector<V> parabola = {
      {0, 0}, {1.0 / 3, 0}, {2.0 / 3, 1.0 / 3}, {1, 1}, {4.0 / 3, 5.0 / 3}, {5.0 / 3, 8.0 / 3}, {2, 4}};
  for (size_t i = 0; i < results.size(); ++i) {
    const auto s = expectSpline(results[i], {{0, 0}, {1, 1}, {2, 4}}, 2, false, "parabola #" + std::to_string(i));
    ASSERT_TRUE(s);
    EXPECT_EQ(s->t, (std::vector<double>{0, 1, 2}));
    expectPoints(*s, parabola, "parabola #" + std::to_string(i));
  }
}

TEST(FitCliValues, ParameterizationsByHand) {
  // Centripetal: chords 1, 4, 9 → Δ = 1, 2, 3, knots 0, 1, 3, 6.
  // The rectangle (0,0), (4,0), (4,2), (0,2): chords 4, 2, 4, right angles at k1 and k2 (α̂ = π/2).
  //   Foley: Δ0 = 4(1 + 3/2·π/2·2/6) = 4 + π, Δ1 = 2(1 + 2·3/2·π/2·4/6) = 2 + 2π, Δ2 = 4 + π.
  //   Affine: mean (2,1), Vx = 4, Vy = 1, Vxy = 0: ‖(x,y)‖²_M = x²/4 + y², every Δ = 2: knots 0, 2, 4, 6.
  const std::string centripetal = R"({"points": [[0, 0], [1, 0], [1, 4], [10, 4]]})";
  const std::string rectangle = R"({"points": [[0, 0], [4, 0], [4, 2], [0, 2]]})";
  const auto results = runAll({fitJob({"--param", "centripetal"}, centripetal), fitJob({"--param", "foley"}, rectangle),
                               fitJob({"--param", "affine"}, rectangle)});
  const auto c = expectSpline(results[0], parseData(centripetal).points, 2, false, "centripetal");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->t, (std::vector<double>{0, 1, 3, 6}));
  const auto pts = parseData(rectangle).points;
  const auto f = expectSpline(results[1], pts, 2, false, "foley");
  ASSERT_TRUE(f);
  expectKnots(*f, {0, 4 + kPi, 6 + 3 * kPi, 10 + 4 * kPi}, "foley");
  const auto a = expectSpline(results[2], pts, 2, false, "affine");
  ASSERT_TRUE(a);
  expectKnots(*a, {0, 2, 4, 6}, "affine");
}

TEST(FitCliValues, ExplicitKnotsAreEchoedVerbatim) {
  // The knots' exact doubles come back (shortest round-trip text), also when they do not start at 0, and the
  // result is still C² on them (check). Closed: one knot per point + 1.
  const std::string open = R"({"points": [[0, 0], [1, 0], [1, 1]], "knots": [0, 0.1, 0.30000000000000004]})";
  const std::string closed = R"({"points": [[0, 0], [2, 0], [1, 2]], "closed": true, "knots": [10, 10.5, 12, 12.25]})";
  auto results = runAll({fitJob({"-"}, open), fitJob({}, closed)});
  const auto o = expectSpline(results[0], parseData(open).points, 2, false, "explicit knots", false);
  ASSERT_TRUE(o);
  ASSERT_EQ(o->t.size(), 3u);
  EXPECT_EQ(o->t[0], 0.0);
  EXPECT_EQ(o->t[1], 0.1);
  EXPECT_EQ(o->t[2], 0.30000000000000004);
  EXPECT_NE(o->t[2], 0.3);
  EXPECT_NE(results[0].out.find("0.30000000000000004"), std::string::npos) << results[0].out;
  const auto c = expectSpline(results[1], parseData(closed).points, 2, true, "explicit closed knots", false);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->t, (std::vector<double>{10, 10.5, 12, 12.25}));
  expectC2Oracle(*o, "explicit knots");
  expectC2Oracle(*c, "explicit closed knots");
  const auto checks = runAll({Job{{"check"}, results[0].out}, Job{{"check", "-"}, results[1].out}});
  expectCheckReport(checks[0], {1}, {}, "check of explicit knots");
  expectCheckReport(checks[1], {0, 1, 2}, {}, "check of explicit closed knots");
}

TEST(FitCliValues, CollinearPointsGiveControlPointsOnTheLine) {
  // Points s·(3,4) + (1,1) for s = 0, 1, 3, 2, 7 (the run doubles back): every coordinate of the spline is an
  // affine function of one scalar spline, so every control point lies on the line, for any knots and for end
  // tangents along it. Affine on collinear data: the pseudo-inverse keeps the line's variance 146 (positions
  // 0, 5, 15, 10, 35 along it, mean 13): Δ = chord/√146. Closed in 3D: s·(1,2,2), s = 0, 1, 3, 2.
  const std::string in =
      R"({"points": [[1, 1], [4, 5], [10, 13], [7, 9], [22, 29]], "start_tangent": [6, 8], "end_tangent": [-3, -4]})";
  const std::string in3 = R"({"points": [[0, 0, 0], [1, 2, 2], [3, 6, 6], [2, 4, 4]]})";
  const std::vector<std::vector<std::string>> runs = {
      {"--param", "foley", "--end", "bessel"}, {"--param", "centripetal", "--end", "clamped"}, {"--param", "affine"}};
  std::vector<Job> jobs;
  for (const auto& a : runs) jobs.push_back(fitJob(a, in));
  jobs.push_back(fitJob({"--closed"}, in3));
  const auto results = runAll(jobs);
  const Data d = parseData(in), d3 = parseData(in3);
  for (size_t i = 0; i < results.size(); ++i) {
    const bool closed = i + 1 == results.size();
    const std::string what = describe(jobs[i]);
    const auto s = expectSpline(results[i], closed ? d3.points : d.points, closed ? 3 : 2, closed, what);
    if (!s) continue;
    const V origin = closed ? V{} : V{1, 1}, dir = closed ? V{1, 2, 2} : V{3, 4};
    for (size_t k = 0; k < s->b.size(); ++k) {
      const V off = s->b[k] - origin;
      EXPECT_LE(norm(cross(off, dir)), kNum * norm(dir) * (1 + norm(off)))
          << what << ": b_" << k << " = " << str(s->b[k]) << " is off the line";
    }
    expectC2Oracle(*s, what);
    if (i == 2) {
      const double r = std::sqrt(146.0);
      expectKnots(*s, {0, 5 / r, 15 / r, 20 / r, 45 / r}, "affine on collinear data");
    }
  }
}

TEST(FitCliValues, CoincidentConsecutivePointsAreAcceptedUnderUniform) {
  // Uniform knots ignore the geometry, so a repeated point is just a knot with a velocity through it
  // (MATH.md §6 makes coincidence an error only for the other parameterizations). Open and closed.
  const std::string open = R"({"points": [[0, 0], [1, 0], [1, 0], [2, 1]], "parameterization": "uniform"})";
  const std::string closed = R"({"points": [[0, 0], [1, 0], [1, 0], [0, 1]], "closed": true})";
  const auto results = runAll({fitJob({}, open), fitJob({"--param", "uniform"}, closed)});
  const auto o = expectSpline(results[0], parseData(open).points, 2, false, "uniform, repeated point");
  const auto c = expectSpline(results[1], parseData(closed).points, 2, true, "uniform closed, repeated point");
  ASSERT_TRUE(o && c);
  EXPECT_EQ(o->t, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(c->t, (std::vector<double>{0, 1, 2, 3, 4}));
  expectC2Oracle(*o, "uniform, repeated point");
  expectC2Oracle(*c, "uniform closed, repeated point");
}

// ---------------------------------------------------------------------------------------------------------
// fit | check: C = 2 at every joint.

TEST(FitCliPipe, EveryParameterizationTimesEveryEndConditionOpen) {
  // 6 parameterization names x 7 end specifications (aliases and a mixed pair included) on 6 points, 2D or 3D
  // in a checkerboard (each parameterization and each end condition sees both; an alias and its name share the
  // dimension so their outputs must be identical bytes). Every output: shape, knots (MATH.md §6), both end
  // conditions (MATH.md §5) and C² (§3), re-derived here. Then `check`: the literal pipe for one combination per
  // end specification, and all 42 at once per dimension (laid end to end in segments form: the seams between two
  // fits are gaps, every other joint C = 2).
  const Data data[2] = {loadData("sweep_2d.json"), loadData("sweep_3d.json")};
  const std::string files[2] = {dataFile("sweep_2d.json"), dataFile("sweep_3d.json")};
  auto canonicalIndex = [](const std::vector<std::string>& names, const std::string& name) {
    const std::string c = name == "nielson" ? "affine" : name == "not_a_knot" ? "not-a-knot" : name;
    int k = 0;
    for (const auto& n : names) {
      if (n == "nielson" || n == "not_a_knot") continue;
      if (n == c) return k;
      ++k;
    }
    return -1;
  };
  struct Combo {
    std::string param, end;
    int dim;
  };
  std::vector<Combo> combos;
  std::vector<Job> jobs;
  for (const auto& p : kParams)
    for (const auto& e : kEnds) {
      const int dimIndex = (canonicalIndex(kParams, p) + canonicalIndex(kEnds, e)) % 2;
      combos.push_back({p, e, dimIndex});
      jobs.push_back(fitJob({files[dimIndex], "--param", p, "--end", e}));
    }
  const auto results = runAll(jobs);

  std::vector<Spline> byDim[2];
  std::vector<Job> pipes;
  std::vector<int> pipeSegments;
  for (size_t i = 0; i < combos.size(); ++i) {
    const Combo& c = combos[i];
    const std::string what = describe(jobs[i]);
    const auto s = expectFit(results[i], data[c.dim], c.param, c.end, false, what);
    if (!s) continue;
    byDim[c.dim].push_back(*s);
    // Literal pipes for natural, clamped, not_a_knot and bessel,clamped, each with another parameterization.
    const size_t e = i % kEnds.size(), p = i / kEnds.size();
    if (e % 2 == 0 && p == e / 2 + 1) {
      pipes.push_back(Job{{"check"}, results[i].out});
      pipeSegments.push_back(s->segments());
    }
    for (size_t k = 0; k < i; ++k) {
      const bool aliasPair = canonicalIndex(kParams, combos[k].param) == canonicalIndex(kParams, c.param) &&
                             canonicalIndex(kEnds, combos[k].end) == canonicalIndex(kEnds, c.end);
      if (aliasPair) {
        EXPECT_EQ(results[k].out, results[i].out) << what << " vs " << describe(jobs[k]);
      }
    }
  }
  EXPECT_EQ(pipes.size(), 4u);
  // Segments form: segment s of fit f on [t_s + T_f, t_{s+1} + T_f], T_f the end of the previous fits. The knots
  // here are O(10) and their sums O(1e3), so the shift costs ~1e-13 relative in Δ, far below check's 1e-8.
  std::vector<int> batchJoints[2];
  std::set<int> batchSeams[2];
  for (int dim = 0; dim < 2; ++dim) {
    json knots = json::array({0.0}), segments = json::array();
    double offset = 0;
    int count = 0;
    for (const Spline& s : byDim[dim]) {
      if (count > 0) batchSeams[dim].insert(count);
      for (int k = 0; k < s.segments(); ++k) {
        json seg = json::array();
        for (int q = 0; q < 4; ++q) {
          const V v = s.b[3 * k + q];
          seg.push_back(dim == 0 ? json::array({v.x, v.y}) : json::array({v.x, v.y, v.z}));
        }
        segments.push_back(seg);
        knots.push_back(offset + s.t[k + 1]);
        if (count > 0) batchJoints[dim].push_back(count);
        ++count;
      }
      offset += s.t.back();
    }
    const json batch = {{"knots", knots}, {"segments", segments}, {"closed", false}};
    pipes.push_back(Job{{"check", "-"}, batch.dump()});
  }
  const auto checks = runAll(pipes);
  for (size_t i = 0; i < pipeSegments.size(); ++i)
    expectCheckReport(checks[i], jointIndices(pipeSegments[i], false), {}, "fit | check #" + std::to_string(i));
  for (int dim = 0; dim < 2; ++dim)
    expectCheckReport(checks[pipeSegments.size() + dim], batchJoints[dim], batchSeams[dim],
                      std::string("all open fits at once in ") + (dim == 0 ? "2D" : "3D"));
}

TEST(FitCliPipe, ClosedEveryParameterization) {
  // Closed: each parameterization in 2D or 3D (alternating), end conditions ignored; fit | check reports C = 2 at
  // joints 0 (the closing one) ... m−1.
  const Data data[2] = {loadData("sweep_2d.json"), loadData("sweep_3d.json")};
  const std::string files[2] = {dataFile("sweep_2d.json"), dataFile("sweep_3d.json")};
  std::vector<Job> jobs;
  for (size_t p = 0; p < kParams.size(); ++p) jobs.push_back(fitJob({files[p % 2], "--closed", "--param", kParams[p]}));
  const auto results = runAll(jobs);
  std::vector<Job> checks;
  for (size_t p = 0; p < kParams.size(); ++p) {
    const auto s = expectFit(results[p], data[p % 2], kParams[p], "", true, describe(jobs[p]));
    checks.push_back(Job{{"check"}, s ? results[p].out : ""});
  }
  const auto reports = runAll(checks);
  for (size_t p = 0; p < kParams.size(); ++p)
    expectCheckReport(reports[p], jointIndices(6, true), {}, "closed " + describe(jobs[p]));
}

TEST(FitCliPipe, VeryUnevenSpacing) {
  // Steps of 1e-3, 1e-2, ..., 1e3, then 1 and 1e-3 again (neighbouring intervals 1000 times apart), turning by
  // right angles, 2D and 3D. A correct fit has relative C² residuals up to ~1e-8 here (FORMAT.md `check`);
  // check's floors must still call every joint C². Open with rotating end conditions, and closed.
  const Data data[2] = {loadData("uneven_2d.json"), loadData("uneven_3d.json")};
  const std::string files[2] = {dataFile("uneven_2d.json"), dataFile("uneven_3d.json")};
  struct Case {
    int dim;
    std::string param, end;
    bool closed;
  };
  const std::vector<Case> cases = {
      {0, "chordal", "natural", false},  {1, "centripetal", "bessel,clamped", false},
      {0, "foley", "not-a-knot", false}, {1, "affine", "quadratic", false},
      {0, "chordal", "", true},          {1, "foley", "", true},
  };

  std::vector<Job> jobs;
  for (const auto& c : cases) {
    Job j = fitJob({files[c.dim], "--param", c.param});
    if (c.closed) {
      j.args.push_back("--closed");
    } else {
      j.args.insert(j.args.end(), {"--end", c.end});
    }
    jobs.push_back(j);
  }
  const auto results = runAll(jobs);
  std::vector<Job> checks;
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto s =
        expectFit(results[i], data[cases[i].dim], cases[i].param, cases[i].end, cases[i].closed, describe(jobs[i]));
    checks.push_back(Job{{"check", "-"}, s ? results[i].out : ""});
  }
  const auto reports = runAll(checks);
  for (size_t i = 0; i < cases.size(); ++i)
    expectCheckReport(reports[i], jointIndices(cases[i].closed ? 10 : 9, cases[i].closed), {}, describe(jobs[i]));
}

TEST(FitCliPipe, ValidInputNearTheLimitStaysReadableByCheck) {
  // FORMAT.md: ±1e15 is valid input, and fit's output is check's input, so `fit | check` reports C = 2. Chords of
  // 2e15 give knots beyond 1e15 (and a natural spline overshoots the points), which check refuses as input. fit
  // must then either refuse the input itself (exit 2, one "fit:" line) or write what check accepts.
  const std::string in = R"({"points": [[-1e15, 0], [1e15, 0], [1e15, 1e15], [-1e15, 1e15]]})";
  const auto r = fit({}, in);
  if (r.exitCode == 2) {
    expectFitError(r, "input whose fit leaves check's range");
    return;
  }
  ASSERT_EQ(r.exitCode, 0) << describe(r);
  expectCheckReport(run({"check"}, r.out), {1, 2}, {}, "fit | check at the limit of valid input");
}

// ---------------------------------------------------------------------------------------------------------
// Precedence: flag > file field > default.

TEST(FitCliPrecedence, ParameterizationAndKnots) {
  // Chordal knots of pts_2d are 0, 5, 11, 21, uniform 0, 1, 2, 3, centripetal 0, √5, √5+√6, √5+√6+√10.
  const std::string base = R"("points": [[0, 0], [3, 4], [3, 10], [11, 16]])";
  const std::string withKnots = "{" + base + R"(, "parameterization": "uniform", "knots": [0, 1, 5, 6]})";
  const std::string fileUniform = "{" + base + R"(, "parameterization": "uniform"})";
  const std::string badKnots = "{" + base + R"(, "knots": [0, 1]})";
  const auto results = runAll({
      fitJob({}, withKnots),                            // the file's knots win over its parameterization
      fitJob({"--param", "chordal"}, withKnots),        // --param discards the knots and beats the file's field
      fitJob({"--param=centripetal", "-"}, withKnots),  // --param=P form
      fitJob({}, fileUniform),                          // file field beats the default
      fitJob({"--param", "uniform"}, badKnots),         // discarded knots are not used, so not validated
  });
  const auto pts = parseData(withKnots).points;
  const std::vector<std::vector<double>> want = {
      {0, 1, 5, 6},
      {0, 5, 11, 21},
      {0, std::sqrt(5.0), std::sqrt(5.0) + std::sqrt(6.0), std::sqrt(5.0) + std::sqrt(6.0) + std::sqrt(10.0)},
      {0, 1, 2, 3},
      {0, 1, 2, 3}};
  for (size_t i = 0; i < results.size(); ++i) {
    const auto s = expectSpline(results[i], pts, 2, false, "precedence #" + std::to_string(i));
    if (s) expectKnots(*s, want[i], "precedence #" + std::to_string(i));
  }
}

TEST(FitCliPrecedence, EndConditions) {
  const std::string base = R"("points": [[0, 0], [3, 4], [3, 10], [11, 16]])";
  const std::string fileEnds = "{" + base + R"(, "end": ["bessel", "not_a_knot"]})";
  const std::string clampedFile = "{" + base + R"(, "end": ["clamped", "quadratic"], "start_tangent": [1, 0],
      "end_tangent": [1, 2, 3]})";
  const std::string clampedNoTangents = "{" + base + R"(, "end": "clamped"})";
  struct Case {
    Job job;
    std::string e0, e1;
  };
  const std::vector<Case> cases = {
      {fitJob({}, fileEnds), "bessel", "not-a-knot"},                              // file beats the default
      {fitJob({"--end=natural,bessel"}, clampedNoTangents), "natural", "bessel"},  // flag: no tangents needed
      {fitJob({}, clampedFile), "clamped", "quadratic"},  // the end tangent (wrong dimension) is ignored: not clamped
      {fitJob({"--end", "clamped,natural"}, clampedFile), "clamped", "natural"},
  };
  std::vector<Job> jobs;
  for (const auto& c : cases) jobs.push_back(c.job);
  const auto results = runAll(jobs);
  const Data d = parseData("{" + base + "}");
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string what = describe(jobs[i]);
    const auto s = expectSpline(results[i], d.points, 2, false, what);
    if (!s) continue;
    EXPECT_EQ(s->t, (std::vector<double>{0, 5, 11, 21})) << what;
    expectEnd(*s, 0, cases[i].e0, V{1, 0}, what);
    expectEnd(*s, 1, cases[i].e1, std::nullopt, what);
  }
}

TEST(FitCliPrecedence, ClosedOpenAndIgnoredFields) {
  // Closed knots: the chords 5, 6, 10 and the closing chord √(11² + 16²) = √377.
  const std::string base = R"("points": [[0, 0], [3, 4], [3, 10], [11, 16]])";
  const std::string fileClosed = "{" + base + R"(, "closed": true})";
  const std::string fileOpen = "{" + base + R"(, "closed": false})";
  const std::string closedClamped = "{" + base + R"(, "closed": true, "end": "clamped"})";
  const std::string plain = "{" + base + "}";
  const std::string tangents = "{" + base + R"(, "start_tangent": [1, 2, 3], "end_tangent": [100, -100]})";
  const auto results = runAll({
      fitJob({}, fileClosed),                           // 0: file closed
      fitJob({"--open"}, fileClosed),                   // 1: --open beats the file
      fitJob({"--closed"}, fileOpen),                   // 2: --closed beats the file
      fitJob({}, closedClamped),                        // 3: end ignored when closed (no tangents needed)
      fitJob({"--closed", "--end", "clamped"}, plain),  // 4: also the flag's end
      fitJob({}, tangents),                             // 5: tangents ignored with natural ends
      fitJob({"--closed", "--open"}, plain),            // 6, 7: both flags
      fitJob({"--open", "--closed"}, plain),
  });
  const auto pts = parseData(plain).points;
  const auto closed = expectSpline(results[0], pts, 2, true, "file closed");
  ASSERT_TRUE(closed);
  expectKnots(*closed, {0, 5, 11, 21, 21 + std::sqrt(377.0)}, "closed chordal knots");
  expectC2Oracle(*closed, "file closed");
  const auto open = expectSpline(results[1], pts, 2, false, "--open over file closed");
  ASSERT_TRUE(open);
  EXPECT_EQ(open->t, (std::vector<double>{0, 5, 11, 21}));
  expectEnd(*open, 0, "natural", std::nullopt, "--open over file closed");
  expectEnd(*open, 1, "natural", std::nullopt, "--open over file closed");
  expectSpline(results[2], pts, 2, true, "--closed over file open");
  EXPECT_EQ(results[2].out, results[0].out);
  expectSpline(results[3], pts, 2, true, "closed with a clamped end in the file");
  EXPECT_EQ(results[3].out, results[0].out) << "end is ignored for closed curves";
  expectSpline(results[4], pts, 2, true, "--closed --end clamped");
  EXPECT_EQ(results[4].out, results[0].out) << "end is ignored for closed curves";
  expectSpline(results[5], pts, 2, false, "tangents with natural ends");
  EXPECT_EQ(results[5].out, results[1].out) << "tangents are ignored with non-clamped ends";
  // Both flags: FORMAT.md's synopsis offers `--closed | --open` as alternatives and does not say more. Either
  // reading is consistent: a usage error whatever the order, or the last flag wins.
  if (results[6].exitCode == 2) {
    expectFitError(results[6], "--closed --open");
    expectFitError(results[7], "--open --closed");
  } else {
    expectSpline(results[6], pts, 2, false, "--closed --open");
    EXPECT_EQ(results[6].out, results[1].out) << "--closed --open: the last flag wins";
    expectSpline(results[7], pts, 2, true, "--open --closed");
    EXPECT_EQ(results[7].out, results[0].out) << "--open --closed: the last flag wins";
  }
}

// ---------------------------------------------------------------------------------------------------------
// Errors: exit 2, nothing on stdout, one line on stderr beginning with "fit:".

struct BadRun {
  const char* what;
  std::vector<std::string> args;
  std::string input;
  std::string needle = "";
};

void expectErrors(const std::vector<BadRun>& cases) {
  std::vector<Job> jobs;
  for (const auto& c : cases) jobs.push_back(fitJob(c.args, c.input));
  const auto results = runAll(jobs);
  for (size_t i = 0; i < cases.size(); ++i) expectFitError(results[i], cases[i].what, cases[i].needle);
}

TEST(FitCliErrors, PointsAndGeometry) {
  expectErrors({
      {"one point", {}, R"({"points": [[1, 2]]})"},
      {"closed, two points", {"--closed"}, R"({"points": [[0, 0], [1, 0]]})"},
      {"closed, three points but two distinct (uniform: not a coincidence error)",
       {"--param", "uniform"},
       R"({"points": [[0, 0], [1, 0], [1, 0]], "closed": true})"},
      {"closed input repeating its first point",
       {},
       R"({"points": [[0, 0], [1, 0], [1, 1], [0, 0]], "closed": true})",
       "fit: closed input repeats its first point; list each knot once\n"},
      {"closed input repeating its first point within 1e-14 of the extent, closed by the flag",
       {"--closed", "--param", "uniform"},
       R"({"points": [[0, 0], [1, 0], [1, 1], [1e-15, 0]]})",
       "fit: closed input repeats its first point; list each knot once\n"},
      {"chordal, points 2 and 3 coincide",
       {},
       R"({"points": [[0, 0], [1, 0], [2, 1], [2, 1], [3, 3]]})",
       "points 2 and 3 coincide"},
      {"foley 3D, points 1 and 2 coincide",
       {"--param", "foley"},
       R"({"points": [[0, 0, 0], [1, 0, 1], [1, 0, 1], [2, 2, 2]]})",
       "points 1 and 2 coincide"},
      {"affine, points 3 and 4 coincide",
       {"--param=affine"},
       R"({"points": [[0, 0], [1, 0], [1, 1], [0, 2], [0, 2]]})",
       "points 3 and 4 coincide"},
      {"closed chordal, points 1 and 2 coincide",
       {},
       R"({"points": [[0, 0], [1, 0], [1, 0], [0, 1]], "closed": true})",
       "points 1 and 2 coincide"},
      {"mixed 2D/3D", {}, R"({"points": [[0, 0], [1, 0, 0], [1, 1]]})"},
  });
}

TEST(FitCliErrors, NonFiniteNumbers) {
  expectErrors({
      {"NaN in points", {}, R"({"points": [[0, 0], [NaN, 1]]})"},
      {"1e400 in points", {}, R"({"points": [[0, 0], [1e400, 1]]})"},
      {"null in points", {}, R"({"points": [[0, 0], [1, null], [2, 0]]})"},
      {"-1.5e15 in 3D points", {}, R"({"points": [[0, 0, 0], [1, 1, -1.5e15]]})"},
      {"null in knots", {}, R"({"points": [[0, 0], [1, 1], [2, 0]], "knots": [0, null, 2]})"},
      {"1e16 in knots", {}, R"({"points": [[0, 0], [1, 1]], "knots": [0, 1e16]})"},
      {"NaN in a clamped tangent",
       {"--end", "clamped"},
       R"({"points": [[0, 0], [1, 1]], "start_tangent": [NaN, 0], "end_tangent": [1, 0]})"},
      {"null in a clamped tangent",
       {"--end", "clamped"},
       R"({"points": [[0, 0], [1, 1]], "start_tangent": [1, 0], "end_tangent": [1, null]})"},
      {"1e400 in a 3D tangent",
       {"--end", "natural,clamped"},
       R"({"points": [[0, 0, 0], [1, 1, 1]], "end_tangent": [0, 0, 1e400]})"},
  });
}

TEST(FitCliErrors, NamesTangentsAndKnots) {
  const std::string pts = R"("points": [[0, 0], [1, 0], [1, 1]])";
  expectErrors({
      {"unknown parameterization in the file", {}, "{" + pts + R"(, "parameterization": "chebyshev"})", "chebyshev"},
      {"unknown parameterization on the command line", {"--param", "chebyshev"}, "{" + pts + "}", "chebyshev"},
      {"unknown end condition in the file", {}, "{" + pts + R"(, "end": "periodic"})", "periodic"},
      {"unknown end condition in the file's pair", {}, "{" + pts + R"(, "end": ["natural", "free"]})", "free"},
      {"unknown end condition on the command line", {"--end", "periodic"}, "{" + pts + "}", "periodic"},
      {"unknown second end on the command line", {"--end=natural,free"}, "{" + pts + "}", "free"},
      {"clamped start without start_tangent",
       {"--end", "clamped"},
       "{" + pts + R"(, "end_tangent": [1, 0]})",
       "start_tangent"},
      {"clamped end without end_tangent",
       {},
       "{" + pts + R"(, "end": ["natural", "clamped"], "start_tangent": [1, 0]})",
       "end_tangent"},
      {"a 3D tangent for 2D points",
       {"--end", "clamped"},
       "{" + pts + R"(, "start_tangent": [1, 0, 0], "end_tangent": [1, 0]})",
       "start_tangent"},
      {"a 2D tangent for 3D points",
       {"--end", "clamped"},
       R"({"points": [[0, 0, 0], [1, 1, 1]], "start_tangent": [1, 0, 0], "end_tangent": [1, 0]})",
       "end_tangent"},
      {"too few knots", {}, "{" + pts + R"(, "knots": [0, 1]})"},
      {"closed: the open count of knots", {"--closed"}, "{" + pts + R"(, "knots": [0, 1, 2]})"},
      {"knots not increasing", {}, "{" + pts + R"(, "knots": [0, 2, 1]})"},
  });
}

TEST(FitCliErrors, DocumentsOptionsAndFiles) {
  const std::string file = dataFile("pts_2d.json");
  expectErrors({
      {"not JSON", {}, "this is not json"},
      {"truncated JSON file", {dataFile("bad_not_json.json")}, ""},
      {"points missing", {}, R"({"knots": [0, 1]})"},
      {"unknown option", {file, "--frobnicate"}, ""},
      {"two files", {file, file}, ""},
      {"a missing file", {dataFile("does_not_exist.json")}, "", "does_not_exist.json"},
  });
}

}  // namespace
}  // namespace continuum::test
