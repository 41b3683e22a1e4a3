#include "core/engine/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/common/errors.hpp"
#include "core/engine/threads.hpp"

namespace dem {

namespace {

/// Thread `t`'s share [b, e) of n items split in `n_threads` contiguous
/// ranges in order (the static schedule of OpenMP's loops over particles).
std::pair<std::size_t, std::size_t> share_of(std::size_t n, int t, int n_threads) {
  const std::size_t q = n / n_threads, r = n % n_threads, k = static_cast<std::size_t>(t);
  const std::size_t b = k * q + std::min(k, r);
  return {b, b + q + (k < r ? 1 : 0)};
}

/// A stable counting sort of the items of the calling team's threads by
/// their keys in [0, n_keys), called by every thread of a parallel region
/// (or outside one, as one thread): `for_counts(count)` calls count(key)
/// for each of the calling thread's items, `for_places(place)` calls
/// place(key) for each again, in the same order, and puts the item at the
/// position returned. On return `starts` (n_keys + 1) holds the first
/// position of each key; a key's items lie in the order of the threads,
/// then of each thread's calls: the order of one thread counting every
/// thread's items in turn. Every thread counts and places its own items
/// and prefix-sums its share of the keys; `counts` (one array of keys per
/// thread) and `partial` are scratch kept by the caller.
template <class Offset, class ForCounts, class ForPlaces>
void counting_sort(std::size_t n_keys, std::vector<Offset>& starts, std::vector<std::vector<Offset>>& counts,
                   std::vector<Offset>& partial, ForCounts&& for_counts, ForPlaces&& for_places) {
  const int t = omp_get_thread_num(), n_threads = omp_get_num_threads();
  std::vector<Offset>& mine = counts[t];
  mine.assign(n_keys, 0);
#pragma omp single
  partial.assign(n_threads + 1, 0);  // (the single's barrier: every count array set)
  for_counts([&](std::size_t key) { ++mine[key]; });
#pragma omp barrier
  // Each key's count over the threads, and thread k's first place in it
  // relative to the key's start; then the keys' prefix sum, in two levels.
  const auto [k0, k1] = share_of(n_keys, t, n_threads);
  Offset sum = 0;
  for (std::size_t key = k0; key < k1; ++key) {
    Offset before = 0;
    for (int k = 0; k < n_threads; ++k) {
      const Offset c = counts[k][key];
      counts[k][key] = before;
      before += c;
    }
    starts[key] = before;  // the key's count, until the prefix sum below
    sum += before;
  }
  partial[t + 1] = sum;
#pragma omp barrier
  Offset run = 0;
  for (int k = 0; k < t; ++k) run += partial[k + 1];
  for (std::size_t key = k0; key < k1; ++key) {
    const Offset c = starts[key];
    starts[key] = run;
    for (int k = 0; k < n_threads; ++k) counts[k][key] += run;
    run += c;
  }
  if (t == n_threads - 1) starts[n_keys] = run;
#pragma omp barrier
  for_places([&](std::size_t key) { return mine[key]++; });
#pragma omp barrier
}

}  // namespace

template <int Dim>
bool NeighborList<Dim>::needs_rebuild(const Particles<Dim>& p) const {
  if (x_build_.size() != p.size() || n_builds_ == 0) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const std::size_t n = p.size();
  bool moved = false;
  parallel_region(threads_for(n), [&] {
#pragma omp for reduction(|| : moved) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if ((p.x[i] - x_build_[i]).squaredNorm() > limit2) moved = true;
  });
  return moved;
}

template <int Dim>
void NeighborList<Dim>::build(Particles<Dim>& p, const SimulationBox<Dim>& box) {
  // Named steps: the grid, the particles binned in its cells, the pairs of
  // a half stencil of cells, the entries sorted by owner and neighbour,
  // the history of the old list carried over.
  // Every per-particle pass of a build runs in parallel over the
  // particles in order (schedule(static)), so that each thread writes
  // about the particles, entries and reference positions it reads in the
  // next step's passes, whose ranges lie close to these.
  const std::size_t n = p.size();
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) box.wrap(p.x[i]);
  });
  build_wrapped(p, box);
}

