// bodymodel.Model, Mesh and Surface: a built BodyModel seen from Python. Meshes are copied
// into read-only numpy arrays once, when the model is wrapped; the figures come from the same
// manifest text that writeOutputs writes, so Python and manifest.json never disagree.
#include "model.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bodymodel/exporters/outputs.hpp"
#include "bodymodel/recipe_options.hpp"
#include "bodymodel/tracking/model_from_build.hpp"
#include "tracking.hpp"

namespace bodymodel::python {
namespace {

// A numpy array of `rows` x `columns`, filled by `fill(row, column)`, then made read-only: the
// arrays are the model's, and changing them would not change what Model.write() writes.
template <typename T, typename Fill>
py::array_t<T> readOnlyArray(std::size_t rows, std::size_t columns, Fill fill) {
  py::array_t<T> array({rows, columns});
  auto cells = array.template mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c) cells(r, c) = fill(r, c);
  array.attr("flags").attr("writeable") = false;
  return array;
}

std::int64_t indexOrMinusOne(std::uint32_t index) { return index == Mesh::kNone ? -1 : static_cast<std::int64_t>(index); }

struct PyMesh {
  py::array_t<double> vertices;
  py::array_t<std::int64_t> faces;
  py::array_t<std::int64_t> triangles;
  py::object grid;  // (L, A) for grid meshes, None for the print mesh
};

PyMesh toPython(const Mesh& mesh, std::optional<GridMeshOptions> grid) {
  PyMesh out;
  out.vertices = readOnlyArray<double>(mesh.vertices.size(), 3, [&](std::size_t r, std::size_t c) { return mesh.vertices[r][c]; });
  out.faces = readOnlyArray<std::int64_t>(mesh.faces.size(), 4,
                                          [&](std::size_t r, std::size_t c) { return indexOrMinusOne(mesh.faces[r][c]); });
  // Quads split along a-c, as the mesh writers and the validation split them.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  triangles.reserve(mesh.triangleCount());
  for (const Mesh::Face& f : mesh.faces) {
    triangles.push_back({f[0], f[1], f[2]});
    if (!Mesh::isTriangle(f)) triangles.push_back({f[0], f[2], f[3]});
  }
  out.triangles = readOnlyArray<std::int64_t>(triangles.size(), 3, [&](std::size_t r, std::size_t c) { return triangles[r][c]; });
  out.grid = grid ? py::object(py::make_tuple(grid->stations, grid->around)) : py::object(py::none());
  return out;
}

struct PySurface {
  Handle(Geom_BSplineSurface) surface;
  std::vector<double> stations;
  int controlPointsAround = 0, controlPointsAlong = 0;
};

// Points S(u, v) for u and v broadcast against each other: an array of their shape + (3,).
py::array_t<double> evaluate(const PySurface& s, const py::object& u, const py::object& v) {
  const py::module_ numpy = py::module_::import("numpy");
  const py::tuple both = numpy.attr("broadcast_arrays")(numpy.attr("asarray")(u, "float64"), numpy.attr("asarray")(v, "float64"));
  using Dense = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Dense us = Dense::ensure(both[0]), vs = Dense::ensure(both[1]);  // broadcast views become dense copies
  if (!us || !vs) throw py::error_already_set();
  std::vector<py::ssize_t> shape(us.shape(), us.shape() + us.ndim());
  shape.push_back(3);
  py::array_t<double> points(shape);
  const double* uu = us.data();
  const double* vv = vs.data();
  double* out = points.mutable_data();
  const py::ssize_t n = us.size();
  py::ssize_t bad = -1;
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n && bad < 0; ++i) {
      if (!std::isfinite(uu[i]) || !(vv[i] >= 0.0 && vv[i] <= 1.0)) {
        bad = i;
        break;
      }
      const gp_Pnt p = s.surface->Value(uu[i], vv[i]);
      out[3 * i] = p.X();
      out[3 * i + 1] = p.Y();
      out[3 * i + 2] = p.Z();
    }
  }
  if (bad >= 0)
    throw py::value_error(fmt::format("Surface.evaluate: expected any finite u (periodic, period 1) and v in [0, 1] "
                                      "(snout 0, tail 1), found u = {}, v = {}",
                                      uu[bad], vv[bad]));
  return points;
}

