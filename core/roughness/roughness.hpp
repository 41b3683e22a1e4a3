#pragma once
/** @file
 * @brief The roughness indicator of a base: R_a (paper Eq. 1-9), its
 *  per-layer statistics (Fig. 14), R_p (Eq. 11) and the slip class.
 */
#include <string>
#include <vector>

#include "core/geometry/base.hpp"
#include "core/roughness/convention.hpp"
#include "core/roughness/slip_class.hpp"
#include "core/roughness/void_model.hpp"

namespace dem {

/** @brief What to compute R_a for. */
struct RoughnessOptions {
  double phi = 1.0;  ///< size ratio Phi = d_p / d
  Convention convention = Convention::geometric;
  /// Critical-void model of the layers (2D extensions, section IV.D). For
  /// `staggered`, a layer lying on the flat plane keeps Eq. (6).
  CriticalModel critical;
  Substrate substrate = Substrate::flat;
  double layer_tolerance = 0.5;  ///< layer rule, in units of d (see assign_layers)
  Triangulation triangulation = Triangulation::images;
  bool keep_voids = false;  ///< keep every void's values in the report (for VTK output)
};

/** @brief The options a base is evaluated with by default: Phi and the
 *  critical-void model the base carries (standard when it carries none). */
template <int Dim>
RoughnessOptions roughness_options_for(const Base<Dim>& base, double phi) {
  RoughnessOptions options;
  options.phi = phi;
  if (base.critical) options.critical = *base.critical;
  return options;
}

/** @brief Statistics of one particle layer (or of the flat plane). */
struct LayerRoughness {
  int index = 0;             ///< paper numbering: the flat plane is 1, the lowest particle layer 2
  bool flat_plane = false;
  std::size_t n_particles = 0;
  std::size_t n_voids = 0;
  double height = 0.0;       ///< mean centroid height y of the layer
  double critical_void = 0.0;  ///< A_cr or L_cr used for this layer
  double ra_mean = 0.0;      ///< R_aj, Eq. (8a): mean capped local roughness R_aij
  double ra_std = 0.0;       ///< population standard deviation of R_aij
  double ra_min = 0.0, ra_max = 0.0;
  double rai_mean = 0.0;     ///< mean of the uncapped R_ai
  double capped_fraction = 0.0;  ///< fraction of voids larger than the critical one
  /// Fraction of voids at least as large as the most stable void of the
  /// geometric convention (A_m, L_m = (1+Phi)d): a flow particle fits
  /// through them whole and is trapped there (paper Fig. 3b).
  double open_fraction = 0.0;
  double w = 1.0;            ///< w_j, Eq. (8b)
  double eta = 0.0;          ///< packing density eta_j
  double c = 0.0;            ///< compactness c_j
  double rp = 0.0;           ///< R_pj of Eq. (11), capped as Eq. (7b)
  double wp = 1.0;           ///< weight of Eq. (11)
  double ra_folded = 0.0;    ///< R_a of the base up to and including this layer
  double rp_folded = 0.0;    ///< R_p likewise
};

/** @brief Every void of one layer, with its local roughness and weight. */
template <int Dim>
struct LayerVoids {
  std::vector<int> particles;  ///< base particle indices of the layer
  VoidSet<Dim> voids;          ///< vertices index into `particles`
  std::vector<double> roughness;  ///< R_aij (capped)
  std::vector<double> weight;     ///< w_ij
};

/** @brief The full roughness report of a base. */
template <int Dim>
struct RoughnessReport {
  RoughnessOptions options;
  double d = 0.0;
  PeriodicBox<Dim> box;
  std::size_t n_particles = 0;
  double most_stable_void = 0.0;  ///< A_m or L_m
  double ra = 0.0;
  double rp = 0.0;
  SlipClass slip_class = SlipClass::slip;
  bool rp_non_slip = false;
  SlipThresholds thresholds;
  std::vector<LayerRoughness> layers;  ///< bottom first, the flat plane included when substrate = flat
  std::vector<int> particle_layer;     ///< 0-based particle layer of every particle
  std::vector<LayerVoids<Dim>> voids;  ///< per particle layer, when options.keep_voids
  std::vector<std::string> warnings;
  std::string origin;

  /** @brief One value of each particle layer, bottom first, the flat
   *  plane left out: `&LayerRoughness::eta`, the packing density eta_j
   *  (`base --json`'s `eta`, the chute summary's `base.eta`), or
   *  `&LayerRoughness::open_fraction`, the fraction of the layer's voids
   *  that trap a flow particle (their `open_fraction`). */
  std::vector<double> per_particle_layer(double LayerRoughness::*value) const {
    std::vector<double> out;
    for (const auto& l : layers)
      if (!l.flat_plane) out.push_back(l.*value);
    return out;
  }
};

/** @brief Computes the roughness of a checked base (see check_base).
 *  @throws InputError when a layer cannot be evaluated. */
template <int Dim>
RoughnessReport<Dim> compute_roughness(const Base<Dim>& base, double d,
                                       const RoughnessOptions& options,
                                       const SlipThresholds& thresholds);

extern template RoughnessReport<2> compute_roughness<2>(const Base<2>&, double,
                                                        const RoughnessOptions&,
                                                        const SlipThresholds&);
extern template RoughnessReport<3> compute_roughness<3>(const Base<3>&, double,
                                                        const RoughnessOptions&,
                                                        const SlipThresholds&);

}  // namespace dem
