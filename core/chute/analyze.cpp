#include "core/chute/analyze.hpp"

#include <filesystem>
#include <iostream>
#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "core/bases/base_checks.hpp"
#include "core/common/errors.hpp"
#include "core/common/warnings.hpp"
#include "core/io/base_csv.hpp"
#include "core/io/output_folder.hpp"
#include "core/io/output_lock.hpp"
#include "core/io/particle_files/lammps_contacts.hpp"

namespace dem {

template <int Dim>
typename ChuteExperiment<Dim>::Snapshot flow_snapshot(const ParticleTable& t, double time, const FileFrame& frame,
                                                     const std::set<int>& flow_types, std::vector<std::size_t>* rows) {
  typename ChuteExperiment<Dim>::Snapshot s;
  s.time = time;
  if (t.velocity.empty())
    throw InputError(t.path + ": no velocities (a dump needs the columns vx vy vz; a VTK file a 'velocity' array)");
  if (!flow_types.empty() && t.type.empty()) throw InputError("--flow-types: " + t.path + " has no type column");
  if (flow_types.empty() && t.fixed.empty() && !t.type.empty()) {
    const std::set<int> present(t.type.begin(), t.type.end());
    if (present.size() > 1)
      throw InputError(t.path + ": particles of several types and no 'fixed' column: say which are the flow with "
                                "--flow-types (the base comes from --base)");
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!t.fixed.empty() && t.fixed[i]) continue;
    if (!flow_types.empty() && !flow_types.count(t.type[i])) continue;
    if (rows) rows->push_back(i);
    s.x.push_back(frame.position<Dim>(t.position[i]));
    s.v.push_back(frame.vector<Dim>(t.velocity[i]));
    s.d.push_back(t.diameter[i] * frame.scale);
    if (!t.omega.empty()) {
      const auto& w = t.omega[i];
      if constexpr (Dim == 2) s.w.push_back(w[3 - frame.vertical - frame.streamwise]);
      else s.w.push_back(typename DimTraits<3>::Omega(w[frame.streamwise], w[frame.vertical], w[frame.spanwise]));
    }
  }
  return s;
}

template <int Dim>
std::vector<ContactSample<Dim>> snapshot_contacts(const ParticleTable& t, const std::vector<std::size_t>& rows,
                                                  const FileFrame& frame, const std::string& pairs,
                                                  const std::string& walls) {
  if (frame.scale != 1.0)
    throw InputError(pairs + ": contact forces are read in SI units only (the snapshots' frame scales lengths by " +
                     std::to_string(frame.scale) + ")");
  if (t.id.empty()) throw InputError(t.path + ": no id column: the contacts cannot be matched to the particles");
  std::unordered_map<long long, std::size_t> flow;  // atom id -> flow index
  for (std::size_t f = 0; f < rows.size(); ++f) flow[t.id[rows[f]]] = f;
  const LammpsContactFrame frame_pairs = read_lammps_pair_contacts(pairs);
  auto same_step = [&](long long step, const std::string& path) {
    if (t.timestep && step != *t.timestep)
      throw InputError(path + ": timestep " + std::to_string(step) + ", the snapshot's " + std::to_string(*t.timestep));
  };
  same_step(frame_pairs.timestep, pairs);
  std::vector<ContactSample<Dim>> out;
  out.reserve(frame_pairs.pairs.size());
  for (const LammpsPairContact& p : frame_pairs.pairs) {
    const auto i = flow.find(p.id_i), j = flow.find(p.id_j);
    if (i == flow.end() && j == flow.end()) continue;  // within the base
    ContactSample<Dim> c;
    const bool i_flows = i != flow.end();
    c.i = i_flows ? i->second : j->second;
    c.j = i_flows ? (j != flow.end() ? static_cast<int>(j->second) : -1) : -1;
    const double sign = i_flows ? 1.0 : -1.0;  // the force on the flow particle, the branch to it
    c.force = frame.vector<Dim>(p.force) * sign;
    c.branch = frame.vector<Dim>(p.branch) * sign;
    out.push_back(c);
  }
  if (walls.empty()) return out;
  long long step = 0;
  const std::vector<LammpsWallContact> wall = read_lammps_wall_contacts(walls, &step);
  same_step(step, walls);
  for (const LammpsWallContact& w : wall) {
    const auto i = flow.find(w.id);
    if (i == flow.end()) throw InputError(walls + ": atom " + std::to_string(w.id) + " is not a flow particle of " + t.path);
    const auto& x = t.position[rows[i->second]];
    ContactSample<Dim> c;
    c.i = i->second;
    c.j = -1;
    c.force = frame.vector<Dim>(w.force);
    c.branch = frame.vector<Dim>({x[0] - w.point[0], x[1] - w.point[1], x[2] - w.point[2]});
    out.push_back(c);
  }
  return out;
}

