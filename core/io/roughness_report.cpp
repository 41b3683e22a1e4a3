#include "core/io/roughness_report.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <nlohmann/json.hpp>

namespace dem {

namespace {

const char* void_noun(int dim) { return dim == 3 ? "area" : "length"; }

nlohmann::json layer_json(const LayerRoughness& l) {
  nlohmann::json j;
  j["index"] = l.index;
  j["kind"] = l.flat_plane ? "flat plane" : "particles";
  j["particles"] = l.n_particles;
  j["voids"] = l.n_voids;
  j["height"] = l.flat_plane ? nlohmann::json(nullptr) : nlohmann::json(l.height);
  j["critical_void"] = l.critical_void;
  j["Ra_mean"] = l.ra_mean;
  j["Ra_std"] = l.ra_std;
  j["Ra_min"] = l.ra_min;
  j["Ra_max"] = l.ra_max;
  j["Rai_mean_uncapped"] = l.rai_mean;
  j["capped_fraction"] = l.capped_fraction;
  j["open_fraction"] = l.open_fraction;
  j["w"] = l.w;
  j["eta"] = l.eta;
  j["c"] = l.c;
  j["Rp"] = l.rp;
  j["wp"] = l.wp;
  j["Ra_folded"] = l.ra_folded;
  j["Rp_folded"] = l.rp_folded;
  return j;
}

nlohmann::json source_json(const BaseSource& s) {
  nlohmann::json j;
  j["path"] = s.path;
  j["format"] = s.format;
  j["frame"] = s.frame.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.frame);
  j["particles_in_file"] = s.n_in_file;
  j["particles_taken"] = s.n_taken;
  j["particles_left_out"] = s.n_in_file - s.n_taken;
  j["selection"] = s.selection;
  j["vertical"] = s.vertical;
  j["vertical_reason"] = s.vertical_reason;
  j["streamwise"] = s.streamwise;
  j["spanwise"] = s.spanwise.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.spanwise);
  j["metres_per_unit"] = s.scale;
  j["periodic"] = s.periodic;
  j["notes"] = s.notes;
  return j;
}

void write_source_text(std::ostream& out, const BaseSource& s) {
  out << "  read        " << s.format << (s.frame.empty() ? "" : ", " + s.frame) << "; " << s.n_taken << " of "
      << s.n_in_file << " particles (" << s.selection << ")";
  if (s.scale != 1.0) out << ", " << s.scale << " m per unit";
  out << "\n  axes        up = file " << s.vertical << " (" << s.vertical_reason << "), stream-wise = file "
      << s.streamwise;
  if (!s.spanwise.empty()) out << ", span-wise = file " << s.spanwise;
  out << "\n";
  for (const auto& p : s.periodic) out << "  box         " << p << "\n";
  for (const auto& n : s.notes) out << "  note        " << n << "\n";
}

/// One row of the bounds table (`bounds --json`, and the Python module).
nlohmann::json bounds_row(const RoughnessBounds& b) {
  return {{"phi", b.phi},
          {"lower", b.lower},
          {"upper", b.upper},
          {"dense_on_flat", b.dense_on_flat},
          {"eta_optimal", b.optimal_density},
          {"eps_optimal", b.optimal_spacing}};
}

}  // namespace

std::string bounds_json(const RoughnessBounds& b) { return bounds_row(b).dump(); }

std::string base_source_json(const BaseSource& source) { return source_json(source).dump(); }

template <int Dim>
std::string roughness_json(const RoughnessReport<Dim>& r, const BaseSource* source) {
  nlohmann::json j;
  j["dim"] = Dim;
  j["convention"] = to_string(r.options.convention);
  j["phi"] = r.options.phi;
  j["d"] = r.d;
  j["dp"] = r.options.phi * r.d;
  j["base"] = r.origin;
  std::vector<double> box(r.box.length.data(), r.box.length.data() + Dim - 1);
  j["box"] = box;
  j["particles"] = r.n_particles;
  j["source"] = source ? source_json(*source) : nlohmann::json(nullptr);
  j["critical"] = {{"model", to_string(r.options.critical.kind)},
                   {"delta", r.options.critical.delta}};
  j["substrate"] = to_string(r.options.substrate);
  j["layer_tolerance"] = r.options.layer_tolerance;
  j["most_stable_void"] = r.most_stable_void;
  j["Ra"] = r.ra;
  j["Rp"] = r.rp;
  j["class"] = to_string(r.slip_class);
  j["Rp_non_slip"] = r.rp_non_slip;
  j["thresholds"] = {{"Ra_slip_below", r.thresholds.slip_below},
                     {"Ra_non_slip_from", r.thresholds.non_slip_from},
                     {"Rp_non_slip_above", r.thresholds.rp_non_slip_above},
                     {"source", r.thresholds.source}};
  nlohmann::json layers = nlohmann::json::array();
  for (const auto& l : r.layers) layers.push_back(layer_json(l));
  j["layers"] = layers;
  j["warnings"] = r.warnings;
  return j.dump(2);
}

