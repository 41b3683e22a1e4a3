#pragma once
/** @file
 * @brief Verlet neighbour list with a skin, built from linked cells, with
 *  periodic images and the tangential contact history of every pair.
 */
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/engine/box.hpp"
#include "core/engine/particles.hpp"

namespace dem {

/** @brief The tangential spring of one pair, keyed by the particles' stable
 *  ids (Particles::id); `xi` is oriented as seen from `id_i` (the pair's
 *  lower index when it was taken). */
template <int Dim>
struct PairSpring {
  std::size_t id_i = 0, id_j = 0;
  typename DimTraits<Dim>::Vec xi;
};

/** @brief Half neighbour list (each pair once, under its lower index) of the
 *  pairs closer than the sum of their radii plus a skin. Rebuilt before a
 *  pair left out can touch: when the displacements since the last build,
 *  \f$\Delta_i\f$, allow two particles to have closed in by more than the
 *  skin \f$s\f$. Since \f$|\Delta_i - \Delta_j| \le |\Delta_i - c| +
 *  |\Delta_j - c|\f$ for any point \f$c\f$, the list holds while
 *  \f$\max_i |\Delta_i - c| \le s/2\f$ for some \f$c\f$: with \f$c = 0\f$
 *  the usual rule (no particle moved more than half the skin), with
 *  \f$c\f$ the centre of the box of the last step's displacements
 *  (drift_centre()) a bound that a flow moving as a whole, or sheared
 *  over a fixed base, meets twice as long; the list is rebuilt when both
 *  fail, or when a particle moved more than the whole skin (which keeps
 *  the positions within a skin of the box between the builds). At a
 *  build, positions are wrapped into the periodic box and each pair gets
 *  the periodic image it interacts through (minimum image). The tangential
 *  displacement of each pair lives beside its entry and is carried over
 *  from list to list, so a contact keeps its history across rebuilds and
 *  periodic wraps. Pairs of two fixed particles are left out. Memory is
 *  linear in the number of particles. */
template <int Dim>
class NeighborList {
 public:
  using Vec = typename DimTraits<Dim>::Vec;

  /** @param[in] skin extra distance beyond contact, > 0 */
  explicit NeighborList(double skin = 0.0) : skin_(skin) {}

  /** @brief Wraps the positions and builds the list, keeping the history of
   *  the pairs that stay in it. @throws InputError for a periodic length
   *  below twice the interaction range. */
  void build(Particles<Dim>& p, const SimulationBox<Dim>& box);

  /** @brief Follows a reordering of the particles (Particles::permute with
   *  the same `order`): entries, history and reference positions are moved
   *  to the new indices, each pair again under its lower index. */
  void permute(const std::vector<std::size_t>& order);

  /** @brief True when some particle moved more than half the skin since the
   *  last build (or none was done, or the particle count changed). */
  bool needs_rebuild(const Particles<Dim>& p) const;
  /** @brief The rule of the class comment for `n` particles whose largest
   *  squared displacement from reference_positions() is `d2_max` and whose
   *  largest squared distance of a displacement from drift_centre() is
   *  `d2_centred_max` (both measured by the caller, during the drift). */
  bool needs_rebuild(std::size_t n, double d2_max, double d2_centred_max) const {
    const double s2 = skin_ * skin_;
    return x_build_.size() != n || n_builds_ == 0 || d2_max > s2 ||
           std::min(d2_max, d2_centred_max) > 0.25 * s2;
  }
  /** @brief The point the displacements since the last build are measured
   *  against besides 0: zero after a build, then the centre of the box of
   *  the displacements of the step before (follow_drift()). */
  const Vec& drift_centre() const { return drift_centre_; }
  /** @brief Takes the centre of the box [lo, hi] of this step's
   *  displacements as the next step's drift_centre() (zero for an empty
   *  box). */
  void follow_drift(const Vec& lo, const Vec& hi) {
    drift_centre_ = (lo.array() <= hi.array()).all() ? Vec(0.5 * (lo + hi)) : Vec(Vec::Zero());
  }
  /** @brief Positions at the last build (empty before it, or after
   *  set_history()). */
  const std::vector<Vec>& reference_positions() const { return x_build_; }

  /** @brief The non-zero tangential springs of the list, keyed by ids. */
  std::vector<PairSpring<Dim>> springs(const Particles<Dim>& p) const;
  /** @brief Replaces the list by the history `h` (ids of `p`): the next
   *  build (which needs_rebuild() then asks for) carries these springs over
   *  exactly as it would from a list holding them. For a restart. */
  void set_history(const Particles<Dim>& p, const std::vector<PairSpring<Dim>>& h);

  /** @brief What the list is rebuilt from between two builds, besides the
   *  springs: the positions of its last build (wrapped into the box then),
   *  the drift centre and the build count. A checkpoint keeps it, so that a
   *  restart continues with the list the saved run had. */
  struct BuildState {
    std::vector<Vec> x_build;
    Vec drift_centre = Vec::Zero();
    long n_builds = 0;
  };
  BuildState build_state() const { return {x_build_, drift_centre_, n_builds_}; }
  /** @brief The list of the run that build_state() `s` was taken from, at
   *  that moment: after set_history() with that run's springs, builds from
   *  `s.x_build` (the same positions, hence the same entries, the springs
   *  carried over) without moving the particles, and takes the drift centre
   *  and build count over, so that the rebuilds to come fall at the steps
   *  where the saved run's fell (bitwise the same trajectory).
   *  @throws InputError when `s` is of another particle count. */
  void resume(Particles<Dim>& p, const SimulationBox<Dim>& box, const BuildState& s);

