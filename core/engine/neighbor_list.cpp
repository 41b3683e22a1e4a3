#include "core/engine/threads.hpp"
#include "core/engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/errors.hpp"

namespace dem {

template <int Dim>
bool NeighborList<Dim>::needs_rebuild(const Particles<Dim>& p) const {
  if (x_build_.size() != p.size() || n_builds_ == 0) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const std::size_t n = p.size();
  bool moved = false;
#pragma omp parallel for num_threads(threads_for(n)) reduction(|| : moved) schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if ((p.x[i] - x_build_[i]).squaredNorm() > limit2) moved = true;
  return moved;
}

template <int Dim>
void NeighborList<Dim>::build(Particles<Dim>& p, const SimulationBox<Dim>& box) {
  const std::size_t n = p.size();
  for (auto& x : p.x) box.wrap(x);
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double range = 2.0 * r_max + skin_;

  // Cells at least `range` wide; periodic axes wrap.
  std::array<int, Dim> n_cells{};
  Vec lo = box.lower, cell = Vec::Constant(range);
  std::size_t total = 1;
  for (int a = 0; a < Dim; ++a) {
    if (box.periodic[a]) {
      if (box.length[a] < 2.0 * range)
        throw InputError("periodic length " + std::to_string(box.length[a]) + " m along axis " +
                         std::to_string(a) + " is below twice the interaction range " +
                         std::to_string(range) + " m");
      n_cells[a] = std::max(1, static_cast<int>(std::floor(box.length[a] / range)));
      cell[a] = box.length[a] / n_cells[a];
    } else {
      double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
      for (const auto& x : p.x) {
        x_lo = std::min(x_lo, x[a]);
        x_hi = std::max(x_hi, x[a]);
      }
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

  auto cell_coords = [&](const Vec& x) {
    std::array<int, Dim> c{};
    for (int a = 0; a < Dim; ++a)
      c[a] = std::clamp(static_cast<int>(std::floor((x[a] - lo[a]) / cell[a])), 0, n_cells[a] - 1);
    return c;
  };
  auto cell_index = [&](const std::array<int, Dim>& c) {
    int k = 0;
    for (int a = Dim - 1; a >= 0; --a) k = k * n_cells[a] + c[a];
    return k;
  };
  cell_of_.assign(n, 0);
  cell_start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = cell_index(cell_coords(p.x[i]));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < total; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  {
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_particles_[fill[cell_of_[i]]++] = static_cast<int>(i);
  }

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
  const bool have_old = old_offsets_.size() == n + 1;

  // Candidate pairs of particle i: the unique cells around its cell.
  auto visit = [&](std::size_t i, auto&& accept) {
    const std::array<int, Dim> c0 = cell_coords(p.x[i]);
    std::array<int, 27> seen{};
    int n_seen = 0;
    std::array<int, Dim> off{};
    off.fill(-1);
    while (true) {
      std::array<int, Dim> c = c0;
      bool inside = true;
      for (int a = 0; a < Dim; ++a) {
        c[a] += off[a];
        if (box.periodic[a]) c[a] = (c[a] + n_cells[a]) % n_cells[a];
        else if (c[a] < 0 || c[a] >= n_cells[a]) inside = false;
      }
      if (inside) {
        const int k = cell_index(c);
        if (std::find(seen.begin(), seen.begin() + n_seen, k) == seen.begin() + n_seen) {
          seen[n_seen++] = k;
          for (int q = cell_start_[k]; q < cell_start_[k + 1]; ++q) {
            const int j = cell_particles_[q];
            if (static_cast<std::size_t>(j) <= i || (p.fixed[i] && p.fixed[j])) continue;
            Vec dx = p.x[i] - p.x[j];
            int code = 0, pow3 = 1;
            for (int a = 0; a < Dim; ++a, pow3 *= 3) {
              int s = 0;
              if (box.periodic[a]) {
                s = static_cast<int>(std::round(dx[a] / box.length[a]));
                dx[a] -= s * box.length[a];
              }
              code += (s + 1) * pow3;
            }
            const double reach = p.radius[i] + p.radius[j] + skin_;
            if (dx.squaredNorm() < reach * reach) accept(j, code);
          }
        }
      }
      int a = 0;
      while (a < Dim && off[a] == 1) off[a++] = -1;
      if (a == Dim) break;
      ++off[a];
    }
  };

  std::vector<std::size_t> count(n + 1, 0);
#pragma omp parallel for num_threads(threads_for(n)) schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = 0;
    visit(i, [&](int, int) { ++k; });
    count[i + 1] = k;
  }
  offsets_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] = offsets_[i] + count[i + 1];
  const std::size_t n_entries = offsets_[n];
  j_.resize(n_entries);
  image_.resize(n_entries);
  xi_.assign(n_entries, Vec::Zero());
#pragma omp parallel for num_threads(threads_for(n)) schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t e = offsets_[i];
    visit(i, [&](int j, int code) {
      j_[e] = j;
      image_[e] = static_cast<std::uint8_t>(code);
      ++e;
    });
    // Sort the entries of i by neighbour index (insertion sort: few entries).
    for (std::size_t a = offsets_[i] + 1; a < offsets_[i + 1]; ++a)
      for (std::size_t b = a; b > offsets_[i] && j_[b - 1] > j_[b]; --b) {
        std::swap(j_[b - 1], j_[b]);
        std::swap(image_[b - 1], image_[b]);
      }
    if (have_old) {  // carry the history over (both lists sorted by j)
      std::size_t o = old_offsets_[i];
      for (std::size_t a = offsets_[i]; a < offsets_[i + 1]; ++a) {
        while (o < old_offsets_[i + 1] && old_j_[o] < j_[a]) ++o;
        if (o < old_offsets_[i + 1] && old_j_[o] == j_[a]) xi_[a] = old_xi_[o];
      }
    }
  }
  x_build_ = p.x;
  ++n_builds_;
}

template <int Dim>
std::size_t NeighborList<Dim>::memory_bytes() const {
  return offsets_.capacity() * sizeof(std::size_t) + j_.capacity() * sizeof(int) +
         image_.capacity() + xi_.capacity() * sizeof(Vec) + x_build_.capacity() * sizeof(Vec) +
         (cell_of_.capacity() + cell_start_.capacity() + cell_particles_.capacity() +
          old_j_.capacity()) * sizeof(int) +
         old_offsets_.capacity() * sizeof(std::size_t) + old_xi_.capacity() * sizeof(Vec);
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace dem
