#pragma once
/** @file
 * @brief Every base of the paper's Table I from one request: the generator
 *  of each type, the box made commensurate where a lattice needs it, the top
 *  of the base at y = 0 and the flat plane under it.
 */
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"
#include "core/bases/lattice.hpp"
#include "core/bases/poured.hpp"
#include "core/roughness/roughness.hpp"

namespace dem {

/** @brief The base types. 3D: poured (Sets 1-6, 10), layer and two-layer
 *  (Set 7), hex and optimal (Set 8), flat (Set 9). 2D: line (Set 11),
 *  staggered and arcs (section IV.D, Fig. 17-18), optimal, poured, flat.
 *  `optimal` is `hex` (3D) or `line` (2D) at the optimal spacing of Eq. 10. */
enum class BaseType { poured, layer, two_layer, hex, optimal, flat, line, staggered, arcs, triangles, drum };

/** @brief True for the 2D bases of section IV.D that are not a periodic line
 *  of discs (triangular asperities, beads on a drum wall): `base` reports
 *  their R_a from dim2/triangular_asperities.hpp and dim2/drum.hpp;
 *  generate_base refuses them. */
inline bool is_profile_base(BaseType t) { return t == BaseType::triangles || t == BaseType::drum; }

/** @brief The name of a type as the command line spells it ("two-layer"). */
std::string base_type_name(BaseType t);

/** @brief The base types of dimension `dim`, '|'-separated, as `--type`
 *  takes them; `particles_only`: without the profiles (is_profile_base),
 *  which the engine does not take (`chute --base-type`). */
std::string base_type_names(int dim, bool particles_only = false);
/** @brief Parses a type valid in dimension `Dim`.
 *  @throws InputError naming the types of that dimension. */
template <int Dim>
BaseType parse_base_type(const std::string& name);

/** @brief The most particles a generated base may hold (Table I's bases
 *  hold 10^2 to 10^4): a larger request is refused before anything is made. */
inline constexpr double max_base_particles = 2e6;

/** @brief What to generate (SI units; the paper's names). */
struct BaseRequest {
  BaseType type = BaseType::optimal;
  double phi = 1.0;    ///< size ratio Phi = d_p / d
  /// Base particle diameter d, m; 0: d_p / Phi with the paper's d_p = 5 mm.
  double d = 0.0;
  /// Box L (x) and W (z, 3D), m; 0: the paper's 30 d_p and 10 d_p.
  double box_x = 0.0, box_z = 0.0;
  double hb = 1.8;     ///< poured: H_b / d, the wall at y = -H_b
  PourOptions pour;    ///< poured: the pour's mu and e, the trimming rule
  double eta = 0.3;    ///< layer: eta; two-layer: eta_s of the upper layer
  HexOrientation orientation = HexOrientation::streamwise;  ///< hex, optimal
  double eps = 0.0;    ///< spacing eps = L_ij / d - 1 (hex, line, arcs)
  /// staggered: thickness / d; arcs, triangles: height / d; NaN (unset):
  /// the type's own (delta_value)
  double delta = std::numeric_limits<double>::quiet_NaN();
  double drum_radius = 0.0;  ///< drum: radius of the drum wall, m
  /// hex, line, optimal: 1, the regular layer on the flat plane; 2, resting
  /// on a dense layer (rotated by 30 deg in 3D, as Fig. 10b)
  int layers = 1;
  unsigned seed = 1;   ///< random types
  long mc_sweeps = 2000;  ///< layer: hard-disc Monte Carlo sweeps
  /// Lines of progress of a long generation (the pour, a random layer's Monte Carlo); empty: none.
  std::function<void(const std::string&)> progress;

  double base_diameter() const { return d > 0.0 ? d : 0.005 / phi; }
  double flow_diameter() const { return phi * base_diameter(); }
  /// `delta`, or where it is unset the type's own: arcs 0.5 (hemispheres),
  /// staggered and triangles 1.2.
  double delta_value() const { return !std::isnan(delta) ? delta : type == BaseType::arcs ? 0.5 : 1.2; }
  /** @throws InputError naming the bad value (negative eta, eta above close
   *  packing, H_b < d, a box smaller than a particle, ...). */
  template <int Dim>
  void validate() const;
  /// About how many particles the base will hold (its box over the layers
  /// it has: H_b/d + 1.5 for a pour), for the size checks.
  template <int Dim>
  double estimated_particles() const;
};

/** @brief A generated base with what the generator knows about it. */
template <int Dim>
struct GeneratedBase {
  Base<Dim> base;
  BaseRequest request;
  double d = 0.0;
  std::string method;              ///< how it was made, in words
  std::vector<std::string> notes;  ///< box adjustments, departures from the request
  std::optional<double> psi6;      ///< random layer: global hexatic order
  std::optional<double> psi6_local;
};

/** @brief Generates the base of `request` (validated first).
 *  @throws InputError on a bad request, SimulationError if pouring fails. */
template <int Dim>
GeneratedBase<Dim> generate_base(const BaseRequest& request);

/** @brief R_a, R_p and the class of a generated base, measured with its own
 *  options (the critical model of arcs and staggered layers). */
template <int Dim>
RoughnessReport<Dim> measure_base(const GeneratedBase<Dim>& g, const SlipThresholds& thresholds,
                                  bool keep_voids = false);

extern template RoughnessReport<2> measure_base<2>(const GeneratedBase<2>&, const SlipThresholds&, bool);
extern template RoughnessReport<3> measure_base<3>(const GeneratedBase<3>&, const SlipThresholds&, bool);
extern template BaseType parse_base_type<2>(const std::string&);
extern template BaseType parse_base_type<3>(const std::string&);
extern template void BaseRequest::validate<2>() const;
extern template void BaseRequest::validate<3>() const;
extern template double BaseRequest::estimated_particles<2>() const;
extern template double BaseRequest::estimated_particles<3>() const;
extern template GeneratedBase<2> generate_base<2>(const BaseRequest&);
extern template GeneratedBase<3> generate_base<3>(const BaseRequest&);

}  // namespace dem
