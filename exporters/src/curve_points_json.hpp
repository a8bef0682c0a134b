#pragma once
// points.json, the digitized points the report draws (private to the exporters layer): each
// curve's cleaned points in the body frame with their distance to the surface, and the points
// the cleaning removed, with the warning that says why. A file of its own so that curves.json
// stays the short table of figures it is.
#include <string>

#include "bodymodel/body_model.hpp"

namespace bodymodel::detail {

// The text of points.json; the curves in curves.json's order (dorsal rail, ventral rail,
// sections snout -> tail).
std::string pointsJson(const BodyModel& model);

}  // namespace bodymodel::detail
