#include "core/bases/random_layer.hpp"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "core/common/errors.hpp"
#include "core/geometry/bond_order.hpp"

namespace dem {

namespace {

using Lateral = DimTraits<3>::Lateral;

/** Close packing of discs, c = pi / (2 sqrt 3); eta = 2/3 c. */
constexpr double c_close = std::numbers::pi / (2.0 * std::numbers::sqrt3);

/** A periodic grid of cells of side >= d holding disc indices: overlap
 *  queries look at the 3 x 3 cells around a point. */
class DiscGrid {
 public:
  DiscGrid(const Lateral& box, double d) : box_(box), d2_(d * d) {
    for (int k = 0; k < 2; ++k) n_[k] = std::max(1, static_cast<int>(box[k] / d));
    cells_.resize(static_cast<std::size_t>(n_[0]) * n_[1]);
  }
  int cell(const Lateral& x) const {
    int c[2];
    for (int k = 0; k < 2; ++k)
      c[k] = std::min(n_[k] - 1, static_cast<int>(x[k] / box_[k] * n_[k]));
    return c[0] * n_[1] + c[1];
  }
  void insert(int i, const Lateral& x) { cells_[cell(x)].push_back(i); }
  void erase(int i, const Lateral& x) {
    auto& v = cells_[cell(x)];
    v.erase(std::find(v.begin(), v.end(), i));
  }
  /** True when a disc at `x` overlaps a disc of `points` other than `skip`. */
  bool overlaps(const Lateral& x, const std::vector<Lateral>& points, int skip) const {
    return visit_near(x, points, skip, [&](int, double r2) { return r2 < d2_; });
  }
  /** Indices of `points` (other than `skip`) within `radius` <= cell side of `x`. */
  std::vector<int> within(const Lateral& x, const std::vector<Lateral>& points, double radius,
                          int skip) const {
    std::vector<int> found;
    visit_near(x, points, skip, [&](int j, double r2) {
      if (r2 <= radius * radius) found.push_back(j);
      return false;
    });
    return found;
  }

 private:
  /** Calls stop(j, r2) for the points of the 3 x 3 cells around `x` (all
   *  cells along an axis of fewer than 3), r2 the squared minimum-image
   *  distance; returns true as soon as `stop` does. */
  template <class Stop>
  bool visit_near(const Lateral& x, const std::vector<Lateral>& points, int skip, Stop stop) const {
    const int c = cell(x);
    const int cx = c / n_[1], cz = c % n_[1];
    const int lo_x = n_[0] < 3 ? 0 : cx - 1, hi_x = n_[0] < 3 ? n_[0] - 1 : cx + 1;
    const int lo_z = n_[1] < 3 ? 0 : cz - 1, hi_z = n_[1] < 3 ? n_[1] - 1 : cz + 1;
    for (int a = lo_x; a <= hi_x; ++a)
      for (int b = lo_z; b <= hi_z; ++b)
        for (int j : cells_[((a + n_[0]) % n_[0]) * n_[1] + (b + n_[1]) % n_[1]]) {
          if (j == skip) continue;
          double r2 = 0.0;
          for (int k = 0; k < 2; ++k) {
            double dx = x[k] - points[j][k];
            dx -= box_[k] * std::round(dx / box_[k]);
            r2 += dx * dx;
          }
          if (stop(j, r2)) return true;
        }
    return false;
  }

