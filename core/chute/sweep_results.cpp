#include "core/chute/sweep_results.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/chute/chute_config.hpp"
#include "core/io/atomic_file.hpp"
#include "core/chute/chute_output.hpp"
#include "core/io/gnuplot.hpp"

namespace dem {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double number(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : nan;
}

std::string text(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

std::string field(double x) {
  if (!std::isfinite(x)) return "";
  std::ostringstream s;
  s << std::setprecision(8) << x;
  return s.str();
}

std::string parameter(const SweepRow& r, const std::string& name) {
  for (const auto& [k, v] : r.parameters)
    if (k == name) return v;
  return "";
}

std::string csv_quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/** Distinct values of a parameter over the rows (empty: not varied). */
std::set<std::string> distinct(const std::vector<SweepRow>& rows, const std::string& name) {
  std::set<std::string> v;
  for (const auto& r : rows) v.insert(parameter(r, name));
  return v;
}

/** One plot: series of (x, y) points, written as gnuplot data blocks. */
struct Plot {
  std::string file, title, xlabel, ylabel;
  std::map<std::string, std::vector<std::pair<double, double>>> series;
  std::string extra;  ///< gnuplot commands before the plot (arrows, ranges)
  std::string style = "points pt 7 ps 0.8";
};

void write_plot(std::ostream& out, const Plot& p, int& block) {
  const int first = block;
  for (const auto& [label, points] : p.series) {
    out << "$S" << block++ << " << EOD\n";
    for (const auto& [x, y] : points) out << x << ' ' << y << '\n';
    out << "EOD\n";
  }
  out << "set output '" << p.file << ".tmp'\nset title '" << p.title << "'\nset xlabel '" << p.xlabel
      << "'\nset ylabel '" << p.ylabel << "'\n" << p.extra << "plot ";
  int k = first;
  bool comma = false;
  for (const auto& [label, points] : p.series) {
    // Cases that are not steady flows are drawn apart: open grey circles
    // (last state of an unsteady flow), black crosses (arrested).
    const std::string style = label.rfind("arrested", 0) == 0     ? "points pt 2 ps 1.2 lc rgb 'black'"
                              : label.rfind("not steady", 0) == 0 ? "points pt 6 ps 1 lc rgb 'gray40'"
                                                                  : p.style;
    out << (comma ? ", " : "") << "$S" << k++ << " using 1:2 with " << style << " title '" << label << "'";
    comma = true;
  }
  out << "\nset output\nunset arrow\nunset label\nunset object\nunset offsets\nset autoscale\n";
}

}  // namespace

SweepRow read_sweep_row(const std::string& case_dir, const SweepCase& c, int dim) {
  SweepRow r;
  r.name = c.name;
  r.parameters = c.parameters;
  const std::string path = (std::filesystem::path(case_dir) / "summary.json").string();
  std::ifstream in(path);
  if (!in) {
    r.error = "no summary.json";
    return r;
  }
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    r.error = std::string("unreadable summary.json: ") + e.what();
    return r;
  }
  // A summary of this program's, whole, of this dimension, with numbers where numbers belong.
  if (!j.is_object() || !j.contains("flow_state") || !j["flow_state"].is_string() || !j.contains("inputs")) {
    r.error = "summary.json is not a chute summary (no flow_state or inputs)";
    return r;
  }
  if (dim != 0 && (!j.contains("dim") || !j["dim"].is_number_integer() || j["dim"].get<int>() != dim)) {
    r.error = "summary.json is of a " + (j.contains("dim") ? j["dim"].dump() : std::string("?")) + "D run, the sweep " +
              std::to_string(dim) + "D";
    return r;
  }
  for (const char* key : {"phi", "Ra", "Rp", "v_xb", "v_xs", "ratio", "v_xb_layer", "ratio_layer", "flow_height_dp",
                          "flow_rate", "steady_time", "run_time"})
    if (j.contains(key) && !j[key].is_number() && !j[key].is_null()) {
      r.error = std::string("summary.json: '") + key + "' is " + j[key].dump() + ", not a number";
      return r;
    }
  r.finished = true;
  const nlohmann::json inputs = j.value("inputs", nlohmann::json::object());
  r.flow_state = text(j, "flow_state");
  r.phi = number(j, "phi");
  // The configuration's columns, by the keys of its table.
  r.theta = number(inputs, chute_config_field("theta").json_key);
  r.mu_base = number(inputs, chute_config_field("mu-base").json_key);
  r.e_base = number(inputs, chute_config_field("e-base").json_key);
  r.ra = number(j, "Ra");
  r.rp = number(j, "Rp");
  r.predicted_class = text(j, "predicted_class");
  r.v_xb = number(j, "v_xb");
  r.v_xs = number(j, "v_xs");
  r.ratio = number(j, "ratio");
  r.v_xb_layer = number(j, "v_xb_layer");  // absent (NaN) in summaries written before it existed
  r.ratio_layer = number(j, "ratio_layer");
  r.flow_height_dp = number(j, "flow_height_dp");
  r.flow_rate = number(j, "flow_rate");
  r.order = j.contains("order_parameter") ? number(j["order_parameter"], "mean") : nan;
  r.steady_time = number(j, "steady_time");
  r.run_time = number(j, "run_time");
  if (r.flow_state != "steady" && j.contains("last_state") && j["last_state"].is_object())
    r.last_state_ratio = number(j["last_state"], "ratio");
  if (j.contains("rheology") && j["rheology"].is_object()) {
    const nlohmann::json& rh = j["rheology"];
    r.mu_bulk = number(rh, "mu_bulk");
    r.inertial_number_bulk = number(rh, "inertial_number_bulk");
    if (rh.contains("basal_traction") && rh["basal_traction"].is_object())
      r.basal_ratio = number(rh["basal_traction"], "ratio");
  }
  // A summary of format 1 may have no `base`, or a base without open_fraction.
  if (j.contains("base") && j["base"].is_object()) {
    const nlohmann::json& b = j["base"];
    r.hb_over_d = number(b, "Hb_over_d");
    const auto top = [&](const char* key) {
      return b.contains(key) && b[key].is_array() && !b[key].empty() && b[key].back().is_number()
                 ? b[key].back().get<double>()
                 : nan;
    };
    r.eta_s = top("eta");
    r.open_fraction_s = top("open_fraction");
  }
  return r;
}

