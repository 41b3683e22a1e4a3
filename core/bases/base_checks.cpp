#include "core/bases/base_checks.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <tuple>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/huge_pages.hpp"

namespace dem {

template <int Dim>
double base_diameter(const Base<Dim>& base, bool allow_mean, std::vector<std::string>& warnings) {
  if (base.particles.empty())
    throw InputError(base.origin + ": the base has no particles (a flat plane has R_a = 0)");
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0, sum = 0.0;
  for (const auto& p : base.particles) {
    lo = std::min(lo, p.diameter);
    hi = std::max(hi, p.diameter);
    sum += p.diameter;
  }
  const double mean = sum / static_cast<double>(base.n_particles());
  if (hi == lo) return lo;
  if (hi - lo <= 1e-6 * mean) return mean;
  std::ostringstream msg;
  msg << base.origin << ": polydisperse base (diameters from " << lo << " to " << hi
      << " m); R_a is defined for one diameter d";
  if (!allow_mean) throw InputError(msg.str() + " (use --mean-diameter to use the mean)");
  msg << ": using the mean d = " << mean << " m";
  warnings.push_back(msg.str());
  return mean;
}

template <int Dim>
std::size_t wrap_into_box(Base<Dim>& base) {
  const auto& L = base.box.length;
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
    if (!(L[k] > 0.0) || !std::isfinite(L[k]))
      throw InputError("the periodic box lengths must be positive and finite");
  std::size_t n_out = 0;
  for (auto& p : base.particles) {
    bool out = false;
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      double& x = p.centre[DimTraits<Dim>::lateral_axes[k]];
      if (x < 0.0 || x >= L[k]) {
        x = PeriodicBox<Dim>::wrap(x, L[k]);
        out = true;
      }
    }
    n_out += out ? 1 : 0;
  }
  return n_out;
}

namespace {

/** The particles in the columns of a lateral grid (columns at least d wide,
 *  about one particle each at most; an axis of fewer than three is one
 *  column), each column sorted by height, then input order, as compact
 *  records: a scan walks memory nearly in order. */
template <int Dim>
struct ColumnGrid {
  using Vec = typename DimTraits<Dim>::Vec;
  static constexpr int nl = DimTraits<Dim>::n_lateral;
  static constexpr int y = DimTraits<Dim>::vertical_axis;
  struct Entry {
    Vec c;
    std::uint32_t index;
  };
  std::array<long, 2> nc{1, 1};
  std::vector<std::uint32_t> start;  ///< column c holds sorted[start[c], start[c + 1])
  std::unique_ptr<Entry[]> sorted;   ///< written once by the binning, never zeroed

