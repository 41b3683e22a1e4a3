#include "core/bases/base_parameters.hpp"

#include <numbers>
#include <sstream>
#include <type_traits>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/number_text.hpp"
#include "dim2/critical_length.hpp"
#include "dim3/critical_area.hpp"

namespace dem {

namespace {

/// The close packing of a layer of equal spheres, pi/(3 sqrt 3).
constexpr double layer_close_packing = std::numbers::pi / (3.0 * std::numbers::sqrt3);

constexpr const char* trim_names[] = {"top", "centre"};
constexpr const char* orientation_names[] = {"streamwise", "spanwise"};

template <int Dim>
std::array<BaseParameter, 10> table() {
  using R = BaseRequest;
  using T = BaseType;
  constexpr double delta_max = Dim == 2 ? dim2::staggered_delta_max : dim3::staggered_delta_max;
  const BaseTypes poured = base_types({T::poured});
  return {{
      {"hb", 0, +[](R& r) -> double& { return r.hb; }, "poured: base thickness H_b/d, wall at y = -H_b", nullptr,
       {{{poured, closed(1.0, 10.0), "H_b >= d: one particle layer; above 10 d it is not a base"}}}},
      {"pour-mu", 0, +[](R& r) -> double& { return r.pour.mu; },
       "poured: friction of the pour's contacts (0: a frictionless pour)", nullptr, {{{poured, closed(0.0, 10.0)}}}},
      {"pour-e", 0, +[](R& r) -> double& { return r.pour.e; },
       "poured: restitution of the pour's contacts, (0, 1] (1: elastic)", nullptr, {{{poured, open_closed(0.0, 1.0)}}}},
      {"trim", 0, +[](R& r) -> Trim& { return r.pour.trim; },
       "poured: remove the particles whose top (top) or whose centre (centre) lies above y = 0", nullptr},
      {"eta", 3, +[](R& r) -> double& { return r.eta; },
       "layer: packing density eta; two-layer: eta_s of the upper layer", nullptr,
       {{{base_types({T::layer, T::two_layer}), open_closed(0.0, layer_close_packing),
          "up to the close packing of a layer, pi/(3 sqrt 3) = 0.6046"}}}},
      {"orientation", 3, +[](R& r) -> HexOrientation& { return r.orientation; },
       "hex, optimal, arcs, staggered: streamwise (Fig. 2g) | spanwise (Fig. 2h)", nullptr},
      {"mc-sweeps", 3, +[](R& r) -> long& { return r.mc_sweeps; },
       "layer: hard-disc Monte Carlo sweeps that randomise the layer", nullptr,
       {{{every_base_type, non_negative}}}},
      {"eps", 0, +[](R& r) -> double& { return r.eps; },
       "line, arcs: spacing eps (L_ij = (1 + eps) d); triangles: apex spacing (1 + eps) b; drum: "
       "chord between neighbouring beads (1 + eps) d",
       "hex, arcs: spacing eps (L_ij = (1 + eps) d)",
       {{{base_types({T::hex, T::line, T::arcs}), non_negative, "spacing L_ij = (1 + eps) d"}}}},
      {"delta", 0, +[](R& r) -> double& { return r.delta; },
       "staggered: thickness delta*d (1..1.866, up to close packing); arcs: height delta*d (0..1]; "
       "triangles: tooth height delta*b (b = d, the tooth width) (unset: staggered, triangles 1.2; "
       "arcs 0.5)",
       "staggered: thickness delta*d (1..1.816, up to close packing); arcs: height delta*d (0..1], "
       "hemispheres at 0.5 (unset: staggered 1.2, arcs 0.5)",
       {{{base_types({T::arcs}), open_closed(0.0, 1.0), "arcs: height delta*d"},
         {base_types({T::staggered}), closed(1.0, delta_max + 1e-12),
          Dim == 2 ? "staggered: Eq. 16, up to close packing" : "staggered: Eq. 16's 3D form, up to close packing"}}},
       "the type's own"},
      {"layers", 0, +[](R& r) -> int& { return r.layers; },
       "line, optimal: 1 on the flat plane, 2 resting on a dense line",
       "hex, optimal: 1 on the flat plane, 2 resting on a dense layer",
       {{{base_types({T::optimal, T::hex, T::line}), closed(1.0, 2.0), "1 on the flat plane, 2 on a dense layer"}}}},
  }};
}

template <int Dim>
std::array<BaseParameter, 6> request_table() {
  using R = BaseRequest;
  return {{
      {"phi", 0, +[](R& r) -> double& { return r.phi; }, "size ratio Phi = d_p/d", nullptr,
       {{{every_base_type, positive}}}},
      {"d", 0, +[](R& r) -> double& { return r.d; }, "base particle diameter d, m", nullptr,
       {{{every_base_type, non_negative}}}, "d_p/Phi, the paper's d_p = 5 mm"},
      {"box-x", 0, +[](R& r) -> double& { return r.box_x; }, "box length L along x, m", nullptr,
       {{{every_base_type, non_negative}}}, "30 d_p"},
      {"box-z", 3, +[](R& r) -> double& { return r.box_z; }, "box width W along z, m", nullptr,
       {{{every_base_type, non_negative}}}, "10 d_p"},
      {"drum-radius", 2, +[](R& r) -> double& { return r.drum_radius; },
       "drum: radius of the drum wall, m (beads of diameter d touching it inside)", nullptr,
       {{{every_base_type, non_negative}}}},
      {"base-seed", 0, +[](R& r) -> unsigned& { return r.seed; },
       "seed of a random base (poured, random types), as chute's --base-seed", nullptr},
  }};
}

/// The rows of `all` that exist in dimension Dim.
template <int Dim, std::size_t N>
std::vector<BaseParameter> in_dimension(const std::array<BaseParameter, N>& all) {
  std::vector<BaseParameter> v;
  for (const BaseParameter& p : all)
    if (p.in(Dim)) v.push_back(p);
  return v;
}

}  // namespace

template <int Dim>
std::span<const BaseParameter> base_parameters() {
  static const std::vector<BaseParameter> mine = in_dimension<Dim>(table<Dim>());
  return mine;
}

template <int Dim>
std::span<const BaseParameter> base_request_parameters() {
  static const std::vector<BaseParameter> mine = in_dimension<Dim>(request_table<Dim>());
  return mine;
}

std::span<const char* const> choice_names(const BaseParameter::Ref& ref) {
  if (std::holds_alternative<Trim& (*)(BaseRequest&)>(ref)) return trim_names;
  if (std::holds_alternative<HexOrientation& (*)(BaseRequest&)>(ref)) return orientation_names;
  return {};
}

std::string parameter_text(const BaseParameter& p, const BaseRequest& r) {
  BaseRequest m = r;  // the accessors give references into a request they may write
  return std::visit(
      [&](auto get) -> std::string {
        const auto v = get(m);
        if constexpr (std::is_enum_v<decltype(v)>) {
          return choice_names(p.ref)[static_cast<std::size_t>(v)];
        } else if constexpr (std::is_floating_point_v<decltype(v)>) {
          std::ostringstream s;
          s.precision(17);
          s << v;
          return s.str();
        } else {
          return std::to_string(v);
        }
      },
      p.ref);
}

void set_choice(const BaseParameter& p, BaseRequest& r, const std::string& name) {
  const auto names = choice_names(p.ref);
  for (std::size_t k = 0; k < names.size(); ++k)
    if (name == names[k]) {
      std::visit(
          [&](auto get) {
            auto& v = get(r);
            if constexpr (std::is_enum_v<std::remove_reference_t<decltype(v)>>)
              v = static_cast<std::remove_reference_t<decltype(v)>>(k);
          },
          p.ref);
      return;
    }
  std::string expected;
  for (std::size_t k = 0; k < names.size(); ++k)
    expected += (k ? (k + 1 == names.size() ? " or '" : ", '") : "'") + std::string(names[k]) + "'";
  throw InputError("--" + std::string(p.option) + ": expected " + expected + ", got '" + name + "'");
}

template <int Dim>
void check_base_parameters(const BaseRequest& r) {
  const BaseTypes type = base_types({r.type});
  BaseRequest m = r;  // the accessors give references into a request they may write
  m.delta = r.delta_value();  // the value the generator uses
  for (const auto& rows : {base_request_parameters<Dim>(), base_parameters<Dim>()})
    for (const BaseParameter& p : rows)
      for (const BaseParameterCheck& c : p.checks) {
        if (!(c.types & type)) continue;
        const double v = std::visit(
            [&](auto get) -> double {
              const auto x = get(m);
              if constexpr (std::is_enum_v<decltype(x)>) return 0.0;
              else return static_cast<double>(x);
            },
            p.ref);
        if (!c.range.contains(v))
          throw InputError("--" + std::string(p.option) + " " + c.range.rule() +
                           (c.why ? " (" + std::string(c.why) + ")" : std::string()) + ", got " + number_text(v));
      }
}

template std::span<const BaseParameter> base_parameters<2>();
template std::span<const BaseParameter> base_parameters<3>();
template std::span<const BaseParameter> base_request_parameters<2>();
template std::span<const BaseParameter> base_request_parameters<3>();
template void check_base_parameters<2>(const BaseRequest&);
template void check_base_parameters<3>(const BaseRequest&);

}  // namespace dem
