#pragma once
// bodymodel.TrackingModel and bodymodel.pose(): the poseable tracking model in Python.
#include <pybind11/numpy.h>

#include <memory>

#include "bindings.hpp"
#include "bodymodel/tracking/pose.hpp"

namespace bodymodel::python {

// The tracking model as Python's bodymodel.TrackingModel.
py::object wrapTrackingModel(tracking::TrackingModel model);

// The poses of `dof` ((8,) → (N, 3); (F, 8) → (F, N, 3)) with the scale a float, a
// (length, width, height) triple, or a body length in mm. The GIL is released while posing.
py::array_t<double> poseArray(const tracking::TrackingModel& model, const py::object& dof, const py::object& scale,
                              const py::object& lengthMm);

}  // namespace bodymodel::python
