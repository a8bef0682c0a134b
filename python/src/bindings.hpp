#pragma once
// The parts of the Python module `bodymodel`, each adding its names to the module.
#include <pybind11/pybind11.h>

namespace bodymodel::python {

namespace py = pybind11;

void bindErrors(py::module_& module);  // bodymodel.Error and the C++ exceptions it stands for
void bindModel(py::module_& module);   // Model, Mesh, Surface
void bindBuild(py::module_& module);   // bodymodel.build(inputs, **options)
void bindTracking(py::module_& module);  // TrackingModel, tracking_model(path), pose(tracking, dof)

}  // namespace bodymodel::python