template <int Dim>
void NeighborList<Dim>::resume(Particles<Dim>& p, const SimulationBox<Dim>& box, const BuildState& s) {
  if (s.x_build.size() != p.size())
    throw InputError("neighbour list: the positions of its last build are of " + std::to_string(s.x_build.size()) +
                     " particles, not " + std::to_string(p.size()));
  std::vector<Vec> x_now = std::move(p.x);
  p.x = s.x_build;
  build_wrapped(p, box);
  p.x = std::move(x_now);
  drift_centre_ = s.drift_centre;
  n_builds_ = s.n_builds;
}

template <int Dim>
void NeighborList<Dim>::build_wrapped(Particles<Dim>& p, const SimulationBox<Dim>& box) {
  const Grid grid = set_up_grid(p, box);
  bin(p, grid);
  // Periodic images: code = sum_a (s_a + 1) 3^a, shift = sum_a s_a L_a e_a.
  for (int code = 0; code < 27; ++code) {
    Vec s = Vec::Zero();
    int c = code;
    for (int a = 0; a < Dim; ++a, c /= 3) s[a] = box.periodic[a] ? (c % 3 - 1) * box.length[a] : 0.0;
    shifts_[code] = s;
  }

  // Keep the old list for the history.
  old_offsets_.swap(offsets_);
  old_j_.swap(j_);
  old_xi_.swap(xi_);
  // Particles are only ever appended (Simulation::add_particle) or
  // reordered (permute(), which reorders the old list too): the first
  // n_old keep their indices, the new ones have no history.
  const std::size_t n_old = old_offsets_.empty() ? 0 : old_offsets_.size() - 1;
  const bool have_old = n_old > 0 && n_old <= p.size();
  search_pairs(p, box, grid);
  sort_entries(p.size());
  carry_history(p.size(), n_old, have_old);
  const std::size_t n = p.size();
  x_build_.resize(n);
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) x_build_[i] = p.x[i];
  });
  drift_centre_ = Vec::Zero();
  ++n_builds_;
}

template <int Dim>
typename NeighborList<Dim>::Grid NeighborList<Dim>::set_up_grid(const Particles<Dim>& p,
                                                               const SimulationBox<Dim>& box) const {
  const std::size_t n = p.size();
  // The largest radius and the particles' extent, in parallel (a serial
  // pass would read the other threads' particles every build).
  double r_max = 0.0;
  std::array<double, Dim> x_lo_all, x_hi_all;
  x_lo_all.fill(std::numeric_limits<double>::infinity());
  x_hi_all.fill(-std::numeric_limits<double>::infinity());
  {
    double* const x_lo_a = x_lo_all.data();
    double* const x_hi_a = x_hi_all.data();
    parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static) reduction(max : r_max) reduction(min : x_lo_a[:Dim]) reduction(max : x_hi_a[:Dim])
      for (std::size_t i = 0; i < n; ++i) {
        r_max = std::max(r_max, p.radius[i]);
        for (int a = 0; a < Dim; ++a) {
          x_lo_a[a] = std::min(x_lo_a[a], p.x[i][a]);
          x_hi_a[a] = std::max(x_hi_a[a], p.x[i][a]);
        }
      }
    });
  }
  const double range = 2.0 * r_max + skin_;
  // Cells at least `range` wide; periodic axes wrap.
  Grid g;
  std::array<int, Dim>& n_cells = g.n_cells;
  Vec& lo = g.lo;
  Vec& cell = g.cell;
  std::size_t& total = g.total;
  lo = box.lower;
  cell = Vec::Constant(range);
  total = 1;
  for (int a = 0; a < Dim; ++a) {
    if (box.periodic[a]) {
      if (box.length[a] < 2.0 * range)
        throw InputError("periodic length " + std::to_string(box.length[a]) + " m along axis " +
                         std::to_string(a) + " is below twice the interaction range " +
                         std::to_string(range) + " m");
      n_cells[a] = std::max(1, static_cast<int>(std::floor(box.length[a] / range)));
      cell[a] = box.length[a] / n_cells[a];
    } else {
      double x_lo = x_lo_all[a], x_hi = x_hi_all[a];
      if (n == 0) x_lo = x_hi = 0.0;
      lo[a] = x_lo;
      n_cells[a] = static_cast<int>(std::floor((x_hi - x_lo) / range)) + 1;
    }
    total *= static_cast<std::size_t>(n_cells[a]);
  }
  // An open axis with particles far apart (a particle thrown high) must not
  // make the grid huge: coarser cells along it are still correct.
  const std::size_t cap = 8 * n + 1024;
  for (int a = 0; a < Dim && total > cap; ++a)
    if (!box.periodic[a]) {
      const std::size_t others = total / n_cells[a];
      const int want = std::max<std::size_t>(1, cap / others);
      if (want < n_cells[a]) {
        cell[a] *= static_cast<double>(n_cells[a]) / want;
        n_cells[a] = want;
        total = others * want;
      }
    }

  int stride = 1;
  const std::array<int, Dim> slowest_first = box.slowest_first();
  for (int k = Dim - 1; k >= 0; --k) {
    g.stride[slowest_first[k]] = stride;
    stride *= n_cells[slowest_first[k]];
  }
  return g;
}

