#pragma once
/** @file
 * @brief Shared parsing step of the subcommands (Boost.Program_options).
 */
#include <boost/program_options.hpp>
#include <chrono>
#include <charconv>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <unistd.h>
#include <type_traits>
#include <typeinfo>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/io/file_kind.hpp"

namespace dem::options {

/** @brief Progress lines of a long step on standard error when it is a
 *  terminal (and `quiet` is false), each replacing the last, at most five a
 *  second; empty otherwise. `done_line()` ends the line. */
inline std::function<void(const std::string&)> terminal_progress(const std::string& who, bool quiet) {
  if (quiet || !isatty(fileno(stderr))) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [who, last](const std::string& line) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(200)) return;
    *last = now;
    std::cerr << "\r\033[K" << who << ": " << line << std::flush;
  };
}
/// Ends a line that terminal_progress() may have left open.
inline void done_line(const std::function<void(const std::string&)>& progress) {
  if (progress) std::cerr << "\r\033[K" << std::flush;
}

/** @brief The shortest decimal form that reads back as `x` exactly. */
inline std::string shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

/** @brief `po::value(v)` with `*v` as its default, a floating-point default
 *  shown in its shortest exact form (`0.3`, not `0.29999999999999999`, as
 *  Boost's own rendering gives). */
template <class T>
boost::program_options::typed_value<T>* with_default(T* v) {
  if constexpr (std::is_floating_point_v<T>) return boost::program_options::value(v)->default_value(*v, shortest(*v));
  else return boost::program_options::value(v)->default_value(*v);
}
/** @brief A typed option defaulting to `x` (a floating `x` shown shortest). */
template <class T>
boost::program_options::typed_value<T>* with_default(const T& x) {
  if constexpr (std::is_floating_point_v<T>) return boost::program_options::value<T>()->default_value(x, shortest(x));
  else return boost::program_options::value<T>()->default_value(x);
}

/** @brief Boost's command-line style without prefix guessing: `--seed`
 *  must not silently mean `--seeds`, nor `--e` `--e-base`. */
inline constexpr int exact_options_style =
    boost::program_options::command_line_style::default_style &
    ~boost::program_options::command_line_style::allow_guessing;

/** @brief Refuses a negative value given to an unsigned option (a seed, a
 *  count): Boost would wrap `--seed -1` to 2^64 - 1 without a word.
 *  @throws InputError naming the option and the value. */
inline void refuse_negative_unsigned(const boost::program_options::parsed_options& parsed,
                                     const boost::program_options::variables_map& vm) {
  for (const auto& o : parsed.options) {
    if (o.string_key.empty() || !vm.count(o.string_key)) continue;
    const auto& type = vm[o.string_key].value().type();
    const bool is_unsigned = type == typeid(unsigned) || type == typeid(unsigned long) ||
                             type == typeid(unsigned long long) || type == typeid(std::size_t);
    if (!is_unsigned) continue;
    for (const auto& v : o.value)
      if (!v.empty() && v.find('-') != std::string::npos)
        throw InputError("--" + o.string_key + ": '" + v + "' is negative; it must be a non-negative integer");
  }
}

/** @brief Stores the command line `args` in `vm` as every command reads
 *  it: exact option names (exact_options_style), a negative value to an
 *  unsigned option refused; with `allow_unregistered`, unknown options are
 *  kept in the result for the caller (sweep passes them on to chute).
 *  Nothing is notified yet. */
inline boost::program_options::parsed_options store_command_line(
    const boost::program_options::options_description& opts, const std::vector<std::string>& args,
    boost::program_options::variables_map& vm, bool allow_unregistered = false) {
  namespace po = boost::program_options;
  po::command_line_parser parser(args);
  parser.options(opts).style(exact_options_style);
  if (allow_unregistered) parser.allow_unregistered();
  const po::parsed_options parsed = parser.run();
  // A word that belongs to no option (boost keeps it aside, and it would be
  // dropped): an unquoted pattern the shell expanded, a value without its
  // option. Not with `allow_unregistered`: the values of the options passed
  // on come as such words, and the command they go to checks them.
  for (const po::option& o : parsed.options)
    if (!allow_unregistered && (o.position_key >= 0 || (o.string_key.empty() && !o.original_tokens.empty()))) {
      const std::string word = o.original_tokens.empty() ? (o.value.empty() ? "?" : o.value.front()) : o.original_tokens.front();
      throw InputError("unexpected argument '" + word + "', which belongs to no option (each option takes one value: "
                       "quote a pattern, as --dump 'DIR/dump.*', for the program to expand)");
    }
  po::store(parsed, vm);
  refuse_negative_unsigned(parsed, vm);
  return parsed;
}

/** @brief Parses `args` into `vm` (store_command_line), then, unless
 *  `--help` was asked (the options are printed, then `help_epilogue`, and
 *  nothing is returned), calls `before_notify` (chute: its --config file
 *  and preset, stored after the command line so that the command line's
 *  values win) and notifies the bound variables. Unknown options and bad
 *  values throw boost's errors, which run<Dim> reports as bad input.
 *  @return what the command line held; empty on --help. */
