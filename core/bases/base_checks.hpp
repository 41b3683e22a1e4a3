#pragma once
/** @file
 * @brief Checks of a base before its roughness is computed: one diameter,
 *  particles inside the box, no overlaps.
 */
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"

namespace dem {

/** @brief The base diameter `d`. The definition of R_a assumes one `d`: a
 *  base whose diameters differ by more than 1e-6 relatively is refused,
 *  unless `allow_mean`, when the mean is used and a warning says so.
 *  @throws InputError for an empty base or a refused polydisperse one. */
template <int Dim>
double base_diameter(const Base<Dim>& base, bool allow_mean, std::vector<std::string>& warnings);

/** @brief Wraps lateral coordinates into the box; returns how many particles
 *  were outside. @throws InputError for a non-positive box length. */
template <int Dim>
std::size_t wrap_into_box(Base<Dim>& base);

/** @brief Overlapping pairs (centre distance below `d (1 - 1e-6)`, periodic
 *  minimum image), found in columns of a lateral grid sorted by height. */
struct OverlapReport {
  std::size_t n_pairs = 0;
  double max_overlap = 0.0;  ///< largest overlap, in units of d
  int first_i = -1, first_j = -1;
  /// The first pair by input order at the same place (centres closer than
  /// 1e-9 d), -1 if none; how many pairs are.
  int coincident_i = -1, coincident_j = -1;
  std::size_t n_coincident = 0;
  /// false when counting stopped early (degenerate input, thousands of
  /// coincident particles): n_pairs is then a lower bound.
  bool complete = true;
};

template <int Dim>
OverlapReport find_overlaps(const Base<Dim>& base, double d);

/// Overlaps up to this fraction of d are contacts (a poured base keeps them), not warned about.
inline constexpr double contact_overlap = 1e-3;

/** @brief Runs the checks and appends warnings for wrapped particles and
 *  overlaps beyond `contact_overlap`; returns d.
 *  @throws InputError for particles at the same place (they have no void
 *  between them), and for particles separated from the rest of the base by
 *  a vertical gap of more than 2 d (a particle 1000 m above a base is not
 *  a layer of it). */
template <int Dim>
double check_base(Base<Dim>& base, bool allow_mean, std::vector<std::string>& warnings);

/** @brief A length the chute box asks for along one lateral axis: in
 *  metres, or none (the base's own period), and the option that gave it
 *  (for the messages). */
struct BoxLength {
  std::optional<double> metres;
  const char* option = "length";
};

/** @brief Fits the base to the chute box. The chute box is the base's box,
 *  unless `lengths` ask for another: a base wider than that box is refused,
 *  a base whose box divides it a whole number of times is repeated (with a
 *  warning), anything else refused; a base without a box takes the one
 *  asked for (and needs it). @throws InputError naming the option. */
template <int Dim>
void fit_base_to_box(Base<Dim>& base, const std::array<BoxLength, DimTraits<Dim>::n_lateral>& lengths,
                     std::vector<std::string>& warnings);

extern template void fit_base_to_box<2>(Base<2>&, const std::array<BoxLength, 1>&, std::vector<std::string>&);
extern template void fit_base_to_box<3>(Base<3>&, const std::array<BoxLength, 2>&, std::vector<std::string>&);
extern template double base_diameter<2>(const Base<2>&, bool, std::vector<std::string>&);
extern template double base_diameter<3>(const Base<3>&, bool, std::vector<std::string>&);
extern template std::size_t wrap_into_box<2>(Base<2>&);
extern template std::size_t wrap_into_box<3>(Base<3>&);
extern template OverlapReport find_overlaps<2>(const Base<2>&, double);
extern template OverlapReport find_overlaps<3>(const Base<3>&, double);
extern template double check_base<2>(Base<2>&, bool, std::vector<std::string>&);
extern template double check_base<3>(Base<3>&, bool, std::vector<std::string>&);

}  // namespace dem
