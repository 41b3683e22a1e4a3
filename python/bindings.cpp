/** @file
 * @brief The compiled half of the Python package `base_roughness`
 *  (`base_roughness._core`): the library's roughness indicator, bases and
 *  file formats on numpy arrays. The typed, documented functions users call
 *  are in `base_roughness/__init__.py`; this file only converts.
 *
 * Arrays in: checked (numpy float64, C-contiguous, the right shape, finite)
 * and read in place, never converted by numpy; anything else raises
 * ValueError saying how to convert. Arrays out: numpy arrays that own the
 * C++ vectors they were computed in (no copy). The library's InputError,
 * IoError and SimulationError become ValueError, OSError and RuntimeError
 * with the message the command line prints; options that the command line
 * has are parsed by its own option tables (options/), so names, defaults and
 * messages are the same.
 */
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "options/base_file_options.hpp"
#include "options/base_request_options.hpp"
#include "options/parse.hpp"
#include "core/bases/base_checks.hpp"
#include "core/bases/generate.hpp"
#include "core/common/data_directory.hpp"
#include "core/common/errors.hpp"
#include "core/io/base_csv.hpp"
#include "core/io/base_file.hpp"
#include "core/io/base_report.hpp"
#include "core/io/base_vtk.hpp"
#include "core/io/particle_files/lammps_data.hpp"
#include "core/io/roughness_report.hpp"
#include "core/roughness/bounds.hpp"
#include "core/roughness/roughness.hpp"

namespace py = pybind11;
namespace po = boost::program_options;

