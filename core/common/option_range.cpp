#include "core/common/option_range.hpp"

#include <sstream>

namespace dem {

std::string OptionRange::rule() const {
  const double inf = std::numeric_limits<double>::infinity();
  std::ostringstream m;
  if (lo == 0.0 && hi == inf) return lo_open ? "must be positive" : "must not be negative";
  if (lo == -inf && hi == inf) return "must be a number";
  if (hi == inf) {
    m << (lo_open ? "must be above " : "must be at least ") << lo;
    return m.str();
  }
  m << "must lie in " << (lo_open ? '(' : '[') << lo << ", " << hi << (hi_open ? ')' : ']');
  return m.str();
}

}  // namespace dem
