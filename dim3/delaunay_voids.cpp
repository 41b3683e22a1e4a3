/** @file
 * @brief 3D voids: the Delaunay triangles of a layer's centroids projected on
 *  the base plane (x, z), periodic in x and z (paper Fig. 5), by CGAL.
 *
 * Two ways, giving the same voids:
 *  - `images`: CGAL's plain Delaunay_triangulation_2 of the centres plus
 *    their periodic images (the paper's ghost particles) in a margin around
 *    the box. A triangle is kept once: when its lexicographically smallest
 *    vertex (by x, then z) is an original centre, i.e. lies in [0,L)x[0,W).
 *    Each periodic triangle has exactly one such translate. The result is
 *    checked: every kept triangle's circumdisk lies inside the region
 *    covered by images (so it is empty of all periodic copies), there are
 *    2N of them (Euler on the torus) and their areas sum to L*W. A failed
 *    disk check widens the margin; a failed count on degenerate input
 *    (cocircular centres, triangulated differently in two images) retries
 *    with the centres perturbed by 1e-10 of the mean spacing.
 *  - `periodic`: CGAL's Periodic_2_Delaunay_triangulation_2, whose domain
 *    must be a square: the box is tiled p x q times to a square when
 *    p L = q W for small integers, each triangle kept in its first tile.
 */
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_2.h>
#include <CGAL/Periodic_2_Delaunay_triangulation_traits_2.h>
#include <CGAL/Periodic_2_triangulation_face_base_2.h>
#include <CGAL/Periodic_2_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/common/errors.hpp"
#include "core/roughness/void_model.hpp"
#include "dim3/hero.hpp"

