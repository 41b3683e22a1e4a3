#include "apps/config_options.hpp"

#include <algorithm>
#include <ostream>
#include <variant>

#include "options/parse.hpp"
#include "core/engine/contact_law.hpp"

namespace po = boost::program_options;

namespace dem::apps {

void add_chute_config_options(po::options_description& opts, ChuteConfig& c, const std::vector<std::string>& only,
                              const std::map<std::string, std::string>& help) {
  auto add = opts.add_options();
  for (const ChuteConfigField& f : chute_config_fields()) {
    if (!only.empty() && std::find(only.begin(), only.end(), f.option) == only.end()) continue;
    const auto text = help.find(f.option);
    const char* description = text == help.end() ? f.help : text->second.c_str();
    std::visit(
        [&](auto member) {
          auto& value = c.*member;
          auto* typed = po::value(&value);
          if (f.default_text) typed->default_value(value, f.default_text);
          else if (!f.no_default) typed = with_default(&value);
          add(f.option, typed, description);
        },
        f.member);
  }
}

void print_chute_config(std::ostream& out, const ChuteConfig& c) {
  const auto precision = out.precision(12);
  for (const ChuteConfigField& f : chute_config_fields())
    if (f.applies_to(c)) std::visit([&](auto member) { out << f.option << " = " << c.*member << "\n"; }, f.member);
  out.precision(precision);
}

}  // namespace dem::apps