template <int Dim>
void NeighborList<Dim>::bin(const Particles<Dim>& p, const Grid& g) {
  const std::size_t n = p.size();
  cell_of_.resize(n);
  cell_start_.resize(g.total + 1);
  cell_particles_.resize(n);
  const int n_threads = threads_for(n);
  sort_counts_.resize(n_threads);
  parallel_region(n_threads, [&] {
    const auto [b, e] = share_of(n, omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t i = b; i < e; ++i) cell_of_[i] = g.index(g.coords(p.x[i]));
    counting_sort(
        g.total, cell_start_, sort_counts_, sort_partial_,
        [&](auto&& count) {
          for (std::size_t i = b; i < e; ++i) count(cell_of_[i]);
        },
        [&](auto&& place) {
          for (std::size_t i = b; i < e; ++i) cell_particles_[place(cell_of_[i])] = static_cast<int>(i);
        });
  });
}

namespace {

/// The half stencil of the pair search: the offsets in {-1, 0, 1}^Dim
/// whose last non-zero component is positive (13 in 3D, 4 in 2D), so that
/// each pair of neighbouring cells is met once.
template <int Dim>
std::vector<std::array<int, Dim>> half_stencil() {
  std::vector<std::array<int, Dim>> stencil;
  std::array<int, Dim> off{};
  off.fill(-1);
  while (true) {
    int first = 0;
    for (int a = Dim - 1; a >= 0 && first == 0; --a) first = off[a];
    if (first > 0) stencil.push_back(off);
    int a = 0;
    while (a < Dim && off[a] == 1) off[a++] = -1;
    if (a == Dim) break;
    ++off[a];
  }
  return stencil;
}

/// The image code of shift s (sum_a (s_a + 1) 3^a), the index of its vector
/// in the list's shifts.
template <int Dim>
std::uint8_t image_code(const std::array<int, Dim>& s) {
  int code = 0, pow3 = 1;
  for (int a = 0; a < Dim; ++a, pow3 *= 3) code += (s[a] + 1) * pow3;
  return static_cast<std::uint8_t>(code);
}

/// The cell `nb` at offset `off` of cell `cc`, wrapped across the periodic
/// axes (`s`: the wrap, -1, 0 or 1 a box length per axis); false when it
/// lies beyond an open axis.
template <int Dim>
bool neighbour_cell(const std::array<int, Dim>& cc, const std::array<int, Dim>& off,
                    const std::array<bool, Dim>& periodic, const std::array<int, Dim>& n_cells,
                    std::array<int, Dim>& nb, std::array<int, Dim>& s) {
  for (int a = 0; a < Dim; ++a) {
    nb[a] = cc[a] + off[a];
    s[a] = 0;
    if (periodic[a]) {
      s[a] = nb[a] < 0 ? -1 : (nb[a] >= n_cells[a] ? 1 : 0);
      nb[a] -= s[a] * n_cells[a];
    } else if (nb[a] < 0 || nb[a] >= n_cells[a]) {
      return false;
    }
  }
  return true;
}

/// What the pair search reads of the particles and the cells.
template <class Vec>
struct PairSearchInput {
  const Vec* x;
  const double* radius;
  const std::uint8_t* fixed;
  const int* cells;  ///< particle indices, cell by cell
  double skin;
};

/// The pairs within reach of the particles of cells[a0, a1) with those of
/// cells[b0, b1) (qb > qa when the ranges are one cell's), `s_ab` the image
/// of b seen from a, appended to `out` from `n_out` (returned: the new
/// count). Candidates are written unconditionally and kept by the distance
/// test (no branch on it); pairs of two fixed particles are skipped.
/// (Inlined: called as a separate function, the search ran 1 % slower.)
template <class Vec, class Found>
[[gnu::always_inline]] inline std::size_t collect_pairs(const PairSearchInput<Vec>& in, int a0, int a1, int b0,
                                                        int b1, bool same, const Vec& s_ab, const Vec& s_ba,
                                                        std::uint8_t code_ab, std::uint8_t code_ba,
                                                        std::vector<Found>& out, std::size_t n_out) {
  const std::size_t most = static_cast<std::size_t>(a1 - a0) * static_cast<std::size_t>(b1 - b0);
  if (out.size() < n_out + most) out.resize(std::max(2 * out.size(), n_out + most));
  Found* const o = out.data();
  // The inputs in registers: the stores through `o` could alias `in` for all the compiler knows.
  const Vec* const x = in.x;
  const double* const radius = in.radius;
  const std::uint8_t* const fixed = in.fixed;
  const int* const cells = in.cells;
  const double skin = in.skin;
  const Vec sa = s_ab, sb = s_ba;
  for (int qa = a0; qa < a1; ++qa) {
    const int a = cells[qa];
    const bool fixed_a = fixed[a];
    for (int qb = same ? qa + 1 : b0; qb < b1; ++qb) {
      const int b = cells[qb];
      if (fixed_a && fixed[b]) continue;
      const bool a_low = a < b;
      const int i = a_low ? a : b, j = a_low ? b : a;
      const Vec dx = x[i] - x[j] - (a_low ? sa : sb);
      const double reach = radius[i] + radius[j] + skin;
      o[n_out] = {i, j, a_low ? code_ab : code_ba};
      n_out += dx.squaredNorm() < reach * reach ? 1 : 0;
    }
  }
  return n_out;
}

}  // namespace