namespace dem {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;

using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;

using PGT = CGAL::Periodic_2_Delaunay_triangulation_traits_2<K>;
using PVb = CGAL::Triangulation_vertex_base_with_info_2<
    int, PGT, CGAL::Periodic_2_triangulation_vertex_base_2<PGT>>;
using PFb = CGAL::Periodic_2_triangulation_face_base_2<PGT>;
using PTds = CGAL::Triangulation_data_structure_2<PVb, PFb>;
using PeriodicDelaunay = CGAL::Periodic_2_Delaunay_triangulation_2<PGT, PTds>;

using Indexed = std::pair<Point, int>;

/// Hilbert order (CGAL's spatial sort, median policy) of points with indices:
/// insertion in this order, each with the previous vertex as hint, is about
/// twice as fast as CGAL's range insertion at 10^6 points.
void hilbert_sort(std::vector<Indexed>& pts) {
  using Traits = CGAL::Spatial_sort_traits_adapter_2<K, CGAL::First_of_pair_property_map<Indexed>>;
  CGAL::spatial_sort(pts.begin(), pts.end(), Traits(), CGAL::Hilbert_sort_middle_policy());
}

bool lex_less(const Point& a, const Point& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

double side(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

/// Appends a triangle given by its (unwrapped) vertices and original indices.
void add_triangle(VoidSet<3>& out, const Point& p0, const Point& p1, const Point& p2,
                  int i0, int i1, int i2) {
  out.size.push_back(dim3::hero_area(side(p0, p1), side(p1, p2), side(p2, p0)));
  out.vertices.push_back({i0, i1, i2});
}

/// Small deterministic offset in [-1, 1) from an index (splitmix64).
double jitter(std::uint64_t i) {
  std::uint64_t z = i + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

enum class Check { ok, margin_too_small, inconsistent };

/// One attempt of the image method with a given margin.
Check images_attempt(const std::vector<Point>& pts, double lx, double lz, double margin,
                     VoidSet<3>& out) {
  const int n = static_cast<int>(pts.size());
  const int kx = static_cast<int>(std::ceil(margin / lx));
  const int kz = static_cast<int>(std::ceil(margin / lz));
  std::vector<Indexed> all;
  all.reserve(pts.size() + pts.size() / 8 + 64);
  for (int i = 0; i < n; ++i) all.emplace_back(pts[i], i);
  for (int a = -kx; a <= kx; ++a)
    for (int b = -kz; b <= kz; ++b) {
      if (a == 0 && b == 0) continue;
      for (int i = 0; i < n; ++i) {
        const double x = pts[i].x() + a * lx;
        const double z = pts[i].y() + b * lz;
        if (x >= -margin && x <= lx + margin && z >= -margin && z <= lz + margin)
          all.emplace_back(Point(x, z), i);
      }
    }
  hilbert_sort(all);
  Delaunay dt;
  Delaunay::Face_handle hint;
  for (const auto& [p, i] : all) {
    const auto v = dt.insert(p, hint);
    v->info() = i;
    hint = v->face();
  }

  out.size.clear();
  out.vertices.clear();
  out.size.reserve(2 * pts.size());
  out.vertices.reserve(2 * pts.size());
  double area_sum = 0.0;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const Point& p0 = f->vertex(0)->point();
    const Point& p1 = f->vertex(1)->point();
    const Point& p2 = f->vertex(2)->point();
    const Point* lo = &p0;
    if (lex_less(p1, *lo)) lo = &p1;
    if (lex_less(p2, *lo)) lo = &p2;
    if (!(lo->x() >= 0.0 && lo->x() < lx && lo->y() >= 0.0 && lo->y() < lz)) continue;
    // The circumdisk must lie where every periodic copy is present.
    const Point c = CGAL::circumcenter(p0, p1, p2);
    const double r = std::sqrt(CGAL::squared_distance(c, p0));
    if (c.x() - r < -margin || c.x() + r > lx + margin || c.y() - r < -margin ||
        c.y() + r > lz + margin)
      return Check::margin_too_small;
    add_triangle(out, p0, p1, p2, f->vertex(0)->info(), f->vertex(1)->info(),
                 f->vertex(2)->info());
    area_sum += out.size.back();
  }
  if (out.n_voids() != 2 * pts.size() || std::abs(area_sum - lx * lz) > 1e-9 * lx * lz)
    return Check::inconsistent;
  return Check::ok;
}

VoidSet<3> images_voids(std::vector<Point> pts, double lx, double lz) {
  const double spacing = std::sqrt(lx * lz / static_cast<double>(pts.size()));
  double margin = 3.0 * spacing;
  bool perturbed = false;
  VoidSet<3> out;
  for (int attempt = 0; attempt < 24; ++attempt) {
    switch (images_attempt(pts, lx, lz, margin, out)) {
      case Check::ok: return out;
      case Check::margin_too_small: margin *= 2.0; break;
      case Check::inconsistent:
        if (perturbed)
          throw std::logic_error("periodic Delaunay triangulation (images) is inconsistent");
        perturbed = true;
        for (std::size_t i = 0; i < pts.size(); ++i)
          pts[i] = Point(PeriodicBox<3>::wrap(pts[i].x() + 1e-10 * spacing * jitter(2 * i), lx),
                         PeriodicBox<3>::wrap(pts[i].y() + 1e-10 * spacing * jitter(2 * i + 1), lz));
        break;
    }
  }
  throw std::logic_error("periodic Delaunay triangulation (images) did not converge");
}

/// Smallest integers p, q <= 64 with p*lx == q*lz (relative 1e-9), or {0, 0}.
std::pair<int, int> square_tiling(double lx, double lz) {
  for (int p = 1; p <= 64; ++p)
    for (int q = 1; q <= 64; ++q)
      if (std::abs(p * lx - q * lz) <= 1e-9 * std::max(p * lx, q * lz)) return {p, q};
  return {0, 0};
}

VoidSet<3> periodic_voids(const std::vector<Point>& pts, double lx, double lz) {
  const auto [p, q] = square_tiling(lx, lz);
  if (p == 0)
    throw InputError("--triangulation periodic: CGAL's periodic triangulation needs a square "
                     "domain and the box ratio L/W is not a ratio of integers up to 64; use "
                     "--triangulation images");
  const double s = p * lx;
  PeriodicDelaunay pt(PGT::Iso_rectangle_2(0.0, 0.0, s, s));
  const int n = static_cast<int>(pts.size());
  std::vector<Indexed> tiled;
  tiled.reserve(static_cast<std::size_t>(p) * q * n);
  for (int a = 0; a < p; ++a)
    for (int b = 0; b < q; ++b)
      for (int i = 0; i < n; ++i) {
        // Tiles are offset by whole periods: keep the coordinates inside [0, s).
        const double x = std::min(pts[i].x() + a * lx, std::nextafter(s, 0.0));
        const double z = std::min(pts[i].y() + b * lz, std::nextafter(s, 0.0));
        tiled.emplace_back(Point(x, z), i);
      }
  hilbert_sort(tiled);
  PeriodicDelaunay::Face_handle hint;
  for (const auto& [point, i] : tiled) {
    const auto v = pt.insert(point, hint);
    v->info() = i;
    hint = v->face();
  }
  if (!pt.is_1_cover()) pt.convert_to_1_sheeted_covering();
  if (!pt.is_1_cover())
    throw InputError("--triangulation periodic: too few particles for CGAL's 1-sheeted "
                     "periodic triangulation; use --triangulation images");
  VoidSet<3> out;
  for (auto f = pt.faces_begin(); f != pt.faces_end(); ++f) {
    const auto tri = pt.triangle(pt.periodic_triangle(f));
    const Point& p0 = tri[0];
    const Point& p1 = tri[1];
    const Point& p2 = tri[2];
    const Point* lo = &p0;
    if (lex_less(p1, *lo)) lo = &p1;
    if (lex_less(p2, *lo)) lo = &p2;
    const double x = PeriodicBox<3>::wrap(lo->x(), s);
    const double z = PeriodicBox<3>::wrap(lo->y(), s);
    if (!(x < lx && z < lz)) continue;  // another tile's copy
    add_triangle(out, p0, p1, p2, f->vertex(0)->info(), f->vertex(1)->info(),
                 f->vertex(2)->info());
  }
  return out;
}

}  // namespace

template <>
VoidSet<3> find_voids<3>(const std::vector<DimTraits<3>::Lateral>& centres,
                         const PeriodicBox<3>& box, Triangulation method) {
  if (centres.empty()) throw InputError("a 3D layer without particles cannot be triangulated");
  const double lx = box.length[0];
  const double lz = box.length[1];
  if (centres.size() == 1) {
    // One particle: its periodic images form the box's rectangular lattice,
    // whose Delaunay triangulation is degenerate (four cocircular corners a
    // cell) and which no perturbation of the single point can break; both
    // diagonals give two right triangles of half the box each (2N voids, as
    // for any N).
    VoidSet<3> out;
    out.size.assign(2, 0.5 * lx * lz);
    out.vertices.assign(2, {0, 0, 0});
    return out;
  }
  std::vector<Point> pts;
  pts.reserve(centres.size());
  for (const auto& c : centres)
    pts.emplace_back(PeriodicBox<3>::wrap(c[0], lx), PeriodicBox<3>::wrap(c[1], lz));
  return method == Triangulation::images ? images_voids(std::move(pts), lx, lz)
                                         : periodic_voids(pts, lx, lz);
}

}  // namespace dem