std::vector<Sensitivity> sensitivity(const std::vector<SweepRow>& rows, const std::string& axis) {
  std::vector<Sensitivity> out(rows.size());
  if (distinct(rows, axis).size() < 2) return out;
  // The group of a row: the values of every other parameter the sweep varies.
  auto key = [&](const SweepRow& r) {
    std::vector<std::pair<std::string, std::string>> k;
    for (const auto& p : r.parameters)
      if (p.first != axis) k.push_back(p);
    std::sort(k.begin(), k.end());
    return k;
  };
  std::map<std::vector<std::pair<std::string, std::string>>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < rows.size(); ++i) groups[key(rows[i])].push_back(i);
  for (const auto& [k, members] : groups) {
    Sensitivity s;
    s.cases = static_cast<int>(members.size());
    std::vector<double> v;
    for (std::size_t i : members) {
      const SweepRow& r = rows[i];
      if (std::isfinite(r.ratio)) v.push_back(r.ratio);
      else if (r.flow_state != "arrested" && std::isfinite(r.last_state_ratio))
        v.push_back(r.last_state_ratio), ++s.not_steady;
    }
    if (v.size() == members.size() && v.size() >= 2) {
      double mean = 0.0, var = 0.0;
      for (double x : v) mean += x;
      mean /= static_cast<double>(v.size());
      for (double x : v) var += (x - mean) * (x - mean);
      s.sigma = std::sqrt(var / static_cast<double>(v.size()));  // Eq. 12-13: 1/N
    }
    for (std::size_t i : members) out[i] = s;
    out[members.front()].first_of_group = true;
  }
  return out;
}

void write_sweep_results(const std::string& path, const std::vector<SweepRow>& rows) {
  const std::vector<Sensitivity> sigma_mu = sensitivity(rows, "mu-base"), sigma_e = sensitivity(rows, "e-base");
  std::vector<std::string> names;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.parameters)
      if (std::find(names.begin(), names.end(), k) == names.end()) names.push_back(k);
  write_atomically(path, [&](std::ostream& out) {
    out << "case";
    for (const auto& n : names) out << ',' << n;
    out << ",Phi,theta_deg,mu_base,e_base,Ra,Rp,predicted_class,flow_state,v_xb,v_xs,ratio,"
           "flow_height_dp,flow_rate,order,steady_time,run_time,last_state_ratio,mu_bulk,inertial_number_bulk,"
           "basal_ratio,v_xb_layer,ratio_layer,Hb_over_d,eta_s,open_fraction_s,sigma_mu,sigma_e,error,format_version\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const SweepRow& r = rows[i];
      out << csv_quoted(r.name);
      for (const auto& n : names) out << ',' << csv_quoted(parameter(r, n));
      out << ',' << field(r.phi) << ',' << field(r.theta) << ',' << field(r.mu_base) << ','
          << field(r.e_base) << ',' << field(r.ra) << ',' << field(r.rp) << ',' << r.predicted_class
          << ',' << r.flow_state << ',' << field(r.v_xb) << ',' << field(r.v_xs) << ','
          << field(r.ratio) << ',' << field(r.flow_height_dp) << ',' << field(r.flow_rate) << ','
          << field(r.order) << ',' << field(r.steady_time) << ',' << field(r.run_time) << ','
          << field(r.last_state_ratio) << ',' << field(r.mu_bulk) << ',' << field(r.inertial_number_bulk) << ','
          << field(r.basal_ratio) << ',' << field(r.v_xb_layer) << ',' << field(r.ratio_layer) << ','
          << field(r.hb_over_d) << ',' << field(r.eta_s) << ',' << field(r.open_fraction_s) << ','
          << field(sigma_mu[i].sigma) << ',' << field(sigma_e[i].sigma) << ','
          << csv_quoted(r.error) << ',' << results_format_version << '\n';
    }
  });
}

