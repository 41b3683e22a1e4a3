#include "core/roughness/roughness.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include "core/common/allocation.hpp"
#include "core/common/huge_pages.hpp"
#include "core/common/errors.hpp"
#include "core/roughness/fold.hpp"
#include "core/roughness/layers.hpp"
#include "core/roughness/local_roughness.hpp"
#include "core/roughness/packing.hpp"

namespace dem {

namespace {

/// The critical model of particle layer `j` (0 = lowest): a staggered row
/// lying on the flat plane has the flat plane as reference, Eq. (6).
CriticalModel layer_model(const CriticalModel& model, int j, Substrate substrate) {
  if (model.kind == CriticalModel::Kind::staggered && j == 0 && substrate == Substrate::flat)
    return CriticalModel{};
  return model;
}

/// Removes the voids that span the box's edge along a bounded (not
/// periodic) lateral axis: two of their particles lie more than half the
/// box apart there, so the void joins them through the periodic image.
/// Returns how many were removed.
template <int Dim>
std::size_t drop_edge_voids(VoidSet<Dim>& voids, const std::vector<typename DimTraits<Dim>::Lateral>& centres,
                            const Base<Dim>& base) {
  bool any = false;
  for (bool b : base.bounded) any |= b;
  if (!any) return 0;
  std::size_t kept = 0;
  for (std::size_t v = 0; v < voids.n_voids(); ++v) {
    bool edge = false;
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      if (!base.bounded[k]) continue;
      for (int a = 0; a < Dim; ++a)
        for (int b = a + 1; b < Dim; ++b)
          edge |= std::abs(centres[voids.vertices[v][a]][k] - centres[voids.vertices[v][b]][k]) >
                  0.5 * base.box.length[k];
    }
    if (edge) continue;
    voids.size[kept] = voids.size[v];
    voids.vertices[kept] = voids.vertices[v];
    ++kept;
  }
  const std::size_t dropped = voids.n_voids() - kept;
  voids.size.resize(kept);
  voids.vertices.resize(kept);
  return dropped;
}

template <int Dim>
void validate(const RoughnessOptions& o) {
  if (!(o.phi > 0.0) || !std::isfinite(o.phi))
    throw InputError("--phi: the size ratio Phi = d_p/d must be positive, got " +
                     std::to_string(o.phi));
  // Checks the model and its delta for this dimension (throws if invalid).
  (void)critical_void<Dim>(o.phi, 1.0, o.convention, o.critical);
}

}  // namespace

