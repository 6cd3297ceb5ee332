// `continuum check` from outside (FORMAT.md "One executable", "Numbers", `check`): the real binary run as a
// subprocess. Both input forms in 2D and 3D, stdin, options, the report's exact shape and hand-derived
// values (derivations beside each file's test; the rules are MATH.md §1-3), and every kind of bad input:
// exit 2, nothing on stdout, exactly one line on stderr beginning with "check:".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_process.hpp"

namespace continuum::test {
namespace {

using nlohmann::json;

constexpr double kPi = std::numbers::pi;
// Hand-derived numbers against the report: the values are O(1) and the shortest round-trip output is
// exact, so only the classification's own rounding (~1e-15) remains.
constexpr double kNum = 1e-12;
constexpr double kNull = std::numeric_limits<double>::quiet_NaN();  // expect null
constexpr double kAny = std::numeric_limits<double>::infinity();    // check only that it is a number or null

std::string dataDir() {
  return std::string(CONTINUUM_TEST_DATA_DIR) + "/check";
}
std::string dataFile(const std::string& name) {
  return dataDir() + "/" + name;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  EXPECT_TRUE(f.good()) << "cannot open " << path;
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

ProcessResult run(const std::vector<std::string>& args, const std::string& input = "", const std::string& cwd = "") {
  ProcessResult r = runProcess(CONTINUUM_EXE, args, input, cwd);
  EXPECT_FALSE(r.timedOut) << "continuum timed out";
  return r;
}

ProcessResult check(std::vector<std::string> args, const std::string& input = "", const std::string& cwd = "") {
  args.insert(args.begin(), "check");
  return run(args, input, cwd);
}

std::string describe(const ProcessResult& r) {
  return "exit " + std::to_string(r.exitCode) + "\n--- stdout ---\n" + r.out + "--- stderr ---\n" + r.err;
}

/// A successful run: exit 0, nothing on stderr, stdout one JSON object of exactly FORMAT.md's shape.
json expectReport(const ProcessResult& r) {
  EXPECT_EQ(r.exitCode, 0) << describe(r);
  EXPECT_EQ(r.err, "") << describe(r);
  json report;
  try {
    report = json::parse(r.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "stdout is not JSON: " << e.what() << "\n" << describe(r);
    return json::object();
  }
  EXPECT_TRUE(report.is_object());
  std::set<std::string> keys;
  for (const auto& item : report.items()) keys.insert(item.key());
  EXPECT_EQ(keys, (std::set<std::string>{"tolerance", "joints"})) << r.out;
  EXPECT_TRUE(report["tolerance"].is_number()) << r.out;
  EXPECT_TRUE(report["joints"].is_array()) << r.out;
  const std::set<std::string> jointKeys = {"index",         "C", "G", "position_gap", "tangent_angle", "speed_ratio",
                                           "curvature_jump"};
  int previous = -1;
  for (const auto& j : report["joints"]) {
    std::set<std::string> got;
    for (const auto& item : j.items()) got.insert(item.key());
    EXPECT_EQ(got, jointKeys) << j.dump();
    EXPECT_TRUE(j["index"].is_number_integer()) << j.dump();
    EXPECT_TRUE(j["C"].is_number_integer()) << j.dump();
    EXPECT_TRUE(j["G"].is_number_integer()) << j.dump();
    if (!j["index"].is_number_integer() || !j["C"].is_number_integer() || !j["G"].is_number_integer()) continue;
    const int index = j["index"].get<int>();
    EXPECT_GT(index, previous) << "indices ascend: " << r.out;
    previous = index;
    const int c = j["C"].get<int>(), g = j["G"].get<int>();
    EXPECT_GE(c, -1);
    EXPECT_LE(c, 2);
    EXPECT_GE(g, -1);
    EXPECT_LE(g, 2);
    EXPECT_EQ(c == -1, g == -1) << "a gap gives C = G = -1: " << j.dump();
    EXPECT_TRUE(j["position_gap"].is_number()) << j.dump();
    for (const char* k : {"tangent_angle", "speed_ratio", "curvature_jump"})
      EXPECT_TRUE(j[k].is_number() || j[k].is_null()) << k << ": " << j.dump();
    if (j["tangent_angle"].is_number()) {
      EXPECT_GE(j["tangent_angle"].get<double>(), 0.0);
      EXPECT_LE(j["tangent_angle"].get<double>(), kPi);
    }
  }
  return report;
}

struct Joint {
  int index, C, G;
  double gap, angle = kAny, speedRatio = kAny, curvatureJump = kAny;
};

void expectField(const json& j, const char* key, double want) {
  if (std::isinf(want)) return;
  if (std::isnan(want)) {
    EXPECT_TRUE(j[key].is_null()) << key << " should be null: " << j.dump();
    return;
  }
  ASSERT_TRUE(j[key].is_number()) << key << " should be " << want << ": " << j.dump();
  EXPECT_NEAR(j[key].get<double>(), want, kNum * (1 + std::abs(want))) << key << ": " << j.dump();
}

void expectJoints(const json& report, const std::vector<Joint>& want) {
  ASSERT_TRUE(report.contains("joints"));
  const json& joints = report["joints"];
  ASSERT_EQ(joints.size(), want.size()) << report.dump();
  for (size_t i = 0; i < want.size(); ++i) {
    const json& j = joints[i];
    EXPECT_EQ(j["index"], want[i].index) << j.dump();
    EXPECT_EQ(j["C"], want[i].C) << j.dump();
    EXPECT_EQ(j["G"], want[i].G) << j.dump();
    expectField(j, "position_gap", want[i].gap);
    expectField(j, "tangent_angle", want[i].angle);
    expectField(j, "speed_ratio", want[i].speedRatio);
    expectField(j, "curvature_jump", want[i].curvatureJump);
  }
}

/// An input or usage error: exit 2, stdout empty, exactly one line on stderr beginning with "check:".
void expectUsageError(const ProcessResult& r, const std::string& what) {
  EXPECT_EQ(r.exitCode, 2) << what << "\n" << describe(r);
  EXPECT_EQ(r.out, "") << what << "\n" << describe(r);
  EXPECT_EQ(r.err.rfind("check:", 0), 0u) << what << "\n" << describe(r);
  ASSERT_FALSE(r.err.empty()) << what;
  EXPECT_EQ(r.err.back(), '\n') << what << "\n" << describe(r);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << "\n" << describe(r);
}

// ---------------------------------------------------------------------------------------------------------
// Help and the one executable.

TEST(CheckCliHelp, VerbHelpPrintsUsageOnStdout) {
  for (const char* flag : {"--help", "-h"}) {
    const auto r = check({flag});
    EXPECT_EQ(r.exitCode, 0) << describe(r);
    EXPECT_EQ(r.err, "") << describe(r);
    EXPECT_EQ(r.out.rfind("usage: continuum check", 0), 0u) << describe(r);
    EXPECT_NE(r.out.find("--tol"), std::string::npos) << describe(r);
  }
}

TEST(CheckCliHelp, TopLevelHelpExitsZero) {
  const auto r = run({"--help"});
  EXPECT_EQ(r.exitCode, 0) << describe(r);
  EXPECT_EQ(r.err, "") << describe(r);
  EXPECT_NE(r.out.find("usage"), std::string::npos) << describe(r);
  EXPECT_NE(r.out.find("check"), std::string::npos) << "the usage names the check verb\n" << describe(r);
}

// ---------------------------------------------------------------------------------------------------------
// Reports on hand-built inputs.

TEST(CheckCliReport, ControlPoints2DOpen) {
  // Cubic, Δ = (1, 3, 1). Joint 1: left handle (-1,0)·1, b⁻₁ = (-2,1); right handle (3,0) = 3 × the left
  // one (ratio Δ₀:Δ₁ = 1:3 → C¹); a⁻ = 6((0,0) - 2(-1,0) + (-2,1)) = (0,6), a⁺ = 6((6,9) - 2(3,0))/9 = (0,6):
  // C². Joint 2 at (9,9): v⁻ = 3(3,0)/3 = (3,0), v⁺ = 3(0,1): a right angle, speed ratio 1. K⁻: h = 3,
  // e = 9 (b = (3,0) below the tangent line y = 9) → κ = (2/3)·9/9 = 2/3; K⁺ = 0 (straight): jump 2/3.
  const auto report = expectReport(check({dataFile("cp_2d_open.json")}));
  EXPECT_EQ(report["tolerance"], 1e-8);
  expectJoints(report, {{1, 2, 2, 0, 0, 1, 0}, {2, 0, 0, 0, kPi / 2, 1, 2.0 / 3}});
}

TEST(CheckCliReport, ControlPoints3DOpen) {
  // Quadratic, uniform knots. Joint 1: equally spaced points on the diagonal: C², speed ratio 1, no
  // curvature. Joint 2: the right handle is retracted ((4,4,4) twice); its tangent comes from (5,4,4):
  // angle between (1,1,1)/√3 and (1,0,0) = acos(1/√3); v⁻ = 2(1,1,1), v⁺ = 0: not C¹, speed ratio 0,
  // curvature jump null.
  const auto report = expectReport(check({dataFile("cp_3d_open.json")}));
  expectJoints(report, {{1, 2, 2, 0, 0, 1, 0}, {2, 0, 0, 0, std::acos(1 / std::sqrt(3.0)), 0, kNull}});
}

TEST(CheckCliReport, Segments2DMixedDegree) {
  // Joint 1: quadratic (-2,1),(-1,0),(0,0) on Δ = 1: v⁻ = 2(1,0), a⁻ = 2((0,0) - 2(-1,0) + (-2,1)) = (0,2);
  // cubic (0,0),(1,0),(2,0.75),(3,1) on Δ = 1.5: v⁺ = 3(1,0)/1.5 = (2,0), a⁺ = 6(0,0.75)/2.25 = (0,2): C²
  // across a change of degree. Joint 2: the line starts at (3,1.5), 0.5 above the cubic's end: a gap.
  const auto report = expectReport(check({dataFile("seg_2d_mixed.json")}));
  expectJoints(report, {{1, 2, 2, 0, 0, 1, 0}, {2, -1, -1, 0.5}});
}

TEST(CheckCliReport, Segments3D) {
  // Joint 1: handles 1 and 2 along x on equal Δ (speed ratio 2); far points (-2,1,0) and (3,0,4) give equal
  // |κ| = 2/3 but K⁻ = (0,2/3,0), K⁺ = (0,0,2/3): not coplanar, G¹, jump (2/3)√2.
  // Joint 2: v⁻ = 3((4,0,4) - (3,0,4)) = v⁺ = (3,0,0): C¹; a⁻ = 6((4,0,4) - 2(3,0,4) + (2,0,0)) = (0,0,-24),
  // a⁺ = 0: K⁻ = (0,0,-24)/9, jump 8/3, G¹.
  // Joint 3: left handle retracted ((6,0,4) twice), tangent from (5,0,4) = the right tangent: G¹, not C¹;
  // speed ratio and curvature jump null.
  const auto report = expectReport(check({dataFile("seg_3d.json")}));
  expectJoints(
      report,
      {{1, 0, 1, 0, 0, 2, 2.0 / 3 * std::sqrt(2.0)}, {2, 1, 1, 0, 0, 1, 8.0 / 3}, {3, 0, 1, 0, 0, kNull, kNull}});
}

TEST(CheckCliReport, ClosedControlPointsC2) {
  // The uniform periodic cubic B-spline of the square (0,0),(3,0),(3,3),(0,3) in Bezier form (inner points at
  // thirds of the legs, knots at the midpoints): every joint C². E.g. joint 0: v⁻ = 3((0.5,0.5) - (0,1)) =
  // (1.5,-1.5) = v⁺ = 3((1,0) - (0.5,0.5)); a⁻ = 6((0.5,0.5) - 2(0,1) + (0,2)) = (3,3) = a⁺ = 6((2,0) - 2(1,0) +
  // (0.5,0.5)). Joint 0 (closing) first.
  const auto report = expectReport(check({dataFile("closed_cp_c2.json")}));
  expectJoints(report, {{0, 2, 2, 0, 0, 1, 0}, {1, 2, 2, 0, 0, 1, 0}, {2, 2, 2, 0, 0, 1, 0}, {3, 2, 2, 0, 0, 1, 0}});
}

TEST(CheckCliReport, ClosedControlPointsWhoseLastPointDiffers) {
  // As above with the last point (0.5,0.75) instead of (0.5,0.5): joint 0 is a gap of 0.25 — reported, exit 0.
  // Joint 3 is at the start of the last segment and does not see its end point: still C².
  const auto report = expectReport(check({dataFile("closed_cp_gap.json")}));
  expectJoints(report, {{0, -1, -1, 0.25}, {1, 2, 2, 0, 0, 1, 0}, {2, 2, 2, 0, 0, 1, 0}, {3, 2, 2, 0, 0, 1, 0}});
}

TEST(CheckCliReport, ClosedSegments) {
  // A lens: joint 1 at (3,0): v⁻ = 3((3,0) - (2,1)) = (3,-3), v⁺ = 3((2,-1) - (3,0)) = (-3,-3): right angle.
  // K⁻ = a⊥/|v|² with a⁻ = 6(0,-1): a⊥ = (0,-6) - (3,-3) = (-3,-3), K⁻ = (-1,-1)/6; a⁺ = 6(0,1), a⊥ = (-3,3),
  // K⁺ = (-1,1)/6: jump 1/3. Joint 0 (end of segment 1 to start of segment 0) is the mirror image.
  const auto report = expectReport(check({dataFile("closed_seg.json")}));
  expectJoints(report, {{0, 0, 0, 0, kPi / 2, 1, 1.0 / 3}, {1, 0, 0, 0, kPi / 2, 1, 1.0 / 3}});
}

TEST(CheckCliReport, LargestAcceptedMagnitude) {
  // FORMAT.md "Numbers": beyond ±1e15 is an error, so ±1e15 itself is accepted. Two linear segments from
  // (-1e15, 0) through (0, 0) to (1e15, 0) on uniform knots: equal velocities, x'' = 0: C².
  const std::string in = R"({"degree": 1, "knots": [0, 1, 2], "control_points": [[-1e15, 0], [0, 0], [1e15, 0]]})";
  const auto report = expectReport(check({}, in));
  expectJoints(report, {{1, 2, 2, 0, 0, 1, 0}});
}

TEST(CheckCliReport, TinyKnotIntervals) {
  // FORMAT.md's tests are invariant under scaling all knots (x⁽ᵏ⁾ and S/hᵏ both scale by λ⁻ᵏ), and knots
  // 1e-100 apart are valid input. Cubic C¹-not-C² joint (MATH.md §3): left b⁻₁ = (-2,1), b⁻₂ = (-1,0); right
  // b⁺₁ = (1,0) (mirrored, equal Δ: C¹), b⁺₂ = (2,2): κ⁻ = (2/3)·1/1 = 2/3, κ⁺ = (2/3)·2/1 = 4/3, same side:
  // jump 2/3, G¹. Same report as on knots [0, 1, 2].
  for (const char* knots : {"[0, 1, 2]", "[0, 1e-100, 2e-100]", "[5, 5.000001, 5.000002]"}) {
    const std::string in = std::string(R"({"degree": 3, "knots": )") + knots +
                           R"(, "control_points": [[-3, 1], [-2, 1], [-1, 0], [0, 0], [1, 0], [2, 2], [3, 2]]})";
    const auto report = expectReport(check({}, in));
    SCOPED_TRACE(knots);
    expectJoints(report, {{1, 1, 1, 0, 0, 1, 2.0 / 3}});
  }
}

// ---------------------------------------------------------------------------------------------------------
// Input channels and options.

TEST(CheckCliInput, StdinByDashAndByNoFileGiveTheSameReport) {
  for (const char* name : {"cp_2d_open.json", "seg_3d.json", "closed_cp_gap.json"}) {
    const auto fromFile = check({dataFile(name)});
    ASSERT_EQ(fromFile.exitCode, 0) << describe(fromFile);
    const std::string text = readFile(dataFile(name));
    const auto dash = check({"-"}, text);
    const auto none = check({}, text);
    expectReport(dash);
    expectReport(none);
    EXPECT_EQ(dash.out, fromFile.out) << name;
    EXPECT_EQ(none.out, fromFile.out) << name;
  }
}

TEST(CheckCliInput, RelativePathFromTheWorkingDirectory) {
  const auto r = check({"./cp_2d_open.json"}, "", dataDir());
  const auto report = expectReport(r);
  expectJoints(report, {{1, 2, 2, 0, 0, 1, 0}, {2, 0, 0, 0, kPi / 2, 1, 2.0 / 3}});
  // Also a bare relative name, and the option before the file.
  expectReport(check({"--tol", "1e-8", "cp_2d_open.json"}, "", dataDir()));
}

TEST(CheckCliTolerance, OneMicroradianIsCaughtByDefaultAndAcceptedAt1e5) {
  // Straight in along x; the right piece leaves along (1, 1e-6): tangent angle atan(1e-6) ≈ 1e-6, |Δv| = 3e-6.
  // Default 1e-8: not C¹ (3e-6 > 1e-8·max(3, S ≈ 6)), not G¹ (1e-6 > 1e-8). At 1e-5 everything passes
  // (x'' = 0 on both sides: (5,2e-6) - 2(4,1e-6) + (3,0) = 0 exactly).
  const auto strict = expectReport(check({dataFile("tol_perturbed.json")}));
  EXPECT_EQ(strict["tolerance"], 1e-8);
  expectJoints(strict, {{1, 0, 0, 0, std::atan(1e-6), 1, 0}});
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--tol", "1e-5", dataFile("tol_perturbed.json")},
        std::vector<std::string>{dataFile("tol_perturbed.json"), "--tol=1e-5"},
        std::vector<std::string>{"--tol=0.00001", "-"}}) {
    const auto r = check(args, readFile(dataFile("tol_perturbed.json")));
    const auto loose = expectReport(r);
    EXPECT_EQ(loose["tolerance"], 1e-5) << r.out;
    expectJoints(loose, {{1, 2, 2, 0, std::atan(1e-6), 1, 0}});
  }
}

// ---------------------------------------------------------------------------------------------------------
// Bad input: exit 2, nothing on stdout, one line on stderr beginning with "check:".

TEST(CheckCliErrors, FilesThatCannotBeRead) {
  expectUsageError(check({dataFile("does_not_exist.json")}), "missing file");
  expectUsageError(check({dataFile("bad_not_json.json")}), "truncated JSON file");
  expectUsageError(check({dataFile("bad_count.json")}), "count mismatch file");
  expectUsageError(check({dataDir()}), "a directory");
}

struct BadInput {
  const char* what;
  const char* json;
};

TEST(CheckCliErrors, BadInputOnStdin) {
  const std::vector<BadInput> cases = {
      {"empty input", ""},
      {"not JSON", "this is not json"},
      {"truncated JSON", R"({"degree": 3, "knots": [0, 1], "control_points": [[0, 0], [1, 0])"},
      {"a JSON array", "[1, 2, 3]"},
      {"unknown input shape", R"({"knots": [0, 1], "points": [[0, 0], [1, 1]]})"},
      {"both forms", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1, 0]],
                         "segments": [[[0, 0], [1, 0]]]})"},
      {"missing knots", R"({"degree": 1, "control_points": [[0, 0], [1, 0]]})"},
      {"missing degree", R"({"knots": [0, 1], "control_points": [[0, 0], [1, 0]]})"},
      {"count mismatch (needs n·d+1 = 7)",
       R"({"degree": 3, "knots": [0, 1, 2], "control_points": [[0,0],[1,0],[2,0],[3,0],[4,0],[5,0]]})"},
      {"count mismatch (8 for 7)",
       R"({"degree": 3, "knots": [0, 1, 2], "control_points": [[0,0],[1,0],[2,0],[3,0],[4,0],[5,0],[6,0],[7,0]]})"},
      {"segments count mismatch", R"({"knots": [0, 1], "segments": [[[0, 0], [1, 0]], [[1, 0], [2, 0]]]})"},
      {"one knot", R"({"degree": 1, "knots": [0], "control_points": [[0, 0]]})"},
      {"equal knots", R"({"degree": 1, "knots": [0, 1, 1], "control_points": [[0, 0], [1, 0], [2, 0]]})"},
      {"decreasing knots", R"({"degree": 1, "knots": [0, 2, 1], "control_points": [[0, 0], [1, 0], [2, 0]]})"},
      {"NaN in points", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [NaN, 0]]})"},
      {"NaN in knots", R"({"degree": 1, "knots": [0, NaN], "control_points": [[0, 0], [1, 0]]})"},
      {"Infinity in points", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [Infinity, 0]]})"},
      {"-Infinity in knots", R"({"degree": 1, "knots": [-Infinity, 1], "control_points": [[0, 0], [1, 0]]})"},
      {"1e400 in points", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1e400, 0]]})"},
      {"1e400 in knots", R"({"degree": 1, "knots": [0, 1e400], "control_points": [[0, 0], [1, 0]]})"},
      {"null in points", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1, null]]})"},
      {"null as a point", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], null]})"},
      {"null in knots", R"({"degree": 1, "knots": [0, null], "control_points": [[0, 0], [1, 0]]})"},
      {"null in segments", R"({"knots": [0, 1], "segments": [[[0, 0], [null, 0]]]})"},
      {"2e15 in points", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [2e15, 0]]})"},
      {"-1.5e15 in knots", R"({"degree": 1, "knots": [-1.5e15, 1], "control_points": [[0, 0], [1, 0]]})"},
      {"1e16 in segments", R"({"knots": [0, 1], "segments": [[[0, 0], [0, 1e16]]]})"},
      {"a string as a number", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], ["1", 0]]})"},
      {"a bool as a number", R"({"degree": 1, "knots": [0, true], "control_points": [[0, 0], [1, 0]]})"},
      {"mixed 2D/3D points", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1, 0, 0]]})"},
      {"mixed 2D/3D segments", R"({"knots": [0, 1, 2], "segments": [[[0, 0], [1, 0]], [[1, 0, 0], [2, 0, 0]]]})"},
      {"a 1D point", R"({"degree": 1, "knots": [0, 1], "control_points": [[0], [1]]})"},
      {"a 4D point", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0, 0, 0], [1, 0, 0, 0]]})"},
      {"degree 0", R"({"degree": 0, "knots": [0, 1], "control_points": [[0, 0]]})"},
      {"degree -1", R"({"degree": -1, "knots": [0, 1], "control_points": [[0, 0], [1, 0]]})"},
      {"degree 2.5", R"({"degree": 2.5, "knots": [0, 1], "control_points": [[0, 0], [1, 0], [2, 0]]})"},
      {"degree as a string", R"({"degree": "1", "knots": [0, 1], "control_points": [[0, 0], [1, 0]]})"},
      {"a one-point segment", R"({"knots": [0, 1], "segments": [[[0, 0]]]})"},
      {"no segments", R"({"knots": [0, 1], "segments": []})"},
      {"closed not a bool", R"({"degree": 1, "knots": [0, 1], "control_points": [[0, 0], [1, 0]], "closed": "yes"})"},
  };
  for (const auto& c : cases) expectUsageError(check({}, c.json), c.what);
}

TEST(CheckCliErrors, BadOptions) {
  const std::string file = dataFile("cp_2d_open.json");
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"unknown option", {file, "--frobnicate"}},
      {"unknown option with a value", {"--frobnicate=3", file}},
      {"unknown short option", {"-x", file}},
      {"--tol without a value", {file, "--tol"}},
      {"--tol -1", {file, "--tol", "-1"}},
      {"--tol=-1", {file, "--tol=-1"}},
      {"--tol 0", {file, "--tol", "0"}},
      {"--tol abc", {file, "--tol", "abc"}},
      {"--tol 1e-5x", {file, "--tol", "1e-5x"}},
      {"--tol= (empty)", {file, "--tol="}},
      {"--tol nan", {file, "--tol", "nan"}},
      {"--tol inf", {file, "--tol", "inf"}},
      {"--tol 1e400", {file, "--tol", "1e400"}},
      {"two files", {file, file}},
      {"a file and -", {file, "-"}},
  };
  for (const auto& [what, args] : cases) expectUsageError(check(args), what);
}

}  // namespace
}  // namespace continuum::test
