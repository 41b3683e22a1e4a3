#include "core/bases/generate.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <iomanip>
#include <sstream>

#include "core/bases/base_parameters.hpp"
#include "core/bases/poured.hpp"
#include "core/bases/random_layer.hpp"
#include "core/common/allocation.hpp"
#include "core/common/errors.hpp"
#include "core/common/number_text.hpp"
#include "core/roughness/bounds.hpp"
#include "dim2/critical_length.hpp"
#include "dim3/critical_area.hpp"

namespace dem {

namespace {

struct TypeName {
  BaseType type;
  const char* name;
  int dims;  ///< 2, 3, or 5 for both
};
constexpr TypeName type_names[] = {
    {BaseType::poured, "poured", 5},   {BaseType::layer, "layer", 3},
    {BaseType::two_layer, "two-layer", 3}, {BaseType::hex, "hex", 3},
    {BaseType::optimal, "optimal", 5}, {BaseType::flat, "flat", 5},
    {BaseType::line, "line", 2},       {BaseType::staggered, "staggered", 5},
    {BaseType::arcs, "arcs", 5},     {BaseType::triangles, "triangles", 2},
    {BaseType::drum, "drum", 2},
};
bool valid_in(const TypeName& t, int dim) { return t.dims == 5 || t.dims == dim; }

/** The requested box, defaulting to the paper's 30 d_p x 10 d_p. */
template <int Dim>
typename DimTraits<Dim>::Lateral requested_box(const BaseRequest& r) {
  typename DimTraits<Dim>::Lateral box;
  box[0] = r.box_x > 0.0 ? r.box_x : 30.0 * r.flow_diameter();
  if constexpr (Dim == 3) box[1] = r.box_z > 0.0 ? r.box_z : 10.0 * r.flow_diameter();
  return box;
}

template <int Dim>
void note_box(GeneratedBase<Dim>& g, const typename DimTraits<Dim>::Lateral& wanted) {
  const auto& got = g.base.box.length;
  if (((got - wanted).array().abs() <= 1e-9 * wanted.array()).all()) return;
  std::ostringstream s;
  s << "box adjusted to the lattice:";
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) s << ' ' << got[k];
  s << " m (requested";
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) s << ' ' << wanted[k];
  s << " m)";
  g.notes.push_back(s.str());
}

/** A hexagonal layer of spacing `side` in the box closest to `box`, centroids at -d/2. */
Base<3> hex_in_box(double d, double side, DimTraits<3>::Lateral box, HexOrientation o) {
  const int across = o == HexOrientation::streamwise ? 0 : 1;
  const int rows = std::max(2, 2 * static_cast<int>(std::lround(box[across] / (std::numbers::sqrt3 * side))));
  const int per = std::max(1, static_cast<int>(std::lround(box[1 - across] / side)));
  return hexagonal_layer(d, side, rows, per, o, {0.0, 0.0}, -d / 2.0);
}

/** Optimal side of a regular layer (Eq. 10: voids of area A_cr; dense below Phi_0). */
template <int Dim>
double optimal_side(double phi, double d) {
  return (1.0 + roughness_bounds<Dim>(phi, Convention::geometric).optimal_spacing) * d;
}

/** Fig. 10b generalised: an optimal layer resting on a dense stream-wise
 *  layer; the box (within 15 % of the request) chosen so that the optimal
 *  lattice fits the dense one's period best. */
