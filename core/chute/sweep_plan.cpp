#include "core/chute/sweep_plan.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/common/errors.hpp"

namespace dem {

namespace {

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/** A directory-safe rendering of a parameter value. */
std::string safe(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return out;
}

/** Appends `part` to a case name, with '_' between parts. */
void append(std::string& name, const std::string& part) {
  if (!name.empty()) name += '_';
  name += part;
}

}  // namespace

SweepDefinition read_sweep_definition(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open the preset");
  SweepDefinition d;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind("#@", 0) != 0) continue;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw InputError(where + "a '#@' line needs '='");
    const std::vector<std::string> head = words(line.substr(2, eq - 2));
    const std::vector<std::string> tail = words(line.substr(eq + 1));
    if (head.size() == 1 && head[0] == "case") {
      d.cases.push_back(tail);
    } else if (head.size() == 2 && head[0] == "axis") {
      if (tail.empty()) throw InputError(where + "axis '" + head[1] + "' has no values");
      d.axes.push_back({head[1], tail});
    } else {
      throw InputError(where + "expected '#@ case = OPTIONS' or '#@ axis NAME = VALUES'");
    }
  }
  if (in.bad()) throw IoError(path + ": read error");
  return d;
}

std::vector<unsigned> parse_sweep_seeds(const std::string& text) {
  std::vector<unsigned> seeds;
  std::stringstream in(text);
  for (std::string s; std::getline(in, s, ',');) {
    std::size_t used = 0;
    unsigned long v = 0;
    try {
      v = std::stoul(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    // std::stoul reads "-1" as 2^64 - 1: a sign is refused, as a seed past 32 bits is.
    if (s.empty() || used != s.size() || s.find_first_of("+-") != std::string::npos ||
        v > std::numeric_limits<unsigned>::max())
      throw InputError("--seeds: '" + s + "' is not a seed (non-negative integers below 2^32, e.g. 1,2,3)");
    seeds.push_back(static_cast<unsigned>(v));
  }
  return seeds;
}

SweepAxis parse_sweep_axis(const std::string& text) {
  const auto eq = text.find('=');
  SweepAxis a;
  if (eq == std::string::npos || eq == 0)
    throw InputError("--vary '" + text + "': expected NAME=V1,V2,... (a chute option and its values)");
  a.option = text.substr(0, eq);
  if (a.option.rfind("--", 0) == 0) a.option = a.option.substr(2);
  std::stringstream values(text.substr(eq + 1));
  for (std::string v; std::getline(values, v, ',');)
    if (!v.empty()) a.values.push_back(v);
  if (a.values.empty()) throw InputError("--vary " + a.option + ": no values");
  return a;
}

std::vector<SweepCase> plan_sweep(const SweepDefinition& definition,
                                  const std::vector<SweepAxis>& extra_axes,
                                  const std::vector<unsigned>& seeds) {
  if (seeds.empty()) throw InputError("--seeds: give at least one seed");
  std::vector<SweepAxis> axes = definition.axes;
  for (std::size_t k = 0; k < extra_axes.size(); ++k) {
    const SweepAxis& e = extra_axes[k];
    if (e.values.empty()) throw InputError("--vary " + e.option + ": no values");
    for (std::size_t j = 0; j < k; ++j)
      if (extra_axes[j].option == e.option)
        throw InputError("--vary " + e.option + " given twice (the second would replace the first): give its values "
                         "once, --vary " + e.option + "=V1,V2,...");
    for (std::size_t a = 0; a < e.values.size(); ++a)
      for (std::size_t b = 0; b < a; ++b)
        if (e.values[a] == e.values[b])
          throw InputError("--vary " + e.option + ": the value " + e.values[a] + " is given twice");
    auto same = std::find_if(axes.begin(), axes.end(), [&](const SweepAxis& a) { return a.option == e.option; });
    if (same != axes.end()) *same = e;
    else axes.push_back(e);
  }
  std::vector<std::vector<std::string>> explicit_cases = definition.cases;
  if (explicit_cases.empty()) explicit_cases.emplace_back();
  std::vector<SweepCase> out;
  for (std::size_t c = 0; c < explicit_cases.size(); ++c) {
    // Odometer over the axes.
    std::vector<std::size_t> at(axes.size(), 0);
    while (true) {
      for (unsigned seed : seeds) {
        SweepCase k;
        k.args = explicit_cases[c];
        std::string name;
        // The explicit case's own options name it too (e.g. base-type, eta).
        for (std::size_t w = 0; w + 1 < k.args.size(); ++w)
          if (k.args[w].rfind("--", 0) == 0 && k.args[w + 1].rfind("--", 0) != 0) {
            k.parameters.emplace_back(k.args[w].substr(2), k.args[w + 1]);
            append(name, k.args[w].substr(2) + "-" + safe(k.args[w + 1]));
          }
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const std::string& v = axes[a].values[at[a]];
          k.args.push_back("--" + axes[a].option);
          k.args.push_back(v);
          k.parameters.emplace_back(axes[a].option, v);
          append(name, axes[a].option + "-" + safe(v));
        }
        k.args.push_back("--seed");
        k.args.push_back(std::to_string(seed));
        k.args.push_back("--base-seed");
        k.args.push_back(std::to_string(seed));
        k.parameters.emplace_back("seed", std::to_string(seed));
        k.name = (name.empty() ? "case" : name) + "_seed" + std::to_string(seed);
        out.push_back(std::move(k));
      }
      std::size_t a = 0;
      while (a < axes.size() && ++at[a] == axes[a].values.size()) at[a++] = 0;
      if (a == axes.size()) break;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = i + 1; j < out.size(); ++j)
      if (out[i].name == out[j].name) throw InputError("the sweep has two cases named " + out[i].name);
  return out;
}

}  // namespace dem