  Lateral box_;
  double d2_;
  int n_[2];
  std::vector<std::vector<int>> cells_;
};

double wrap(double x, double L) { return PeriodicBox<3>::wrap(x, L); }

/// `n` discs of diameter `d` placed one by one at random where they overlap none before.
std::vector<Lateral> random_sequential_addition(const Lateral& box, double d, std::size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Lateral> x;
  DiscGrid grid(box, d);
  const long max_tries = 1000L * static_cast<long>(n) + 100000L;
  for (long t = 0; x.size() < n && t < max_tries; ++t) {
    const Lateral p(unit(rng) * box[0], unit(rng) * box[1]);
    if (grid.overlaps(p, x, -1)) continue;
    grid.insert(static_cast<int>(x.size()), p);
    x.push_back(p);
  }
  if (x.size() < n)
    throw InputError("random layer: random sequential addition placed only " + std::to_string(x.size()) + " of " +
                     std::to_string(n) + " particles");
  return x;
}

/** `n` sites, drawn at random, of the triangular lattice (rows along z) of
 *  fewest sites at spacing >= d in `out.box`; where none fits, the box made
 *  commensurate with the close-packed lattice (`out.box`, `box_adjusted`)
 *  and `n` counted again by `count`. */
template <class Count>
std::vector<Lateral> lattice_with_vacancies(RandomLayer& out, double d, double eta, std::size_t n, const Count& count,
                                            std::mt19937_64& rng) {
  const Lateral box = out.box;
  int rows = 0, per = 0;
  auto fits = [&](const Lateral& b, int r, int p) {
    const double gap = b[0] / r, along = b[1] / p;
    return std::min(along, std::hypot(gap, along / 2.0)) >= d * (1.0 - 1e-12);
  };
  double best = std::numeric_limits<double>::infinity();
  const int max_r = static_cast<int>(box[0] / (d * std::numbers::sqrt3 / 2.0)) + 1;
  const int max_p = static_cast<int>(box[1] / d) + 1;
  for (int r = 2; r <= max_r; r += 2)
    for (int p = 1; p <= max_p; ++p) {
      if (static_cast<std::size_t>(r) * p < n || !fits(box, r, p)) continue;
      const double sites = static_cast<double>(r) * p;
      if (sites < best) best = sites, rows = r, per = p;
    }
  if (rows == 0) {
    // Make the box commensurate with the close-packed lattice.
    rows = std::max(2, 2 * static_cast<int>(std::lround(box[0] / (std::numbers::sqrt3 * d))));
    per = std::max(1, static_cast<int>(std::lround(box[1] / d)));
    out.box = Lateral(rows * std::numbers::sqrt3 / 2.0 * d, per * d);
    out.box_adjusted = true;
    n = count(out.box);
    if (n > static_cast<std::size_t>(rows) * per)
      throw InputError("random layer: eta = " + std::to_string(eta) +
                       " does not fit this box even as a close-packed layer");
  }
  const double gap = out.box[0] / rows, along = out.box[1] / per;
  std::vector<Lateral> sites;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < per; ++k) sites.emplace_back(r * gap, wrap((k + 0.5 * (r % 2)) * along, out.box[1]));
  std::shuffle(sites.begin(), sites.end(), rng);
  return {sites.begin(), sites.begin() + static_cast<long>(n)};
}

/// `sweeps` sweeps of hard-disc Monte Carlo over `x` in `box`: randomises
/// the start without ever overlapping; the last sweep's acceptance.
double hard_disc_monte_carlo(std::vector<Lateral>& x, const Lateral& box, double d, long sweeps,
                             std::mt19937_64& rng, const std::function<void(const std::string&)>& progress) {
  const auto started = std::chrono::steady_clock::now();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  DiscGrid grid(box, d);
  for (std::size_t i = 0; i < x.size(); ++i) grid.insert(static_cast<int>(i), x[i]);
  double step = 0.5 * d, acceptance = 0.0;
  std::uniform_int_distribution<std::size_t> pick(0, x.size() - 1);
  for (long s = 0; s < sweeps; ++s) {
    std::size_t accepted = 0;
    for (std::size_t m = 0; m < x.size(); ++m) {
      const std::size_t i = pick(rng);
      const Lateral trial(wrap(x[i][0] + step * (2.0 * unit(rng) - 1.0), box[0]),
                          wrap(x[i][1] + step * (2.0 * unit(rng) - 1.0), box[1]));
      if (grid.overlaps(trial, x, static_cast<int>(i))) continue;
      grid.erase(static_cast<int>(i), x[i]);
      x[i] = trial;
      grid.insert(static_cast<int>(i), x[i]);
      ++accepted;
    }
    acceptance = static_cast<double>(accepted) / static_cast<double>(x.size());
    step = std::clamp(step * (acceptance > 0.4 ? 1.1 : 0.9), 1e-6 * d, 0.5 * d);
    if (progress) {
      const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::ostringstream line;
      line << "randomising the layer of " << x.size() << " discs: Monte Carlo sweep " << s + 1 << " of " << sweeps
           << ", acceptance " << std::setprecision(2) << acceptance << ", ETA " << std::fixed << std::setprecision(0)
           << spent / static_cast<double>(s + 1) * static_cast<double>(sweeps - s - 1) << " s";
      progress(line.str());
    }
  }
  return acceptance;
}

}  // namespace

RandomLayer random_layer(double d, double eta, Lateral box, unsigned seed, long sweeps,
                         const std::function<void(const std::string&)>& progress) {
  if (!(d > 0.0)) throw InputError("random layer: the diameter d must be positive");
  if (!(eta > 0.0)) throw InputError("--eta must be positive, got " + std::to_string(eta));
  if (!(eta <= 2.0 / 3.0 * c_close))
    throw InputError("--eta " + std::to_string(eta) +
                     " is above the close packing of a layer with coplanar centroids, "
                     "eta = pi/(3 sqrt 3) = 0.6046");
  if (!(box[0] >= d && box[1] >= d))
    throw InputError("random layer: the box is smaller than a particle");
  RandomLayer out;
  out.box = box;
  std::mt19937_64 rng(seed);
  const double c = 1.5 * eta;
  auto count = [&](const Lateral& b) {
    return static_cast<std::size_t>(std::llround(c * b[0] * b[1] / (std::numbers::pi * d * d / 4.0)));
  };
  const std::size_t n = count(box);
  if (n == 0) throw InputError("random layer: eta and the box give no particle");
  out.method = c <= 0.45 ? "random sequential addition" : "lattice with vacancies";
  std::vector<Lateral> x = c <= 0.45 ? random_sequential_addition(box, d, n, rng)
                                     : lattice_with_vacancies(out, d, eta, n, count, rng);
  if (sweeps > 0) out.acceptance = hard_disc_monte_carlo(x, out.box, d, sweeps, rng, progress);
  out.mc_sweeps = sweeps;
  out.centres = std::move(x);
  out.eta = static_cast<double>(out.centres.size()) * std::numbers::pi * d * d / 6.0 /
            (out.box[0] * out.box[1]);
  std::vector<Eigen::Vector2d> pts(out.centres.begin(), out.centres.end());
  const BondOrder order = hexatic_order(pts, out.box, {true, true});
  out.psi6 = order.global;
  out.psi6_local = order.local;
  return out;
}

