#include "options/engine_options.hpp"

#include <array>

namespace dem::options {

namespace {

constexpr const char* engines[] = {"dem", "lammps"};
constexpr const char* lammps_dampings[] = {"tsuji", "coeff_restitution"};

bool on_lammps(const EngineOptions& o) { return o.on_lammps(); }

using Row = OptionRow<EngineOptions>;
using O = EngineOptions;
constexpr const char* for_lammps = "--engine lammps";

const std::array<Row, 7> rows{{
    {"engine", &O::engine,
     "dem: this engine | lammps: settle here, run the flow after the tilt on LAMMPS, analyse its dumps", true,
     any_number, engines},
    {"ranks", &O::ranks, "--engine lammps: MPI ranks", true, at_least(1.0), {}, on_lammps,
     for_lammps},
    {"lammps-command", &O::lammps_command,
     "--engine lammps: the command, {N} the ranks (default: lmp, or mpirun --oversubscribe -np {N} lmp; e.g. "
     "\"srun lmp\")",
     false, any_number, {}, on_lammps, for_lammps},
    {"lammps-damping", &O::lammps_damping,
     "--engine lammps: tsuji (any LAMMPS; e mapped so that the damping is this engine's) | coeff_restitution "
     "(LAMMPS from 2024 on)",
     true, any_number, lammps_dampings, on_lammps, for_lammps},
    {"dump-interval", &O::dump_interval, "--engine lammps: s between LAMMPS dumps (default 0.05 in 3D, 0.02 in 2D)",
     false, positive, {}, on_lammps, for_lammps},
    {"lammps-stall", &O::lammps_stall,
     "--engine lammps: wall s without a thermo line before LAMMPS's first after which it is stopped as stalled "
     "(after the first, 20 times its usual interval, at least 60 s)",
     true, positive, {}, on_lammps, for_lammps},
    {"dry-run", &O::dry_run, "--engine lammps: only write the LAMMPS data file and deck (DIR/lammps/)", true,
     any_number, {}, on_lammps, for_lammps},
}};

}  // namespace

std::span<const OptionRow<EngineOptions>> engine_option_rows() { return rows; }

void add_engine_options(boost::program_options::options_description& opts, EngineOptions& o) {
  add_option_rows(opts, engine_option_rows(), o);
}

LammpsRun lammps_run(const boost::program_options::variables_map& vm, const EngineOptions& o, const ChuteConfig& c) {
  check_option_rows(vm, engine_option_rows(), o);
  LammpsRun run;
  run.ranks = o.ranks;
  run.command = o.lammps_command;
  run.stall_seconds = o.lammps_stall;
  run.dump_interval = o.dump_interval;
  run.dry_run = o.dry_run;
  run.damping = o.lammps_damping == "tsuji" ? LammpsDamping::tsuji : LammpsDamping::coeff_restitution;
  if (c.damping == Damping::paper_literal) {
    if (given(vm, "lammps-damping"))
      throw InputError("--lammps-damping maps the restitution damping; with --damping paper-literal the deck has "
                       "damping mass_velocity: leave --lammps-damping out");
    run.damping = LammpsDamping::mass_velocity;
  }
  if (o.on_lammps() && run.damping == LammpsDamping::tsuji)  // before settling: e reachable?
    for (const double e_pair : {c.e_flow, c.e_base})
      if (e_pair < 1.0) lammps_tsuji_restitution(e_pair, c.law);
  return run;
}

}  // namespace dem::options
