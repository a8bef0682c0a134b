// bodymodel.TrackingModel, bodymodel.tracking_model(path) and bodymodel.pose(tracking, dof):
// posing by the 8 DOF (docs/tracking.md) on numpy arrays.
#include "tracking.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "bodymodel/tracking/electrosensory.hpp"
#include "bodymodel/tracking/tracking_json.hpp"

namespace bodymodel::python {
namespace {

using tracking::TrackingModel;

py::array_t<double> points(const std::vector<Eigen::Vector3d>& p) {
  py::array_t<double> out({p.size(), std::size_t{3}});
  auto cells = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int c = 0; c < 3; ++c) cells(static_cast<py::ssize_t>(i), c) = p[i][c];
  return out;
}

tracking::Scale scaleOf(const TrackingModel& model, const py::object& scale, const py::object& lengthMm) {
  if (!lengthMm.is_none()) {
    if (!scale.is_none()) throw py::value_error("pose: give scale or length_mm, not both");
    const double length = lengthMm.cast<double>();
    if (!(length > 0)) throw py::value_error(fmt::format("pose: length_mm must be a positive length, found {}", length));
    return tracking::uniformScale(length / model.lengthMm);
  }
  if (scale.is_none()) return {};
  if (py::isinstance<py::float_>(scale) || py::isinstance<py::int_>(scale)) return tracking::uniformScale(scale.cast<double>());
  const auto axes = scale.cast<std::vector<double>>();
  if (axes.size() != 3) throw py::value_error(fmt::format("pose: scale must be a number or (length, width, height), found {} numbers", axes.size()));
  return {axes[0], axes[1], axes[2]};
}

const TrackingModel& modelOf(const py::object& tracking, std::optional<TrackingModel>& loaded) {
  if (py::isinstance<TrackingModel>(tracking)) return tracking.cast<const TrackingModel&>();
  if (py::isinstance<py::str>(tracking) || py::hasattr(tracking, "__fspath__")) {
    loaded = tracking::readTrackingJson(tracking.cast<std::filesystem::path>());
    return *loaded;
  }
  if (py::hasattr(tracking, "tracking_model")) {  // a Model: its low mesh
    loaded = tracking.attr("tracking_model")().cast<TrackingModel>();
    return *loaded;
  }
  throw py::type_error(fmt::format("pose: tracking must be a TrackingModel, a Model or the path of a tracking.json, found {}",
                                   std::string(py::str(tracking.get_type().attr("__name__")))));
}

}  // namespace

py::object wrapTrackingModel(TrackingModel model) { return py::cast(std::move(model)); }

py::array_t<double> poseArray(const TrackingModel& model, const py::object& dofIn, const py::object& scaleIn, const py::object& lengthMm) {
  using Dense = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Dense dof = Dense::ensure(dofIn);
  if (!dof) throw py::type_error("pose: dof must be an array of numbers of shape (8,) or (F, 8)");
  const bool single = dof.ndim() == 1;
  if (!(single || dof.ndim() == 2) || dof.shape(dof.ndim() - 1) != tracking::kDofCount)
    throw py::value_error(fmt::format("pose: dof must have shape (8,) or (F, 8) (x, y, z, yaw, pitch, roll, lateral, dv), "
                                      "found {}",
                                      std::string(py::str(dof.attr("shape")))));
  const tracking::Scale scale = scaleOf(model, scaleIn, lengthMm);
  const py::ssize_t fields = single ? 1 : dof.shape(0);
  const auto nodes = static_cast<py::ssize_t>(model.nodeCount());
  py::array_t<double> out = single ? py::array_t<double>({nodes, py::ssize_t{3}}) : py::array_t<double>({fields, nodes, py::ssize_t{3}});
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, tracking::kDofCount, Eigen::RowMajor>> rows(dof.data(), fields,
                                                                                                           tracking::kDofCount);
  const tracking::DofMatrix columns = rows;
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    tracking::poseFields(model, columns, scale, std::span<double>(data, static_cast<std::size_t>(fields * nodes * 3)));
  }
  return out;
}