std::string write_sweep_figures(const std::string& dir, const std::vector<SweepRow>& rows,
                                const SlipThresholds& thresholds, int dim) {
  std::vector<SweepRow> ok, unsteady, arrested;
  for (const auto& r : rows) {
    if (!r.finished || !std::isfinite(r.ra)) continue;
    if (std::isfinite(r.ratio)) ok.push_back(r);
    else if (r.flow_state == "arrested") arrested.push_back(r);
    else if (std::isfinite(r.last_state_ratio)) unsteady.push_back(r);
  }
  if (ok.empty() && unsteady.empty() && arrested.empty()) return "no case with a measured ratio: no figures";
  std::set<double> thetas, phis;
  for (const auto& r : ok) thetas.insert(r.theta), phis.insert(r.phi);
  auto phi_label = [](double phi) {
    std::ostringstream s;
    s << "Φ = " << phi;
    return s.str();
  };
  // R_a lies in [0, 1]: the axis always shows the whole range (and a margin: points at 0 and 1 off the frame), so both
  // thresholds are in it; the ratio plots shade the paper's three zones (Fig. 11).
  const std::string lo = field(thresholds.slip_below), hi = field(thresholds.non_slip_from);
  const std::string marks = "set xrange [-0.02:1.02]\nset arrow from " + lo + ", graph 0 to " + lo +
                            ", graph 1 nohead dt 2 lc rgb 'gray'\nset arrow from " + hi + ", graph 0 to " + hi +
                            ", graph 1 nohead dt 2 lc rgb 'gray'\n";
  const std::string zones =
      "set xrange [-0.02:1.02]\nset yrange [-0.08:1.05]\n"
      "set object 1 rect from graph 0, graph 0 to first " + lo + ", graph 1 fc rgb '#fbe3e1' fs solid noborder behind\n"
      "set object 2 rect from first " + lo + ", graph 0 to first " + hi + ", graph 1 fc rgb '#fdf3d6' fs solid noborder behind\n"
      "set object 3 rect from first " + hi + ", graph 0 to graph 1, graph 1 fc rgb '#e2f0e0' fs solid noborder behind\n"
      "set label 11 'I: slip' at first " + field(0.5 * thresholds.slip_below) + ", graph 0.96 center\n"
      "set label 12 'II' at first " + field(0.5 * (thresholds.slip_below + thresholds.non_slip_from)) +
      ", graph 0.96 center\nset label 13 'III: non-slip' at first " + field(0.5 * (thresholds.non_slip_from + 1.0)) +
      ", graph 0.96 center\n";
  std::vector<Plot> plots;
  {
    Plot p{"ratio_vs_Ra.svg", std::string(dim == 3 ? "3D" : "2D") + ": base velocity against R_a (Fig. 11, 12)",
           "R_a", "v_{xb} / v_{xs}", {}, zones};
    for (const auto& r : ok) {
      std::ostringstream label;
      if (thetas.size() > 1) label << "θ = " << r.theta;
      else label << phi_label(r.phi);
      p.series[label.str()].emplace_back(r.ra, r.ratio);
    }
    for (const auto& r : unsteady)
      p.series["not steady (" + r.flow_state + "): last state"].emplace_back(r.ra, r.last_state_ratio);
    for (const auto& r : arrested) p.series["arrested (no flow), drawn at -0.04"].emplace_back(r.ra, -0.04);
    plots.push_back(p);
  }
  for (const char* name : {"hb", "eta", "eps"}) {
    if (distinct(ok, name).size() < 2) continue;
    const std::string xl = std::string(name) == "hb"    ? "H_b / d"
                           : std::string(name) == "eta" ? "η (η_s)"
                                                        : "ε";
    Plot p{std::string("ratio_vs_") + name + ".svg", "base velocity against " + xl + " (Fig. 4)", xl,
           "v_{xb} / v_{xs}", {}, "set yrange [-0.05:1.05]\n", "linespoints pt 7 ps 0.8"};
    for (const auto& r : ok) {
      const std::string type = parameter(r, "base-type");
      p.series[type.empty() ? phi_label(r.phi) : type + ", " + phi_label(r.phi)].emplace_back(
          std::stod(parameter(r, name)), r.ratio);
    }
    for (auto& [label, points] : p.series) std::sort(points.begin(), points.end());
    plots.push_back(p);
  }
  if (thetas.size() > 1) {  // Fig. 13 needs inclinations
    // The inclinations at the ends of the range kept off the frame.
    Plot p{"phase_diagram.svg", "measured basal condition (Fig. 13)", "R_a", "θ (deg)", {},
           marks + "set offsets 0, 0, graph 0.05, graph 0.05\n"};
    for (const auto& r : ok)
      p.series[r.ratio < non_slip_ratio ? "non-slip (v_{xb}/v_{xs} < 0.1)" : "slip"].emplace_back(r.ra, r.theta);
    plots.push_back(p);
  }
  if (distinct(ok, "mu-base").size() > 1 || distinct(ok, "e-base").size() > 1) {
    Plot p{"sensitivity_mu_e.svg", "flow-base μ and e (Fig. 15)", "R_a", "v_{xb} / v_{xs}", {}, zones};
    for (const auto& r : ok) {
      std::ostringstream label;
      label << "μ = " << r.mu_base << ", e = " << r.e_base;
      p.series[label.str()].emplace_back(r.ra, r.ratio);
    }
    plots.push_back(p);
  }
  {
    // Fig. 15a, b: sigma_mu and sigma_e against R_a, one point per base
    // (the group's rows share it); groups counting a flow that was not
    // steady at its last state drawn apart.
    Plot p{"sigma_vs_Ra.svg", "spread of v_{xb}/v_{xs} over the flow-base μ and e (Fig. 15, Eq. 12-13)", "R_a",
           "σ_μ, σ_e", {}, marks + "set yrange [0:*]\n"};
    for (const char* axis : {"mu-base", "e-base"}) {
      const std::vector<Sensitivity> s = sensitivity(rows, axis);
      const std::string name = std::string(axis) == "mu-base" ? "σ_μ (μ_{base} = " : "σ_e (e_{base} = ";
      std::string values;
      for (const auto& v : distinct(rows, axis)) values += (values.empty() ? "" : ", ") + v;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (!s[i].first_of_group || !std::isfinite(s[i].sigma) || !std::isfinite(rows[i].ra)) continue;
        p.series[name + values + ")" + (s[i].not_steady > 0 ? ", with unsteady flows" : "")].emplace_back(
            rows[i].ra, s[i].sigma);
      }
    }
    if (!p.series.empty()) plots.push_back(p);
  }
  {
    // Bulk friction of the steady flows against R_a; and mu(I) when the
    // inclination varies (each base its own series).
    Plot p{"mu_vs_Ra.svg", "bulk effective friction of the steady flows", "R_a", "μ = -s_{xy} / s_{yy} (bulk)", {}, marks,
           "points pt 7 ps 0.8"};
    Plot q{"mu_vs_I.svg", "μ(I) of the steady flows (bulk)", "I (bulk)", "μ (bulk)", {}, "", "points pt 7 ps 0.8"};
    for (const auto& r : ok) {
      if (!std::isfinite(r.mu_bulk)) continue;
      std::ostringstream label;
      if (thetas.size() > 1) label << "θ = " << r.theta;
      else label << phi_label(r.phi);
      p.series[label.str()].emplace_back(r.ra, r.mu_bulk);
      if (std::isfinite(r.inertial_number_bulk)) {
        std::ostringstream base;
        base << "R_a = " << std::setprecision(3) << r.ra;
        q.series[base.str()].emplace_back(r.inertial_number_bulk, r.mu_bulk);
      }
    }
    if (!p.series.empty()) plots.push_back(p);
    if (thetas.size() > 1 && !q.series.empty()) {
      for (auto& [label, points] : q.series) std::sort(points.begin(), points.end());
      plots.push_back(q);
    }
  }
  std::vector<GnuplotFigure> figures;
  int block = 0;  // the data blocks' numbers, distinct across the script
  for (const auto& p : plots) {
    const int first = block;
    for (std::size_t k = 0; k < p.series.size(); ++k) ++block;
    figures.push_back({p.file, [&p, first](std::ostream& out) {
                         int b = first;
                         write_plot(out, p, b);
                       }});
  }
  return run_gnuplot(dir, "figures.gp", [](std::ostream& out) {
    out << "# gnuplot script written by dem sweep; rerun with: gnuplot figures.gp\n"
        << "# (for a PNG: set terminal pngcairo size 720,560 and outputs ending in .png)\n"
        << "set encoding utf8\nset terminal svg size 720,560 dynamic\nset key outside bottom center horizontal maxcols 3\nset grid\n";
  }, figures);
}

}  // namespace dem