  ColumnGrid(const Base<Dim>& base, double d) {
    const auto& parts = base.particles;
    const std::size_t n = parts.size();
    if (n >= std::numeric_limits<std::uint32_t>::max())
      throw InputError(base.origin + ": more than 4e9 particles");
    for (int k = 0; k < nl; ++k) nc[k] = std::max(1L, static_cast<long>(std::floor(base.box.length[k] / d)));
    const double limit_columns = static_cast<double>(n) + 64.0;
    if (const double n_columns = static_cast<double>(nc[0] * nc[1]); n_columns > limit_columns) {
      const double shrink = std::pow(n_columns / limit_columns, 1.0 / nl);
      for (int k = 0; k < nl; ++k) nc[k] = std::max(1L, static_cast<long>(std::floor(static_cast<double>(nc[k]) / shrink)));
    }
    // Two columns along an axis would be each other's neighbour on both sides.
    for (int k = 0; k < nl; ++k)
      if (nc[k] < 3) nc[k] = 1;
    auto column_of = [&](const Vec& c) {
      long col = 0;
      for (int k = nl - 1; k >= 0; --k) {
        const double L = base.box.length[k];
        long i = static_cast<long>(std::floor(PeriodicBox<Dim>::wrap(c[DimTraits<Dim>::lateral_axes[k]], L) / L *
                                              static_cast<double>(nc[k])));
        i = std::clamp(i, 0L, nc[k] - 1);
        col = col * nc[k] + i;
      }
      return static_cast<std::uint32_t>(col);
    };
    const std::size_t n_cols = columns();
    // Binned on the threads: each counts and places the particles of its
    // own share of the input, into slots after those of the threads before
    // it in every column (the order within a column is sorted below).
    const int threads = n > 50000 ? std::max(1, omp_get_max_threads()) : 1;
    std::vector<std::uint32_t> col;
    reserve_on_huge_pages(col, n);
    col.resize(n);
    std::vector<std::vector<std::uint32_t>> count(threads);  // then each thread's first slot in each column
    sorted.reset(new Entry[n]);
    advise_huge_pages(sorted.get(), n * sizeof(Entry));
    start.assign(n_cols + 1, 0);
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
      const int t = omp_get_thread_num();
      const std::size_t i0 = n * t / threads, i1 = n * (t + 1) / threads;
      std::vector<std::uint32_t>& mine = count[t];
      mine.assign(n_cols, 0);
      for (std::size_t i = i0; i < i1; ++i) ++mine[col[i] = column_of(parts[i].centre)];
#pragma omp barrier
#pragma omp single
      {
        std::uint32_t at = 0;
        for (std::size_t c = 0; c < n_cols; ++c) {
          start[c] = at;
          for (int k = 0; k < threads; ++k) {
            const std::uint32_t m = count[k][c];
            count[k][c] = at;
            at += m;
          }
        }
        start[n_cols] = at;
      }
      for (std::size_t i = i0; i < i1; ++i) sorted[mine[col[i]]++] = {parts[i].centre, static_cast<std::uint32_t>(i)};
    }
    // Each column on its own (the order is a total one: the same on any thread count).
    const long n_cols_l = static_cast<long>(n_cols);
#pragma omp parallel for schedule(static) if (n > 50000)
    for (long c = 0; c < n_cols_l; ++c)
      std::sort(&sorted[start[c]], &sorted[start[c + 1]],
                [](const Entry& a, const Entry& b) { return a.c[y] < b.c[y] || (a.c[y] == b.c[y] && a.index < b.index); });
  }
  std::size_t columns() const { return static_cast<std::size_t>(nc[0] * nc[1]); }
  /** The columns after `home` in a half stencil: of each pair of opposite
   *  neighbours one, so that each pair of neighbouring columns is met once
   *  ((+1, 0), (-1, +1), (0, +1), (+1, +1) in 3D, +1 in 2D; only the
   *  offsets along axes of three columns or more, all distinct). */
  int forward(long home_col, std::array<long, 4>& out) const {
    const long hx = home_col % nc[0], hz = home_col / nc[0];
    static constexpr int offsets[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    int m = 0;
    for (const auto& o : offsets) {
      if ((o[0] != 0 && nc[0] == 1) || (o[1] != 0 && (nl == 1 || nc[1] == 1))) continue;
      const long cx = (hx + o[0] + nc[0]) % nc[0], cz = (hz + o[1]) % nc[1];
      out[m++] = cx + nc[0] * cz;
    }
    return m;
  }
};

/// `b`'s pairs added to `a`: the counts summed, the first pairs by input order kept.
void merge(OverlapReport& a, const OverlapReport& b) {
  if (b.n_pairs > 0 && (a.n_pairs == 0 || b.first_i < a.first_i || (b.first_i == a.first_i && b.first_j < a.first_j)))
    a.first_i = b.first_i, a.first_j = b.first_j;
  if (b.coincident_i >= 0 && (a.coincident_i < 0 || b.coincident_i < a.coincident_i ||
                              (b.coincident_i == a.coincident_i && b.coincident_j < a.coincident_j)))
    a.coincident_i = b.coincident_i, a.coincident_j = b.coincident_j;
  a.n_pairs += b.n_pairs;
  a.n_coincident += b.n_coincident;
  a.max_overlap = std::max(a.max_overlap, b.max_overlap);
  a.complete = a.complete && b.complete;
}

/// A pair closer than `limit` into the report: its overlap, the first by input order, a pair at one place.
void count_overlap(OverlapReport& report, std::uint32_t a, std::uint32_t b, double r, double d) {
  const int i = static_cast<int>(std::min(a, b)), j = static_cast<int>(std::max(a, b));
  if (r < 1e-9 * d) {
    ++report.n_coincident;
    if (report.coincident_i < 0 || i < report.coincident_i || (i == report.coincident_i && j < report.coincident_j))
      report.coincident_i = i, report.coincident_j = j;
  }
  if (report.n_pairs == 0 || i < report.first_i || (i == report.first_i && j < report.first_j)) {
    report.first_i = i;
    report.first_j = j;
  }
  ++report.n_pairs;
  report.max_overlap = std::max(report.max_overlap, (d - r) / d);
}

/** The pairs closer than `limit` of the particles of columns [c0, c1) with
 *  the later particles of their own column and those of the half stencil
 *  (ColumnGrid::forward): each pair once. Counting stops after `max_checks`
 *  candidates. A particle's candidates are those within d in height, found
 *  by binary search, so a particle far above the others costs nothing. */
template <int Dim>
void scan_columns(const Base<Dim>& base, double d, const ColumnGrid<Dim>& grid, std::size_t c0, std::size_t c1,
                  double limit, std::size_t max_checks, OverlapReport& report) {
  using Vec = typename DimTraits<Dim>::Vec;
  using Entry = typename ColumnGrid<Dim>::Entry;
  constexpr int nl = DimTraits<Dim>::n_lateral;
  constexpr int y = DimTraits<Dim>::vertical_axis;
  const Entry* sorted = grid.sorted.get();
  const auto& start = grid.start;
  std::size_t checks = 0;
  // The candidates of `ei` from `it` on, up to d above it.
  auto scan = [&](const Entry& ei, const Entry* it, const Entry* last) {
    for (; it != last && it->c[y] <= ei.c[y] + d; ++it) {
      if (++checks > max_checks) {
        report.complete = false;
        return;
      }
      Vec diff = it->c - ei.c;
      for (int k = 0; k < nl; ++k) {
        const int ax = DimTraits<Dim>::lateral_axes[k];
        diff[ax] = base.box.minimum_image(diff[ax], k);
      }
      const double r = diff.norm();
      if (r < limit) count_overlap(report, ei.index, it->index, r, d);
    }
  };
  std::array<long, 4> next{};
  for (std::size_t home_col = c0; home_col < c1 && report.complete; ++home_col) {
    if (start[home_col] == start[home_col + 1]) continue;
    const int n_next = grid.forward(static_cast<long>(home_col), next);
    for (std::size_t a = start[home_col]; a < start[home_col + 1] && report.complete; ++a) {
      const Entry& ei = sorted[a];
      scan(ei, sorted + a + 1, sorted + start[home_col + 1]);
      for (int q = 0; q < n_next && report.complete; ++q) {
        const Entry *first = sorted + start[next[q]], *last = sorted + start[next[q] + 1];
        // The first within d below: a walk in a short column, a binary search in a long one.
        const double from = ei.c[y] - d;
        const Entry* it = first;
        if (last - first > 16) it = std::lower_bound(first, last, from, [](const Entry& e, double v) { return e.c[y] < v; });
        else
          while (it != last && it->c[y] < from) ++it;
        scan(ei, it, last);
      }
    }
  }
}

}  // namespace