template <int Dim>
void NeighborList<Dim>::search_pairs(const Particles<Dim>& p, const SimulationBox<Dim>& box, const Grid& g) {
  // Pairs from a half stencil of cells: each cell with itself (pairs in
  // list order) and with the cells "after" it (half_stencil()); each pair
  // is stored under its lower index, with the periodic image of the other
  // particle.
  //
  // The image is the cell offset's: an offset that wraps around a periodic
  // axis puts the neighbour cell's particles one box length away along it.
  // A pair within reach (r_i + r_j + skin, at most the cell width, at most
  // half the periodic length) has that image, the minimum image: along an
  // axis any other image puts it at least L - reach >= reach apart. So a
  // periodic axis of two cells, where two offsets meet the same cell, finds
  // each pair within reach once, through the offset of its image.
  const std::vector<std::array<int, Dim>> stencil = half_stencil<Dim>();
  const int n_threads = threads_for(p.size());
  auto& found = found_;  // per thread, capacity kept between builds
  found.resize(n_threads);
  const PairSearchInput<Vec> in{p.x.data(), p.radius.data(), p.fixed.data(), cell_particles_.data(), skin_};
  const int* const start = cell_start_.data();
  int team = 1;  // the threads the region got (found_ holds one list each)
  parallel_region(n_threads, [&] {
    const int t = omp_get_thread_num(), n_team = omp_get_num_threads();
    if (t == 0) team = n_team;
    auto& out = found[t];
    std::size_t n_out = 0;
    const Vec zero = Vec::Zero();
    const std::uint8_t centre = image_code<Dim>(std::array<int, Dim>{});
    // The thread's cells: from the first holding particle n t / T (the
    // cells are numbered in the particles' order: its share of them holds
    // about its share of the particles of the other passes).
    const auto first_cell = [&](int k) {
      const int at = static_cast<int>(share_of(p.size(), k, n_team).first);
      return static_cast<std::size_t>(std::lower_bound(start, start + g.total, at) - start);
    };
    const std::size_t c0 = t == 0 ? 0 : first_cell(t), c1 = t == n_team - 1 ? g.total : first_cell(t + 1);
    for (std::size_t c = c0; c < c1; ++c) {
      const int b0 = start[c], b1 = start[c + 1];
      if (b0 == b1) continue;
      n_out = collect_pairs(in, b0, b1, b0, b1, true, zero, zero, centre, centre, out, n_out);
      const std::array<int, Dim> cc = g.coords_of(static_cast<int>(c));
      for (const auto& off : stencil) {
        std::array<int, Dim> nb{}, s{}, minus_s{};
        if (!neighbour_cell<Dim>(cc, off, box.periodic, g.n_cells, nb, s)) continue;
        const int k = g.index(nb);
        if (start[k] == start[k + 1]) continue;
        for (int a = 0; a < Dim; ++a) minus_s[a] = -s[a];
        const std::uint8_t code_ab = image_code<Dim>(s), code_ba = image_code<Dim>(minus_s);
        n_out = collect_pairs(in, b0, b1, start[k], start[k + 1], false, shifts_[code_ab], shifts_[code_ba], code_ab,
                              code_ba, out, n_out);
      }
    }
    out.resize(n_out);
  });
  found.resize(team);
}

