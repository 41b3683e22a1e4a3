#include "core/bases/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "dim2/critical_length.hpp"
#include "dim3/critical_area.hpp"

namespace dem {

namespace {
/// Labels `lower`'s particles 0 and appends `upper`'s labelled 1.
template <int Dim>
void stack_labelled(Base<Dim>& lower, const Base<Dim>& upper) {
  for (auto& p : lower.particles) p.label = 0;
  for (auto p : upper.particles) {
    p.label = 1;
    lower.particles.push_back(p);
  }
}
}  // namespace

Base<3> hexagonal_layer(double d, double side, int n_rows, int n_per_row, HexOrientation o,
                        DimTraits<3>::Lateral origin, double height) {
  if (n_rows <= 0 || n_per_row <= 0 || n_rows % 2 != 0)
    throw InputError("hexagonal layer: the row count must be even and positive, got " +
                     std::to_string(n_rows) + " rows of " + std::to_string(n_per_row));
  if (!(side >= d * (1.0 - 1e-12)))
    throw InputError("hexagonal layer: spacing below the particle diameter");
  const double row_gap = side * std::numbers::sqrt3 / 2.0;
  Base<3> base;
  base.origin = std::string("hexagonal layer (") +
                (o == HexOrientation::streamwise ? "stream-wise" : "span-wise") + ")";
  // a: across the rows, b: along a row.
  const int a_axis = o == HexOrientation::streamwise ? 0 : 1;  // lateral index (x=0, z=1)
  const int b_axis = 1 - a_axis;
  DimTraits<3>::Lateral length;
  length[a_axis] = n_rows * row_gap;
  length[b_axis] = n_per_row * side;
  base.box.length = length;
  for (int r = 0; r < n_rows; ++r)
    for (int k = 0; k < n_per_row; ++k) {
      DimTraits<3>::Lateral p;
      p[a_axis] = origin[a_axis] + r * row_gap;
      p[b_axis] = origin[b_axis] + (k + (r % 2 == 1 ? 0.5 : 0.0)) * side;
      BaseParticle<3> q;
      q.centre = {PeriodicBox<3>::wrap(p[0], length[0]), height,
                  PeriodicBox<3>::wrap(p[1], length[1])};
      q.diameter = d;
      base.particles.push_back(q);
    }
  return base;
}

Base<2> disc_line(double d, double spacing, int n, double x0, double height) {
  if (n <= 0) throw InputError("disc line: the particle count must be positive");
  if (!(spacing >= d * (1.0 - 1e-12)))
    throw InputError("disc line: spacing below the particle diameter");
  Base<2> base;
  base.origin = "line of discs";
  base.box.length[0] = n * spacing;
  for (int i = 0; i < n; ++i) {
    BaseParticle<2> q;
    q.centre = {PeriodicBox<2>::wrap(x0 + i * spacing, base.box.length[0]), height};
    q.diameter = d;
    base.particles.push_back(q);
  }
  return base;
}

Base<2> staggered_rows(double d, double delta, int n) {
  const double spacing = dim2::staggered_spacing(delta, d);
  Base<2> base = disc_line(d, spacing, n, 0.0, d / 2.0);
  const Base<2> upper = disc_line(d, spacing, n, spacing / 2.0, d / 2.0 + (delta - 1.0) * d);
  stack_labelled(base, upper);
  base.origin = "staggered rows, delta = " + std::to_string(delta);
  return base;
}

Base<3> staggered_planes(double d, double delta, int n_rows, int n_per_row, HexOrientation o) {
  const double side = dim3::staggered_spacing(delta, d);
  Base<3> base = hexagonal_layer(d, side, n_rows, n_per_row, o, {0.0, 0.0}, d / 2.0);
  // A hole of the lower plane: the centroid of the triangle of particles
  // (row 0, k 0), (row 0, k 1), (row 1, k 0), a third of a row gap across.
  DimTraits<3>::Lateral hole;
  const int a_axis = o == HexOrientation::streamwise ? 0 : 1;
  hole[a_axis] = side * std::numbers::sqrt3 / 6.0;
  hole[1 - a_axis] = side / 2.0;
  const Base<3> upper = hexagonal_layer(d, side, n_rows, n_per_row, o, hole, d / 2.0 + (delta - 1.0) * d);
  stack_labelled(base, upper);
  base.origin = "staggered double layer, delta = " + std::to_string(delta);
  return base;
}

LatticeFit fit_triangular_lattice(double d, double area_per_particle, DimTraits<3>::Lateral box,
                                  HexOrientation o) {
  const int a_axis = o == HexOrientation::streamwise ? 0 : 1;
  const int b_axis = 1 - a_axis;
  const double side = std::sqrt(2.0 * area_per_particle / std::numbers::sqrt3);
  const double ideal = std::numbers::sqrt3 / 2.0;  // row gap / spacing of an equilateral lattice
  LatticeFit best;
  best.score = std::numeric_limits<double>::infinity();
  const int max_rows = static_cast<int>(2.0 * box[a_axis] / (ideal * side)) + 2;
  const int max_per = static_cast<int>(2.0 * box[b_axis] / side) + 2;
  for (int rows = 2; rows <= max_rows; rows += 2)
    for (int per = 1; per <= max_per; ++per) {
      const double gap = box[a_axis] / rows, along = box[b_axis] / per;
      const double distortion = std::abs(gap / along / ideal - 1.0);
      const double nearest = std::min(along, std::hypot(gap, along / 2.0));
      if (distortion > 0.15 || nearest < d * (1.0 - 1e-12)) continue;
      const double score = std::abs(gap * along / area_per_particle - 1.0) + 0.01 * distortion;
      if (score < best.score) best = {rows, per, score};
    }
  return best;
}

Base<3> fitted_triangular_layer(double d, double area_per_particle, DimTraits<3>::Lateral box,
                                HexOrientation o, DimTraits<3>::Lateral origin, double height) {
  const int a_axis = o == HexOrientation::streamwise ? 0 : 1;
  const int b_axis = 1 - a_axis;
  const LatticeFit fit = fit_triangular_lattice(d, area_per_particle, box, o);
  if (fit.n_rows == 0)
    throw InputError("no triangular lattice of " + std::to_string(area_per_particle / (d * d)) +
                     " d^2 per particle fits the box");
  const int best_rows = fit.n_rows, best_per = fit.n_per_row;
  Base<3> base = hexagonal_layer(d, d, best_rows, best_per, o, {0.0, 0.0}, height);
  const double gap = box[a_axis] / best_rows, along = box[b_axis] / best_per;
  for (int r = 0, i = 0; r < best_rows; ++r)
    for (int k = 0; k < best_per; ++k, ++i) {
      DimTraits<3>::Lateral p;
      p[a_axis] = origin[a_axis] + r * gap;
      p[b_axis] = origin[b_axis] + (k + (r % 2 == 1 ? 0.5 : 0.0)) * along;
      base.particles[i].centre[0] = PeriodicBox<3>::wrap(p[0], box[0]);
      base.particles[i].centre[2] = PeriodicBox<3>::wrap(p[1], box[1]);
    }
  base.box.length = box;
  base.origin = "fitted triangular layer";
  return base;
}

template <int Dim>
void add_resting(Base<Dim>& base, const std::vector<typename DimTraits<Dim>::Lateral>& positions,
                 double d, double wall, int label) {
  constexpr int y = DimTraits<Dim>::vertical_axis;
  const std::size_t n_below = base.particles.size();
  for (const auto& q : positions) {
    double height = wall + d / 2.0;
    for (std::size_t j = 0; j < n_below; ++j) {
      const auto& p = base.particles[j];
      double r2 = 0.0;
      for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
        const double dx =
            base.box.minimum_image(q[k] - p.centre[DimTraits<Dim>::lateral_axes[k]], k);
        r2 += dx * dx;
      }
      const double contact = (d + p.diameter) / 2.0;
      if (r2 < contact * contact)
        height = std::max(height, p.centre[y] + std::sqrt(contact * contact - r2));
    }
    BaseParticle<Dim> b;
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
      b.centre[DimTraits<Dim>::lateral_axes[k]] = PeriodicBox<Dim>::wrap(q[k], base.box.length[k]);
    b.centre[y] = height;
    b.diameter = d;
    b.label = label;
    base.particles.push_back(b);
  }
}