template <int Dim>
OverlapReport find_overlaps(const Base<Dim>& base, double d) {
  // O(n log n) (scan_columns); the pair count is capped for degenerate
  // input (thousands of coincident particles).
  OverlapReport report;
  const std::size_t n = base.particles.size();
  if (n < 2) return report;
  const ColumnGrid<Dim> grid(base, d);
  const double limit = d * (1.0 - 1e-6);
  // Blocks of columns on the threads, each with its own report, merged (the
  // same report on any thread count, but for where a degenerate input's
  // counting stops: each block stops after max_checks).
  const std::size_t max_checks = 64 * n + 1000000;  // degenerate input: stop counting
  const int blocks = n > 50000 ? std::max(1, omp_get_max_threads()) : 1;
  std::vector<OverlapReport> of_block(blocks);
#pragma omp parallel for schedule(static) if (blocks > 1)
  for (int b = 0; b < blocks; ++b) {
    const std::size_t c0 = grid.columns() * b / blocks, c1 = grid.columns() * (b + 1) / blocks;
    scan_columns(base, d, grid, c0, c1, limit, max_checks, of_block[b]);
  }
  for (const OverlapReport& r : of_block) merge(report, r);
  return report;
}

namespace {

/** @throws InputError for particles cut off from the base by a vertical gap
 *  of more than 2 d (the smaller side the outlier), naming the lowest gap's
 *  particle next to it. The heights binned by d: a gap of more than 2 d
 *  spans an empty bin, and lies between the highest of one occupied bin and
 *  the lowest of the next (gaps within a bin or between neighbours are
 *  shorter); a sort where the range is too wide for bins. */
template <int Dim>
void check_vertical_gaps(const Base<Dim>& base, double d) {
  constexpr int y = DimTraits<Dim>::vertical_axis;
  const std::size_t n = base.n_particles();
  if (n < 2) return;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : base.particles) lo = std::min(lo, p.centre[y]), hi = std::max(hi, p.centre[y]);
  if (hi - lo <= 2.0 * d) return;
  // (height, index) at either side of each gap over 2 d, lowest gap first; the count below it.
  struct Side {
    double h;
    int i;
  };
  std::vector<std::tuple<Side, Side, std::size_t>> gaps;
  const double n_bins = std::floor((hi - lo) / d) + 1.0;
  if (n_bins <= 4.0 * static_cast<double>(n) + 1024.0) {
    const std::size_t nb = static_cast<std::size_t>(n_bins);
    std::vector<std::size_t> count(nb, 0);
    std::vector<Side> low(nb, {std::numeric_limits<double>::infinity(), 0}), high(nb, {-std::numeric_limits<double>::infinity(), 0});
    for (std::size_t k = 0; k < n; ++k) {
      const double h = base.particles[k].centre[y];
      const std::size_t b = std::min(nb - 1, static_cast<std::size_t>((h - lo) / d));
      ++count[b];
      const int i = static_cast<int>(k);
      if (h < low[b].h || (h == low[b].h && i < low[b].i)) low[b] = {h, i};
      if (h > high[b].h || (h == high[b].h && i > high[b].i)) high[b] = {h, i};
    }
    std::size_t below = 0, prev = nb;
    for (std::size_t b = 0; b < nb; ++b) {
      if (count[b] == 0) continue;
      if (prev != nb && high[prev].h + 2.0 * d < low[b].h) gaps.emplace_back(high[prev], low[b], below);
      below += count[b];
      prev = b;
    }
  } else {
    std::vector<std::pair<double, int>> h;
    h.reserve(n);
    for (std::size_t i = 0; i < n; ++i) h.emplace_back(base.particles[i].centre[y], static_cast<int>(i));
    std::sort(h.begin(), h.end());
    for (std::size_t k = 1; k < n; ++k)
      if (h[k].first - h[k - 1].first > 2.0 * d) gaps.emplace_back(Side{h[k - 1].first, h[k - 1].second}, Side{h[k].first, h[k].second}, k);
  }
  if (gaps.empty()) return;
  const auto& [under, over, k] = gaps.front();
  const double gap = over.h - under.h;
  const bool above = k >= n - k;  // the smaller side is the outlier
  const std::size_t n_out = above ? n - k : k;
  const Side& first = above ? over : under;
  std::ostringstream msg;
  msg << base.origin << ": " << n_out << " particle(s) lie " << gap / d << " d " << (above ? "above" : "below")
      << " the rest of the base (the " << (above ? "lowest" : "highest") << " of them: particle " << first.i + 1
      << " in input order, at y = " << first.h << " m): not part of a base; remove " << (n_out == 1 ? "it" : "them")
      << ", or keep the base with --below or --types";
  throw InputError(msg.str());
}

