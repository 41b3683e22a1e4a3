#pragma once
/** @file
 * @brief OptionRange: the values a number option takes, the one check of an
 *  option's table row (the chute's configuration, a generated base's
 *  parameters).
 */
#include <cmath>
#include <limits>
#include <string>

namespace dem {

/** @brief The values a number option takes: from `lo` to `hi`, each end
 *  open or closed (an infinite end: none). */
struct OptionRange {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = true, hi_open = true;
  /// Finite and within the range.
  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// "must be positive", "must not be negative", "must lie in (0, 1]", ...
  std::string rule() const;
};
/// The ranges most options take.
inline constexpr OptionRange any_number{}, positive{0.0, std::numeric_limits<double>::infinity(), true, true},
    non_negative{0.0, std::numeric_limits<double>::infinity(), false, true};
/// [lo, inf), [lo, hi], (lo, hi], (lo, hi).
constexpr OptionRange at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, true}; }
constexpr OptionRange closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr OptionRange open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr OptionRange open(double lo, double hi) { return {lo, hi, true, true}; }

}  // namespace dem
