// A C++ program using the installed library (docs/api.md): the calls a
// consumer makes, each as the library's own commands make it.
//
//   1. read a base file (any format of docs/base-files.md) and check it;
//   2. compute R_a, R_p and the slip class (the paper's Eq. 2-4, 7, Fig. 11);
//   3. generate a base of the paper's Table I and measure it;
//   4. run a small chute flow over it and read v_xb / v_xs.
//
// Build against the installed package (share/base_roughness_dem/examples/cpp):
//   cmake -S . -B build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build && build/base_roughness_example [BASE_FILE]
// Every call throws dem::InputError for bad input (naming the file, line or
// option), dem::IoError for a file that cannot be read, dem::SimulationError
// for a run that blows up: one handler at the top is enough.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "core/bases/base_checks.hpp"
#include "core/bases/generate.hpp"
#include "core/chute/chute_experiment.hpp"
#include "core/common/data_directory.hpp"
#include "core/common/errors.hpp"
#include "core/io/base_file.hpp"
#include "core/roughness/roughness.hpp"
#include "core/roughness/slip_class.hpp"

int main(int argc, char** argv) {
  try {
    const dem::SlipThresholds thresholds = dem::load_slip_thresholds();  // the installed data/slip_thresholds.json
    std::printf("thresholds: %s\n", thresholds.source.c_str());

    // 1-2. A base file: the installed example (Fig. 10b's dense layer) unless one is given.
    const std::string path = argc > 1 ? argv[1] : dem::data_directory() + "/examples/hex_dense_streamwise.csv";
    dem::BaseFile<3> file = dem::read_base_file<3>(path);
    std::vector<std::string> warnings;
    const double d = dem::check_base(file.base, false, warnings);  // the base's diameter; overlaps, copies refused
    const dem::RoughnessReport<3> report =
        dem::compute_roughness(file.base, d, dem::roughness_options_for(file.base, 1.0), thresholds);
    std::printf("file: %s: R_a = %.4f, R_p = %.4f, %s\n", path.c_str(), report.ra, report.rp,
                dem::to_string(report.slip_class).c_str());

    // 3. A base of Table I: Set 8's optimal packing for Phi = 1 (R_a = 1 by construction).
    dem::BaseRequest request;
    request.type = dem::BaseType::optimal;
    request.phi = 1.0;
    const dem::GeneratedBase<3> generated = dem::generate_base<3>(request);
    const dem::RoughnessReport<3> measured = dem::measure_base(generated, thresholds);
    std::printf("generated: %s: R_a = %.4f, %s\n", generated.method.c_str(), measured.ra,
                dem::to_string(measured.slip_class).c_str());

    // 4. A small 2D chute flow over a line of discs (Set 11, eps = 0.4), in memory.
    dem::BaseRequest line;
    line.type = dem::BaseType::line;
    line.eps = 0.4;
    line.phi = 1.0;
    dem::ChuteConfig config;
    config.height_dp = 6.0;
    config.settle_max_time = 0.2;
    config.max_time = 0.3;
    dem::ChuteExperiment<2> experiment(config, dem::generate_base<2>(line).base);
    while (!experiment.done()) experiment.advance();
    const dem::ChuteResult& r = experiment.result();
    std::printf("chute: %zu flow particles, %s after %.2f s, v_xb/v_xs = %.3f (last state)\n", r.n_flow,
                dem::to_string(r.state).c_str(), experiment.simulation().time() - r.tilt_time, r.measures.ratio);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "base_roughness_example: %s\n", e.what());
    return 1;
  }
}