/** Particles standing proud of the base top: the top (Base::top_height,
 *  the highest particle's) is then theirs, and v_xb is read above them,
 *  with flow particles below counted as trapped. Warned, naming the
 *  highest: more than a quarter of d above the top of the highest 2 %. */
template <int Dim>
void warn_proud_particles(const Base<Dim>& base, double d, std::vector<std::string>& warnings) {
  constexpr int y = DimTraits<Dim>::vertical_axis;
  const std::size_t n = base.n_particles();
  if (n < 10) return;
  auto top_of = [&](std::size_t i) { return base.particles[i].centre[y] + base.particles[i].diameter / 2.0; };
  const std::size_t k = std::max<std::size_t>(1, n / 50);
  // None stands proud when more than k tops lie within d/4 of the highest
  // (the (k+1)-th highest is then among them): two passes, no copy.
  double highest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) highest = std::max(highest, top_of(i));
  std::size_t near_highest = 0;
  for (std::size_t i = 0; i < n; ++i) near_highest += top_of(i) >= highest - 0.25 * d ? 1 : 0;
  if (near_highest > k) return;
  std::vector<std::pair<double, int>> tops;
  tops.reserve(n);
  for (std::size_t i = 0; i < n; ++i) tops.emplace_back(top_of(i), static_cast<int>(i));
  // The (k+1)-th highest top, and the highest: selections, not a sort.
  std::nth_element(tops.begin(), tops.end() - 1 - static_cast<std::ptrdiff_t>(k), tops.end());
  const double reference = tops[tops.size() - 1 - k].first;
  std::size_t proud = 0;
  for (const auto& t : tops) proud += t.first > reference + 0.25 * d ? 1 : 0;
  if (proud == 0 || proud > k) return;
  const auto& [top, i] = *std::max_element(tops.begin(), tops.end());
  std::ostringstream msg;
  msg << base.origin << ": " << proud << " particle(s) stand proud of the base top, the highest (particle " << i + 1
      << " in input order) " << (top - reference) / d << " d above the rest, its top at y = " << top
      << " m: the base top (where v_xb is read, below which flow particles count as trapped) is theirs; "
         "remove them if they do not belong to the base";
  warnings.push_back(msg.str());
}

}  // namespace

