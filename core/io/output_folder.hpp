#pragma once
/** @file
 * @brief Which command made an output folder, so that one command never
 *  removes or replaces another's files: each folder this program writes
 *  records its maker in `DIR/manifest.json` (`{"made_by": "chute",
 *  "program": "dem2d", "format": 1}`); a folder written before manifests
 *  existed is known by its files. A command given another command's
 *  folder as `--out` (a chute run to `analyze`, a sweep to `chute`, ...) is
 *  refused before anything in it is touched.
 */
#include <string>

namespace dem {

/** @brief The manifest's file name in an output folder. */
inline constexpr const char* output_manifest = "manifest.json";

/** @brief The command that made `dir` ("chute", "analyze", "sweep"): its
 *  manifest's `made_by`, or, without a manifest, what its files show (a
 *  sweep's `cases/`, `cases.txt` or `results.csv`; a summary.json with an
 *  `analyzed` source and no LAMMPS engine: analyze; a summary.json,
 *  `checkpoint.bin` or `chute.pvd`: chute). Empty when `dir` is absent or holds none of this
 *  program's outputs.
 *  @throws InputError for a manifest.json or summary.json that this
 *  program did not write (not JSON, or without its keys). */
std::string output_folder_maker(const std::string& dir);

/** @brief Takes `dir` as the output folder of command `kind` run by
 *  `program`: refuses a folder made by another command, then creates it
 *  if need be and writes its manifest (atomically).
 *  @throws InputError naming the folder, its maker and what to do, before
 *  anything is written; IoError. */
void claim_output_folder(const std::string& dir, const std::string& kind, const std::string& program);

}  // namespace dem