template <int Dim>
void NeighborList<Dim>::set_owners(std::size_t n) {
  owner_.resize(offsets_[n]);
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      std::fill(owner_.begin() + static_cast<std::ptrdiff_t>(offsets_[i]),
                owner_.begin() + static_cast<std::ptrdiff_t>(offsets_[i + 1]), static_cast<int>(i));
  });
}

template <int Dim>
void NeighborList<Dim>::sort_entries(std::size_t n) {
  auto& found = found_;
  std::size_t n_found = 0;
  for (const auto& out : found) n_found += out.size();
  offsets_.resize(n + 1);
  owner_.resize(n_found);
  j_.resize(n_found);
  image_.resize(n_found);
  const int n_threads = static_cast<int>(found.size());  // search_pairs's threads
  entry_counts_.resize(n_threads);
  parallel_region(n_threads, [&] {
    // By owner: each thread places the pairs it found (counting_sort; the
    // lists t, t + T, ... should the team be smaller than the search's).
    const int t = omp_get_thread_num(), n_team = omp_get_num_threads();
    counting_sort(
        n, offsets_, entry_counts_, entry_partial_,
        [&](auto&& count) {
          for (int k = t; k < n_threads; k += n_team)
            for (const Found& f : found[k]) count(static_cast<std::size_t>(f.i));
        },
        [&](auto&& place) {
          for (int k = t; k < n_threads; k += n_team)
            for (const Found& f : found[k]) {
              const std::size_t at = place(static_cast<std::size_t>(f.i));
              j_[at] = f.j;
              image_[at] = f.image;
            }
        });
    // Per particle: by neighbour index, and the owners. The search finds
    // each pair once (search_pairs), so there is nothing to remove.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t b = offsets_[i], e = offsets_[i + 1];
      for (std::size_t a = b + 1; a < e; ++a)
        for (std::size_t c = a; c > b && j_[c - 1] > j_[c]; --c) {
          std::swap(j_[c - 1], j_[c]);
          std::swap(image_[c - 1], image_[c]);
        }
      std::fill(owner_.begin() + static_cast<std::ptrdiff_t>(b), owner_.begin() + static_cast<std::ptrdiff_t>(e),
                static_cast<int>(i));
    }
  });
}

template <int Dim>
void NeighborList<Dim>::carry_history(std::size_t n, std::size_t n_old, bool have_old) {
  const std::size_t write = j_.size();
  xi_.resize(write);  // each entry written below, by the thread of its particle
  held_.resize(write);
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t a = offsets_[i]; a < offsets_[i + 1]; ++a) {
        xi_[a] = Vec::Zero();
        held_[a] = 0;
      }
      if (have_old && i < n_old) {  // carry the history over (both lists sorted by j)
        std::size_t o = old_offsets_[i];
        for (std::size_t a = offsets_[i]; a < offsets_[i + 1]; ++a) {
          while (o < old_offsets_[i + 1] && old_j_[o] < j_[a]) ++o;
          if (o < old_offsets_[i + 1] && old_j_[o] == j_[a]) {
            xi_[a] = old_xi_[o];
            held_[a] = xi_[a] != Vec::Zero() ? 1 : 0;
          }
        }
      }
    }
  });
}