template <int Dim>
double check_base(Base<Dim>& base, bool allow_mean, std::vector<std::string>& warnings) {
  const double d = base_diameter(base, allow_mean, warnings);
  if (const std::size_t n_out = wrap_into_box(base); n_out > 0)
    warnings.push_back(base.origin + ": " + std::to_string(n_out) +
                       " particle(s) outside the periodic box were wrapped into it");
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
    if (base.box.length[k] < d)
      throw InputError(base.origin + ": the periodic box is smaller than one particle");
  // Particles cut off from the base by a vertical gap of more than 2 d.
  check_vertical_gaps(base, d);
  warn_proud_particles(base, d, warnings);
  // A poured base keeps the elastic overlaps of its contacts (~1e-5 d):
  // those are not worth a warning.
  // Copies of a particle (the same centre) among them: the first pair by input order.
  const OverlapReport o = find_overlaps(base, d);
  if (o.coincident_i >= 0) {
    std::ostringstream msg;
    msg << base.origin << ": particles " << o.coincident_i + 1 << " and " << o.coincident_j + 1
        << " (in input order) are at the same place"
        << (!o.complete ? " (and many more)"
                        : o.n_coincident > 1 ? " (" + std::to_string(o.n_coincident) + " pairs at one place in all)" : "")
        << ": a base has one particle at a point";
    throw InputError(msg.str());
  }
  if (o.max_overlap > contact_overlap) {
    std::ostringstream msg;
    msg << base.origin << ": " << (o.complete ? "" : "at least ") << o.n_pairs
        << " overlapping pair(s) of particles" << (o.complete ? "" : " (counting stopped: many coincide)")
        << ", largest overlap "
        << o.max_overlap << " d (first: particles " << o.first_i + 1 << " and " << o.first_j + 1
        << " in input order)";
    warnings.push_back(msg.str());
  }
  return d;
}

