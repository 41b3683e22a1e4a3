#pragma once
/** @file
 * @brief Binary checkpoints: a file container (magic, version, dimension,
 *  payload size, checksum) and the state of a Simulation in it.
 *
 * Layout: 8 bytes magic `DEMCKPT1`, uint32 format version, uint32 dimension,
 * uint64 payload size, uint64 FNV-1a checksum of the payload, the payload.
 * Written atomically (temporary file, then rename).
 */
#include <cstdint>
#include <string>

#include "core/engine/simulation.hpp"
#include "core/io/binary_stream.hpp"

namespace dem {

inline constexpr std::uint32_t checkpoint_version = 9;  // 2: the base's wall and critical model; 3: the window's instantaneous v_xb, v_xs; 4: the stress sums; 5: the contact law and rolling resistance; 6: the window's instantaneous v_xb_layer and the neighbour skin; 7: the neighbour list's state; 8: the base's spin, the damping form, the time series' v_xb, v_xs and ratio; 9: the configuration as key = value text
/// The oldest version read_checkpoint() accepts (what a newer version added
/// is then absent: the reader of the payload is given the version).
inline constexpr std::uint32_t oldest_checkpoint_version = 5;

/** @brief FNV-1a, 64 bits. */
std::uint64_t fnv1a64(const std::string& bytes);

/** @brief Writes `payload` for dimension `dim` to `path`, atomically.
 *  @throws IoError */
void write_checkpoint(const std::string& path, int dim, const std::string& payload);

/** @brief Reads a checkpoint written by write_checkpoint for dimension `dim`,
 *  of a version from oldest_checkpoint_version to checkpoint_version; its
 *  version into `*version` when given.
 *  @throws IoError when it cannot be read; InputError naming the file when it
 *  is not a checkpoint, of another version or dimension, truncated, or its
 *  checksum does not match. */
std::string read_checkpoint(const std::string& path, int dim, std::uint32_t* version = nullptr);

/** @brief Appends the full state of `sim` (particles with forces, clock,
 *  contact history, the neighbour list's state) to `out`. Call between
 *  steps. */
template <int Dim>
void save_simulation(ByteWriter& out, const Simulation<Dim>& sim);

/** @brief Restores the state saved by save_simulation into `sim`, built
 *  the same way (same box, table, config, walls) and holding, unsorted, the
 *  first particles inserted in the saved run (the fixed base, say): they
 *  are matched by id (Particles::id, as the saved run may have sorted its
 *  particles), the others are added, and the saved order is taken over.
 *  `version`: the checkpoint's format. From format 7 on the run continues
 *  bitwise as the saved one did (Simulation::restore with the list's
 *  state); from an older one the list is built afresh at the next step.
 *  @throws InputError when the saved particles do not match. */
template <int Dim>
void load_simulation(ByteReader& in, Simulation<Dim>& sim, std::uint32_t version = checkpoint_version);

extern template void save_simulation<2>(ByteWriter&, const Simulation<2>&);
extern template void save_simulation<3>(ByteWriter&, const Simulation<3>&);
extern template void load_simulation<2>(ByteReader&, Simulation<2>&, std::uint32_t);
extern template void load_simulation<3>(ByteReader&, Simulation<3>&, std::uint32_t);

}  // namespace dem
