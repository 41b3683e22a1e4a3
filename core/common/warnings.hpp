#pragma once
/** @file
 * @brief How a program says its warnings: `WHO: warning: TEXT` on stderr,
 *  one a line (WHO: "dem3d chute", ...).
 */
#include <iostream>
#include <string>
#include <vector>

namespace dem {

inline void print_warning(const std::string& who, const std::string& text) {
  if (!text.empty()) std::cerr << who << ": warning: " << text << "\n";
}
inline void print_warnings(const std::string& who, const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) print_warning(who, w);
}

}  // namespace dem