  double skin() const { return skin_; }
  /** @brief A new skin for the builds to come; the entries and their
   *  history stay, and the next build carries them over as usual. */
  void set_skin(double skin) { skin_ = skin; }
  std::size_t begin(std::size_t i) const { return offsets_[i]; }
  std::size_t end(std::size_t i) const { return offsets_[i + 1]; }
  int neighbor(std::size_t e) const { return j_[e]; }
  /// Offset to add to the neighbour's position for entry e.
  const Vec& shift(std::size_t e) const { return shifts_[image_[e]]; }
  Vec& spring(std::size_t e) { return xi_[e]; }
  const Vec& spring(std::size_t e) const { return xi_[e]; }
  /// 1 when the spring of entry e may be non-zero, 0 when it is zero: whoever
  /// writes a spring through spring() sets it (the contact pass, for every
  /// contact it advances), and clears it with the spring. Lets a pass find
  /// the springs of pairs that came apart without reading them all.
  std::uint8_t& held(std::size_t e) { return held_[e]; }
  std::size_t n_entries() const { return j_.size(); }
  /// The arrays behind begin(), neighbor(), the image codes and held(), for
  /// the vector narrow phase (narrow_phase.hpp).
  const std::size_t* offsets_data() const { return offsets_.data(); }
  const int* neighbors_data() const { return j_.data(); }
  const int* owners_data() const { return owner_.data(); }  ///< per entry, the particle it is listed under
  const std::uint8_t* images_data() const { return image_.data(); }
  const std::uint8_t* held_data() const { return held_.data(); }
  std::uint8_t* held_data() { return held_.data(); }
  /// The shift of image code `code` (shift(e) is that of entry e's code).
  const Vec& image_shift(int code) const { return shifts_[code]; }
  long n_builds() const { return n_builds_; }
  /// Bytes held by the list (entries, history, cells, reference positions).
  std::size_t memory_bytes() const;

 private:
  double skin_;
  long n_builds_ = 0;
  std::vector<std::size_t> offsets_;
  std::vector<int> j_;
  std::vector<int> owner_;  ///< per entry, i of begin(i) <= e < end(i)
  std::vector<std::uint8_t> image_;
  std::vector<Vec> xi_;
  std::vector<std::uint8_t> held_;
  std::vector<Vec> x_build_;
  Vec drift_centre_ = Vec::Zero();
  std::array<Vec, 27> shifts_{};
  /// The linked cells of a build: at least one interaction range wide,
  /// periodic axes wrapped, open ones spanning the particles; numbered in
  /// the box's spatial order (SimulationBox::slowest_first(), that of the
  /// particles' sort), so that the threads' shares of the cells hold about
  /// the particles of their shares of the other passes.
  struct Grid {
    Vec lo, cell;
    std::array<int, Dim> n_cells{};
    std::array<int, Dim> stride{};  ///< of each axis in the cells' numbering
    std::size_t total = 1;
    std::array<int, Dim> coords(const Vec& x) const {
      std::array<int, Dim> c{};
      for (int a = 0; a < Dim; ++a)
        c[a] = std::clamp(static_cast<int>(std::floor((x[a] - lo[a]) / cell[a])), 0, n_cells[a] - 1);
      return c;
    }
    int index(const std::array<int, Dim>& c) const {
      int k = 0;
      for (int a = 0; a < Dim; ++a) k += c[a] * stride[a];
      return k;
    }
    /// The cell coordinates of cell number k.
    std::array<int, Dim> coords_of(int k) const {
      std::array<int, Dim> c{};
      for (int a = 0; a < Dim; ++a) c[a] = k / stride[a] % n_cells[a];
      return c;
    }
  };
  /// build() of positions already in the box.
  void build_wrapped(Particles<Dim>& p, const SimulationBox<Dim>& box);
  /// The steps of build(): @throws InputError (set_up_grid) for a periodic
  /// length below twice the interaction range.
  Grid set_up_grid(const Particles<Dim>& p, const SimulationBox<Dim>& box) const;
  /// cell_of_, cell_start_, cell_particles_ (counting sort by cell).
  void bin(const Particles<Dim>& p, const Grid& g);
  /// found_: the pairs within reach, per thread, from a half stencil.
  void search_pairs(const Particles<Dim>& p, const SimulationBox<Dim>& box, const Grid& g);
  /// offsets_, j_, image_ from found_: by owner, then neighbour (each pair is found once).
  void sort_entries(std::size_t n);
  /// owner_ from offsets_.
  void set_owners(std::size_t n);
  /// xi_, held_: the springs of the old list for the pairs still in it.
  void carry_history(std::size_t n, std::size_t n_old, bool have_old);

  // scratch kept between builds
  struct Found {
    int i, j;
    std::uint8_t image;
  };
  std::vector<std::vector<Found>> found_;
  std::vector<int> cell_of_, cell_start_, cell_particles_;
  std::vector<std::vector<int>> sort_counts_;  ///< bin(): per thread, per cell
  std::vector<int> sort_partial_;
  std::vector<std::vector<std::size_t>> entry_counts_;  ///< sort_entries(): per thread, per particle
  std::vector<std::size_t> entry_partial_;
  std::vector<std::size_t> old_offsets_;
  std::vector<int> old_j_;
  std::vector<Vec> old_xi_;
};

extern template class NeighborList<2>;
extern template class NeighborList<3>;

}  // namespace dem
