#pragma once
/** @file
 * @brief OptionRow: one option of a command described once (its name, the
 *  member of the command's options struct it sets, its help, the values it
 *  takes, the runs it is for), and the declaration and the check that a
 *  table of them drives. The engine's options (options/engine_options) and
 *  the sweep's (options/sweep_options) are such tables; the chute's
 *  configuration (ChuteConfigField) and the base generators' parameters
 *  (BaseParameter) are tables of the same kind with extras of their own.
 */
#include <boost/program_options.hpp>
#include <span>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/number_text.hpp"
#include "core/common/option_range.hpp"
#include "options/parse.hpp"

namespace dem::options {

/** @brief One option of the options struct `S` (see the file comment). */
template <class S>
struct OptionRow {
  using Member = std::variant<int S::*, double S::*, std::string S::*, std::vector<std::string> S::*, bool S::*>;
  const char* option;  ///< without the leading `--`
  Member member;       ///< a flag (bool), a number, a word, or a repeatable word (vector)
  const char* help;    ///< --help text, the unit included
  /// Whether the member's initial value is the option's default, shown by
  /// --help (false: unset unless given; the help says what then).
  bool has_default = true;
  OptionRange range = any_number;          ///< a number's values
  std::span<const char* const> choices{};  ///< a word's values (empty: any)
  /// The runs it is for (nullptr: every run), and their name in a refusal
  /// of the option elsewhere ("--engine lammps").
  bool (*applies)(const S&) = nullptr;
  const char* applies_text = nullptr;
};

/// Whether option `name` was given (not merely defaulted).
inline bool given(const boost::program_options::variables_map& vm, const char* name) {
  return vm.count(name) && !vm[name].defaulted();
}

/** @brief Declares the rows' options, each bound to its member of `s`. */
template <class S>
void add_option_rows(boost::program_options::options_description& opts, std::span<const OptionRow<S>> rows, S& s) {
  namespace po = boost::program_options;
  auto add = opts.add_options();
  for (const OptionRow<S>& row : rows)
    std::visit(
        [&](auto m) {
          auto& v = s.*m;
          using T = std::remove_reference_t<decltype(v)>;
          if constexpr (std::is_same_v<T, bool>) add(row.option, po::bool_switch(&v), row.help);
          else if constexpr (std::is_same_v<T, std::vector<std::string>>)
            add(row.option, po::value(&v)->composing(), row.help);
          else if (row.has_default) add(row.option, with_default(&v), row.help);
          else add(row.option, po::value(&v), row.help);
        },
        row.member);
}

/** @brief The rows' checks on `s` as read from `vm`: each value given or
 *  defaulted within its range or among its choices, and no option given
 *  for runs it is not for.
 *  @throws InputError naming the option, what it takes, and the value. */
template <class S>
void check_option_rows(const boost::program_options::variables_map& vm, std::span<const OptionRow<S>> rows,
                       const S& s) {
  for (const OptionRow<S>& row : rows) {
    const std::string name = std::string("--") + row.option;
    const bool is_given = given(vm, row.option);
    if (is_given && row.applies && !row.applies(s)) throw InputError(name + " is for " + row.applies_text);
    if (!is_given && !row.has_default) continue;
    std::visit(
        [&](auto m) {
          const auto& v = s.*m;
          using T = std::remove_cvref_t<decltype(v)>;
          if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double>) {
            if (!row.range.contains(static_cast<double>(v)))
              throw InputError(name + " " + row.range.rule() + ", got " + number_text(static_cast<double>(v)));
          } else if constexpr (std::is_same_v<T, std::string>) {
            if (row.choices.empty()) return;
            std::string expected;
            for (const char* c : row.choices) {
              if (v == c) return;
              expected += (expected.empty() ? "" : " | ") + std::string(c);
            }
            throw InputError(name + ": expected " + expected + ", got '" + v + "'");
          }
        },
        row.member);
  }
}

}  // namespace dem::options