/** The base given and the flow of the first snapshot must be of one run:
 *  the same dimension (a 3D run's snapshots span z), the same periodic box
 *  (where the snapshot file states its box), and the flow on the base: its
 *  lowest particle not more than 2 d_p above the base top, half of it not
 *  below it. A base of another run, or shifted, would give another R_a or
 *  a ratio of 0 (no flow where v_xb is read). @throws InputError. */
template <int Dim>
void check_base_against_flow(const Base<Dim>& base, const typename ChuteExperiment<Dim>::Snapshot& flow,
                             const std::array<AxisBounds, 3>& box, const FileFrame& frame, double dp,
                             const std::string& path, std::vector<std::string>& warnings) {
  std::ostringstream m;
  m << std::setprecision(4);
  if constexpr (Dim == 3) {
    double z_lo = flow.x.front()[2], z_hi = z_lo;
    for (const auto& x : flow.x) z_lo = std::min(z_lo, x[2]), z_hi = std::max(z_hi, x[2]);
    if (flow.x.size() > 1 && z_hi - z_lo < 1e-3 * dp) {
      m << path << ": every flow particle lies at one span-wise coordinate: 2D snapshots; analyse them with dem2d";
      throw InputError(m.str());
    }
  }
  const int lateral_file_axes[2] = {frame.streamwise, frame.spanwise};
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
    const AxisBounds& b = box[lateral_file_axes[k]];
    const double L = base.box.length[k];
    if (!b.known || !(L > 0.0)) continue;
    const double snap = (b.hi - b.lo) * frame.scale;
    if (std::abs(snap - L) > 1e-6 * L) {
      m << path << ": the snapshots' box along " << "xz"[k] << " is " << snap << " m, the base's " << L
        << " m: the base is not this run's (give its own, or the base file written with the run)";
      throw InputError(m.str());
    }
  }
  if (base.particles.empty() && !base.wall) return;
  const double top = base.top_height();
  std::vector<double> y;
  y.reserve(flow.x.size());
  for (const auto& x : flow.x) y.push_back(x[1]);
  std::sort(y.begin(), y.end());
  const double lowest = y.front(), median = y[y.size() / 2];
  if (median < top) {
    m << path << ": half of the flow lies below the base top (y = " << top << " m; the flow's median centre at "
      << median << " m): the base is not under this flow (another run's, or shifted)";
    throw InputError(m.str());
  }
  if (lowest > top + 2.0 * dp) {
    m << path << ": the lowest flow particle lies " << (lowest - top) / dp << " d_p above the base top (y = " << top
      << " m): the base is not under this flow (another run's, or shifted), and v_xb at d_p/2 above it would read "
         "no flow";
    throw InputError(m.str());
  }
  if (lowest > top + dp) {
    m << "the lowest flow particle of the first snapshot lies " << (lowest - top) / dp
      << " d_p above the base top: is the base this run's?";
    warnings.push_back(m.str());
  }
}

