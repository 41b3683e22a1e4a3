/** @file
 * @brief bench_engine: throughput of the DEM engine on the paper's chute
 *  cases, in particle-steps per second.
 *
 *   bench_engine --case chute3d|chute2d|chute3d-large [--threads N[,M...]]
 *                [--steps N] [--settle-steps N] [--develop-steps N]
 *                [--repeat N] [--tiles K[xM]] [--write-data FILE] [--state FILE]
 *                [--law hertz|linear] [--skin D]
 *
 * chute3d: box ~30 d x 10 d, 13,700 spheres (flow height ~40 d at packing
 * 0.6) on a fixed dense monolayer, theta = 30 deg. chute2d: 1,000 discs,
 * box 30 d, theta = 25 deg. chute3d-large: the developed chute3d sample
 * tiled 9 x 9 in x and z (~1.1 million particles; --tiles K: K x K,
 * --tiles KxM: K in x, M in z), a few hundred steps. The sample settles
 * under normal gravity (--settle-steps, 30,000), is tilted and develops
 * (--develop-steps, 50,000: 0.5 s) before the timed steps. Prints one line
 * per case and thread count, with the flow's mean stream-wise velocity at
 * the start of the timing (flow_mean_vx). --write-data writes the
 * developed state for the LAMMPS and LIGGGHTS decks of bench/peers/.
 * --state FILE reads the developed state from the checkpoint FILE when it
 * exists, and otherwise writes it there after developing it (quick
 * comparisons of builds on the same state). --skin D: the neighbour skin,
 * D diameters (default 0.1).
 *
 * --repeat N runs the list of thread counts N times, interleaved (1, 2, 1,
 * 2, ...), so that every ratio compares runs minutes apart at most on a
 * shared machine; it then prints, per thread count, the median speed and
 * the median of the speed-ups over the first thread count of the same
 * round. chute3d-large also times the small sample it is tiled from, with
 * the same thread count, just before and just after each run, and prints
 * the ratio of the large box's speed per particle to the geometric mean of
 * the two (`per_particle_vs_chute3d`).
 */
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "chute_case.hpp"
#include "core/common/errors.hpp"
#include "core/engine/law_pass.hpp"
#include "core/engine/threads.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/lammps_case.hpp"

namespace {

using namespace dem;

struct Options {
  std::string name = "chute3d";
  std::vector<int> threads{1};
  long steps = 20000, settle = 30000, develop = 50000;
  int repeat = 1;
  int tiles = 9, tiles_z = 9;  ///< chute3d-large: the sample tiled tiles (x) x tiles_z (z)
  std::string write_data;  ///< write the developed state for LAMMPS / LIGGGHTS
  std::string state;       ///< checkpoint of the developed state (read or written)
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "bench_engine: %s\nusage: bench_engine --case chute3d|chute2d|chute3d-large "
               "[--threads 1,2] [--steps N] [--settle-steps N] [--develop-steps N] "
               "[--repeat N] [--tiles K[xM]] [--write-data FILE] [--state FILE] [--law hertz|linear] "
               "[--skin D]\n",
               why);
  std::exit(2);
}

/// The whole of `v` as an integer, else the usage naming `option`.
long integer(const std::string& option, const std::string& v) {
  std::size_t used = 0;
  long x = 0;
  try {
    x = std::stol(v, &used);
  } catch (const std::logic_error&) {
    used = 0;
  }
  if (v.empty() || used != v.size()) usage((option + " takes a whole number, not '" + v + "'").c_str());
  return x;
}

Options parse(int argc, char** argv) {
  Options o;
  bool steps_given = false, tiles_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(("missing value after " + a).c_str());
    const std::string v = argv[++i];
    if (a == "--case") o.name = v;
    else if (a == "--threads") {
      o.threads.clear();
      std::stringstream ss(v);
      std::string t;
      while (std::getline(ss, t, ',')) o.threads.push_back(static_cast<int>(integer(a, t)));
    } else if (a == "--steps") o.steps = integer(a, v), steps_given = true;
    else if (a == "--settle-steps") o.settle = integer(a, v);
    else if (a == "--develop-steps") o.develop = integer(a, v);
    else if (a == "--repeat") o.repeat = static_cast<int>(integer(a, v));
    else if (a == "--tiles") {
      const std::size_t x = v.find('x');
      o.tiles = static_cast<int>(integer(a, v.substr(0, x)));
      o.tiles_z = x == std::string::npos ? o.tiles : static_cast<int>(integer(a, v.substr(x + 1)));
      tiles_given = true;
    }
    else if (a == "--write-data") o.write_data = v;
    else if (a == "--state") o.state = v;
    else if (a == "--skin") {
      try {
        bench::case_skin_d() = std::stod(v);
      } catch (const std::logic_error&) {
        usage("--skin takes a number of diameters");
      }
      if (!(bench::case_skin_d() > 0.0)) usage("--skin must be positive");
    } else if (a == "--law") {
      std::istringstream in(v);
      if (!(in >> bench::case_law())) usage(("--law is " + contact_law_names()).c_str());
    }
    else usage(("unknown option " + a).c_str());
  }
  if (o.name == "chute3d-large" && !steps_given) o.steps = 300;
  if (o.repeat < 1) usage("--repeat must be at least 1");
  if (o.steps < 1) usage("--steps must be at least 1");
  if (o.settle < 0 || o.develop < 0) usage("--settle-steps and --develop-steps must not be negative");
  if (o.tiles < 1 || o.tiles_z < 1) usage("--tiles must be at least 1");
  if (tiles_given && o.name != "chute3d-large") usage("--tiles is an option of chute3d-large");
  if (o.threads.empty() || *std::min_element(o.threads.begin(), o.threads.end()) < 1)
    usage("--threads must list thread counts of at least 1");
  if (o.name != "chute3d" && o.name != "chute2d" && o.name != "chute3d-large") usage("unknown case");
  return o;
}

long peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss * 1024L;
}

/// CPU time of the process, all threads (on a shared machine, one thread's
/// CPU time is a steadier measure of its work than the wall time).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// One timed run: `steps` steps of `sim` (a fresh copy of the state) on
/// `threads` threads.
struct Timing {
  double seconds = 0.0, cpu = 0.0, rate = 0.0;  ///< rate: particle-steps per second
  std::size_t n = 0, contacts = 0, entries = 0;
  long builds = 0;
  double skin = 0.0;  ///< neighbour skin, m
  double vx = 0.0;  ///< mean stream-wise velocity of the flowing particles at the start, m/s
  std::string placement;  ///< set_threads
};

template <int Dim>
Timing time_run(Simulation<Dim> sim, int threads, long steps) {
  Timing t;
  t.placement = set_threads(threads);
  const auto& p = sim.particles();
  t.n = p.size();
  std::size_t n_flow = 0;
  for (std::size_t i = 0; i < t.n; ++i)
    if (!p.fixed[i]) t.vx += p.v[i][0], ++n_flow;
  t.vx /= static_cast<double>(std::max<std::size_t>(n_flow, 1));
  sim.step();  // build the list and buffers outside the timing
  const double cpu_start = cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  sim.run(steps);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.cpu = cpu_seconds() - cpu_start;
  t.rate = static_cast<double>(t.n) * static_cast<double>(steps) / t.seconds;
  t.contacts = sim.contact_stats().n_contacts;
  t.builds = sim.neighbor_list().n_builds();
  t.skin = sim.neighbor_list().skin();
  t.entries = sim.neighbor_list().n_entries();
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// Times the state `make()` returns (every run starts from the same state)
/// for every thread count, `o.repeat` rounds; with a `reference`
/// (chute3d-large), the reference is timed before and after each run.
template <int Dim, class Make>
void time_steps(const Make& make, const std::string& name, const Options& o,
                const Simulation<Dim>* reference = nullptr) {
  std::map<int, std::vector<double>> rates, speedups, relative;
  const long reference_steps = 2000;
  for (int round = 0; round < o.repeat; ++round) {
    double first = 0.0;
    for (std::size_t k = 0; k < o.threads.size(); ++k) {
      const int threads = o.threads[k];
      // The reference is timed just before and just after the run, and the
      // geometric mean of the two is taken: the host's speed drifts within
      // a minute, and a long run is compared with what it gave around it.
      const double ref_before = reference ? time_run(*reference, threads, reference_steps).rate : 0.0;
      const Timing t = time_run<Dim>(make(), threads, o.steps);
      const double ref_after = reference ? time_run(*reference, threads, reference_steps).rate : 0.0;
      const double ref = std::sqrt(ref_before * ref_after);
      const std::size_t n = t.n;
      if (k == 0) first = t.rate;
      rates[threads].push_back(t.rate);
      speedups[threads].push_back(t.rate / first);
      std::printf("case=%s threads=%d particles=%zu steps=%ld seconds=%.3f particle_steps_per_s=%.4g"
                  " cpu_seconds=%.3f law=%s simd=%s placement=%s",
                  name.c_str(), threads, n, o.steps, t.seconds, t.rate, t.cpu,
                  contact_law_name(bench::case_law()), simd_isa_name(simd_isa()),
                  t.placement.c_str());
      if (reference) {
        relative[threads].push_back(t.rate / ref);
        std::printf(" peak_rss_bytes_per_particle=%.0f chute3d_particle_steps_per_s=%.4g"
                    " chute3d_before=%.4g chute3d_after=%.4g per_particle_vs_chute3d=%.3f",
                    static_cast<double>(peak_rss_bytes()) / static_cast<double>(n), ref, ref_before,
                    ref_after, t.rate / ref);
      }
      if (o.repeat > 1) std::printf(" round=%d", round + 1);
      std::printf(" contacts=%zu list_entries=%zu list_builds=%ld skin_d=%.3g flow_mean_vx=%.3f\n", t.contacts,
                  t.entries, t.builds, t.skin / bench::d, t.vx);
      std::fflush(stdout);
    }
  }
  if (o.repeat == 1) return;
  for (std::size_t k = 0; k < o.threads.size(); ++k) {
    const int threads = o.threads[k];
    if (std::find(o.threads.begin(), o.threads.begin() + k, threads) != o.threads.begin() + k) continue;
    std::printf("summary case=%s threads=%d rounds=%d median_particle_steps_per_s=%.4g"
                " median_speedup_vs_threads_%d=%.3f",
                name.c_str(), threads, o.repeat, median(rates[threads]), o.threads[0],
                median(speedups[threads]));
    if (reference) std::printf(" median_per_particle_vs_chute3d=%.3f", median(relative[threads]));
    std::printf("\n");
  }
}

template <int Dim>
Simulation<Dim> developed(std::size_t n_flow, double theta_deg, const Options& o) {
  set_threads(o.threads.back());
  if (!o.state.empty() && std::filesystem::exists(o.state)) {
    Simulation<Dim> sim = bench::empty_chute<Dim>(30, 10);
    std::uint32_t version = 0;
    const std::string bytes = read_checkpoint(o.state, Dim, &version);
    ByteReader in(bytes, o.state);
    load_simulation(in, sim, version);
    // The box is not in the checkpoint: a state of another box (an older
    // version of the case) would run, wrongly, in this one. (Positions are
    // wrapped at list builds only: between them a particle may be up to
    // half the skin outside.)
    const auto& box = sim.box();
    for (const auto& x : sim.particles().x)
      for (int a = 0; a < Dim; ++a)
        if (box.periodic[a] && !(x[a] >= -bench::d && x[a] <= box.length[a] + bench::d))
          throw InputError(o.state + ": a particle lies outside this case's box (" +
                           std::to_string(box.length[a]) + " m along axis " + std::to_string(a) +
                           "): the state is of another box; remove the file to develop it again");
    sim.set_gravity(9.81, theta_deg * std::numbers::pi / 180.0);
    sim.sort_particles();  // whatever the order the state was saved in
    return sim;
  }
  Simulation<Dim> sim = bench::chute<Dim>(30, 10, n_flow);
  sim.run(o.settle);
  sim.set_gravity(9.81, theta_deg * std::numbers::pi / 180.0);
  sim.run(o.develop);
  if (!o.state.empty()) {
    ByteWriter out;
    save_simulation(out, sim);
    write_checkpoint(o.state, Dim, out.bytes());
  }
  if (!o.write_data.empty()) {  // FILE and its deck FILE.in for LAMMPS, FILE.liggghts for LIGGGHTS
    write_lammps_state(sim, o.write_data, Material{}.density, false, 0.01, 0.05);
    write_lammps_state(sim, o.write_data + ".liggghts", Material{}.density, true, 0.01, 0.05);
    LammpsDeck deck;
    deck.dim = Dim;
    deck.data_file = std::filesystem::path(o.write_data).filename().string();
    deck.theta_deg = theta_deg;
    deck.steps = -1;  // -var steps N
    deck.thermo_every = 5000;
    deck.skin = bench::case_skin_d() * bench::d;  // 0: a tenth of d, as ours
    write_lammps_deck(deck, o.write_data + ".in");
  }
  return sim;
}

/// The developed sample tiled `kx` times in x and `kz` times in z.
Simulation<3> tiled(const Simulation<3>& small, int kx, int kz) {
  using Vec = Eigen::Vector3d;
  Vec length = small.box().length;
  length[0] *= kx;
  length[2] *= kz;
  Simulation<3> big(SimulationBox<3>::chute(length), bench::paper_table(), bench::config());
  const auto& p = small.particles();
  for (int a = 0; a < kx; ++a)
    for (int b = 0; b < kz; ++b)
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec shift(a * small.box().length[0], 0.0, b * small.box().length[2]);
        const std::size_t j =
            big.add_particle(p.x[i] + shift, p.v[i], 2.0 * p.radius[i], p.species[i], p.fixed[i]);
        big.particles().w[j] = p.w[i];
      }
  big.set_gravity(9.81, 30.0 * std::numbers::pi / 180.0);
  big.sort_particles();  // one box, not 81 tiles one after the other
  return big;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    if (o.name == "chute2d") {
      const Simulation<2> sim = developed<2>(1000, 25.0, o);
      time_steps<2>([&] { return sim; }, o.name, o);
    } else if (o.name == "chute3d") {
      const Simulation<3> sim = developed<3>(13700, 30.0, o);
      time_steps<3>([&] { return sim; }, o.name, o);
    } else {
      // The large box is tiled afresh for every run rather than copied, so
      // that the peak resident memory holds one large simulation, not two.
      const Simulation<3> sim = developed<3>(13700, 30.0, o);
      time_steps<3>([&] { return tiled(sim, o.tiles, o.tiles_z); }, o.name, o, &sim);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_engine: %s\n", e.what());
    return 1;
  }
  return 0;
}
