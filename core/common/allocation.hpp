#pragma once
/** @file
 * @brief An allocation failure that names what was being made, how large
 *  it was and the option that sets its size, instead of a bare
 *  `std::bad_alloc`.
 */
#include <cmath>
#include <iomanip>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/common/errors.hpp"

namespace dem {

/// The message of an allocation failure: what, about how many items of
/// `bytes_each` bytes (particles, mostly; both left out when `count` is negative: not known
/// before), and what sets the count.
inline std::string out_of_memory_text(std::string_view what, double count, double bytes_each, std::string_view set_by) {
  std::ostringstream m;
  m << std::setprecision(3) << "out of memory making " << what;
  if (count >= 0.0) {
    m << " (" << static_cast<long long>(std::llround(count)) << " particles";
    if (bytes_each > 0.0) m << ", about " << count * bytes_each / 1e9 << " GB";
    m << ")";
  }
  m << ": its size is set by " << set_by;
  return m.str();
}

/// `make()`, with a `std::bad_alloc` thrown inside it turned into an
/// OutOfMemoryError that names `what` (about `count` items of `bytes_each`
/// bytes) and `set_by`, the options or input that set the count. The
/// innermost call names the failure: an OutOfMemoryError passes through.
template <class Make>
decltype(auto) allocating(std::string_view what, double count, double bytes_each, std::string_view set_by,
                          Make&& make) {
  try {
    return make();
  } catch (const std::bad_alloc&) {
    throw OutOfMemoryError(out_of_memory_text(what, count, bytes_each, set_by));
  }
}

}  // namespace dem