void bindTracking(py::module_& module) {
  py::class_<TrackingModel>(module, "TrackingModel",
                            "The poseable tracking model (docs/tracking.md): a grid mesh of the body in the body frame\n"
                            "(mm; origin at the snout tip, +x toward the tail tip, +z dorsal, +y the fish's right), its\n"
                            "rings with their station x, the midline and the rigid anterior body. pose(dof) poses it.")
      .def_property_readonly("vertices", [](const TrackingModel& m) { return points(m.rest.vertices); },
                             "(N, 3) float64: the rest vertices, mm")
      .def_property_readonly(
          "faces",
          [](const TrackingModel& m) {
            py::array_t<std::int64_t> out({m.rest.faces.size(), std::size_t{4}});
            auto cells = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < m.rest.faces.size(); ++i)
              for (int c = 0; c < 4; ++c)
                cells(static_cast<py::ssize_t>(i), c) = m.rest.faces[i][c] == Mesh::kNone ? -1 : m.rest.faces[i][c];
            return out;
          },
          "(F, 4) int64: the faces, -1 in the last column for a triangle")
      .def_property_readonly("grid", [](const TrackingModel& m) { return py::make_tuple(m.grid.stations, m.grid.around); },
                             "(L, A): stations along and faces around")
      .def_property_readonly("midline", [](const TrackingModel& m) { return points(m.midline); },
                             "(L+1, 3) float64: section centroids, snout pole, rings, tail pole; column 0 is each ring's station x")
      .def_readonly("length_mm", &TrackingModel::lengthMm, "float: x of the tail tip, mm (the snout is at x = 0)")
      .def_readonly("rigid_length_mm", &TrackingModel::rigidLengthMm, "float: the rigid anterior body, mm")
      .def(
          "pose",
          [](const TrackingModel& m, const py::object& dof, const py::object& scale, const py::object& lengthMm) {
            return poseArray(m, dof, scale, lengthMm);
          },
          py::arg("dof"), py::arg("scale") = py::none(), py::arg("length_mm") = py::none(),
          "pose(dof, scale=None, length_mm=None) -> vertices\n\n"
          "dof: (8,) or (F, 8) array of x, y, z (the snout, mm), yaw, pitch, roll (degrees), lateral, dv (tail tip\n"
          "bends, mm); gives (N, 3) or (F, N, 3) vertices. scale: a number, or (length, width, height); length_mm:\n"
          "scale uniformly to this body length instead. Order: scale, bends, rotation Rz(yaw) Ry(pitch) Rx(roll) about\n"
          "the snout, translation. Bad values raise bodymodel.Error; bad shapes ValueError.")
      .def(
          "tables",
          [](const TrackingModel& m, const py::object& posed) {
            std::vector<Eigen::Vector3d> vertices;
            if (!posed.is_none()) {
              using Dense = py::array_t<double, py::array::c_style | py::array::forcecast>;
              const Dense p = Dense::ensure(posed);
              if (!p || p.ndim() != 2 || p.shape(0) != static_cast<py::ssize_t>(m.nodeCount()) || p.shape(1) != 3)
                throw py::value_error(fmt::format("tables: posed must have shape ({}, 3)", m.nodeCount()));
              for (std::size_t i = 0; i < m.nodeCount(); ++i) vertices.emplace_back(p.at(i, 0), p.at(i, 1), p.at(i, 2));
            }
            const tracking::ElectrosensoryTables t = tracking::electrosensoryTables(m, vertices);
            const auto table = [](const std::vector<tracking::SurfaceSample>& rows) {
              py::array_t<double> out({rows.size(), std::size_t{9}});
              auto cells = out.mutable_unchecked<2>();
              for (std::size_t i = 0; i < rows.size(); ++i) {
                const auto& s = rows[i];
                const double values[9] = {s.position.x(), s.position.y(), s.position.z(), s.normal.x(), s.normal.y(),
                                          s.normal.z(),   s.areaMm2,      s.stationMm,    s.angleDeg};
                for (int c = 0; c < 9; ++c) cells(static_cast<py::ssize_t>(i), c) = values[c];
              }
              return out;
            };
            return py::make_tuple(table(t.faces), table(t.nodes));
          },
          py::arg("posed") = py::none(),
          "tables(posed=None) -> (faces, nodes)\n\n"
          "Electrosensory tables of the mesh at rest or with the (N, 3) posed vertices: two float64 arrays with the\n"
          "columns x, y, z, nx, ny, nz (unit outward normal), area_mm2, station_x_mm, angle_deg (body coordinates at\n"
          "rest: 0 dorsal, 90 the fish's right).")
      .def("__repr__", [](const TrackingModel& m) {
        return fmt::format("<bodymodel.TrackingModel {}x{}: {} nodes, body {:.1f} mm, rigid {:.1f} mm>", m.grid.stations,
                           m.grid.around, m.nodeCount(), m.lengthMm, m.rigidLengthMm);
      });

  module.def(
      "tracking_model", [](const std::filesystem::path& path) { return tracking::readTrackingJson(path); }, py::arg("path"),
      "tracking_model(path) -> TrackingModel\n\nReads a build's tracking.json.");
  module.def(
      "pose",
      [](const py::object& trackingIn, const py::object& dof, const py::object& scale, const py::object& lengthMm) {
        std::optional<TrackingModel> loaded;
        return poseArray(modelOf(trackingIn, loaded), dof, scale, lengthMm);
      },
      py::arg("tracking"), py::arg("dof"), py::arg("scale") = py::none(), py::arg("length_mm") = py::none(),
      "pose(tracking, dof, scale=None, length_mm=None) -> vertices\n\n"
      "tracking: a TrackingModel, a Model (its low mesh) or the path of a tracking.json. dof: (8,) gives (N, 3),\n"
      "(F, 8) gives (F, N, 3) vertices; see TrackingModel.pose.");
}

}  // namespace bodymodel::python