inline std::optional<boost::program_options::parsed_options> parse_options(
    const boost::program_options::options_description& opts, const std::vector<std::string>& args,
    boost::program_options::variables_map& vm, const std::string& help_epilogue = "",
    const std::function<void()>& before_notify = {}, bool allow_unregistered = false) {
  namespace po = boost::program_options;
  po::parsed_options parsed = store_command_line(opts, args, vm, allow_unregistered);
  if (vm.count("help")) {
    std::cout << opts << "\n" << help_epilogue;
    return std::nullopt;
  }
  if (before_notify) before_notify();
  po::notify(vm);
  return parsed;
}

/** @brief The text of a Boost option error. Boost 1.74's
 *  error_with_option_name::what() loops for ever when an option's name or
 *  value holds one of its placeholders (`%value%`, `%original_token%`, ...;
 *  found by fuzzing the --config file): with `risky` (the input holds a
 *  '%'), the message is made from the option's name alone. */
inline std::string option_error_text(const boost::program_options::error& e, bool risky) {
  namespace po = boost::program_options;
  const auto* named = dynamic_cast<const po::error_with_option_name*>(&e);
  if (!risky || !named) return e.what();
  std::string name = named->get_option_name();
  name.insert(name.begin(), '\'');
  name.push_back('\'');
  if (dynamic_cast<const po::invalid_option_value*>(&e)) return "the value given to " + name + " is invalid";
  if (dynamic_cast<const po::unknown_option*>(&e)) return "unrecognised option " + name;
  if (dynamic_cast<const po::multiple_occurrences*>(&e)) return name + " cannot be given more than once";
  if (dynamic_cast<const po::invalid_syntax*>(&e)) return "bad syntax at " + name;
  return "bad option or value: " + name;
}

/** @brief Reads a `key = value` configuration file (`--config`, a preset)
 *  into `vm`: what the command line gave first wins. A bad line is
 *  reported as `FILE:LINE: what was wrong` (Boost names the option only).
 *  @throws IoError when the file cannot be read; InputError for its content. */
inline void store_config_file(const std::string& file, const boost::program_options::options_description& opts,
                              boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  require_regular_input(file);  // a directory read as empty, a FIFO blocked for ever
  std::ifstream in(file);
  if (!in) throw IoError(file + ": cannot open the configuration file");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  // Encodings (as TextFile): a UTF-8 byte-order mark skipped, UTF-16 and CR-only line ends named.
  if (!lines.empty() && lines.front().rfind("\xEF\xBB\xBF", 0) == 0) lines.front().erase(0, 3);
  if (!lines.empty() && lines.front().size() >= 2 &&
      ((lines.front()[0] == '\xFF' && lines.front()[1] == '\xFE') || (lines.front()[0] == '\xFE' && lines.front()[1] == '\xFF')))
    throw InputError(file + ": UTF-16 text (its byte-order mark): save the file as UTF-8 or ASCII");
  if (lines.size() == 1 && lines.front().find('\r') != std::string::npos &&
      lines.front().find('\r') + 1 < lines.front().size())
    throw InputError(file + ": its lines end in CR alone (classic Mac OS line ends), which read as one line: "
                     "convert them to LF (or CR LF)");
  auto trimmed = [](std::string t) {
    const auto b = t.find_first_not_of(" \t\r"), e = t.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
  };
  // The line of `key` (its last occurrence when `last`), or of the text `raw`.
  auto line_of = [&](std::string key, const std::string& raw, bool last) {
    key.erase(0, key.find_first_not_of('-'));
    std::size_t found = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string t = trimmed(lines[i]);
      if (t.empty() || t[0] == '#') continue;
      const bool hit = raw.empty() ? trimmed(t.substr(0, t.find('='))) == key : t == trimmed(raw);
      if (hit) {
        found = i + 1;
        if (!last) break;
      }
    }
    return found ? file + ":" + std::to_string(found) + ": " : file + ": ";
  };
  std::ostringstream joined;
  for (const auto& l : lines) joined << l << '\n';
  const bool risky = joined.str().find('%') != std::string::npos;
  std::istringstream text(joined.str());
  try {
    const po::parsed_options parsed = po::parse_config_file(text, opts);
    po::store(parsed, vm);
    refuse_negative_unsigned(parsed, vm);
  } catch (const po::invalid_config_file_syntax& e) {
    throw InputError(line_of("", e.tokens(), false) + "not a 'key = value' line: '" + trimmed(e.tokens()) + "'");
  } catch (const po::multiple_occurrences& e) {
    throw InputError(line_of(e.get_option_name(), "", true) + option_error_text(e, risky));
  } catch (const po::error_with_option_name& e) {
    throw InputError(line_of(e.get_option_name(), "", false) + option_error_text(e, risky));
  } catch (const po::error& e) {
    throw InputError(file + ": " + option_error_text(e, risky));
  } catch (const InputError& e) {  // refuse_negative_unsigned: "--key: ..."
    const std::string m = e.what();
    throw InputError(line_of(m.substr(0, m.find(':')), "", false) + m);
  }
}

}  // namespace dem::options

namespace dem::apps {
/// The commands use the option layer (options/) by its names.
using namespace dem::options;
}  // namespace dem::apps