Base<3> optimal_on_dense(double d, double side, DimTraits<3>::Lateral box, GeneratedBase<3>& g) {
  const double area = std::numbers::sqrt3 / 2.0 * side * side;
  const double row = std::numbers::sqrt3 / 2.0 * d;
  double best = std::numeric_limits<double>::infinity();
  int best_rows = 0, best_per = 0;
  const int r0 = static_cast<int>(0.85 * box[0] / row), r1 = static_cast<int>(1.15 * box[0] / row) + 1;
  const int p0 = static_cast<int>(0.85 * box[1] / d), p1 = static_cast<int>(1.15 * box[1] / d) + 1;
  for (int r = std::max(2, r0 + r0 % 2); r <= std::max(2, r1); r += 2)
    for (int p = std::max(1, p0); p <= std::max(1, p1); ++p) {
      const DimTraits<3>::Lateral b(r * row, p * d);
      const LatticeFit fit = fit_triangular_lattice(d, area, b, HexOrientation::spanwise);
      const double score = fit.score + 0.02 * std::abs(std::log(b[0] * b[1] / (box[0] * box[1])));
      if (score < best) best = score, best_rows = r, best_per = p;
    }
  if (best_rows == 0) throw InputError("optimal two-layer base: no lattice fits this box");
  Base<3> base = hexagonal_layer(d, d, best_rows, best_per, HexOrientation::streamwise,
                                 {0.0, 0.0}, -d / 2.0);
  for (auto& p : base.particles) p.label = 0;
  // The upper lattice starts in a pocket (rotated by 30 deg, as Fig. 10b).
  const DimTraits<3>::Lateral pocket{std::numbers::sqrt3 / 6.0 * d, d / 2.0};
  const Base<3> upper = fitted_triangular_layer(d, area, base.box.length, HexOrientation::spanwise,
                                                pocket, 0.0);
  std::vector<DimTraits<3>::Lateral> at;
  for (const auto& p : upper.particles) at.emplace_back(p.centre[0], p.centre[2]);
  add_resting(base, at, d, -d, 1);
  const double got = base.box.length.prod() / static_cast<double>(upper.n_particles());
  if (std::abs(got / area - 1.0) > 1e-6)
    g.notes.push_back("optimal layer on the dense layer's period: area per particle " +
                      number_text(got / (d * d)) + " d^2 (optimal " + number_text(area / (d * d)) + " d^2)");
  return base;
}

/** Fig. 10d generalised: discs at the optimal spacing resting on a touching line. */
Base<2> optimal_on_dense(double d, double spacing, DimTraits<2>::Lateral box, GeneratedBase<2>& g) {
  double best = std::numeric_limits<double>::infinity();
  int best_n = 0, best_up = 0;
  const int n0 = std::max(1, static_cast<int>(0.85 * box[0] / d));
  const int n1 = std::max(n0, static_cast<int>(1.15 * box[0] / d) + 1);
  for (int n = n0; n <= n1; ++n) {
    const int up = std::max(1, static_cast<int>(std::lround(n * d / spacing)));
    if (n * d / up < d) continue;
    const double score = std::abs(n * d / up / spacing - 1.0) + 0.02 * std::abs(std::log(n * d / box[0]));
    if (score < best) best = score, best_n = n, best_up = up;
  }
  if (best_n == 0) throw InputError("optimal two-layer base: no spacing fits this box");
  Base<2> base = disc_line(d, d, best_n, 0.0, -d / 2.0);
  for (auto& p : base.particles) p.label = 0;
  const double s = best_n * d / best_up;
  std::vector<DimTraits<2>::Lateral> at;
  for (int k = 0; k < best_up; ++k) at.emplace_back(d / 2.0 + k * s);
  add_resting(base, at, d, -d, 1);
  if (std::abs(s / spacing - 1.0) > 1e-6)
    g.notes.push_back("upper spacing on the dense line's period: " + number_text(s / d) + " d (optimal " +
                      number_text(spacing / d) + " d)");
  return base;
}

}  // namespace

std::string base_type_name(BaseType t) {
  for (const auto& n : type_names)
    if (n.type == t) return n.name;
  return "?";
}

std::string base_type_names(int dim, bool particles_only) {
  std::string names;
  for (const auto& n : type_names) {
    if (!valid_in(n, dim) || (particles_only && is_profile_base(n.type))) continue;
    if (!names.empty()) names += '|';
    names += n.name;
  }
  return names;
}