template double base_diameter<2>(const Base<2>&, bool, std::vector<std::string>&);
template double base_diameter<3>(const Base<3>&, bool, std::vector<std::string>&);
template std::size_t wrap_into_box<2>(Base<2>&);
template std::size_t wrap_into_box<3>(Base<3>&);
template OverlapReport find_overlaps<2>(const Base<2>&, double);
template OverlapReport find_overlaps<3>(const Base<3>&, double);
template <int Dim>
void fit_base_to_box(Base<Dim>& base, const std::array<BoxLength, DimTraits<Dim>::n_lateral>& lengths,
                     std::vector<std::string>& warnings) {
  const bool has_box = base.box.length.minCoeff() > 0.0;
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
    const char* option = lengths[k].option;
    if (!lengths[k].metres) {
      if (!has_box)
        throw InputError(base.origin + ": no '# box' line: give --" + option + " (in d_p)");
      continue;
    }
    const double want = *lengths[k].metres;
    if (!(want > 0.0) || !std::isfinite(want))
      throw InputError(std::string("--") + option + " must be positive");
    if (!has_box) {
      base.box.length[k] = want;
      continue;
    }
    const double have = base.box.length[k];
    std::ostringstream msg;
    if (have > want * (1.0 + 1e-9)) {
      msg << "the base is wider than the box: its period along " << (k == 0 ? "x" : "z") << " is "
          << have << " m, --" << option << " asks for " << want << " m";
      throw InputError(msg.str());
    }
    const double copies = std::round(want / have);
    if (std::abs(copies * have - want) > 1e-9 * want) {
      msg << "--" << option << " " << want << " m is not a whole number of base periods (" << have
          << " m)";
      throw InputError(msg.str());
    }
    if (copies * static_cast<double>(std::max<std::size_t>(1, base.particles.size())) > 5e7) {
      msg << "--" << option << " " << want << " m would repeat the base " << copies << " times along "
          << (k == 0 ? "x" : "z") << " (" << copies * static_cast<double>(base.particles.size())
          << " base particles): check the value (in d_p)";
      throw InputError(msg.str());
    }
    if (copies > 1.0) {
      const auto original = base.particles;
      const int axis = DimTraits<Dim>::lateral_axes[k];
      for (int c = 1; c < static_cast<int>(copies); ++c)
        for (auto p : original) {
          p.centre[axis] += c * have;
          base.particles.push_back(p);
        }
      base.box.length[k] = copies * have;
      msg << "the base is repeated " << copies << " times along " << (k == 0 ? "x" : "z");
      warnings.push_back(msg.str());
    }
  }
}

template void fit_base_to_box<2>(Base<2>&, const std::array<BoxLength, 1>&, std::vector<std::string>&);
template void fit_base_to_box<3>(Base<3>&, const std::array<BoxLength, 2>&, std::vector<std::string>&);
template double check_base<2>(Base<2>&, bool, std::vector<std::string>&);
template double check_base<3>(Base<3>&, bool, std::vector<std::string>&);

}  // namespace dem
