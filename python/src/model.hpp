#pragma once
// The Python view of a built body model (class bodymodel.Model).
#include <memory>

#include "bindings.hpp"
#include "bodymodel/body_model.hpp"

namespace bodymodel::python {

// A bodymodel.Model for a model that ran every stage. Needs the GIL (it makes the arrays).
py::object wrapModel(std::shared_ptr<const BodyModel> model, int threads);

}  // namespace bodymodel::python
