#pragma once
/** @file
 * @brief A number as messages print it (the stream's default format:
 *  6 significant digits, no trailing zeros).
 */
#include <sstream>
#include <string>

namespace dem {

inline std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace dem
