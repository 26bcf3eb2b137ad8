// The compiled part of the Python package `ringtwist` (python/ringtwist/__init__.py wraps it):
// ring cases, area matrices, ring positions, engine cases, cycles, maps, the verification table
// and pictures, with results as numpy arrays in SI units (units in the names). docs/python.md.
//
// Every solve runs with the GIL released (Python threads run meanwhile; two solves from two
// threads run at once). Pictures keep the GIL: VTK and OSMesa are driven from one thread at a
// time. Errors: bad input (a case-file or keyword field, a grid, a map range) raises
// ringtwist.InputError (a ValueError) with the C++ message; a failed solve raises
// ringtwist.SolveError (a RuntimeError).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/file_output.hpp"
#include "fea/error.hpp"
#include "io/cycle_output.hpp"
#include "io/engine_case_file.hpp"
#include "io/point_json.hpp"
#include "io/ring_case_file.hpp"
#include "io/ring_position_io.hpp"
#include "io/study_case_file.hpp"
#include "io/toml_reader.hpp"
#include "io/verification_json.hpp"
#include "mesh/area_matrix.hpp"
#include "mesh/ring_case.hpp"
#include "mesh/ring_model.hpp"
#include "ringgas/cycle_solver.hpp"
#include "ringgas/ode_integrator.hpp"
#include "studies/area_library.hpp"
#include "studies/engine_map.hpp"
#include "studies/operating_point.hpp"
#include "studies/optimisation.hpp"
#include "verify/run_all.hpp"
#include "viz/groove_snapshot.hpp"
#include "viz/image.hpp"
#include "viz/ring_view_3d.hpp"

namespace py = pybind11;
using namespace ringtwist;

namespace {

using Array = py::array_t<double>;

// A 1-D float64 array holding a copy of v.
Array array1(const std::vector<double>& v) {
  Array a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(double));
  return a;
}

// An (n, m) array of rows (the matrices are stored as rows: one copy into contiguous memory).
template <typename T, typename Out = T>
py::array_t<Out> array2(const std::vector<std::vector<T>>& rows, std::size_t cols) {
  py::array_t<Out> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(cols)});
  auto w = a.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < cols; ++j)
      w(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = static_cast<Out>(rows[i][j]);
  return a;
}

std::vector<double> to_vector(const py::object& o, const char* what) {
  const Array a = Array::ensure(o);
  if (!a || a.ndim() != 1)
    throw std::invalid_argument(std::string(what) + ": expected a 1-D sequence of numbers");
  return std::vector<double>(a.data(), a.data() + a.size());
}