namespace {

/** The snapshots at and after the tilt (at least two), d_p from the first
 *  one's flow particles, its checks against the base; the run's length.
 *  @return the number of flow particles. */
template <int Dim>
std::size_t prepare_replay(AnalyzeJob<Dim>& job, double tilt_time) {
  ChuteConfig& c = job.config;
  std::vector<SnapshotRef>& refs = job.snapshots;
  std::erase_if(refs, [&](const SnapshotRef& r) { return r.time < tilt_time * (1.0 - 1e-12) - 1e-15; });
  if (refs.size() < 2)
    throw InputError("--dump '" + job.dumps + "': " + std::to_string(refs.size()) +
                     " snapshot(s) at or after the tilt (t = " + std::to_string(tilt_time) +
                     " s): a steady state needs a series");
  c.max_time = refs.back().time - tilt_time;
  std::optional<typename ChuteExperiment<Dim>::Snapshot> first;
  std::array<AxisBounds, 3> snapshot_box;
  for_each_snapshot({refs.front()}, [&](ParticleTable& t, double time) {
    first = flow_snapshot<Dim>(t, time, job.frame, job.flow_types);
    snapshot_box = t.box;
  });
  if (first->x.empty()) throw InputError(refs.front().path + ": no flow particle in the first snapshot");
  double sum = 0.0, lo = first->d.front(), hi = lo;
  for (double x : first->d) sum += x, lo = std::min(lo, x), hi = std::max(hi, x);
  c.dp = sum / static_cast<double>(first->d.size());
  check_base_against_flow<Dim>(job.base, *first, snapshot_box, job.frame, c.dp, refs.front().path, job.warnings);
  if (hi - lo > 1e-6 * c.dp) {
    std::ostringstream msg;
    msg << "the flow particles are polydisperse (" << lo << " to " << hi << " m): d_p is their mean, " << c.dp << " m";
    job.warnings.push_back(msg.str());
  }
  c.validate();
  return first->x.size();
}

/// `--window T0,T1` within the snapshots (to one snapshot's spacing), or refused.
template <int Dim>
void set_window(ChuteExperiment<Dim>& e, const AnalyzeJob<Dim>& job) {
  if (!job.window) return;
  const std::vector<SnapshotRef>& refs = job.snapshots;
  const double first = refs.front().time, last = refs.back().time;
  const double slack = (last - first) / static_cast<double>(refs.size() - 1);
  if (job.window->first < first - slack || job.window->second > last + slack) {
    std::ostringstream m;
    m << "--window " << job.window->first << "," << job.window->second << " reaches outside the snapshots after the tilt ("
      << first << " to " << last << " s): give a window within them";
    throw InputError(m.str());
  }
  e.set_replay_window(job.window->first, job.window->second);
}

/** The output folder made; an earlier analysis's files are replaced one by
 *  one as this one writes them (its plots removed before the new ones,
 *  which may not come), warned; the folder's other files, the snapshots
 *  read among them, are never touched. */
template <int Dim>
void prepare_output(ChuteExperiment<Dim>& e, const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw IoError(out_dir + ": cannot create the output directory: " + ec.message());
  bool earlier = false;
  for (const std::string& f : analyze_output_files)
    earlier = earlier || std::filesystem::exists(std::filesystem::path(out_dir) / f, ec);
  if (earlier) e.add_warning(out_dir + " held the outputs of an earlier analysis: replaced");
}

/// The (timestep, time) of the snapshots fed, where they have a timestep.
using TimeStamps = std::vector<std::pair<long long, double>>;

/** Every snapshot, with its contact forces where the job names them, to
 *  the replayed experiment until it is decided. @return the snapshots fed
 *  and those with contacts. */
template <int Dim>
std::pair<std::size_t, std::size_t> feed_snapshots(ChuteExperiment<Dim>& e, const AnalyzeJob<Dim>& job,
                                                   TimeStamps& stamps) {
  using Files = std::map<long long, std::string>;
  const Files pair_files = job.contacts.empty() ? Files{} : files_by_timestep(job.contacts);
  const Files wall_files = job.wall_contacts.empty() ? Files{} : files_by_timestep(job.wall_contacts);
  std::size_t k = 0, with_contacts = 0;
  for_each_snapshot(job.snapshots, [&](ParticleTable& t, double time) {
    if (e.done()) return;
    std::vector<std::size_t> rows;
    typename ChuteExperiment<Dim>::Snapshot s = flow_snapshot<Dim>(t, time, job.frame, job.flow_types, &rows);
    const auto pairs = t.timestep ? pair_files.find(*t.timestep) : pair_files.end();
    if (pairs != pair_files.end()) {
      const auto walls = wall_files.find(*t.timestep);
      if (!job.wall_contacts.empty() && walls == wall_files.end())
        throw InputError(job.wall_contacts + ": no file of timestep " + std::to_string(*t.timestep) + " beside " +
                         pairs->second);
      s.contacts = snapshot_contacts<Dim>(t, rows, job.frame, pairs->second,
                                          walls == wall_files.end() ? std::string() : walls->second);
      ++with_contacts;
    }
    e.observe(s);
    if (t.timestep) stamps.emplace_back(*t.timestep, time);
    ++k;
    if (job.progress)
      std::cerr << "\r\033[Ksnapshot " << k << " of " << job.snapshots.size() << ", t = " << time << " s, "
                << to_string(e.phase()) << std::flush;
  });
  if (job.progress) std::cerr << "\n";
  return {k, with_contacts};
}

/** The basal traction of the run's own force on the base (job.basal_force)
 *  over the window of the experiment's rheology, set on it; a warning where
 *  the file has no interval in that window (the contacts' traction stays). */
template <int Dim>
void basal_traction_of_the_run(ChuteExperiment<Dim>& e, const AnalyzeJob<Dim>& job, const TimeStamps& stamps) {
  const std::string& path = job.basal_force;
  if (job.frame.scale != 1.0)
    throw InputError(path + ": forces are read in SI units only (the snapshots' frame scales lengths by " +
                     std::to_string(job.frame.scale) + ")");
  const ChuteResult r = e.result();
  const ChuteConfig& c = e.config();
  double t0 = 0.0, t1 = 0.0;
  if (r.rheology_window == "measurement window") t0 = r.measure_start, t1 = r.measure_end;
  else if (r.rheology_window == "final window")
    t0 = r.tilt_time + c.max_time - c.measure_window * c.time_unit(), t1 = e.simulation().time();
  else return;  // the last state: one instant, the contacts' own
  if (stamps.size() < 2 || stamps.back().first == stamps.front().first)
    throw InputError(path + ": the snapshots give no timesteps to place its rows in time (dumps with ITEM: TIMESTEP)");
  const auto [s0, time0] = stamps.front();
  const double dt = (stamps.back().second - time0) / static_cast<double>(stamps.back().first - s0);
  // Each row is the mean over the interval since the row before (the first
  // row's: as long as the next gap); the rows whose whole interval lies in
  // the window are averaged, each weighted by its steps.
  const std::vector<LammpsBasalForce> rows = read_lammps_basal_force(path);
  typename DimTraits<Dim>::Vec sum = DimTraits<Dim>::Vec::Zero();
  long long steps = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const long long interval = k > 0 ? rows[k].timestep - rows[k - 1].timestep
                                     : (rows.size() > 1 ? rows[1].timestep - rows[0].timestep : 0);
    const double end = time0 + static_cast<double>(rows[k].timestep - s0) * dt;
    const double start = end - static_cast<double>(interval) * dt;
    if (interval <= 0 || start < t0 - 0.5 * dt || end > t1 + 0.5 * dt) continue;
    sum += job.frame.template vector<Dim>(rows[k].force) * static_cast<double>(interval);  // this project's axes
    steps += interval;
  }
  if (steps == 0) {
    e.add_warning(path + ": no interval within the " + r.rheology_window + " (" + std::to_string(t0) + " to " +
                  std::to_string(t1) + " s): the basal traction is the snapshots' contacts'");
    return;
  }
  const double area = e.base().box.lateral_measure();
  BasalTraction b;
  b.normal = -sum[1] / (static_cast<double>(steps) * area);
  b.tangential = sum[0] / (static_cast<double>(steps) * area);
  b.ratio = b.normal > 0.0 ? b.tangential / b.normal : 0.0;
  b.measured = true;
  b.sampled = "every step";
  b.samples = static_cast<std::size_t>(steps);
  e.set_basal_traction(b);
}

}  // namespace