template <int Dim>
void NeighborList<Dim>::permute(const std::vector<std::size_t>& order) {
  const std::size_t n = order.size();
  if (offsets_.size() != n + 1) return;  // no list yet
  std::vector<std::size_t> new_of_old(n);
  for (std::size_t k = 0; k < n; ++k) new_of_old[order[k]] = k;
  constexpr int mirror = Dim == 2 ? 8 : 26;  // image code of the opposite shift
  struct Entry {
    std::size_t owner;
    int other;
    std::uint8_t image;
    Vec xi;
  };
  std::vector<Entry> all;
  all.reserve(j_.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t e = offsets_[i]; e < offsets_[i + 1]; ++e) {
      const std::size_t a = new_of_old[i], b = new_of_old[j_[e]];
      if (a < b) all.push_back({a, static_cast<int>(b), image_[e], xi_[e]});
      else  // the pair changes hands: seen from the other particle
        all.push_back({b, static_cast<int>(a), static_cast<std::uint8_t>(mirror - image_[e]),
                       Vec(-xi_[e])});
    }
  std::sort(all.begin(), all.end(), [](const Entry& p, const Entry& q) {
    return p.owner < q.owner || (p.owner == q.owner && p.other < q.other);
  });
  offsets_.assign(n + 1, 0);
  for (std::size_t e = 0; e < all.size(); ++e) {
    ++offsets_[all[e].owner + 1];
    j_[e] = all[e].other;
    image_[e] = all[e].image;
    xi_[e] = all[e].xi;
    held_[e] = xi_[e] != Vec::Zero() ? 1 : 0;
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  set_owners(n);
  if (x_build_.size() != n) return;  // after set_history: no reference positions yet
  std::vector<Vec> x_old = x_build_;
  for (std::size_t k = 0; k < n; ++k) x_build_[k] = x_old[order[k]];
}

template <int Dim>
std::vector<PairSpring<Dim>> NeighborList<Dim>::springs(const Particles<Dim>& p) const {
  std::vector<PairSpring<Dim>> out;
  if (offsets_.size() != p.size() + 1) return out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t e = offsets_[i]; e < offsets_[i + 1]; ++e)
      if (xi_[e] != Vec::Zero()) out.push_back({p.id[i], p.id[j_[e]], xi_[e]});
  return out;
}

template <int Dim>
void NeighborList<Dim>::set_history(const Particles<Dim>& p, const std::vector<PairSpring<Dim>>& h) {
  const std::size_t n = p.size();
  std::vector<std::size_t> index_of_id(n, n);
  for (std::size_t i = 0; i < n; ++i)
    if (p.id[i] < n) index_of_id[p.id[i]] = i;
  struct Entry {
    std::size_t i;
    int j;
    Vec xi;
  };
  std::vector<Entry> all;
  all.reserve(h.size());
  for (const PairSpring<Dim>& s : h) {
    const std::size_t a = s.id_i < n ? index_of_id[s.id_i] : n;
    const std::size_t b = s.id_j < n ? index_of_id[s.id_j] : n;
    if (a >= n || b >= n || a == b) continue;
    if (a < b) all.push_back({a, static_cast<int>(b), s.xi});
    else all.push_back({b, static_cast<int>(a), Vec(-s.xi)});
  }
  std::sort(all.begin(), all.end(), [](const Entry& x, const Entry& y) {
    return x.i < y.i || (x.i == y.i && x.j < y.j);
  });
  offsets_.assign(n + 1, 0);
  j_.resize(all.size());
  xi_.resize(all.size());
  held_.resize(all.size());
  image_.assign(all.size(), 0);
  for (std::size_t e = 0; e < all.size(); ++e) {
    ++offsets_[all[e].i + 1];
    j_[e] = all[e].j;
    xi_[e] = all[e].xi;
    held_[e] = xi_[e] != Vec::Zero() ? 1 : 0;
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  set_owners(n);
  x_build_.clear();  // needs_rebuild() is true until the next build
  drift_centre_ = Vec::Zero();
}

template <int Dim>
std::size_t NeighborList<Dim>::memory_bytes() const {
  return offsets_.capacity() * sizeof(std::size_t) + (j_.capacity() + owner_.capacity()) * sizeof(int) +
         image_.capacity() + held_.capacity() + xi_.capacity() * sizeof(Vec) + x_build_.capacity() * sizeof(Vec) +
         (cell_of_.capacity() + cell_start_.capacity() + cell_particles_.capacity() +
          old_j_.capacity()) * sizeof(int) +
         old_offsets_.capacity() * sizeof(std::size_t) + old_xi_.capacity() * sizeof(Vec);
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace dem