template <int Dim>
BaseType parse_base_type(const std::string& name) {
  for (const auto& n : type_names)
    if (valid_in(n, Dim) && name == n.name) return n.type;
  throw InputError("--type: unknown " + std::string(DimTraits<Dim>::name) + " base type '" + name +
                   "' (expected " + base_type_names(Dim) + ")");
}

template <int Dim>
void BaseRequest::validate() const {
  bool known = false;
  for (const auto& n : type_names) known = known || (n.type == type && valid_in(n, Dim));
  if (!known)
    throw InputError("--type " + base_type_name(type) + " is not a " + DimTraits<Dim>::name + " base type");
  check_base_parameters<Dim>(*this);  // each parameter's range: the tables' rows
  const double dd = base_diameter();
  for (auto [option, value] : {std::pair{"--box-x", box_x}, std::pair{"--box-z", box_z}}) {
    if (Dim == 2 && std::string(option) == "--box-z") continue;
    if (value > 0.0 && value < dd)
      throw InputError(std::string(option) + " " + number_text(value) +
                       " m is smaller than a base particle (d = " + number_text(dd) + " m)");
  }
  if (type == BaseType::triangles || type == BaseType::drum)
    throw InputError("--type " + base_type_name(type) +
                     ": not a periodic base of particles on a plane (section IV.D); 'dem2d base --type " +
                     base_type_name(type) + "' reports its R_a, the engine and 'roughness' do not take it");
  // The size before anything is made (a 10 m box of 5 mm spheres ran for hours).
  {
    const double L = box_x > 0.0 ? box_x : 30.0 * flow_diameter();
    const double W = Dim == 3 ? (box_z > 0.0 ? box_z : 10.0 * flow_diameter()) : dd;
    const double n = estimated_particles<Dim>();
    if (n > max_base_particles) {
      std::ostringstream m;
      m << "the base would hold about " << std::setprecision(3) << n << " particles (box " << L << (Dim == 3 ? " x " : "")
        << (Dim == 3 ? number_text(W) : std::string()) << " m of particles of d = " << dd << " m), more than "
        << max_base_particles << ": check --box-x" << (Dim == 3 ? ", --box-z" : "") << ", --d, --phi";
      throw InputError(m.str());
    }
  }
}

template <int Dim>
double BaseRequest::estimated_particles() const {
  const double dd = base_diameter();
  const double L = box_x > 0.0 ? box_x : 30.0 * flow_diameter();
  const double W = Dim == 3 ? (box_z > 0.0 ? box_z : 10.0 * flow_diameter()) : dd;
  const double layers = type == BaseType::poured ? hb + 1.5 : (type == BaseType::flat ? 0.0 : 2.0);
  return L * W / (dd * dd) * layers;
}