namespace dem::python {

namespace {

/// A numpy array that owns `v` (moved to the heap, freed with the array).
template <class T>
py::array_t<T> owning_array(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* heap = new std::vector<T>(std::move(v));
  py::capsule free_when_done(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, heap->data(), free_when_done);
}

/// `obj` as a float64 C-contiguous array of `ndim` dimensions (the last of
/// `cols` entries when cols > 0), without a copy; ValueError otherwise.
py::array checked_array(const py::handle& obj, const std::string& name, int ndim, py::ssize_t cols = 0) {
  const std::string convert = " (numpy.ascontiguousarray(" + name + ", dtype=float) gives one)";
  if (!py::isinstance<py::array>(obj))
    throw py::value_error(name + ": expected a numpy array of float64, got " +
                          std::string(py::str(py::type::handle_of(obj).attr("__name__"))) + convert);
  auto a = py::reinterpret_borrow<py::array>(obj);
  if (!py::isinstance<py::array_t<double, 0>>(a))
    throw py::value_error(name + ": expected dtype float64, got " + std::string(py::str(a.dtype())) + convert);
  if (a.ndim() != ndim) {
    std::string want = ndim == 1 ? "a 1-D array (N,)" : "a 2-D array (N, " + std::to_string(cols) + ")";
    if (ndim == 2 && cols == 0) want = "a 2-D array (N, 2) or (N, 3)";
    throw py::value_error(name + ": expected " + want + ", got " + std::to_string(a.ndim()) + " dimensions");
  }
  if (ndim == 2 && cols > 0 && a.shape(1) != cols)
    throw py::value_error(name + ": expected shape (N, " + std::to_string(cols) + "), got (" +
                          std::to_string(a.shape(0)) + ", " + std::to_string(a.shape(1)) + ")");
  if (!(a.flags() & py::array::c_style))
    throw py::value_error(name + ": the array is not C-contiguous (a slice or a transpose)" + convert);
  return a;
}

/// A length along each lateral axis: a number (2D) or a sequence of Dim - 1.
template <int Dim>
std::vector<double> lateral_lengths(const py::handle& box) {
  constexpr int nl = DimTraits<Dim>::n_lateral;
  std::vector<double> out;
  if (py::isinstance<py::float_>(box) || py::isinstance<py::int_>(box)) {
    out.push_back(box.cast<double>());
  } else {
    try {
      out = box.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
      throw py::value_error("box: expected " + std::string(Dim == 3 ? "(L, W)" : "L or (L,)") +
                            ", the periodic lengths in m");
    }
  }
  if (static_cast<int>(out.size()) != nl)
    throw py::value_error("box: expected " + std::to_string(nl) + " periodic length" + (nl > 1 ? "s" : "") +
                          " (the lateral axes, in the order of the columns), got " + std::to_string(out.size()));
  for (double L : out)
    if (!(L > 0.0) || !std::isfinite(L))
      throw py::value_error("box: the periodic lengths must be positive and finite, got " + std::to_string(L));
  return out;
}

/// The particles of the arrays as the table a file reader would give.
template <int Dim>
ParticleTable table_of(const py::handle& centres_obj, const py::handle& diameters_obj, const py::handle& box,
                       const std::optional<double>& wall, const py::handle& labels_obj) {
  const py::array centres = checked_array(centres_obj, "centres", 2, Dim);
  const py::ssize_t n = centres.shape(0);
  const double* c = static_cast<const double*>(centres.data());
  ParticleTable t;
  t.path = "centres";
  t.format = "numpy array";
  t.n_coords = Dim;
  t.position.resize(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i)
    for (int k = 0; k < Dim; ++k) {
      const double x = c[i * Dim + k];
      if (!std::isfinite(x))
        throw py::value_error("centres[" + std::to_string(i) + ", " + std::to_string(k) + "] is not finite");
      t.position[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = x;
    }
  t.diameter.resize(static_cast<std::size_t>(n));
  if (py::isinstance<py::float_>(diameters_obj) || py::isinstance<py::int_>(diameters_obj)) {
    const double d = diameters_obj.cast<double>();
    if (!(d > 0.0) || !std::isfinite(d)) throw py::value_error("diameters: must be positive, got " + std::to_string(d));
    std::fill(t.diameter.begin(), t.diameter.end(), d);
  } else {
    const py::array diameters = checked_array(diameters_obj, "diameters", 1);
    if (diameters.shape(0) != n)
      throw py::value_error("diameters: " + std::to_string(diameters.shape(0)) + " values for " + std::to_string(n) +
                            " centres");
    const double* d = static_cast<const double*>(diameters.data());
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!(d[i] > 0.0) || !std::isfinite(d[i]))
        throw py::value_error("diameters[" + std::to_string(i) + "] = " + std::to_string(d[i]) +
                              ": a diameter must be positive and finite");
      t.diameter[static_cast<std::size_t>(i)] = d[i];
    }
  }
  if (!labels_obj.is_none()) {
    const auto labels = labels_obj.cast<std::vector<int>>();
    if (static_cast<py::ssize_t>(labels.size()) != n)
      throw py::value_error("labels: " + std::to_string(labels.size()) + " values for " + std::to_string(n) + " centres");
    t.label = labels;
  }
  t.lateral_lengths = lateral_lengths<Dim>(box);
  t.wall = wall;
  return t;
}

/// The reading options: `vertical` parsed as `--vertical` is.
BaseReadOptions axis_options(const std::optional<std::string>& vertical) {
  BaseReadOptions o;
  if (vertical) o.vertical = AxisChoice::parse(*vertical, "vertical", true);
  return o;
}

/// `args` (command-line words) parsed by `opts`; ValueError as the CLI says it.
po::variables_map parse_words(const po::options_description& opts, const std::vector<std::string>& args) {
  po::variables_map vm;
  bool risky = false;
  for (const auto& a : args) risky = risky || a.find('%') != std::string::npos;
  try {
    options::parse_options(opts, args, vm);
  } catch (const po::error& e) {
    throw InputError(options::option_error_text(e, risky));
  }
  return vm;
}

/// The base as arrays (project frame: x stream-wise, y up, z span-wise).
template <int Dim>
py::dict base_arrays(const Base<Dim>& base) {
  const std::size_t n = base.particles.size();
  std::vector<double> c(n * Dim), d(n);
  std::vector<int> labels;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < Dim; ++k) c[i * Dim + k] = base.particles[i].centre[k];
    d[i] = base.particles[i].diameter;
  }
  py::dict out;
  if (base.has_labels()) {
    for (const auto& p : base.particles) labels.push_back(p.label);
    out["labels"] = owning_array(std::move(labels), {static_cast<py::ssize_t>(n)});
  } else {
    out["labels"] = py::none();
  }
  out["centres"] = owning_array(std::move(c), {static_cast<py::ssize_t>(n), Dim});
  out["diameters"] = owning_array(std::move(d), {static_cast<py::ssize_t>(n)});
  std::vector<double> box(base.box.length.data(), base.box.length.data() + DimTraits<Dim>::n_lateral);
  out["box"] = py::tuple(py::cast(box));
  out["wall"] = base.wall ? py::object(py::float_(*base.wall)) : py::object(py::none());
  if (base.critical)
    out["critical"] = py::make_tuple(to_string(base.critical->kind), base.critical->delta);
  else
    out["critical"] = py::none();
  return out;
}

