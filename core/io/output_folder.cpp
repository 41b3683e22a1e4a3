#include "core/io/output_folder.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace dem {

namespace {

nlohmann::json read_json(const fs::path& p, const char* what) {
  std::ifstream in(p);
  if (!in) throw IoError(p.string() + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw InputError(p.string() + ": not a " + what + " of this program (not JSON): move it away or use another --out");
  }
}

}  // namespace

std::string output_folder_maker(const std::string& dir) {
  std::error_code ec;
  const fs::path d(dir);
  if (!fs::is_directory(d, ec)) return "";
  const fs::path manifest = d / output_manifest;
  if (fs::exists(manifest, ec)) {
    const nlohmann::json j = read_json(manifest, "manifest");
    if (!j.is_object() || !j.contains("made_by") || !j["made_by"].is_string())
      throw InputError(manifest.string() + ": not a manifest of this program (no 'made_by'): move it away or use "
                       "another --out");
    return j["made_by"].get<std::string>();
  }
  if (fs::exists(d / "cases", ec) || fs::exists(d / "cases.txt", ec) || fs::exists(d / "results.csv", ec))
    return "sweep";
  if (fs::exists(d / "summary.json", ec)) {
    const nlohmann::json j = read_json(d / "summary.json", "summary");
    if (!j.is_object() || !j.contains("inputs") || !j.contains("flow_state"))
      throw InputError((d / "summary.json").string() + ": not a summary of this program: move it away or use "
                       "another --out");
    // chute --engine lammps analyses LAMMPS's dumps into its own folder: its summary says the engine.
    const bool on_lammps = j.contains("engine") && j["engine"].is_string() &&
                           j["engine"].get<std::string>().rfind("lammps", 0) == 0;
    return j.contains("analyzed") && !j["analyzed"].is_null() && !on_lammps ? "analyze" : "chute";
  }
  if (fs::exists(d / "checkpoint.bin", ec) || fs::exists(d / "chute.pvd", ec)) return "chute";
  return "";
}

void claim_output_folder(const std::string& dir, const std::string& kind, const std::string& program) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out " + dir + " is a file, not a folder");
  const std::string maker = output_folder_maker(dir);
  if (!maker.empty() && maker != kind) {
    std::ostringstream m;
    m << "--out " << dir << " is the output folder of '" << maker << "'"
      << (fs::exists(fs::path(dir) / output_manifest, ec) ? " (its manifest.json)" : " (by its files)") << ", whose files '"
      << kind << "' would replace: nothing was written; give '" << kind << "' a folder of its own";
    if (kind == "analyze" && maker == "chute") m << " (to analyse that run's snapshots, --out another folder)";
    throw InputError(m.str());
  }
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create the output folder: " + ec.message());
  if (maker == kind && fs::exists(fs::path(dir) / output_manifest, ec)) return;
  write_atomically((fs::path(dir) / output_manifest).string(), [&](std::ostream& out) {
    out << nlohmann::json{{"made_by", kind}, {"program", program}, {"format", 1}}.dump(2) << "\n";
  });
}

}  // namespace dem
