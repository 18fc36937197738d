#pragma once

#include <optional>
#include <string>

namespace srsplan::planner {

/**
 * @file
 * The accepted range of every bounded input of a run, written once: a scenario key and the command-line
 * flag that stands for it check their value against the same ValueRange and say the same thing when it
 * is out of range. The physical ranges keep inputs where the libraries below compute correctly (FCL's
 * distances overflow on coordinates near 1e308) and bound the work a run can be asked for.
 */

/** An interval of accepted values with its unit. */
struct ValueRange {
  double min{0.0};
  double max{0.0};
  /** The lower end is excluded: (min, max]. */
  bool min_open{false};
  /** Whole numbers only (counts, seeds, iterations). */
  bool integer{false};
  /** Appended to the ends in messages and in the reference ("m", "s", "ms", "rad"; "" for counts). */
  const char* unit{""};

  /** The interval as the reference prints it: "(0, 100] m", "[1, 100000]". */
  std::string Text() const;
  /** What a value must be, as messages say it: "a positive number", "a non-negative integer", "a number". */
  std::string Expected() const;
  /** nullopt when `value` lies inside; otherwise the message ("expected a positive number, got -0.1",
   *  "expected at most 100 m, got 1e+308"), echoing `written` (the value as the user wrote it). */
  std::optional<std::string> Check(double value, const std::string& written) const;
  /** Parses `text` (a whole number for integer ranges; NaN, inf and trailing characters refused) and
   *  checks it: the value, or the message (as Check's; "expected a number, got nan" for text that is no
   *  number). */
  struct Parsed {
    std::optional<double> value;
    std::string error;
  };
  Parsed Parse(const std::string& text) const;
};

// Physical ranges of lengths, positions and sizes (m).
/** A coordinate of a position in the base frame (obstacles, waypoints, goals, constraint points). */
inline constexpr ValueRange kPositionRange{-100.0, 100.0, false, false, "m"};
/** An extent of a body: box edges, radii, lengths. */
inline constexpr ValueRange kSizeRange{0.0, 100.0, true, false, "m"};
/** A length that may be zero: margins, a screw's pitch and lift. */
inline constexpr ValueRange kLengthRange{0.0, 100.0, false, false, "m"};
/** A task's path dimension: a circle's radius, a square's side. */
inline constexpr ValueRange kPathSizeRange{0.0, 100.0, true, false, "m"};
/** A tolerance of a solve or a constraint (m or rad). */
inline constexpr ValueRange kToleranceRange{0.0, 1.0, true, false, ""};
/** A component of a direction (its length is not used; it is normalised without overflow). */
inline constexpr ValueRange kDirectionComponentRange{-1e6, 1e6, false, false, ""};
/** A mesh obstacle's scale per axis. */
inline constexpr ValueRange kMeshScaleRange{0.0, 1e3, true, false, ""};

// Bounds on the work a run can be asked for.
/** TRAC-IK's time budget per point (ms), at most 10 minutes: a solve capped by its work instead (max_work,
 *  a budget independent of the machine's speed) is given that much time so the clock never decides. */
inline constexpr ValueRange kTracIkTimeoutMsRange{0.0, 600000.0, true, false, "ms"};
/** Random configurations of the self-collision pair search (about 4 us each on a 2-core EPYC under load,
 *  so at most about 4 s). */
inline constexpr ValueRange kSelfCollisionSamplesRange{0.0, 1e6, false, true, ""};
/** The largest joint step of the motion check between path points (rad). */
inline constexpr ValueRange kMotionStepRange{1e-4, 1.0, false, false, "rad"};
/** How far axes that must meet may miss each other for an arm to count as SRS (mm): robot.srs_tolerance_mm
 *  and --srs-tolerance-mm. */
inline constexpr ValueRange kSrsToleranceMmRange{0.0, 100.0, true, false, "mm"};
/** A planner's wall-time budget per plan (s). */
inline constexpr ValueRange kPlanTimeLimitRange{0.0, 3600.0, true, false, "s"};
/** srs_chart: the weight of a metre of tool travel against a radian in the chart's distance (rad/m). */
inline constexpr ValueRange kChartLengthWeightRange{0.0, 1000.0, true, false, "rad/m"};
/** srs_chart: relaxation passes over the simplified solution's waypoints. */
inline constexpr ValueRange kChartRelaxPassesRange{0.0, 1000.0, false, true, ""};
/** srs_chart: the tree planners' range in the chart's distance (0 = OMPL's default). */
inline constexpr ValueRange kChartRangeRange{0.0, 100.0, false, false, ""};
/** A planner's iteration budget per plan. */
inline constexpr ValueRange kPlanIterationsRange{1.0, 1e9, false, true, ""};

}  // namespace srsplan::planner