template <int Dim>
py::dict roughness_of(const py::handle& centres, const py::handle& diameters, const py::handle& box, double phi,
                   const std::optional<std::string>& vertical, const std::string& convention,
                   const std::optional<std::string>& critical, double delta, const std::string& substrate,
                   double layer_tolerance, const std::string& triangulation, bool mean_diameter,
                   const std::string& thresholds_file, const std::optional<double>& wall, const py::handle& labels) {
  if (!(phi > 0.0) || !std::isfinite(phi)) throw py::value_error("phi: must be positive, got " + std::to_string(phi));
  ParticleTable table = table_of<Dim>(centres, diameters, box, wall, labels);
  const Convention conv = parse_convention(convention, "convention");
  const Substrate sub = parse_substrate(substrate, "substrate");
  const Triangulation tri = parse_triangulation(triangulation, "triangulation");
  std::optional<CriticalModel> model;
  if (critical) model = CriticalModel{parse_critical_kind(*critical, "critical"), delta};
  const SlipThresholds thresholds = load_slip_thresholds(thresholds_file);
  const BaseReadOptions reading = axis_options(vertical);

  BaseFile<Dim> file;
  RoughnessReport<Dim> report;
  {
    py::gil_scoped_release unlocked;
    file = base_from_table<Dim>(std::move(table), reading);
    std::vector<std::string> warnings = file.source.warnings;
    const double d = file.base.particles.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                 : check_base(file.base, mean_diameter, warnings);
    // The base's own critical model unless `critical` names one, as `roughness` does.
    RoughnessOptions o = roughness_options_for(file.base, phi);
    if (model) o.critical = *model;
    o.convention = conv;
    o.substrate = sub;
    o.layer_tolerance = layer_tolerance;
    o.triangulation = tri;
    o.keep_voids = true;
    report = compute_roughness(file.base, d, o, thresholds);
    report.warnings.insert(report.warnings.begin(), warnings.begin(), warnings.end());
  }

  // The per-void arrays, layer after layer, bottom first.
  std::size_t nv = 0;
  for (const auto& l : report.voids) nv += l.voids.n_voids();
  std::vector<double> ra(nv), w(nv), size(nv);
  std::vector<int> layer(nv);
  std::vector<long long> vertices(nv * Dim);
  const std::size_t first_particle_layer = report.layers.size() - report.voids.size();
  std::size_t at = 0;
  for (std::size_t j = 0; j < report.voids.size(); ++j) {
    const auto& l = report.voids[j];
    const int index = report.layers[first_particle_layer + j].index;
    for (std::size_t v = 0; v < l.voids.n_voids(); ++v, ++at) {
      ra[at] = l.roughness[v];
      w[at] = l.weight[v];
      size[at] = l.voids.size[v];
      layer[at] = index;
      for (int k = 0; k < Dim; ++k) vertices[at * Dim + k] = l.particles[static_cast<std::size_t>(l.voids.vertices[v][k])];
    }
  }
  std::vector<int> particle_layer(report.particle_layer.begin(), report.particle_layer.end());
  const auto n_voids = static_cast<py::ssize_t>(nv);
  py::dict out;
  out["json"] = roughness_json(report, &file.source);
  out["Ra_ij"] = owning_array(std::move(ra), {n_voids});
  out["w_ij"] = owning_array(std::move(w), {n_voids});
  out["area_ij"] = owning_array(std::move(size), {n_voids});
  out["layer_ij"] = owning_array(std::move(layer), {n_voids});
  out["void_particles"] = owning_array(std::move(vertices), {n_voids, Dim});
  out["particle_layer"] = owning_array(std::move(particle_layer), {static_cast<py::ssize_t>(particle_layer.size())});
  out["warnings"] = report.warnings;
  return out;
}

