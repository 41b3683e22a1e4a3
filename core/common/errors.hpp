#pragma once
/** @file
 * @brief Error types of the library and the debug-only assertion macro.
 *
 * Library code never prints or exits: bad input and failed I/O throw, and
 * only `main` (apps/) catches, reports and returns non-zero.
 */
#include <cassert>
#include <stdexcept>
#include <string>

namespace dem {

/** @brief Bad user input: an option value, a malformed file line, ... The
 *  message names the option or the file and line, and what was wrong. */
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** @brief A file could not be opened, read or written. */
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** @brief A run that failed: blow-up (non-finite state, overlap beyond the
 *  limit, a particle jumping past the neighbour skin). The message names the
 *  step and the particle. */
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** @brief The integration blew up (non-finite state, overlap beyond the
 *  limit, a jump past the skin): the failure a smaller time step may cure. */
class BlowUpError : public SimulationError {
 public:
  using SimulationError::SimulationError;
};

/** @brief Memory ran out while making something of a stated size (the
 *  message names it, its size and what sets it: core/common/allocation.hpp). */
class OutOfMemoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dem

/** Programming-error check, active in debug builds only. */
#define DEM_ASSERT(cond, msg) assert((cond) && (msg))
