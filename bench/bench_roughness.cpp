/** @file
 * @brief Timing of the roughness indicator on random monolayers.
 *
 * 3D: N spheres of d = 0.005 m, centres uniform at random in a square box
 * L x L sized for a packing density eta = N pi d^2 / (6 L^2) = 0.3, all at
 * y = d/2 (one layer; overlaps are irrelevant here). Timed:
 *  - `BM_Roughness3D`: dem::compute_roughness<3>, triangulation included;
 *  - `BM_FindVoids3D`: dem::find_voids<3> alone (image method), so that the
 *    triangulation's share of the above is visible;
 *  - `BM_FindVoids3DPeriodic`: the same with CGAL's periodic triangulation
 *    (10^4 and 10^5 only).
 * 2D: `BM_Roughness2D`, 10^6 discs on a line, eta = N pi d / (4 L) = 0.3.
 * Files: `BM_ReadDump3D` reads the 3D monolayer from a LAMMPS text dump
 * (`ITEM: ATOMS id type x y z radius`, z up, 17 digits; written once to
 * the temporary directory), `BM_DumpToRoughness3D` reads it and computes
 * R_a as `roughness --base` does (read, base checks, R_a), `BM_CheckBase3D`
 * times the base checks alone and `BM_FindOverlaps3D` their overlap scan.
 *
 * `BM_BaseFileRoughness3D`, only when `$DEM_BENCH_BASE` names a base file:
 * that base (read once, not timed) through the base checks and R_a with
 * every void kept, the C++ work of the Python module's roughness() on the
 * same particles; bench/bench_python.py runs both side by side.
 *
 * Bases are built once per size, outside the timed loops (fixed seed). Times
 * are wall-clock (UseRealTime), since the per-void loop of compute_roughness
 * runs under OpenMP; set OMP_NUM_THREADS to compare thread counts.
 */
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"
#include "core/bases/base_checks.hpp"
#include "core/io/base_file.hpp"
#include "core/roughness/roughness.hpp"
#include "core/roughness/convention.hpp"
#include "core/roughness/slip_class.hpp"
#include "core/roughness/void_model.hpp"

