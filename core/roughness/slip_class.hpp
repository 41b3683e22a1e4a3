#pragma once
/** @file
 * @brief Slip / transition / non-slip classes of a base (paper III.E, III.F,
 *  IV.A). The thresholds are data (`data/slip_thresholds.json`), not code.
 */
#include <string>

namespace dem {

/** @brief Class boundaries on R_a and the R_p criterion. */
struct SlipThresholds {
  double slip_below = 0.0;         ///< R_a below: slip (Zone I)
  double non_slip_from = 0.0;      ///< R_a at or above: non-slip (Zone III)
  double rp_non_slip_above = 0.0;  ///< R_p above: non-slip (section IV.A)
  std::string source;              ///< file the values came from
};

enum class SlipClass { slip, transition, non_slip };

/** @brief R_a in words for a report: 4 significant digits, more where
 *  those would put it on the other side of a threshold than it is
 *  (0.619976 is "0.61998", not "0.62", below non-slip from 0.62). */
std::string ra_text(double ra, const SlipThresholds& t);

std::string to_string(SlipClass c);

/** @brief Reads thresholds from a JSON file (default:
 *  `data_directory() + "/slip_thresholds.json"`).
 *  @throws IoError, InputError naming the file and the missing or bad key. */
SlipThresholds load_slip_thresholds(const std::string& path = "");

SlipClass classify_ra(double ra, const SlipThresholds& t);
bool rp_predicts_non_slip(double rp, const SlipThresholds& t);

}  // namespace dem