class PyModel {
 public:
  PyModel(std::shared_ptr<const BodyModel> model, int threads)
      : model_(std::move(model)),
        threads_(threads),
        low_(toPython(model_->low.mesh, model_->low.grid)),
        high_(toPython(model_->high.mesh, model_->high.grid)),
        print_(toPython(model_->print.mesh.mesh, std::nullopt)),
        surface_{model_->surface.surface, model_->surface.stations, model_->surface.controlPointsAround,
                 model_->surface.controlPointsAlong} {}

  const BodyModel& model() const { return *model_; }
  const PyMesh& low() const { return low_; }
  const PyMesh& high() const { return high_; }
  const PyMesh& print() const { return print_; }
  const PySurface& surface() const { return surface_; }
  const GridMeshResult& grid(const std::string& mesh) const {
    if (mesh == "low") return model_->low;
    if (mesh == "high") return model_->high;
    throw py::value_error(fmt::format("mesh must be 'low' or 'high', found '{}'", mesh));
  }

  py::object manifest() const { return py::module_::import("json").attr("loads")(manifestJson(*model_)); }

  // Option key -> value as Python sees it (the option's TOML form read back); None when unset.
  py::dict recipe() const {
    const py::object loads = py::module_::import("tomllib").attr("loads");
    py::dict out;
    for (const RecipeOption& option : recipeOptions()) {
      const auto shown = option.show(model_->recipe);
      out[py::str(std::string(option.key))] = shown ? py::object(loads("value = " + *shown)["value"]) : py::object(py::none());
    }
    return out;
  }

  py::dict timings() const {
    py::dict out;
    for (const StageTiming& t : model_->timings) out[py::str(t.stage)] = t.milliseconds;
    return out;
  }

  std::vector<std::string> warnings() const {
    std::vector<std::string> out;
    for (const Warning& w : model_->warnings) out.push_back(w.str());
    return out;
  }

  std::vector<std::string> write(const std::filesystem::path& dir, std::optional<int> threads, bool force) const {
    WriteOptions options;
    options.threads = threads.value_or(threads_);
    options.force = force;
    if (options.threads < 0) throw py::value_error(fmt::format("write(): threads must be 0 (every core) or more, found {}", options.threads));
    const py::gil_scoped_release release;
    return writeOutputs(*model_, dir, options);
  }

 private:
  std::shared_ptr<const BodyModel> model_;
  int threads_;
  PyMesh low_, high_, print_;
  PySurface surface_;
};

}  // namespace