namespace {

constexpr double d = 0.005;   // particle diameter, m
constexpr double eta = 0.3;   // packing density of the layer
constexpr std::uint64_t seed = 20240611ull;

const dem::SlipThresholds& thresholds() {
  static const dem::SlipThresholds t = dem::load_slip_thresholds();
  return t;
}

/// The options in words, for the benchmark label.
std::string describe(const dem::RoughnessOptions& o) {
  return dem::to_string(o.convention) + " " +
         dem::to_string(o.critical.kind) + " " + dem::to_string(o.substrate);
}

/// A random 3D monolayer of n spheres (cached: built once per size).
const dem::Base<3>& base3(std::size_t n) {
  static std::map<std::size_t, dem::Base<3>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  dem::Base<3> b;
  const double side = std::sqrt(static_cast<double>(n) * std::numbers::pi * d * d / (6.0 * eta));
  b.box.length = dem::DimTraits<3>::Lateral(side, side);
  std::mt19937_64 rng(seed + n);
  std::uniform_real_distribution<double> u(0.0, side);
  b.particles.resize(n);
  for (auto& p : b.particles) {
    const double x = u(rng);
    const double z = u(rng);
    p.centre = dem::DimTraits<3>::Vec(x, d / 2.0, z);
    p.diameter = d;
  }
  b.origin = "random 3D monolayer, N = " + std::to_string(n);
  return cache.emplace(n, std::move(b)).first->second;
}

/// Lateral (x, z) centres of base3(n), as compute_roughness hands them to find_voids.
const std::vector<dem::DimTraits<3>::Lateral>& centres3(std::size_t n) {
  static std::map<std::size_t, std::vector<dem::DimTraits<3>::Lateral>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const dem::Base<3>& b = base3(n);
  std::vector<dem::DimTraits<3>::Lateral> c;
  c.reserve(n);
  for (const auto& p : b.particles) c.emplace_back(p.centre[0], p.centre[2]);
  return cache.emplace(n, std::move(c)).first->second;
}

/// A random 2D monolayer of n discs on a line (cached).
const dem::Base<2>& base2(std::size_t n) {
  static std::map<std::size_t, dem::Base<2>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  dem::Base<2> b;
  const double length = static_cast<double>(n) * std::numbers::pi * d / (4.0 * eta);
  b.box.length[0] = length;
  std::mt19937_64 rng(seed + n + 1);
  std::uniform_real_distribution<double> u(0.0, length);
  b.particles.resize(n);
  for (auto& p : b.particles) {
    p.centre = dem::DimTraits<2>::Vec(u(rng), d / 2.0);
    p.diameter = d;
  }
  b.origin = "random 2D monolayer, N = " + std::to_string(n);
  return cache.emplace(n, std::move(b)).first->second;
}

void BM_Roughness3D(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const dem::Base<3>& base = base3(n);
  const dem::RoughnessOptions options;  // images triangulation, Phi = 1
  state.SetLabel(describe(options));
  for (auto _ : state) {
    auto report = dem::compute_roughness<3>(base, d, options, thresholds());
    benchmark::DoNotOptimize(report.ra);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(n));
}

template <dem::Triangulation method>
void BM_FindVoids3D(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& centres = centres3(n);
  const dem::PeriodicBox<3> box = base3(n).box;
  std::size_t n_voids = 0;
  for (auto _ : state) {
    auto voids = dem::find_voids<3>(centres, box, method);
    n_voids = voids.n_voids();
    benchmark::DoNotOptimize(voids.size.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(n));
  state.counters["voids_per_particle"] = static_cast<double>(n_voids) / static_cast<double>(n);
}

void BM_Roughness2D(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const dem::Base<2>& base = base2(n);
  const dem::RoughnessOptions options;
  state.SetLabel(describe(options));
  for (auto _ : state) {
    auto report = dem::compute_roughness<2>(base, d, options, thresholds());
    benchmark::DoNotOptimize(report.ra);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(n));
}

/// base3(n) written as a LAMMPS dump, z up (once per size; removed at exit).
const std::string& dump3(std::size_t n) {
  static std::map<std::size_t, std::string> cache;
  struct Remove {
    std::map<std::size_t, std::string>& files;
    ~Remove() {
      for (const auto& [k, f] : files) std::remove(f.c_str());
    }
  };
  static Remove remove{cache};
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const dem::Base<3>& b = base3(n);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("bench_roughness_" + std::to_string(n) + ".dump")).string();
  std::ofstream out(path);
  out.precision(17);
  out << "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" << n << "\nITEM: BOX BOUNDS pp pp ff\n0 "
      << b.box.length[0] << "\n0 " << b.box.length[1] << "\n0 " << 4 * d << "\nITEM: ATOMS id type x y z radius\n";
  std::size_t id = 0;
  for (const auto& p : b.particles)
    out << ++id << " 1 " << p.centre[0] << ' ' << p.centre[2] << ' ' << p.centre[1] << ' ' << p.diameter / 2 << '\n';
  return cache.emplace(n, path).first->second;
}

void BM_ReadDump3D(benchmark::State& state) {
  const std::string& path = dump3(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto file = dem::read_base_file<3>(path);
    benchmark::DoNotOptimize(file.base.particles.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

void BM_DumpToRoughness3D(benchmark::State& state) {
  // Each stage timed within the same iterations: `ratio`, (read + checks +
  // R_a) / (read + R_a), is what the checks add (the target is 1.2).
  using clock = std::chrono::steady_clock;
  const std::string& path = dump3(static_cast<std::size_t>(state.range(0)));
  double read_s = 0.0, checks_s = 0.0, roughness_s = 0.0;
  for (auto _ : state) {
    const auto t0 = clock::now();
    auto file = dem::read_base_file<3>(path);
    const auto t1 = clock::now();
    std::vector<std::string> warnings;
    const double dd = dem::check_base(file.base, false, warnings);
    const auto t2 = clock::now();
    auto report = dem::compute_roughness<3>(file.base, dd, dem::roughness_options_for(file.base, 1.0), thresholds());
    benchmark::DoNotOptimize(report.ra);
    const auto t3 = clock::now();
    read_s += std::chrono::duration<double>(t1 - t0).count();
    checks_s += std::chrono::duration<double>(t2 - t1).count();
    roughness_s += std::chrono::duration<double>(t3 - t2).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["read_ms"] = 1e3 * read_s / n;
  state.counters["checks_ms"] = 1e3 * checks_s / n;
  state.counters["roughness_ms"] = 1e3 * roughness_s / n;
  state.counters["ratio"] = (read_s + checks_s + roughness_s) / (read_s + roughness_s);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

/// The base checks alone (check_base: outliers, proud particles, copies,
/// overlaps) of the dump's base, as roughness makes them between the read
/// and R_a.
void BM_CheckBase3D(benchmark::State& state) {
  const dem::BaseFile<3> file = dem::read_base_file<3>(dump3(static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) {
    state.PauseTiming();
    dem::Base<3> base = file.base;
    state.ResumeTiming();
    std::vector<std::string> warnings;
    benchmark::DoNotOptimize(dem::check_base(base, false, warnings));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

void BM_FindOverlaps3D(benchmark::State& state) {
  const dem::BaseFile<3> file = dem::read_base_file<3>(dump3(static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(dem::find_overlaps(file.base, d).n_pairs);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

void BM_BaseFileRoughness3D(benchmark::State& state, const std::string& path) {
  const dem::BaseFile<3> file = dem::read_base_file<3>(path);
  state.SetLabel(path);
  for (auto _ : state) {
    dem::Base<3> base = file.base;
    std::vector<std::string> warnings;
    const double dd = dem::check_base(base, false, warnings);
    dem::RoughnessOptions options = dem::roughness_options_for(base, 1.0);
    options.keep_voids = true;
    auto report = dem::compute_roughness<3>(base, dd, options, thresholds());
    benchmark::DoNotOptimize(report.ra);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(file.base.particles.size()));
}

// Common settings; 10^4 and 10^5 let the library choose the iteration count,
// 10^6 runs three iterations.
void common(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_Roughness3D)->Apply(common)->Arg(10'000)->Arg(100'000);
BENCHMARK(BM_Roughness3D)->Apply(common)->Arg(1'000'000)->Iterations(3);
BENCHMARK(BM_FindVoids3D<dem::Triangulation::images>)
    ->Name("BM_FindVoids3D")->Apply(common)->Arg(10'000)->Arg(100'000);
BENCHMARK(BM_FindVoids3D<dem::Triangulation::images>)
    ->Name("BM_FindVoids3D")->Apply(common)->Arg(1'000'000)->Iterations(3);
BENCHMARK(BM_FindVoids3D<dem::Triangulation::periodic>)
    ->Name("BM_FindVoids3DPeriodic")->Apply(common)->Arg(10'000)->Arg(100'000);
BENCHMARK(BM_FindVoids3D<dem::Triangulation::periodic>)
    ->Name("BM_FindVoids3DPeriodic")->Apply(common)->Arg(1'000'000)->Iterations(3);
BENCHMARK(BM_Roughness2D)->Apply(common)->Arg(1'000'000)->Iterations(3);
BENCHMARK(BM_ReadDump3D)->Apply(common)->Arg(1'000'000)->Iterations(3);
BENCHMARK(BM_DumpToRoughness3D)->Apply(common)->Arg(1'000'000)->Iterations(3);
BENCHMARK(BM_CheckBase3D)->Apply(common)->Arg(1'000'000)->Iterations(3);
BENCHMARK(BM_FindOverlaps3D)->Apply(common)->Arg(1'000'000)->Iterations(3);


int main(int argc, char** argv) {
  if (const char* path = std::getenv("DEM_BENCH_BASE"); path != nullptr && *path != '\0')
    benchmark::RegisterBenchmark("BM_BaseFileRoughness3D", BM_BaseFileRoughness3D, std::string(path))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
