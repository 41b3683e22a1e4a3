#pragma once
/** @file
 * @brief The contact forces of a LAMMPS run, one frame a file, as the deck of
 *  this project writes them (lammps_case.hpp): the pairs (`dump local` of
 *  `compute pair/local` and `compute property/local`) and the flat wall
 *  (`dump custom` of `fix wall/gran ... contacts`), plain or gzip-compressed.
 *
 * A pair file's `ITEM: ENTRIES` are lammps_pair_columns: the two atom ids,
 * the normal force on the first (`fx fy fz` of pair/local: pair granular's
 * normal force along the separation), its tangential force (`p1 p2 p3`) and
 * the separation x_1 - x_2 of the periodic images in contact (`p10 p11
 * p12`). A wall file's `ITEM: ATOMS` are lammps_wall_columns: the atom id,
 * the contact flag, the wall's force on the atom and the contact point.
 * The basal-force file is the deck's `fix ave/time` of the force on the
 * base at every step (read_lammps_basal_force): the basal traction without
 * the sampling of the dumps.
 * pair granular's single() evaluates the forces at the dump's step from the
 * stored contact history and the velocities at the end of the step (the
 * run's force used them half a step earlier), so the dumped damping part is
 * off by the velocity change of half a step.
 */
#include <array>
#include <string>
#include <vector>

namespace dem {

/// The columns of a pair file, in order (`ITEM: ENTRIES` of the deck's `dump local`).
inline constexpr std::array<const char*, 11> lammps_pair_columns{
    "c_pairid[1]", "c_pairid[2]", "c_pairf[1]", "c_pairf[2]", "c_pairf[3]", "c_pairf[4]",
    "c_pairf[5]",  "c_pairf[6]",  "c_pairf[7]", "c_pairf[8]", "c_pairf[9]"};
/// The columns of a wall file, in order (`ITEM: ATOMS` of the deck's `dump custom`).
inline constexpr std::array<const char*, 8> lammps_wall_columns{
    "id", "f_wall[1]", "f_wall[2]", "f_wall[3]", "f_wall[4]", "f_wall[5]", "f_wall[6]", "f_wall[7]"};

/** @brief A contact between two atoms: the total force on `id_i` (normal
 *  plus tangential) and the branch from `id_j`'s image to `id_i`, file units. */
struct LammpsPairContact {
  long long id_i = 0, id_j = 0;
  std::array<double, 3> force{}, branch{};
};
/** @brief A contact of an atom with the flat wall: the wall's force on it and
 *  the contact point, file units. */
struct LammpsWallContact {
  long long id = 0;
  std::array<double, 3> force{}, point{};
};

/** @brief The contacts of one frame. */
struct LammpsContactFrame {
  long long timestep = 0;
  std::vector<LammpsPairContact> pairs;
};

/** @brief The force on the base over one interval of a run, as the deck's
 *  `fix ave/time` writes it (lammps_basal_columns): the flow's force on
 *  the base particles (the vector of `fix freeze`, or of `fix setforce`
 *  for a base free to turn) and on the flat wall (minus the wall's force on
 *  the flow, summed over the atoms), each the mean over every step of the
 *  interval that ends at `timestep`, file units. */
struct LammpsBasalForce {
  long long timestep = 0;
  std::array<double, 3> force{};  ///< on the base particles and the wall together
};
/// The values of a row of the basal-force file after its timestep: the base
/// particles' force (3), then the wall's force on the flow (3, absent
/// without a wall).
inline constexpr std::size_t lammps_basal_values = 6;

/** @brief Reads the deck's basal-force file (`# ...` comment lines, then one
 *  row an interval: the timestep and 3 or 6 numbers), in timestep order.
 *  @throws InputError `path:line:` for a row of another width, a bad
 *  number, timesteps that do not increase, no row; IoError. */
std::vector<LammpsBasalForce> read_lammps_basal_force(const std::string& path);

/** @brief Reads a pair file (one frame). @throws InputError `path:line:`
 *  for another layout than lammps_pair_columns, a bad number, a truncated
 *  frame; IoError. */
LammpsContactFrame read_lammps_pair_contacts(const std::string& path);
/** @brief Reads a wall file (one frame): the atoms in contact (flag 1).
 *  @throws InputError as read_lammps_pair_contacts; IoError. */
std::vector<LammpsWallContact> read_lammps_wall_contacts(const std::string& path, long long* timestep = nullptr);

}  // namespace dem
