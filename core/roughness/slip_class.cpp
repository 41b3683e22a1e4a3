#include "core/roughness/slip_class.hpp"

#include <cstdlib>
#include <iomanip>
#include <sstream>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/data_directory.hpp"
#include "core/common/errors.hpp"

namespace dem {

std::string ra_text(double ra, const SlipThresholds& t) {
  std::string text;
  for (int digits = 4; digits <= 17; ++digits) {
    std::ostringstream s;
    s << std::setprecision(digits) << ra;
    text = s.str();
    const double shown = std::strtod(text.c_str(), nullptr);
    if ((shown < t.slip_below) == (ra < t.slip_below) && (shown < t.non_slip_from) == (ra < t.non_slip_from)) break;
  }
  return text;
}

std::string to_string(SlipClass c) {
  switch (c) {
    case SlipClass::slip: return "slip";
    case SlipClass::transition: return "transition";
    case SlipClass::non_slip: return "non-slip";
  }
  return "?";
}

SlipThresholds load_slip_thresholds(const std::string& path_in) {
  const std::string path =
      path_in.empty() ? data_directory() + "/slip_thresholds.json" : path_in;
  std::ifstream in(path);
  if (!in)
    throw IoError(path + ": cannot open the slip-threshold file" +
                  (path_in.empty() ? " (the data directory, from " + data_directory_reason() + ")" : std::string()));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  auto number = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number())
      throw InputError(path + ": missing or non-numeric key '" + key + "'");
    const double v = j[key].get<double>();
    if (!std::isfinite(v)) throw InputError(path + ": key '" + key + "' is not finite");
    return v;
  };
  SlipThresholds t;
  t.slip_below = number("Ra_slip_below");
  t.non_slip_from = number("Ra_non_slip_from");
  t.rp_non_slip_above = number("Rp_non_slip_above");
  t.source = path;
  if (!(t.slip_below <= t.non_slip_from))
    throw InputError(path + ": Ra_slip_below must not exceed Ra_non_slip_from");
  return t;
}

SlipClass classify_ra(double ra, const SlipThresholds& t) {
  if (ra < t.slip_below) return SlipClass::slip;
  if (ra >= t.non_slip_from) return SlipClass::non_slip;
  return SlipClass::transition;
}

bool rp_predicts_non_slip(double rp, const SlipThresholds& t) { return rp > t.rp_non_slip_above; }

}  // namespace dem