namespace {

/// A regular layer (hex in 3D, a line of discs in 2D) or the optimal one (Eq. 10), alone or on a dense layer.
template <int Dim>
Base<Dim> lattice_base(const BaseRequest& r, double d, const typename DimTraits<Dim>::Lateral& box, GeneratedBase<Dim>& g) {
  Base<Dim> base;
  const bool optimal = r.type == BaseType::optimal;
  const double side = optimal ? optimal_side<Dim>(r.phi, d) : (1.0 + r.eps) * d;
  if (optimal && side <= d * (1.0 + 1e-12))
    g.notes.push_back("Phi <= Phi_0: the critical void is smaller than a dense layer's; the optimal layer is dense");
  const std::string what = (optimal ? "optimal layer (Eq. 10), spacing " : "regular layer, spacing ") +
                           number_text(side / d) + " d";
  if (r.layers == 2) {
    base = optimal_on_dense(d, side, box, g);
    g.method = what + ", resting on a dense layer (Fig. 10" + (Dim == 3 ? "b" : "d") + ")";
  } else {
    if constexpr (Dim == 3) {
      base = hex_in_box(d, side, box, r.orientation);
      g.method = what + (r.orientation == HexOrientation::streamwise ? ", stream-wise (Fig. 2g)"
                                                                     : ", span-wise (Fig. 2h)");
    } else {
      base = disc_line(d, side, std::max(1, static_cast<int>(std::lround(box[0] / side))), 0.0, -d / 2.0);
      g.method = what + ", a line of discs (Set 11)";
    }
    g.method += ", on the flat plane";
    base.wall = -d;
  }
  return base;
}

/// The other 3D bases: section IV.D's caps and staggered planes, Set 7's random and two-layer bases.
Base<3> other_base_3d(const BaseRequest& r, double d, const DimTraits<3>::Lateral& box, GeneratedBase<3>& g) {
  Base<3> base;
  if (r.type == BaseType::arcs) {
    base = hex_in_box(d, (1.0 + r.eps) * d, box, r.orientation);
    base.wall = -r.delta_value() * d;
    base.critical = CriticalModel{CriticalModel::Kind::arcs, r.delta_value()};
    g.method = "spherical caps of height " + number_text(r.delta_value()) +
               " d (Fig. 17a in 3D; hemispheres at 0.5): a hexagonal layer cut by the plane, spacing " +
               number_text(1.0 + r.eps) + " d";
  } else if (r.type == BaseType::staggered) {
    const double side = dim3::staggered_spacing(r.delta_value(), d);
    const int across = r.orientation == HexOrientation::streamwise ? 0 : 1;
    const int rows = std::max(2, 2 * static_cast<int>(std::lround(box[across] / (std::numbers::sqrt3 * side))));
    const int per = std::max(1, static_cast<int>(std::lround(box[1 - across] / side)));
    base = staggered_planes(d, r.delta_value(), rows, per, r.orientation);
    base.wall = base.wall_height();
    base.critical = CriticalModel{CriticalModel::Kind::staggered, r.delta_value()};
    g.method = "staggered double layer of thickness " + number_text(r.delta_value()) +
               " d (Fig. 18c in 3D: the upper plane in the lower one's holes), spacing " +
               number_text(side / d) + " d";
  } else if (r.type == BaseType::layer) {
    const RandomLayer layer = random_layer(d, r.eta, box, r.seed, r.mc_sweeps, r.progress);
    base.box.length = layer.box;
    for (const auto& c : layer.centres) {
      BaseParticle<3> p;
      p.centre = {c[0], -d / 2.0, c[1]};
      p.diameter = d;
      base.particles.push_back(p);
    }
    base.wall = -d;
    g.psi6 = layer.psi6;
    g.psi6_local = layer.psi6_local;
    g.method = "random layer (Set 7) at eta = " + number_text(r.eta) + ": " + layer.method + ", then " +
               std::to_string(layer.mc_sweeps) + " hard-disc Monte Carlo sweeps";
  } else {  // two-layer
    base = hex_in_box(d, d, box, HexOrientation::streamwise);
    for (auto& p : base.particles) p.label = 0;
    const double area = base.box.length.prod();
    const auto n = static_cast<std::size_t>(std::llround(r.eta * 6.0 * area / (std::numbers::pi * d * d)));
    if (n == 0) throw InputError("--eta " + number_text(r.eta) + " gives no particle in this box");
    add_resting(base, random_pockets(base, d, n, r.seed), d, -d, 1);
    g.method = "two layers (Set 7): a random layer of eta_s = " + number_text(r.eta) +
               " in the pockets of a dense layer";
  }
  return base;
}

/// The other 2D bases: section IV.D's staggered rows and arcs.
Base<2> other_base_2d(const BaseRequest& r, double d, const DimTraits<2>::Lateral& box, GeneratedBase<2>& g) {
  Base<2> base;
  const double spacing = r.type == BaseType::staggered ? dim2::staggered_spacing(r.delta_value(), d)
                                                       : (1.0 + r.eps) * d;
  const int n = std::max(1, static_cast<int>(std::lround(box[0] / spacing)));
  if (r.type == BaseType::staggered) {
    base = staggered_rows(d, r.delta_value(), n);
    base.wall = base.wall_height();
    base.critical = CriticalModel{CriticalModel::Kind::staggered, r.delta_value()};
    g.method = "staggered layer of thickness " + number_text(r.delta_value()) + " d (Fig. 18c), spacing " +
               number_text(spacing / d) + " d (Eq. 16)";
  } else {  // arcs
    base = disc_line(d, spacing, n, 0.0, -d / 2.0);
    base.wall = -r.delta_value() * d;
    base.critical = CriticalModel{CriticalModel::Kind::arcs, r.delta_value()};
    g.method = "arcs of height " + number_text(r.delta_value()) + " d (Fig. 17a): discs cut by the plane, spacing " +
               number_text(1.0 + r.eps) + " d";
  }
  return base;
}

template <int Dim>
GeneratedBase<Dim> generate_validated(const BaseRequest& r) {
  GeneratedBase<Dim> g;
  g.request = r;
  const double d = g.d = r.base_diameter();
  const auto box = requested_box<Dim>(r);
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
    if (box[k] < d)
      throw InputError("the box (" + number_text(box[k]) + " m) is smaller than a base particle (d = " +
                       number_text(d) + " m)");
  Base<Dim>& base = g.base;
  switch (r.type) {
    case BaseType::flat:
      base.box.length = box;
      base.wall = 0.0;
      g.method = "flat plane (Set 9): the wall at y = 0, no particle";
      break;
    case BaseType::poured: {
      PouredBase<Dim> p = poured_base<Dim>(d, r.hb * d, box, r.seed, r.pour, r.progress);
      base = std::move(p.base);
      g.method = p.method;
      g.notes.insert(g.notes.end(), p.notes.begin(), p.notes.end());
      break;
    }
    case BaseType::optimal:
    case BaseType::hex:
    case BaseType::line: base = lattice_base<Dim>(r, d, box, g); break;
    default:
      if constexpr (Dim == 3) base = other_base_3d(r, d, box, g);
      else base = other_base_2d(r, d, box, g);
      break;
  }
  if (!base.particles.empty()) set_top(base, 0.0);
  note_box<Dim>(g, box);
  std::ostringstream origin;
  origin << "generated " << base_type_name(r.type) << " base (" << g.method << "), d = " << d << " m";
  base.origin = origin.str();
  return g;
}

}  // namespace

