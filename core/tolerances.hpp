// Every named tolerance of core/, each with its reason. Tests print the threshold they use.
#pragma once

namespace continuum::core {

/// Default relative tolerance of joint classification (FORMAT.md `check --tol`). Relative residuals of a
/// correct C² fit with very uneven spacing reach ~1e-9, so 1e-8 separates rounding from real jumps.
inline constexpr double kDefaultJointTolerance = 1e-8;

/// Control points closer than this times the extent count as coincident, e.g. a retracted handle
/// (FORMAT.md). Far above rounding of coordinates (1e-16 relative), far below anything a user draws.
inline constexpr double kCoincidentRelative = 1e-12;

/// Consecutive fit points closer than this times the extent coincide (FORMAT.md `fit`).
inline constexpr double kFitCoincidentRelative = 1e-14;

/// Pieces of a spline whose ends are closer than this times the extent meet, when a spline is imported
/// as document curves (FORMAT.md "Other inputs").
inline constexpr double kMeetRelative = 1e-12;

/// Largest magnitude accepted for any input number (FORMAT.md "Numbers").
inline constexpr double kMaxInputMagnitude = 1e15;

}  // namespace continuum::core
