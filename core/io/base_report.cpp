#include "core/io/base_report.hpp"

#include <iomanip>
#include <nlohmann/json.hpp>

#include "core/io/roughness_report.hpp"

namespace dem {

namespace {

template <int Dim>
std::vector<double> layer_etas(const RoughnessReport<Dim>& report) {
  std::vector<double> eta;
  for (const auto& l : report.layers)
    if (!l.flat_plane) eta.push_back(l.eta);
  return eta;
}

}  // namespace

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
  j["eta"] = layer_etas(report);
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
  for (double e : layer_etas(report)) out << ' ' << e;
  if (report.layers.size() <= 1) out << " (no particle layer)";
  out << "\n";
  if (g.psi6)
    out << "order         psi_6 = " << *g.psi6 << " (global), " << *g.psi6_local
        << " (mean local); 1 = triangular lattice\n";
  for (const auto& n : g.notes) out << "note          " << n << "\n";
  out << "\n";
  write_roughness_text(out, report);
}

template std::string base_json<2>(const GeneratedBase<2>&, const RoughnessReport<2>&, const std::string&);
template std::string base_json<3>(const GeneratedBase<3>&, const RoughnessReport<3>&, const std::string&);
template void write_base_text<2>(std::ostream&, const GeneratedBase<2>&, const RoughnessReport<2>&);
template void write_base_text<3>(std::ostream&, const GeneratedBase<3>&, const RoughnessReport<3>&);

}  // namespace dem