// nlohmann JSON -> Python objects through the json module (exact: doubles round-trip).
py::object from_json(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::dict section_properties(const mesh::RingCase& c) {
  const mesh::CrossSection s = mesh::make_cross_section(c.section);
  mesh::RingSectionProperties p;
  {
    py::gil_scoped_release release;
    p = mesh::compute_section_properties(s, c.material.poisson_ratio, c.material.density_kg_m3);
  }
  py::dict d;
  d["area_m2"] = p.moments.area_m2;
  d["centroid_r_m"] = p.moments.centroid.x();
  d["centroid_z_m"] = p.moments.centroid.y();
  d["I_rr_m4"] = p.moments.I_rr_m4;
  d["I_zz_m4"] = p.moments.I_zz_m4;
  d["I_rz_m4"] = p.moments.I_rz_m4;
  d["principal_angle_rad"] = p.principal.angle_rad;
  d["I1_m4"] = p.principal.I1_m4;
  d["I2_m4"] = p.principal.I2_m4;
  d["J_m4"] = p.J_m4;
  d["J_estimated_rel_error"] = p.J_estimated_rel_error;
  d["shear_coefficient"] = p.shear_coefficient;
  d["shear_area_m2"] = p.shear_area_m2;
  d["mass_per_length_kg_per_m"] = p.mass_per_length_kg_per_m;
  d["radial_width_m"] = s.radial_width_m;
  d["height_m"] = s.height_m;
  std::vector<double> r, z;
  for (const auto& q : s.polygon) {
    r.push_back(q.x());
    z.push_back(q.y());
  }
  d["polygon_r_m"] = array1(r);
  d["polygon_z_m"] = array1(z);
  return d;
}

// position_json (`ringtwist position --json`) with the sections as arrays.
// static_twist_mean_rad: the seated ring's (RingModel::seat), static_twist_free_mean_rad the
// free inserted ring's, as in areas.json.
py::dict position_dict(mesh::RingModel& model, const mesh::RingPosition& p) {
  nlohmann::json j = io::position_json(p);
  std::map<std::string, std::vector<double>> columns;
  std::map<std::string, std::vector<bool>> flags;  // e.g. liner_contact: numpy bool arrays
  for (const nlohmann::json& section : j["sections"])
    for (const auto& [key, value] : section.items()) {
      if (value.is_boolean())
        flags[key].push_back(value.get<bool>());
      else
        columns[key].push_back(value.get<double>());
    }
  j.erase("sections");
  py::dict d = from_json(j);
  for (const auto& [key, values] : columns) d[py::str(key)] = array1(values);
  for (const auto& [key, values] : flags) {
    py::array_t<bool> a(static_cast<py::ssize_t>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = values[i];
    d[py::str(key)] = a;
  }
  d["mean_twist_rad"] = model.mean_twist_rad(p);
  model.reset_solver_state();  // the seated state as the area sweep computes it
  d["static_twist_mean_rad"] = model.mean_twist_rad(model.seat());
  d["static_twist_free_mean_rad"] = model.mean_twist_rad(model.inserted());
  return d;
}

// An engine case as loaded (area matrices shared with its copies).
struct Engine {
  ringgas::EngineCase e;
};

py::array_t<std::uint8_t> image_array(const viz::Image& im) {
  py::array_t<std::uint8_t> a({im.height, im.width, 3});
  std::memcpy(a.mutable_data(), im.rgb.data(), im.rgb.size());
  return a;
}

void write_file(const std::string& path, const std::string& bytes) {
  write_file_atomically(path, bytes);
}

}  // namespace

PYBIND11_MODULE(_ringtwist, m) {
  m.doc() = "ringtwist: piston rings in their grooves (FE) and the gas / ring cycle";

  static py::exception<io::CaseFileError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<fea::SolverError> solve_error(m, "SolveError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::CaseFileError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const std::invalid_argument& e) {  // mesh::CaseError, validate(), grids
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const fea::ModelError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const fea::MechanismError& e) {
      PyErr_SetString(solve_error.ptr(), e.what());
    } catch (const fea::ContactError& e) {
      PyErr_SetString(solve_error.ptr(), e.what());
    } catch (const fea::SolverError& e) {
      PyErr_SetString(solve_error.ptr(), e.what());
    } catch (const ringgas::OdeError& e) {
      PyErr_SetString(solve_error.ptr(), e.what());
    }
  });

  // --- ring cases -------------------------------------------------------------------------
  py::class_<mesh::RingCase>(m, "RingCase",
                             "One ring in its groove (SI units; a case file converts from mm, "
                             "GPa, deg). Build with RingCase.load(path) or RingCase(**keywords).")
      .def(py::init([](const py::kwargs& keywords) {
             // The keywords become a case file (ringtwist/_keywords.py): one reader, one set of
             // checks and messages.
             return py::module_::import("ringtwist")
                 .attr("_ring_case_from_keywords")(**keywords)
                 .cast<mesh::RingCase>();
           }),
           "A ring case from keywords: the case-file fields with their units in their names "
           "(radial_width_mm=3.7, height_mm=1.5, ..., docs/python.md).")
      .def_static(
          "load", [](const std::string& path) { return io::read_ring_case(path); }, py::arg("path"),
          "Reads and validates a ring case file (TOML, docs/case_files.md).")
      .def_static(
          "from_toml",
          [](const std::string& text, const std::string& source) {
            return io::read_ring_case_document(source, io::parse_toml_text(text, source));
          },
          py::arg("text"), py::arg("source") = "<string>",
          "Reads a ring case from TOML text; `source` names it in messages.")
      .def("copy", [](const mesh::RingCase& c) { return c; })
      .def("__copy__", [](const mesh::RingCase& c) { return c; })
      .def("__deepcopy__", [](const mesh::RingCase& c, py::object) { return c; })
      .def(
          "validate", [](const mesh::RingCase& c) { mesh::validate(c); },
          "Raises InputError naming the field if the case is not physically valid.")
      .def_readwrite("name", &mesh::RingCase::name)
      .def_readwrite("tangential_force_N", &mesh::RingCase::tangential_force_N)
      .def_readwrite("bore_diameter_m", &mesh::RingCase::bore_diameter_m)
      .def_readwrite("end_gap_m", &mesh::RingCase::end_gap_m)
      .def_property(
          "radial_width_m", [](const mesh::RingCase& c) { return c.section.radial_width_m; },
          [](mesh::RingCase& c, double v) { c.section.radial_width_m = v; })
      .def_property(
          "height_m", [](const mesh::RingCase& c) { return c.section.height_m; },
          [](mesh::RingCase& c, double v) { c.section.height_m = v; })
      .def_property(
          "youngs_modulus_Pa", [](const mesh::RingCase& c) { return c.material.youngs_modulus_Pa; },
          [](mesh::RingCase& c, double v) { c.material.youngs_modulus_Pa = v; })
      .def_property(
          "poisson_ratio", [](const mesh::RingCase& c) { return c.material.poisson_ratio; },
          [](mesh::RingCase& c, double v) { c.material.poisson_ratio = v; })
      .def_property(
          "density_kg_m3", [](const mesh::RingCase& c) { return c.material.density_kg_m3; },
          [](mesh::RingCase& c, double v) { c.material.density_kg_m3 = v; })
      .def_property(
          "groove_height_m", [](const mesh::RingCase& c) { return c.groove.height_m; },
          [](mesh::RingCase& c, double v) { c.groove.height_m = v; })
      .def_property(
          "groove_root_diameter_m",
          [](const mesh::RingCase& c) { return c.groove.root_diameter_m; },
          [](mesh::RingCase& c, double v) { c.groove.root_diameter_m = v; })
      .def_property(
          "upper_flank_tilt_rad",
          [](const mesh::RingCase& c) { return c.groove.upper_flank_tilt_rad; },
          [](mesh::RingCase& c, double v) { c.groove.upper_flank_tilt_rad = v; })
      .def_property(
          "lower_flank_tilt_rad",
          [](const mesh::RingCase& c) { return c.groove.lower_flank_tilt_rad; },
          [](mesh::RingCase& c, double v) { c.groove.lower_flank_tilt_rad = v; })
      .def_property(
          "sections", [](const mesh::RingCase& c) { return c.model.sections; },
          [](mesh::RingCase& c, int v) { c.model.sections = v; })
      .def_property(
          "axial_force_grid_N",
          [](const mesh::RingCase& c) { return array1(c.axial_force_grid_N); },
          [](mesh::RingCase& c, const py::object& v) {
            c.axial_force_grid_N = to_vector(v, "axial_force_grid_N");
          })
      .def_property(
          "twisting_moment_grid_Nm",
          [](const mesh::RingCase& c) { return array1(c.twisting_moment_grid_Nm); },
          [](mesh::RingCase& c, const py::object& v) {
            c.twisting_moment_grid_Nm = to_vector(v, "twisting_moment_grid_Nm");
          })
      .def_property_readonly("side_clearance_m",
                             [](const mesh::RingCase& c) { return mesh::side_clearance_m(c); })
      .def("section_properties", &section_properties,
           "Area, centroid, second moments, principal axes, torsion constant, shear area, "
           "mass per length of the section (SI), and its polygon.")
      .def("__repr__",
           [](const mesh::RingCase& c) { return "<ringtwist.RingCase '" + c.name + "'>"; });

  m.def(
      "areas",
      [](const mesh::RingCase& case_, const py::object& forces, const py::object& moments,
         int threads) {
        mesh::RingCase c = case_;
        if (!forces.is_none()) c.axial_force_grid_N = to_vector(forces, "forces_N");
        if (!moments.is_none()) c.twisting_moment_grid_Nm = to_vector(moments, "moments_Nm");
        mesh::AreaMatrices a;
        {
          py::gil_scoped_release release;
          a = mesh::compute_area_matrices(c, threads);
        }
        const std::size_t nm = a.twisting_moment_Nm.size();
        py::dict d;
        d["axial_force_N"] = array1(a.axial_force_N);
        d["twisting_moment_Nm"] = array1(a.twisting_moment_Nm);
        d["area_above_m2"] = array2(a.area_above_m2, nm);
        d["area_below_m2"] = array2(a.area_below_m2, nm);
        d["floating"] = array2<char, bool>(a.floating, nm);
        d["side_clearance_m"] = a.side_clearance_m;
        d["throat_circumference_m"] = a.throat_circumference_m;
        d["static_twist_mean_rad"] = a.static_twist_mean_rad;
        d["static_twist_free_mean_rad"] = a.static_twist_free_mean_rad;
        d["static_twist_theta_rad"] = array1(a.static_twist_theta_rad);
        d["static_twist_rad"] = array1(a.static_twist_rad);
        d["static_twist_free_rad"] = array1(a.static_twist_free_rad);
        d["contact_iterations"] = a.contact_iterations;
        return d;
      },
      py::arg("case"), py::arg("forces_N") = py::none(), py::arg("moments_Nm") = py::none(),
      py::arg("threads") = 0,
      "Area matrices over forces_N x moments_Nm (default: the case's grid): area_*[i, j] at "
      "force i, moment j. threads <= 0: all cores; the same bits for any thread count.");

  m.def(
      "position",
      [](const mesh::RingCase& c, double F, double M) {
        std::unique_ptr<mesh::RingModel> model;
        mesh::RingPosition p;
        {
          py::gil_scoped_release release;
          model = std::make_unique<mesh::RingModel>(c);
          p = model->solve(F, M);
        }
        return position_dict(*model, p);
      },
      py::arg("case"), py::arg("force_N"), py::arg("moment_Nm"),
      "The ring's position for one load pair: per-section arrays (theta_rad, twist_rad, ...) "
      "and the flow areas.");

  m.def(
      "inserted",
      [](const mesh::RingCase& c) {
        std::unique_ptr<mesh::RingModel> model;
        {
          py::gil_scoped_release release;
          model = std::make_unique<mesh::RingModel>(c);
        }
        return position_dict(*model, model->inserted());
      },
      py::arg("case"),
      "The ring as inserted in its groove under its tension alone (the free ring's static "
      "twist), like position() without set loads.");

  m.def(
      "seated",
      [](const mesh::RingCase& c) {
        std::unique_ptr<mesh::RingModel> model;
        mesh::RingPosition p;
        {
          py::gil_scoped_release release;
          model = std::make_unique<mesh::RingModel>(c);
          p = model->seat();
        }
        return position_dict(*model, p);
      },
      py::arg("case"),
      "The ring seated on its lower flank by a line load at its lowest corner (the seated "
      "static twist: docs/model.md), as a position() dict.");

  // --- engines ------------------------------------------------------------------------------
  py::class_<Engine>(m, "EngineCase", "An engine operating point with its ring pack.")
      .def_static(
          "load",
          [](const std::string& path, int threads) {
            Engine out;
            py::gil_scoped_release release;
            studies::AreaLibrary library(threads);
            out.e = io::load_engine_case(path, library);
            return out;
          },
          py::arg("path"), py::arg("threads") = 0,
          "Reads an engine case and completes it (area matrices of twist-mode rings, ring "
          "masses); threads for the area sweeps (<= 0: all cores).")
      .def("copy", [](const Engine& e) { return e; })
      .def("__copy__", [](const Engine& e) { return e; })
      .def_property_readonly("name", [](const Engine& e) { return e.e.name; })
      .def_property_readonly("ring_names",
                             [](const Engine& e) {
                               std::vector<std::string> v;
                               for (const auto& r : e.e.rings) v.push_back(r.name);
                               return v;
                             })
      .def_property_readonly("bore_m", [](const Engine& e) { return e.e.bore_m; })
      .def_property_readonly("lubricated", [](const Engine& e) { return e.e.lubrication.enabled; })
      .def_property_readonly(
          "chamber_source",
          [](const Engine& e) { return std::string(e.e.chamber.measured ? "trace" : "model"); })
      .def_property(
          "speed_rpm", [](const Engine& e) { return e.e.speed_rpm; },
          [](Engine& e, double v) { e.e.speed_rpm = v; })
      .def_property(
          "manifold_pressure_Pa", [](const Engine& e) { return e.e.manifold_pressure_Pa; },
          [](Engine& e, double v) { e.e.manifold_pressure_Pa = v; })
      .def_property(
          "manifold_vacuum_inHg",
          [](const Engine& e) { return studies::vacuum_inHg(e.e.manifold_pressure_Pa); },
          [](Engine& e, double v) {
            e.e.manifold_pressure_Pa = ringgas::manifold_pressure_from_vacuum_Pa(v);
          })
      .def(
          "ring",
          [](const Engine& e, std::size_t k) {
            if (k >= e.e.rings.size()) throw py::index_error("ring index out of range");
            return e.e.rings[k].ring;
          },
          py::arg("index"), "The ring case of ring `index` (top first).")
      .def("__repr__", [](const Engine& e) { return "<ringtwist.EngineCase '" + e.e.name + "'>"; });

  m.def(
      "_cycle",
      [](const Engine& engine) {
        ringgas::CycleResult r;
        io::CycleColumns cols;
        nlohmann::json summary;
        {
          py::gil_scoped_release release;
          const auto t0 = std::chrono::steady_clock::now();
          r = ringgas::run_cycles(engine.e);
          const double seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          cols = io::cycle_columns(engine.e, r);
          summary = io::cycle_summary_json(engine.e, r, seconds);
        }
        py::dict traces;
        for (std::size_t k = 0; k < cols.names.size(); ++k)
          traces[py::str(cols.names[k])] = array1(cols.values[k]);
        return py::make_tuple(traces, from_json(summary));
      },
      py::arg("engine"));

  m.def(
      "_map",
      [](const Engine& engine, const py::object& speeds, const py::object& vacuums, int threads,
         bool warm_start) {
        studies::MapGrid grid{to_vector(speeds, "speeds_rpm"), to_vector(vacuums, "vacuums_inHg")};
        studies::MapResult r;
        {
          py::gil_scoped_release release;
          studies::validate(grid);
          studies::MapOptions o;
          o.threads = threads;
          o.warm_start = warm_start;
          r = studies::run_map(engine.e, grid, o);
        }
        const std::size_t ns = grid.speeds_rpm.size(), nv = grid.vacuums_inHg.size(),
                          nr = r.ring_names.size();
        auto field = [&](auto value) {
          py::array_t<double> a({static_cast<py::ssize_t>(ns), static_cast<py::ssize_t>(nv)});
          auto w = a.mutable_unchecked<2>();
          for (std::size_t i = 0; i < ns; ++i)
            for (std::size_t j = 0; j < nv; ++j)
              w(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = value(r.at(i, j));
          return a;
        };
        auto ring_field = [&](auto value) {
          py::array_t<double> a({static_cast<py::ssize_t>(ns), static_cast<py::ssize_t>(nv),
                                 static_cast<py::ssize_t>(nr)});
          auto w = a.mutable_unchecked<3>();
          for (std::size_t i = 0; i < ns; ++i)
            for (std::size_t j = 0; j < nv; ++j)
              for (std::size_t k = 0; k < nr; ++k) {
                const studies::PointResult& p = r.at(i, j);
                w(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j),
                  static_cast<py::ssize_t>(k)) = p.ok ? value(p.rings[k]) : 0.0;
              }
          return a;
        };
        py::dict d;
        d["speed_rpm"] = array1(grid.speeds_rpm);
        d["manifold_vacuum_inHg"] = array1(grid.vacuums_inHg);
        d["ring_names"] = r.ring_names;
        d["volume_names"] = r.volume_names;
        d["ok"] = field([](const studies::PointResult& p) { return p.ok ? 1.0 : 0.0; });
        d["converged"] =
            field([](const studies::PointResult& p) { return p.converged ? 1.0 : 0.0; });
        d["cycles"] = field([](const studies::PointResult& p) { return double(p.cycles); });
        d["blowby_kg_per_cycle"] =
            field([](const studies::PointResult& p) { return p.blowby_kg_per_cycle; });
        d["blowby_L_per_min"] =
            field([](const studies::PointResult& p) { return p.blowby_L_per_min; });
        d["backflow_kg_per_cycle"] =
            field([](const studies::PointResult& p) { return p.backflow_kg_per_cycle; });
        d["intake_air_kg_per_cycle"] =
            field([](const studies::PointResult& p) { return p.intake_air_kg_per_cycle; });
        d["blowby_per_intake_air"] =
            field([](const studies::PointResult& p) { return p.blowby_per_intake_air; });
        d["backflow_per_intake_air"] =
            field([](const studies::PointResult& p) { return p.backflow_per_intake_air; });
        d["peak_chamber_pressure_Pa"] =
            field([](const studies::PointResult& p) { return p.peak_chamber_pressure_Pa; });
        d["collapse_deg"] =
            ring_field([](const studies::RingPointResult& q) { return q.collapse_deg; });
        d["lower_flank_fraction"] =
            ring_field([](const studies::RingPointResult& q) { return q.lower_fraction; });
        d["upper_flank_fraction"] =
            ring_field([](const studies::RingPointResult& q) { return q.upper_fraction; });
        d["between_flanks_fraction"] =
            ring_field([](const studies::RingPointResult& q) { return q.between_fraction; });
        py::list errors, points;
        for (const studies::PointResult& p : r.points) {
          errors.append(p.error);
          points.append(from_json(io::point_json(p, r.ring_names, r.volume_names)));
        }
        d["errors"] = errors;
        d["points"] = points;
        d["failed_points"] = r.failed;
        d["not_converged_points"] = r.not_converged;
        return d;
      },
      py::arg("engine"), py::arg("speeds_rpm"), py::arg("vacuums_inHg"), py::arg("threads") = 0,
      py::arg("warm_start") = true);

  m.def(
      "_optimise",
      [](const std::string& study_file, int threads, int max_evaluations) {
        io::StudyCase sc = io::read_study_case(study_file);
        studies::OptimisationStudy& st = sc.study;
        if (max_evaluations > 0) st.optimiser.max_evaluations = max_evaluations;
        studies::validate(st);
        studies::OptimisationResult r;
        {
          py::gil_scoped_release release;
          studies::AreaLibrary library(threads);
          studies::OptimisationOptions o;
          o.threads = threads;
          r = studies::run_optimisation(st, library, o);
        }
        const std::size_t ne = r.history.size(), nv = st.variables.size();
        py::array_t<double> x({static_cast<py::ssize_t>(ne), static_cast<py::ssize_t>(nv)});
        py::array_t<double> g(static_cast<py::ssize_t>(ne));
        auto xw = x.mutable_unchecked<2>();
        auto gw = g.mutable_unchecked<1>();
        for (std::size_t i = 0; i < ne; ++i) {
          gw(static_cast<py::ssize_t>(i)) = r.history[i].objective;
          for (std::size_t k = 0; k < nv; ++k)
            xw(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = r.history[i].x_m[k];
        }
        py::list vars;
        for (std::size_t k = 0; k < nv; ++k) {
          const studies::DesignVariable& v = st.variables[k];
          py::dict d;
          d["name"] = studies::variable_label(st.engine, v);
          d["lower_m"] = v.lower_m;
          d["upper_m"] = v.upper_m;
          d["initial_m"] = r.initial().x_m[k];
          d["optimum_m"] = r.best().x_m[k];
          vars.append(d);
        }
        py::dict d;
        d["study"] = st.name;
        d["variables"] = vars;
        d["initial_G"] = r.initial().objective;
        d["final_G"] = r.best().objective;
        d["evaluations"] = r.evaluations;
        d["stop_reason"] = r.stop_reason;
        d["history_x_m"] = x;
        d["history_G"] = g;
        return d;
      },
      py::arg("study_file"), py::arg("threads") = 0, py::arg("max_evaluations") = 0);

  m.def(
      "verify",
      [] {
        std::vector<verify::CaseResult> rows;
        {
          py::gil_scoped_release release;
          rows = verify::run_all_cases();
        }
        return from_json(io::verification_json(rows)["cases"]);
      },
      "The closed-form verification problems of the FE solver: one dict per row.");

  // --- pictures (off-screen on OSMesa: viz/offscreen_gl.cpp, docs/python.md) ------------------
  m.def(
      "_render_groove",
      [](const mesh::RingCase& c, double F, double M, const std::string& path, int width,
         int height, const std::vector<double>& theta, const std::string& title) {
        viz::SnapshotRing ring;
        {
          py::gil_scoped_release release;
          mesh::RingModel model(c);
          const mesh::RingPosition p = model.solve(F, M);
          ring = viz::snapshot_ring(model, p, c.name);
        }
        viz::SnapshotOptions so;
        so.width = width;
        so.height = height;
        so.theta_rad = theta;
        so.title = title;
        const viz::Image im = viz::render_groove_snapshot({ring}, so);
        if (!path.empty()) write_file(path, viz::encode_png(im));
        return image_array(im);
      },
      py::arg("case"), py::arg("force_N"), py::arg("moment_Nm"), py::arg("path"), py::arg("width"),
      py::arg("height"), py::arg("theta_rad"), py::arg("title"));

  m.def(
      "_render_ring_3d",
      [](const mesh::RingCase& c, double F, double M, const std::string& path, int width,
         int height, const std::string& title) {
        viz::SnapshotRing ring;
        {
          py::gil_scoped_release release;
          mesh::RingModel model(c);
          const mesh::RingPosition p = model.solve(F, M);
          ring = viz::snapshot_ring(model, p, c.name);
        }
        viz::RingViewOptions ro;
        ro.width = width;
        ro.height = height;
        ro.title = title;
        const viz::Image im = viz::render_ring_3d(ring, ro);
        if (!path.empty()) write_file(path, viz::encode_png(im));
        return image_array(im);
      },
      py::arg("case"), py::arg("force_N"), py::arg("moment_Nm"), py::arg("path"), py::arg("width"),
      py::arg("height"), py::arg("title"));
}