template <int Dim>
void write_roughness_text(std::ostream& out, const RoughnessReport<Dim>& r, const BaseSource* source) {
  const auto& o = r.options;
  out << std::setprecision(4);
  out << "Base roughness (" << Dim << "D, convention " << to_string(o.convention) << ")\n";
  out << "  base        " << r.origin << "\n";
  if (source) write_source_text(out, *source);
  out << "  particles   " << r.n_particles << ", d = " << r.d << " m, box";
  for (int k = 0; k < Dim - 1; ++k) out << (k ? " x " : " ") << r.box.length[k];
  out << " m\n";
  out << "  flow        Phi = d_p/d = " << o.phi << " (d_p = " << o.phi * r.d << " m)\n";
  out << "  critical    " << to_string(o.critical.kind);
  if (o.critical.kind != CriticalModel::Kind::standard) out << " (delta = " << o.critical.delta << ")";
  out << ", substrate " << to_string(o.substrate) << ", most stable void " << void_noun(Dim)
      << " " << r.most_stable_void << "\n\n";
  out << "  layer  particles  voids   Ra_mean  Ra_std   Ra_min   Ra_max   w        eta      c        "
         "Rp       Ra_fold\n";
  char buf[256];
  for (const auto& l : r.layers) {
    if (l.flat_plane) {
      std::snprintf(buf, sizeof buf, "  %-5d  flat plane        %-8.4f %-8.4f %-8.4f %-8.4f %-8.4f\n",
                    l.index, 0.0, 0.0, 0.0, 0.0, 1.0);
    } else {
      std::snprintf(buf, sizeof buf,
                    "  %-5d  %-9zu  %-6zu  %-8.4f %-8.4f %-8.4f %-8.4f %-8.4f %-8.4f %-8.4f %-8.4f %-8.4f\n",
                    l.index, l.n_particles, l.n_voids, l.ra_mean, l.ra_std, l.ra_min, l.ra_max, l.w,
                    l.eta, l.c, l.rp, l.ra_folded);
    }
    out << buf;
  }
  out << "\n  R_a = " << ra_text(r.ra, r.thresholds) << std::setprecision(4) << "  ->  " << to_string(r.slip_class)
      << "  (slip below " << r.thresholds.slip_below << ", non-slip from "
      << r.thresholds.non_slip_from << ")\n";
  out << "  R_p = " << r.rp << "  ->  "
      << (r.rp_non_slip ? "non-slip" : "not non-slip") << " by the R_p criterion (R_p > "
      << r.thresholds.rp_non_slip_above << ")\n";
  for (const auto& w : r.warnings) out << "  warning: " << w << "\n";
}

template <int Dim>
void write_bounds(std::ostream& out, double phi_min, double phi_max, double phi_step,
                  Convention c, bool json) {
  const int n = static_cast<int>(std::floor((phi_max - phi_min) / phi_step + 1e-9)) + 1;
  nlohmann::json rows = nlohmann::json::array();
  if (!json) {
    out << "# Bounds of R_a against Phi (Fig. 9), " << Dim << "D, convention " << to_string(c)
        << "\n# two-layer optimal thickness H_b = " << optimal_two_layer_thickness<Dim>(1.0)
        << " d";
    if (Dim == 3) out << "; Phi_0 = " << phi_0();
    out << "\n" << std::setw(8) << "phi" << std::setw(10) << "lower" << std::setw(10) << "upper"
        << std::setw(15) << "dense_on_flat" << std::setw(14) << "eta_optimal" << std::setw(14)
        << "eps_optimal" << "\n";
  }
  for (int i = 0; i < n; ++i) {
    const double phi = phi_min + i * phi_step;
    const RoughnessBounds b = roughness_bounds<Dim>(phi, c);
    if (json) {
      rows.push_back(bounds_row(b));
    } else {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%8.3f%10.4f%10.4f%15.4f%14.4f%14.4f\n", phi, b.lower,
                    b.upper, b.dense_on_flat, b.optimal_density, b.optimal_spacing);
      out << buf;
    }
  }
  if (json) {
    nlohmann::json j;
    j["dim"] = Dim;
    j["convention"] = to_string(c);
    j["two_layer_optimal_thickness_over_d"] = optimal_two_layer_thickness<Dim>(1.0);
    if (Dim == 3) j["phi_0"] = phi_0();
    j["rows"] = rows;
    out << j.dump(2) << "\n";
  }
}

template std::string roughness_json<2>(const RoughnessReport<2>&, const BaseSource*);
template std::string roughness_json<3>(const RoughnessReport<3>&, const BaseSource*);
template void write_roughness_text<2>(std::ostream&, const RoughnessReport<2>&, const BaseSource*);
template void write_roughness_text<3>(std::ostream&, const RoughnessReport<3>&, const BaseSource*);
template void write_bounds<2>(std::ostream&, double, double, double, Convention, bool);
template void write_bounds<3>(std::ostream&, double, double, double, Convention, bool);

}  // namespace dem