void bindModel(py::module_& module) {
  py::class_<PyMesh>(module, "Mesh",
                     "A polygon mesh of the body, in mm in the body frame (origin at the snout tip, +x toward the tail,\n"
                     "+z dorsal, +y the fish's right). Its arrays are read-only copies: .copy() one to change it.")
      .def_readonly("vertices", &PyMesh::vertices, "(N, 3) float64: vertex positions, mm")
      .def_readonly("faces", &PyMesh::faces,
                    "(F, 4) int64: vertex indices of each face, counter-clockwise seen from outside;\n"
                    "-1 in the last column for a triangle")
      .def_readonly("triangles", &PyMesh::triangles,
                    "(T, 3) int64: the faces as triangles, each quad a-b-c-d split into a-b-c and a-c-d\n"
                    "(as the mesh files and the validation split them)")
      .def_readonly("grid", &PyMesh::grid,
                    "(L, A): stations along and faces around of a grid mesh; None for the print mesh")
      .def("__repr__", [](const PyMesh& m) {
        const std::string grid = m.grid.is_none() ? "" : fmt::format(" {}x{}", m.grid[py::int_(0)].cast<int>(), m.grid[py::int_(1)].cast<int>());
        return fmt::format("<bodymodel.Mesh{}: {} vertices, {} faces>", grid, m.vertices.shape(0), m.faces.shape(0));
      });

  py::class_<PySurface>(module, "Surface",
                        "The NURBS body surface: one B-spline surface, periodic in u around the body (u = 0 at the\n"
                        "dorsal seam, toward the fish's right), v from the snout pole (0) to the tail pole (1).")
      .def("evaluate", &evaluate, py::arg("u"), py::arg("v"),
           "evaluate(u, v) -> points\n\n"
           "Surface points S(u, v), mm, body frame. u and v are numbers or arrays, broadcast against each other;\n"
           "the result has their broadcast shape + (3,). u is periodic (period 1); v must lie in [0, 1]\n"
           "(ValueError otherwise).")
      .def_readonly("stations", &PySurface::stations, "v of each digitized section, snout to tail")
      .def_property_readonly(
          "control_points", [](const PySurface& s) { return py::make_tuple(s.controlPointsAround, s.controlPointsAlong); },
          "(around, along): control points of the surface in u and v")
      .def("__repr__", [](const PySurface& s) {
        return fmt::format("<bodymodel.Surface: {}x{} control points, {} stations>", s.controlPointsAround, s.controlPointsAlong,
                           s.stations.size());
      });

  py::class_<PyModel>(module, "Model",
                      "A body model made by bodymodel.build(): the surface, the meshes, the fit and the manifest.\n"
                      "Everything is in mm in the body frame. write(folder) writes every output file.")
      .def_property_readonly("low", &PyModel::low, py::return_value_policy::reference_internal,
                             "Mesh: the low (tracking) grid mesh, 15x6 = 90 faces unless the recipe says otherwise")
      .def_property_readonly("high", &PyModel::high, py::return_value_policy::reference_internal,
                             "Mesh: the high (electrosensory) grid mesh, 70x22 = 1540 faces unless the recipe says otherwise")
      .def_property_readonly("print_mesh", &PyModel::print, py::return_value_policy::reference_internal,
                             "Mesh: the watertight triangle mesh for printing, within the chord tolerance of the surface")
      .def_property_readonly("surface", &PyModel::surface, py::return_value_policy::reference_internal,
                             "Surface: the NURBS body surface")
      .def_property_readonly(
          "quality", [](const PyModel& m) { return py::object(m.manifest()["quality"]); },
          "dict: the fit of the surface to every digitized point (rms_mm, max_mm, per curve, worst points) and\n"
          "the print mesh's and solid's figures, as in manifest.json")
      .def_property_readonly("manifest", &PyModel::manifest,
                             "dict: the manifest.json that write() writes (its 'write' timing 0 until written)")
      .def_property_readonly("warnings", &PyModel::warnings, "list of str: every stage's warnings, 'FILE:LINE: message'")
      .def_property_readonly("timings", &PyModel::timings, "dict: stage name -> milliseconds, in the order the stages started")
      .def_property_readonly(
          "body_length_mm", [](const PyModel& m) { return m.model().curves.bodyLengthMm; }, "float: snout tip to tail tip, mm")
      .def_property_readonly("recipe", &PyModel::recipe,
                             "dict: recipe key ('tolerances.print_mm') -> the value the model was built with; None when unset")
      .def("write", &PyModel::write, py::arg("folder"), py::arg("threads") = py::none(), py::arg("force") = false,
           "write(folder, threads=None, force=False) -> list of str\n\n"
           "Writes every output (grid meshes, print mesh, STEP/IGES solid, curves.json, manifest.json) into folder,\n"
           "all or nothing: the files move in only when every one was written. folder must be new, empty or an\n"
           "earlier output (force=True: any folder, whose other files are kept), and never one holding an input.\n"
           "Returns the paths written, relative to folder, manifest.json last. threads: as for build() (None: the\n"
           "build's).\n"
           "The GIL is released while writing.")
      .def(
          "tracking_model",
          [](const PyModel& m, const std::string& mesh) { return tracking::makeTrackingModel(m.model(), m.grid(mesh)); },
          py::arg("mesh") = "low",
          "tracking_model(mesh='low') -> TrackingModel\n\n"
          "The poseable tracking model of the low or high grid mesh (what tracking.json holds for the low one).")
      .def(
          "pose",
          [](const PyModel& m, const py::object& dof, const std::string& mesh, const py::object& scale, const py::object& lengthMm) {
            return poseArray(tracking::makeTrackingModel(m.model(), m.grid(mesh)), dof, scale, lengthMm);
          },
          py::arg("dof"), py::arg("mesh") = "low", py::arg("scale") = py::none(), py::arg("length_mm") = py::none(),
          "pose(dof, mesh='low', scale=None, length_mm=None) -> vertices\n\n"
          "The low or high grid mesh posed: dof (8,) gives (N, 3), (F, 8) gives (F, N, 3) vertices; see\n"
          "TrackingModel.pose.")
      .def("__repr__", [](const PyModel& m) {
        const BodyModel& b = m.model();
        return fmt::format("<bodymodel.Model '{}': body {:.1f} mm, low {}x{}, high {}x{}, print {} triangles>",
                           b.recipe.specimenName(), b.curves.bodyLengthMm, b.low.grid.stations, b.low.grid.around,
                           b.high.grid.stations, b.high.grid.around, b.print.mesh.mesh.faces.size());
      });
}

py::object wrapModel(std::shared_ptr<const BodyModel> model, int threads) {
  return py::cast(PyModel(std::move(model), threads));
}

}  // namespace bodymodel::python