template <int Dim>
ChuteResult analyze_snapshots(AnalyzeJob<Dim> job) {
  const ChuteConfig& c = job.config;
  const std::string& out_dir = job.output.dir;
  Base<Dim>& base = job.base;
  const double d = base.particles.empty() ? 0.0 : check_base(base, true, job.warnings);
  if (job.snapshots.empty()) throw InputError("--dump '" + job.dumps + "': no snapshot");
  const double tilt_time = job.tilt_time ? *job.tilt_time : job.snapshots.front().time;
  const std::size_t n_flow = prepare_replay(job, tilt_time);
  const std::vector<SnapshotRef>& refs = job.snapshots;
  ChuteOutputOptions options = job.output;
  options.base = summarize_base(base, base.particles.empty() ? c.dp : d, base.particles.empty() ? 1.0 : c.dp / d,
                                job.warnings);
  std::optional<OutputLock> lock;
  if (job.lock_output) {
    claim_output_folder(out_dir, "analyze", job.program);
    lock.emplace(out_dir);
    print_warning(job.program, lock->warning());
  }
  ChuteExperiment<Dim> e = ChuteExperiment<Dim>::replay(c, base, tilt_time);
  set_window(e, job);
  for (const auto& w : job.warnings) e.add_warning(w);
  prepare_output(e, out_dir);
  write_run_base(base, options.base, out_dir);
  std::cout << "base: " << base.origin << ", " << base.n_particles() << " particles, Phi = " << options.base.phi
            << ", R_a = " << options.base.ra << ", predicted " << options.base.predicted_class << "\nsnapshots: "
            << refs.size() << " from t = " << refs.front().time << " to " << refs.back().time << " s, " << n_flow
            << " flow particles of d_p = " << c.dp << " m\n";
  TimeStamps stamps;
  const auto [frames, with_contacts] = feed_snapshots(e, job, stamps);
  e.finish_replay();
  if (!job.basal_force.empty()) basal_traction_of_the_run(e, job, stamps);
  options.replay = ReplaySource{job.dumps, frames, to_string(refs.front().format), refs.front().time, refs.back().time,
                                job.vertical};
  const ChuteResult r = write_chute_results(e, options, job.files);
  print_warnings(job.program, r.warnings);
  std::cout << "flow: " << to_string(r.state);
  if (r.state == FlowState::steady)
    std::cout << " after " << r.steady_time << " s; v_xb = " << r.measures.v_xb << " m/s, v_xs = " << r.measures.v_xs
              << " m/s, v_xb/v_xs = " << r.measures.ratio << " +- " << r.ratio_error << ", flow height "
              << r.measures.height / c.dp << " d_p";
  std::cout << "\n" << frames << " snapshots analysed, every " << e.sampled_every() << " s";
  if (!job.contacts.empty()) std::cout << ", " << with_contacts << " with their contact forces";
  std::cout << "\noutputs in " << out_dir << " (summary.json, profile.csv, timeseries.csv, plots *.svg)\n";
  return r;
}

template ChuteResult analyze_snapshots<2>(AnalyzeJob<2>);
template ChuteResult analyze_snapshots<3>(AnalyzeJob<3>);
template ChuteExperiment<2>::Snapshot flow_snapshot<2>(const ParticleTable&, double, const FileFrame&, const std::set<int>&,
                                                       std::vector<std::size_t>*);
template ChuteExperiment<3>::Snapshot flow_snapshot<3>(const ParticleTable&, double, const FileFrame&, const std::set<int>&,
                                                       std::vector<std::size_t>*);
template std::vector<ContactSample<2>> snapshot_contacts<2>(const ParticleTable&, const std::vector<std::size_t>&,
                                                            const FileFrame&, const std::string&, const std::string&);
template std::vector<ContactSample<3>> snapshot_contacts<3>(const ParticleTable&, const std::vector<std::size_t>&,
                                                            const FileFrame&, const std::string&, const std::string&);

}  // namespace dem