template <int Dim>
py::dict read_base_of(const std::string& path, const std::vector<std::string>& words) {
  po::options_description opts;
  options::add_base_file_options(opts);
  const po::variables_map vm = parse_words(opts, words);
  const BaseReadOptions reading = options::base_read_options(vm);
  BaseFile<Dim> file;
  {
    py::gil_scoped_release unlocked;
    file = read_base_file<Dim>(path, reading);
  }
  py::dict out = base_arrays(file.base);
  if (!file.has_box) out["box"] = py::none();
  out["source"] = base_source_json(file.source);
  out["warnings"] = file.source.warnings;
  return out;
}

template <int Dim>
void write_base_of(const std::string& path, const py::handle& centres, const py::handle& diameters, const py::handle& box,
                const std::optional<std::string>& vertical, const std::optional<double>& wall, const py::handle& labels,
                const std::string& format, const std::optional<double>& phi,
                const std::optional<std::string>& critical, double delta) {
  const ParticleFormat out_format = output_format(path, parse_particle_format(format, "format"), "path");
  if (out_format == ParticleFormat::vtk && !phi)
    throw py::value_error("write_base: a .vtp base carries each particle's layer and R_a: give phi");
  ParticleTable table = table_of<Dim>(centres, diameters, box, wall, labels);
  if (critical) table.critical = CriticalModel{parse_critical_kind(*critical, "critical"), delta};
  py::gil_scoped_release unlocked;
  BaseFile<Dim> file = base_from_table<Dim>(std::move(table), axis_options(vertical));
  if (out_format == ParticleFormat::csv) write_base_csv(file.base, path);
  if (out_format == ParticleFormat::lammps_data) write_lammps_data(file.base, path);
  if (out_format == ParticleFormat::vtk) {
    std::vector<std::string> warnings;
    const double d = check_base(file.base, false, warnings);
    RoughnessOptions o = roughness_options_for(file.base, *phi);
    o.keep_voids = true;
    write_base_vtp(file.base, compute_roughness(file.base, d, o, load_slip_thresholds()), path);
  }
}

template <int Dim>
py::dict generate_base_of(const std::string& type, const std::vector<std::string>& words, const std::string& thresholds) {
  BaseRequest request;
  po::options_description opts;
  options::add_request_options<Dim>(opts);
  options::read_request_options<Dim>(parse_words(opts, words), request);
  request.type = parse_base_type<Dim>(type);
  GeneratedBase<Dim> g;
  RoughnessReport<Dim> report;
  {
    py::gil_scoped_release unlocked;
    g = generate_base<Dim>(request);
    report = measure_base(g, load_slip_thresholds(thresholds));
  }
  py::dict out = base_arrays(g.base);
  out["report"] = base_json(g, report);
  out["warnings"] = report.warnings;
  return out;
}

std::string profile_base_of(const std::string& type, const std::vector<std::string>& words,
                            const std::string& thresholds) {
  BaseRequest request;
  po::options_description opts;
  options::add_request_options<2>(opts);
  options::read_request_options<2>(parse_words(opts, words), request);
  request.type = parse_base_type<2>(type);
  return profile_base_report(request, load_slip_thresholds(thresholds)).json;
}

template <int Dim>
std::string bounds_of(double phi, const std::string& convention) {
  if (!(phi > 0.0) || !std::isfinite(phi)) throw py::value_error("phi: must be positive, got " + std::to_string(phi));
  return bounds_json(roughness_bounds<Dim>(phi, parse_convention(convention, "convention")));
}

/// One function of the module for both dimensions: `dim` picks the instance.
template <class F2, class F3>
auto by_dim(int dim, F2&& f2, F3&& f3) {
  if (dim == 2) return f2();
  if (dim == 3) return f3();
  throw py::value_error("dim: expected 2 or 3, got " + std::to_string(dim));
}

}  // namespace

}  // namespace dem::python