template <int Dim>
void set_top(Base<Dim>& base, double top) {
  const double shift = top - base.top_height();
  for (auto& p : base.particles) p.centre[DimTraits<Dim>::vertical_axis] += shift;
  base.wall = base.wall_height() + (base.wall ? shift : 0.0);
}

template void add_resting<2>(Base<2>&, const std::vector<DimTraits<2>::Lateral>&, double, double,
                             int);
template void add_resting<3>(Base<3>&, const std::vector<DimTraits<3>::Lateral>&, double, double,
                             int);
template void set_top<2>(Base<2>&, double);
template void set_top<3>(Base<3>&, double);

template <>
Base<3> example_base<3>() {
  const double d = 0.005;
  const int k = 4;  // box 24 rows x 12 = 0.104 m x 0.06 m
  Base<3> lower = hexagonal_layer(d, d, 6 * k, 3 * k, HexOrientation::streamwise, {0.0, 0.0},
                                  d / 2.0);
  // The sqrt(3) x sqrt(3) lattice of one kind of pocket, rotated by 30 deg.
  const DimTraits<3>::Lateral pocket{std::numbers::sqrt3 / 6.0 * d, d / 2.0};
  const Base<3> upper =
      hexagonal_layer(d, std::numbers::sqrt3 * d, 2 * k, 3 * k, HexOrientation::spanwise, pocket,
                      d / 2.0 + std::sqrt(2.0 / 3.0) * d);
  lower.particles.insert(lower.particles.end(), upper.particles.begin(), upper.particles.end());
  lower.origin = "built-in example: two-layer optimal base of Fig. 10b (Phi = 1), d = 5 mm";
  return lower;
}

template <>
Base<2> example_base<2>() {
  const double d = 0.005;
  const int n = 15;  // box 30 d = 0.15 m
  Base<2> lower = disc_line(d, d, 2 * n, 0.0, d / 2.0);
  const Base<2> upper = disc_line(d, 2.0 * d, n, d / 2.0, d / 2.0 + std::sqrt(3.0) / 2.0 * d);
  lower.particles.insert(lower.particles.end(), upper.particles.begin(), upper.particles.end());
  lower.origin = "built-in example: two-layer optimal base of Fig. 10d (Phi = 1), d = 5 mm";
  return lower;
}

}  // namespace dem
