#include "core/io/base_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <nlohmann/json.hpp>

#include "core/io/roughness_report.hpp"
#include "dim2/drum.hpp"
#include "dim2/triangular_asperities.hpp"

namespace dem {

template <int Dim>
std::string base_json(const GeneratedBase<Dim>& g, const RoughnessReport<Dim>& report,
                      const std::string& extra) {
  nlohmann::json j;
  j["dim"] = Dim;
  j["type"] = base_type_name(g.request.type);
  j["method"] = g.method;
  j["notes"] = g.notes;
  j["d"] = g.d;
  j["phi"] = g.request.phi;
  j["dp"] = g.request.phi * g.d;
  std::vector<double> box(g.base.box.length.data(), g.base.box.length.data() + Dim - 1);
  j["box"] = box;
  j["particles"] = g.base.n_particles();
  j["Hb"] = g.base.thickness();
  j["Hb_over_d"] = g.base.thickness() / g.d;
  j["wall"] = g.base.wall_height();
  j["top"] = g.base.top_height();
  j["eta"] = report.per_particle_layer(&LayerRoughness::eta);
  j["open_fraction"] = report.per_particle_layer(&LayerRoughness::open_fraction);
  j["psi6"] = g.psi6 ? nlohmann::json(*g.psi6) : nlohmann::json(nullptr);
  j["psi6_local"] = g.psi6_local ? nlohmann::json(*g.psi6_local) : nlohmann::json(nullptr);
  j["seed"] = g.request.seed;
  j["Ra"] = report.ra;
  j["Rp"] = report.rp;
  j["class"] = to_string(report.slip_class);
  j["roughness"] = nlohmann::json::parse(roughness_json(report));
  if (!extra.empty()) j.update(nlohmann::json::parse(extra));
  return j.dump(2);
}

template <int Dim>
void write_base_text(std::ostream& out, const GeneratedBase<Dim>& g, const RoughnessReport<Dim>& report) {
  const double d = g.d;
  out << std::setprecision(4);
  out << "base type     " << base_type_name(g.request.type) << " (" << DimTraits<Dim>::name << ")\n"
      << "method        " << g.method << "\n"
      << "d             " << d << " m   (Phi = " << g.request.phi << ", d_p = " << g.request.phi * d
      << " m)\n"
      << "box           " << g.base.box.length[0];
  if constexpr (Dim == 3) out << " x " << g.base.box.length[1];
  out << " m   (" << g.base.box.length[0] / d;
  if constexpr (Dim == 3) out << " x " << g.base.box.length[1] / d;
  out << " d)\n"
      << "particles     " << g.base.n_particles() << "\n"
      << "H_b           " << g.base.thickness() / d << " d   (bounding box of the particles; top at y = "
      << g.base.top_height() << " m, flat plane at y = " << g.base.wall_height() << " m)\n"
      << "eta per layer";
  for (double e : report.per_particle_layer(&LayerRoughness::eta)) out << ' ' << e;
  if (report.layers.size() <= 1) out << " (no particle layer)";
  out << "\n";
  if (g.psi6)
    out << "order         psi_6 = " << *g.psi6 << " (global), " << *g.psi6_local
        << " (mean local); 1 = triangular lattice\n";
  for (const auto& n : g.notes) out << "note          " << n << "\n";
  out << "\n";
  write_roughness_text(out, report);
}

ProfileBaseReport profile_base_report(const BaseRequest& r, const SlipThresholds& thresholds) {
  if (!is_profile_base(r.type))
    throw InputError("--type " + base_type_name(r.type) + ": not a profile base (triangles, drum)");
  if (r.type == BaseType::drum && !(r.drum_radius > 0.0))
    throw InputError("--type drum needs --drum-radius (m)");
  if (r.type != BaseType::drum && r.drum_radius != 0.0)
    throw InputError("--drum-radius applies to --type drum only");
  if (!(r.phi > 0.0) || !std::isfinite(r.phi)) throw InputError("--phi must be positive");
  nlohmann::ordered_json j;
  std::ostringstream text;
  text << std::setprecision(4);
  const double d = r.base_diameter();
  double ra = 0.0;
  j["dim"] = 2;
  j["type"] = base_type_name(r.type);
  j["phi"] = r.phi;
  j["d"] = d;
  if (r.type == BaseType::triangles) {
    const dim2::AsperityRoughness a = dim2::triangular_asperity_roughness({r.phi, r.delta_value(), r.eps});
    ra = a.ra;
    j["method"] = "triangular asperities (Fig. 17b): isosceles teeth of width b = d and height delta b, apex "
                  "spacing (1 + eps) b, on the flat plane; lengths in b (docs/definitions.md)";
    j["delta"] = r.delta_value();
    j["eps"] = r.eps;
    j["flank_angle_deg"] = a.flank_angle_deg;
    j["L_m"] = a.l_m;
    j["L_flank"] = a.l_flank;
    j["L_cr"] = a.l_cr;
    j["L_ij"] = a.l_ij;
    j["contact"] = a.apex_contact ? "apexes" : "flanks";
    j["critical_on"] = a.critical_on_apexes ? "apexes" : "flanks";
    j["Rai"] = a.r_ai;
    j["cap"] = a.cap;
    j["w"] = a.w;
    text << "base type     triangles (2D, section IV.D, Fig. 17b)\n"
         << "teeth         width b = d = " << d << " m, height " << r.delta_value() << " b (flank angle "
         << a.flank_angle_deg << " deg), apex spacing L_ij = " << a.l_ij << " b\n"
         << "flow          Phi = d_p/b = " << r.phi << "\n"
         << "lengths       L_m = " << a.l_m << " b, L_flank = " << a.l_flank << " b (flank contact beyond), L_cr = "
         << a.l_cr << " b (reached on the " << (a.critical_on_apexes ? "apexes" : "flanks") << ")\n"
         << "void          the flow disc rests on the " << (a.apex_contact ? "apexes" : "flanks")
         << (a.l_ij > a.l_cr ? " and reaches the floor (L_ij > L_cr)" : "") << "; R_ai = " << a.r_ai
         << ", cap " << a.cap << ", w = " << a.w << "\n";
  } else {
    const dim2::DrumBeads beads = dim2::drum_ring(d, r.drum_radius, r.eps);
    const dim2::DrumRoughness dr = dim2::drum_roughness(beads, r.phi);
    ra = dr.ra;
    j["method"] = "beads in a drum (Fig. 17d): " + std::to_string(beads.angles.size()) +
                  " equally spaced beads touching the drum wall inside; voids as arcs along the circle of "
                  "their centres (docs/definitions.md)";
    j["drum_radius"] = beads.drum_radius;
    j["beads"] = beads.angles.size();
    j["eps_reached"] = dr.eps_reached;
    j["l_m"] = dr.l_m;
    j["l_cr"] = dr.l_cr;
    j["arc_mean"] = dr.arc_mean;
    j["Ra_layer"] = dr.ra_layer;
    j["Ra_std"] = dr.ra_std;
    j["w"] = dr.w;
    text << "base type     drum (2D, section IV.D, Fig. 17d)\n"
         << "beads         " << beads.angles.size() << " of d = " << d << " m on a drum of radius "
         << beads.drum_radius << " m (" << beads.drum_radius / d << " d), spacing eps = " << dr.eps_reached << "\n"
         << "flow          Phi = d_p/d = " << r.phi << "\n"
         << "arcs          l_m = " << dr.l_m / d << " d, l_cr = " << dr.l_cr / d << " d, mean void arc "
         << dr.arc_mean / d << " d (flat line: " << 1.0 + r.phi << " d, "
         << (r.phi >= 1.0 ? 2.0 * std::sqrt(r.phi) : 1.0 + r.phi) << " d)\n"
         << "layer         R_aj = " << dr.ra_layer << ", w = " << dr.w << " (over the smooth wall)\n";
  }
  ProfileBaseReport out;
  out.ra = ra;
  out.cls = classify_ra(ra, thresholds);
  j["Ra"] = ra;
  j["class"] = to_string(out.cls);
  out.json = j.dump(2);
  text << "\n  R_a = " << ra_text(ra, thresholds) << "  ->  " << to_string(out.cls) << "\n";
  out.text = text.str();
  return out;
}

template std::string base_json<2>(const GeneratedBase<2>&, const RoughnessReport<2>&, const std::string&);
template std::string base_json<3>(const GeneratedBase<3>&, const RoughnessReport<3>&, const std::string&);
template void write_base_text<2>(std::ostream&, const GeneratedBase<2>&, const RoughnessReport<2>&);
template void write_base_text<3>(std::ostream&, const GeneratedBase<3>&, const RoughnessReport<3>&);

}  // namespace dem