std::vector<Lateral> random_pockets(const Base<3>& lower, double d, std::size_t n, unsigned seed) {
  // The pockets of a hexagonal layer are the centroids of its triangles,
  // two per particle: with e and e' bonds 60 deg apart, the triangles
  // (p, p + e, p + e') and (p, p + e', p + e' rotated by 60 deg), whose
  // centroids lie at d/sqrt(3) from p at 30 and 90 deg from e.
  if (lower.particles.size() < 3) throw InputError("two-layer base: the dense layer is empty");
  std::vector<Lateral> pockets;
  const double r = d / std::numbers::sqrt3;
  const auto& box = lower.box.length;
  const auto& p0 = lower.particles.front().centre;
  double best = std::numeric_limits<double>::infinity();
  double angle0 = 0.0;
  for (std::size_t j = 1; j < lower.particles.size(); ++j) {
    const auto& q = lower.particles[j].centre;
    const double dx = lower.box.minimum_image(q[0] - p0[0], 0);
    const double dz = lower.box.minimum_image(q[2] - p0[2], 1);
    if (dx * dx + dz * dz < best) best = dx * dx + dz * dz, angle0 = std::atan2(dz, dx);
  }
  for (const auto& p : lower.particles)
    for (int k = 0; k < 2; ++k) {
      const double a = angle0 + std::numbers::pi / 6.0 + k * std::numbers::pi / 3.0;
      pockets.emplace_back(wrap(p.centre[0] + r * std::cos(a), box[0]),
                           wrap(p.centre[2] + r * std::sin(a), box[1]));
    }
  // Random sequential addition over the pockets jams near eta_s = 0.29;
  // between passes, hard-disc moves of the placed particles to neighbouring
  // pockets (lattice-gas Monte Carlo) open room for more.
  std::mt19937_64 rng(seed);
  std::shuffle(pockets.begin(), pockets.end(), rng);
  DiscGrid pocket_cells(box, d);
  for (std::size_t q = 0; q < pockets.size(); ++q) pocket_cells.insert(static_cast<int>(q), pockets[q]);
  std::vector<std::vector<int>> near(pockets.size());
  for (std::size_t q = 0; q < pockets.size(); ++q)
    near[q] = pocket_cells.within(pockets[q], pockets, 1.001 * d, static_cast<int>(q));
  std::vector<Lateral> chosen;
  std::vector<int> at;  // pocket of each chosen particle
  DiscGrid grid(box, d);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int pass = 0; pass < 50 && chosen.size() < n; ++pass) {
    for (std::size_t q = 0; q < pockets.size() && chosen.size() < n; ++q) {
      if (grid.overlaps(pockets[q], chosen, -1)) continue;
      grid.insert(static_cast<int>(chosen.size()), pockets[q]);
      chosen.push_back(pockets[q]);
      at.push_back(static_cast<int>(q));
    }
    for (int sweep = 0; sweep < 20 && chosen.size() < n; ++sweep)
      for (std::size_t m = 0; m < chosen.size(); ++m) {
        const auto i = static_cast<std::size_t>(unit(rng) * static_cast<double>(chosen.size())) % chosen.size();
        const auto& options = near[at[i]];
        if (options.empty()) continue;
        const int q = options[static_cast<std::size_t>(unit(rng) * static_cast<double>(options.size())) % options.size()];
        if (grid.overlaps(pockets[q], chosen, static_cast<int>(i))) continue;
        grid.erase(static_cast<int>(i), chosen[i]);
        chosen[i] = pockets[q];
        at[i] = q;
        grid.insert(static_cast<int>(i), chosen[i]);
      }
  }
  if (chosen.size() < n)
    throw InputError("two-layer base: the pockets of the dense layer took only " +
                     std::to_string(chosen.size()) + " of " + std::to_string(n) +
                     " particles; lower eta_s");
  return chosen;
}

}  // namespace dem