PYBIND11_MODULE(_core, m) {
  using namespace dem;
  using namespace dem::python;
  m.doc() = "Compiled core of base_roughness (use the functions of the package, not these)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const SimulationError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const OutOfMemoryError& e) {
      PyErr_SetString(PyExc_MemoryError, e.what());
    }
  });
  m.def(
      "roughness",
      [](int dim, const py::handle& centres, const py::handle& diameters, const py::handle& box, double phi,
         const std::optional<std::string>& vertical, const std::string& convention,
         const std::optional<std::string>& critical, double delta, const std::string& substrate,
         double layer_tolerance, const std::string& triangulation, bool mean_diameter, const std::string& thresholds,
         const std::optional<double>& wall, const py::handle& labels) {
        return by_dim(
            dim,
            [&] {
              return roughness_of<2>(centres, diameters, box, phi, vertical, convention, critical, delta, substrate,
                                  layer_tolerance, triangulation, mean_diameter, thresholds, wall, labels);
            },
            [&] {
              return roughness_of<3>(centres, diameters, box, phi, vertical, convention, critical, delta, substrate,
                                  layer_tolerance, triangulation, mean_diameter, thresholds, wall, labels);
            });
      },
      py::arg("dim"), py::arg("centres"), py::arg("diameters"), py::arg("box"), py::arg("phi"), py::arg("vertical"),
      py::arg("convention"), py::arg("critical"), py::arg("delta"), py::arg("substrate"), py::arg("layer_tolerance"),
      py::arg("triangulation"), py::arg("mean_diameter"), py::arg("thresholds"), py::arg("wall"), py::arg("labels"));
  m.def(
      "read_base",
      [](int dim, const std::string& path, const std::vector<std::string>& words) {
        return by_dim(dim, [&] { return read_base_of<2>(path, words); }, [&] { return read_base_of<3>(path, words); });
      },
      py::arg("dim"), py::arg("path"), py::arg("words"));
  m.def(
      "write_base",
      [](int dim, const std::string& path, const py::handle& centres, const py::handle& diameters,
         const py::handle& box, const std::optional<std::string>& vertical, const std::optional<double>& wall,
         const py::handle& labels, const std::string& format, const std::optional<double>& phi,
         const std::optional<std::string>& critical, double delta) {
        by_dim(
            dim,
            [&] { write_base_of<2>(path, centres, diameters, box, vertical, wall, labels, format, phi, critical, delta); },
            [&] { write_base_of<3>(path, centres, diameters, box, vertical, wall, labels, format, phi, critical, delta); });
      },
      py::arg("dim"), py::arg("path"), py::arg("centres"), py::arg("diameters"), py::arg("box"), py::arg("vertical"),
      py::arg("wall"), py::arg("labels"), py::arg("format"), py::arg("phi"), py::arg("critical"), py::arg("delta"));
  m.def(
      "generate_base",
      [](int dim, const std::string& type, const std::vector<std::string>& words, const std::string& thresholds) {
        return by_dim(
            dim, [&] { return generate_base_of<2>(type, words, thresholds); },
            [&] { return generate_base_of<3>(type, words, thresholds); });
      },
      py::arg("dim"), py::arg("type"), py::arg("words"), py::arg("thresholds"));
  m.def("profile_base", &profile_base_of, py::arg("type"), py::arg("words"), py::arg("thresholds"));
  m.def(
      "bounds",
      [](int dim, double phi, const std::string& convention) {
        return by_dim(dim, [&] { return bounds_of<2>(phi, convention); }, [&] { return bounds_of<3>(phi, convention); });
      },
      py::arg("dim"), py::arg("phi"), py::arg("convention"));
  m.def("phi_0", &phi_0);
  m.def(
      "slip_class",
      [](double ra, const std::string& thresholds) {
        if (!std::isfinite(ra)) throw py::value_error("Ra: must be finite");
        return to_string(classify_ra(ra, load_slip_thresholds(thresholds)));
      },
      py::arg("ra"), py::arg("thresholds"));
  m.def(
      "thresholds",
      [](const std::string& path) {
        const SlipThresholds t = load_slip_thresholds(path);
        py::dict out;
        out["Ra_slip_below"] = t.slip_below;
        out["Ra_non_slip_from"] = t.non_slip_from;
        out["Rp_non_slip_above"] = t.rp_non_slip_above;
        out["source"] = t.source;
        return out;
      },
      py::arg("path"));
  m.def("data_directory", &data_directory);
  m.def("set_data_directory", &set_data_directory, py::arg("path"));
  m.attr("__version__") = DEM_VERSION;
}
