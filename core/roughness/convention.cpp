#include "core/roughness/convention.hpp"

#include "core/common/errors.hpp"

namespace dem {

std::string to_string(Convention c) {
  return c == Convention::geometric ? "geometric" : "printed";
}

Convention parse_convention(std::string_view text, std::string_view option) {
  if (text == "geometric") return Convention::geometric;
  if (text == "printed") return Convention::printed;
  throw InputError(std::string(option) + ": unknown convention '" + std::string(text) +
                   "' (expected 'geometric' or 'printed')");
}

std::string to_string(CriticalModel::Kind k) {
  switch (k) {
    case CriticalModel::Kind::standard: return "standard";
    case CriticalModel::Kind::arcs: return "arcs";
    case CriticalModel::Kind::staggered: return "staggered";
  }
  return "?";
}

CriticalModel::Kind parse_critical_kind(std::string_view text, std::string_view option) {
  if (text == "standard") return CriticalModel::Kind::standard;
  if (text == "arcs") return CriticalModel::Kind::arcs;
  if (text == "staggered") return CriticalModel::Kind::staggered;
  throw InputError(std::string(option) + ": unknown critical-void model '" + std::string(text) +
                   "' (expected 'standard', 'arcs' or 'staggered')");
}

std::string to_string(Substrate s) { return s == Substrate::flat ? "flat" : "repeat"; }

Substrate parse_substrate(std::string_view text, std::string_view option) {
  if (text == "flat") return Substrate::flat;
  if (text == "repeat") return Substrate::repeat;
  throw InputError(std::string(option) + ": unknown substrate '" + std::string(text) +
                   "' (expected 'flat' or 'repeat')");
}

}  // namespace dem
