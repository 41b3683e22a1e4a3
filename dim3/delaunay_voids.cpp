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

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/huge_pages.hpp"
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

/** The periodic images of the centres within `margin` of the box, block by
 *  block of image offsets (a lx, b lz), a and b from -k to k, each block in
 *  the centres' order. */
std::vector<Indexed> margin_images(const std::vector<Point>& pts, double lx, double lz, double margin) {
  const int n = static_cast<int>(pts.size());
  const int kx = static_cast<int>(std::ceil(margin / lx));
  const int kz = static_cast<int>(std::ceil(margin / lz));
  std::vector<Indexed> images;
  for (int a = -kx; a <= kx; ++a)
    for (int b = -kz; b <= kz; ++b) {
      if (a == 0 && b == 0) continue;
      for (int i = 0; i < n; ++i) {
        const double x = pts[i].x() + a * lx;
        const double z = pts[i].y() + b * lz;
        if (x >= -margin && x <= lx + margin && z >= -margin && z <= lz + margin) images.emplace_back(Point(x, z), i);
      }
    }
  return images;
}

/** The points the triangulation of [lo, hi] in x takes: of the centres,
 *  then of their images (margin_images), those with x in [lo, hi], in that
 *  order: for any strip the order of the whole list (the triangles' order,
 *  and so the last bit of R_a's sums, follows it). */
void strip_points(const std::vector<Point>& pts, const std::vector<Indexed>& images, double lo, double hi,
                  double lx, std::vector<Indexed>& out) {
  const int n = static_cast<int>(pts.size());
  const double share = std::min(1.0, (hi - lo) / lx);  // of the centres, about
  reserve_on_huge_pages(out, static_cast<std::size_t>(share * n) + images.size() + 64);
  for (int i = 0; i < n; ++i)
    if (pts[i].x() >= lo && pts[i].x() <= hi) out.emplace_back(pts[i], i);
  for (const auto& q : images)
    if (q.first.x() >= lo && q.first.x() <= hi) out.push_back(q);
}

/// The triangles of one strip [x0, x1) of [0, lx): the Delaunay
/// triangulation of the points within the margin of it, each triangle kept
/// when its lexicographically smallest vertex is an original centre in the
/// strip. Each periodic triangle is kept by exactly one strip: the one its
/// smallest vertex lies in; its circumdisk must lie where the strip's points
/// cover (then it is empty of every periodic copy, a Delaunay triangle of
/// the whole set). The whole box is one strip, [0, lx).
Check strip_triangles(const std::vector<Point>& pts, const std::vector<Indexed>& images, double x0, double x1,
                      double lx, double lz, double margin, VoidSet<3>& out, double& area_sum) {
  // The box's edges have the images' margin; a strip's inner edges twice
  // that (a triangle whose smallest vertex lies just inside the strip
  // reaches up to its circumdiameter beyond it).
  const double lo = x0 <= 0.0 ? -margin : x0 - 2.0 * margin, hi = x1 >= lx ? lx + margin : x1 + 2.0 * margin;
  std::vector<Indexed> strip;
  strip_points(pts, images, lo, hi, lx, strip);
  hilbert_sort(strip);
  Delaunay dt;
  Delaunay::Face_handle hint;
  for (const auto& [p, i] : strip) {
    const auto v = dt.insert(p, hint);
    v->info() = i;
    hint = v->face();
  }
  area_sum = 0.0;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const Point& p0 = f->vertex(0)->point();
    const Point& p1 = f->vertex(1)->point();
    const Point& p2 = f->vertex(2)->point();
    const Point* low = &p0;
    if (lex_less(p1, *low)) low = &p1;
    if (lex_less(p2, *low)) low = &p2;
    if (!(low->x() >= x0 && low->x() < x1 && low->y() >= 0.0 && low->y() < lz)) continue;
    const Point c = CGAL::circumcenter(p0, p1, p2);
    const double r = std::sqrt(CGAL::squared_distance(c, p0));
    if (c.x() - r < lo || c.x() + r > hi || c.y() - r < -margin || c.y() + r > lz + margin)
      return Check::margin_too_small;
    add_triangle(out, p0, p1, p2, f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info());
    area_sum += out.size.back();
  }
  return Check::ok;
}

/** The strips the box is triangulated in: on one thread, or for a layer of
 *  fewer than 50,000 centres, one (the whole box: the triangulation of one
 *  thread is the same whatever the machine); else at least one a thread,
 *  and more for a large layer (about 125,000 centres a strip: a smaller
 *  triangulation is faster per point, its working set nearer the caches;
 *  docs/roughness-speed.md), none narrower than ten margins. */
int strip_count(std::size_t n, double lx, double margin) {
  const int threads = omp_get_max_threads();
  if (threads < 2 || n < 50'000) return 1;
  const int want = std::max(threads, static_cast<int>(n / 125'000));
  return std::max(1, std::min(want, static_cast<int>(lx / (10.0 * margin))));
}

/// One attempt of the image method with a given margin.
Check images_attempt(const std::vector<Point>& pts, double lx, double lz, double margin,
                     VoidSet<3>& out) {
  // Strips along x triangulated in parallel, each gathering its own points
  // (strip_points), merged in strip order (the same voids for any number of
  // strips; their order, and so the last bit of R_a's sums, depend on it).
  const std::vector<Indexed> images = margin_images(pts, lx, lz, margin);
  const int strips = strip_count(pts.size(), lx, margin);
  std::vector<VoidSet<3>> part(strips);
  std::vector<double> area(strips, 0.0);
  std::vector<Check> check(strips, Check::ok);
  std::vector<std::exception_ptr> failed(strips);  // out of memory, say: rethrown outside the parallel region
#pragma omp parallel for schedule(dynamic, 1) if (strips > 1)
  for (int s = 0; s < strips; ++s) {
    try {
      const double x0 = lx * s / strips, x1 = s + 1 == strips ? lx : lx * (s + 1) / strips;
      reserve_on_huge_pages(part[s].size, 2 * pts.size() / strips + 64);
      reserve_on_huge_pages(part[s].vertices, 2 * pts.size() / strips + 64);
      check[s] = strip_triangles(pts, images, x0, x1, lx, lz, margin, part[s], area[s]);
    } catch (...) {
      failed[s] = std::current_exception();
    }
  }
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
  for (const Check c : check)
    if (c != Check::ok) return c;
  double area_sum = area[0];
  if (strips == 1) {
    out = std::move(part[0]);
  } else {  // into arrays of the whole size at once (appending strip by strip reallocated them each time)
    std::size_t total = 0;
    for (const VoidSet<3>& v : part) total += v.size.size();
    out = VoidSet<3>{};
    reserve_on_huge_pages(out.size, total);
    reserve_on_huge_pages(out.vertices, total);
    for (int s = 0; s < strips; ++s) {
      out.size.insert(out.size.end(), part[s].size.begin(), part[s].size.end());
      out.vertices.insert(out.vertices.end(), part[s].vertices.begin(), part[s].vertices.end());
      if (s > 0) area_sum += area[s];
    }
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
  reserve_on_huge_pages(pts, centres.size());
  for (const auto& c : centres)
    pts.emplace_back(PeriodicBox<3>::wrap(c[0], lx), PeriodicBox<3>::wrap(c[1], lz));
  return method == Triangulation::images ? images_voids(std::move(pts), lx, lz)
                                         : periodic_voids(pts, lx, lz);
}

}  // namespace dem