template <int Dim>
RoughnessReport<Dim> compute_roughness(const Base<Dim>& base, double d,
                                       const RoughnessOptions& options,
                                       const SlipThresholds& thresholds) {
  validate<Dim>(options);
  RoughnessReport<Dim> report;
  report.options = options;
  report.d = d;
  report.box = base.box;
  report.n_particles = base.n_particles();
  report.thresholds = thresholds;
  report.origin = base.origin;
  report.most_stable_void = most_stable_void<Dim>(options.phi, d, options.convention);

  int n_layers = 0;
  report.particle_layer = assign_layers(base, d, options.layer_tolerance, n_layers);
  std::vector<std::vector<int>> members(n_layers);
  {
    std::vector<std::size_t> count(n_layers, 0);
    for (const int l : report.particle_layer) ++count[l];
    for (int j = 0; j < n_layers; ++j) members[j].reserve(count[j]);
  }
  for (std::size_t i = 0; i < base.n_particles(); ++i)
    members[report.particle_layer[i]].push_back(static_cast<int>(i));

  // A void this large lets a flow particle through (its centre reaches the
  // plane of the void's centres): the geometric A_m / L_m whatever the
  // convention of R_a.
  const double open_void = most_stable_void<Dim>(options.phi, d, Convention::geometric) * (1.0 - 1e-9);
  std::vector<LayerMean> ra_means, rp_means;
  std::vector<LayerRoughness> stats;
  std::size_t n_edge_voids = 0;
  for (int j = 0; j < n_layers; ++j) {
    const CriticalModel model = layer_model(options.critical, j, options.substrate);
    const VoidScale<Dim> scale(options.phi, d, options.convention, model);
    // The layer's lateral centres, written on the threads (the array's
    // first touch shared), and its mean height, summed in order.
    const std::vector<int>& in_layer = members[j];
    const long n_in = static_cast<long>(in_layer.size());
    std::vector<typename DimTraits<Dim>::Lateral> centres(in_layer.size());  // Eigen's: not zeroed
    advise_huge_pages(centres.data(), centres.size() * sizeof(centres[0]));
#pragma omp parallel for schedule(static) if (n_in > 50000)
    for (long k = 0; k < n_in; ++k)
      for (int a = 0; a < DimTraits<Dim>::n_lateral; ++a)
        centres[k][a] = base.particles[in_layer[k]].centre[DimTraits<Dim>::lateral_axes[a]];
    double height = 0.0;
    for (const int i : in_layer) height += base.particles[i].centre[DimTraits<Dim>::vertical_axis];
    VoidSet<Dim> voids;
    try {
      voids = allocating("the triangulation of base layer " + std::to_string(j + 2), static_cast<double>(centres.size()),
                         300.0, "the base: its file, or the box of a generated one",
                         [&] { return find_voids<Dim>(centres, base.box, options.triangulation); });
    } catch (const InputError& e) {
      throw InputError(base.origin + ": layer " + std::to_string(j + 2) + " (paper numbering) at y = " +
                       std::to_string(height / members[j].size()) + " m: " + e.what());
    }
    n_edge_voids += drop_edge_voids<Dim>(voids, centres, base);
    const std::size_t nv = voids.n_voids();
    if (nv == 0)
      throw InputError(base.origin + ": layer " + std::to_string(j + 2) +
                       " (paper numbering) has no void inside the bounded box");
    // Each void's R_aij and w kept only when the report keeps the voids.
    std::vector<double> r(options.keep_voids ? nv : 0), w(options.keep_voids ? nv : 0);
    double* const r_out = r.data();
    double* const w_out = w.data();
    const bool keep = options.keep_voids;
    double sum_r = 0.0, sum_r2 = 0.0, sum_w = 0.0, sum_rai = 0.0;
    double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
    std::size_t n_capped = 0, n_open = 0;
#pragma omp parallel for reduction(+ : sum_r, sum_r2, sum_w, sum_rai, n_capped, n_open) \
    reduction(min : r_min) reduction(max : r_max) schedule(static)
    for (std::size_t v = 0; v < nv; ++v) {
      const double size = voids.size[v];
      const double rai = scale.local(size);
      const double rv = std::min(rai, scale.cap), wv = scale.weight(size);
      if (keep) r_out[v] = rv, w_out[v] = wv;
      sum_rai += rai;
      sum_r += rv;
      sum_r2 += rv * rv;
      sum_w += wv;
      n_capped += size > scale.critical ? 1 : 0;
      n_open += size >= open_void ? 1 : 0;
      r_min = std::min(r_min, rv);
      r_max = std::max(r_max, rv);
    }
    LayerRoughness s;
    s.index = j + 2;
    s.n_particles = members[j].size();
    s.n_voids = nv;
    s.height = height / static_cast<double>(s.n_particles);
    s.critical_void = scale.critical;
    const double n = static_cast<double>(nv);
    s.ra_mean = sum_r / n;
    s.ra_std = std::sqrt(std::max(0.0, sum_r2 / n - s.ra_mean * s.ra_mean));
    s.ra_min = r_min;
    s.ra_max = r_max;
    s.rai_mean = sum_rai / n;
    s.capped_fraction = static_cast<double>(n_capped) / n;
    s.open_fraction = static_cast<double>(n_open) / n;
    s.w = sum_w / n;
    s.eta = packing_density<Dim>(s.n_particles, d, base.box);
    s.c = compactness<Dim>(s.n_particles, d, base.box);
    // Eq. (11): the layer as a whole, one equivalent regular void.
    const double a_eq = equivalent_void<Dim>(s.eta, d);
    s.rp = scale.capped(a_eq);
    s.wp = scale.weight(a_eq);
    ra_means.push_back({s.ra_mean, s.w});
    rp_means.push_back({s.rp, s.wp});
    stats.push_back(s);
    if (options.keep_voids)
      report.voids.push_back({members[j], std::move(voids), std::move(r), std::move(w)});
  }
  const std::vector<double> ra_after = fold_layers(ra_means, options.substrate);
  const std::vector<double> rp_after = fold_layers(rp_means, options.substrate);
  if (options.substrate == Substrate::flat) {
    LayerRoughness flat;
    flat.index = 1;
    flat.flat_plane = true;
    flat.height = std::numeric_limits<double>::quiet_NaN();
    report.layers.push_back(flat);
  }
  for (int j = 0; j < n_layers; ++j) {
    stats[j].ra_folded = ra_after[j];
    stats[j].rp_folded = rp_after[j];
    report.layers.push_back(stats[j]);
  }
  if (n_edge_voids > 0)
    report.warnings.push_back(std::to_string(n_edge_voids) +
                              " void(s) spanning the edge of the box along a non-periodic axis were left out");
  if (!stats.empty() && stats.back().open_fraction > 0.0) {
    const LayerRoughness& top = stats.back();
    std::ostringstream msg;
    msg << std::setprecision(3) << 100.0 * top.open_fraction << " % of the voids of the top layer ("
        << std::llround(top.open_fraction * static_cast<double>(top.n_voids)) << " of " << top.n_voids
        << ") are at least as large as the most stable void: a flow particle of Phi = " << options.phi
        << " fits into them whole and is trapped there (paper Fig. 3b); the flow then runs over the "
           "base and its trapped particles, which R_a does not count";
    report.warnings.push_back(msg.str());
  }
  report.ra = ra_after.empty() ? 0.0 : ra_after.back();
  report.rp = rp_after.empty() ? 0.0 : rp_after.back();
  report.slip_class = classify_ra(report.ra, thresholds);
  report.rp_non_slip = rp_predicts_non_slip(report.rp, thresholds);
  return report;
}

template RoughnessReport<2> compute_roughness<2>(const Base<2>&, double, const RoughnessOptions&,
                                                 const SlipThresholds&);
template RoughnessReport<3> compute_roughness<3>(const Base<3>&, double, const RoughnessOptions&,
                                                 const SlipThresholds&);

}  // namespace dem
