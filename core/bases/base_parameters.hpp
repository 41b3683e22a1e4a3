#pragma once
/** @file
 * @brief The parameters of the base generators (`--hb`, `--pour-mu`,
 *  `--pour-e`, `--trim`, `--eta`, `--orientation`, `--mc-sweeps`, `--eps`,
 *  `--delta`, `--layers`) and the request's own (`--phi`, `--d`, the box,
 *  the seed), each described once: its option, the dimensions
 *  it exists in, where it lives in a BaseRequest, its help, and the values
 *  it takes for the base types it applies to. The table drives the
 *  options' declaration and reading (options/base_request_options), a
 *  generated base's lines of `chute --print-config`, and the checks of
 *  BaseRequest::validate().
 */
#include <array>
#include <span>
#include <string>
#include <variant>

#include "core/bases/generate.hpp"
#include "core/common/option_range.hpp"

namespace dem {

/// A set of base types (bit t: BaseType t).
using BaseTypes = unsigned;
constexpr BaseTypes base_types(std::initializer_list<BaseType> types) {
  BaseTypes s = 0;
  for (const BaseType t : types) s |= 1u << static_cast<unsigned>(t);
  return s;
}
inline constexpr BaseTypes every_base_type = ~0u;

/** @brief What a parameter must be for some base types: the values it
 *  takes there, and why (said with a refusal; may be null). */
struct BaseParameterCheck {
  BaseTypes types = 0;  ///< 0: no check
  OptionRange range;
  const char* why = nullptr;
};

/** @brief One parameter of the base generators (see the file comment). */
struct BaseParameter {
  /// Where the value lives in a request (a number, or a named choice).
  using Ref = std::variant<double& (*)(BaseRequest&), int& (*)(BaseRequest&), long& (*)(BaseRequest&),
                           unsigned& (*)(BaseRequest&), Trim& (*)(BaseRequest&), HexOrientation& (*)(BaseRequest&)>;
  const char* option;  ///< without the leading `--`
  int dims;            ///< 0: both dimensions; 2 or 3: that one only
  Ref ref;
  const char* help_2d;  ///< --help text in 2D
  const char* help_3d;  ///< in 3D (nullptr: help_2d)
  std::array<BaseParameterCheck, 2> checks{};
  /// --help shows this instead of the default's digits (nullptr: the digits).
  const char* default_text = nullptr;

  bool in(int dim) const { return dims == 0 || dims == dim; }
  const char* help(int dim) const { return dim == 3 && help_3d ? help_3d : help_2d; }
};

/** @brief The generators' parameters of `Dim`, in the order of `--help` and
 *  `--print-config`. */
template <int Dim>
std::span<const BaseParameter> base_parameters();

/** @brief What a generated base is made of besides the generators'
 *  parameters (`--phi`, `--d`, `--box-x`, `--box-z`, `--drum-radius`,
 *  `--base-seed`), rows of the same kind: `base` and the Python module's
 *  generate_base declare them (chute has its own --phi and box). */
template <int Dim>
std::span<const BaseParameter> base_request_parameters();

/** @brief The names of a choice's values ("top", "centre"; "streamwise",
 *  "spanwise"), and the name of a value. */
std::span<const char* const> choice_names(const BaseParameter::Ref& ref);
/** @brief The value of parameter `p` in `r` as an option value: a number
 *  (round-trip digits) or a choice's name. */
std::string parameter_text(const BaseParameter& p, const BaseRequest& r);
/** @brief Sets parameter `p` of `r` from an option value.
 *  @throws InputError naming the option: a choice it does not have. */
void set_choice(const BaseParameter& p, BaseRequest& r, const std::string& name);

/** @brief The checks of both tables for `r`'s base type.
 *  @throws InputError naming the option, the range, why, and the value. */
template <int Dim>
void check_base_parameters(const BaseRequest& r);

}  // namespace dem