template <int Dim>
GeneratedBase<Dim> generate_base(const BaseRequest& r) {
  r.validate<Dim>();
  // A pour holds its flow of base particles too: a few hundred bytes each.
  return allocating("the " + base_type_name(r.type) + " base", r.estimated_particles<Dim>(), 400.0,
                    Dim == 3 ? "--box-x, --box-z, --d, --phi, --hb" : "--box-x, --d, --phi, --hb",
                    [&] { return generate_validated<Dim>(r); });
}

template <int Dim>
RoughnessReport<Dim> measure_base(const GeneratedBase<Dim>& g, const SlipThresholds& thresholds,
                                  bool keep_voids) {
  RoughnessOptions options = roughness_options_for(g.base, g.request.phi);
  options.keep_voids = keep_voids;
  return compute_roughness(g.base, g.d, options, thresholds);
}

template RoughnessReport<2> measure_base<2>(const GeneratedBase<2>&, const SlipThresholds&, bool);
template RoughnessReport<3> measure_base<3>(const GeneratedBase<3>&, const SlipThresholds&, bool);
template BaseType parse_base_type<2>(const std::string&);
template BaseType parse_base_type<3>(const std::string&);
template void BaseRequest::validate<2>() const;
template void BaseRequest::validate<3>() const;
template double BaseRequest::estimated_particles<2>() const;
template double BaseRequest::estimated_particles<3>() const;
template GeneratedBase<2> generate_base<2>(const BaseRequest&);
template GeneratedBase<3> generate_base<3>(const BaseRequest&);

}  // namespace dem
