#pragma once
// The points curves.json carries for the report (private to the exporters layer): each curve's
// cleaned points in the body frame with their distance to the surface, and the points the
// cleaning removed, with the warning that says why.
#include <nlohmann/json.hpp>

#include "bodymodel/body_model.hpp"

namespace bodymodel::detail {

// `doc` is curves.json with "curves" listed as curvesJson lists them (dorsal rail, ventral
// rail, sections snout -> tail): adds "digitized" to each curve and "removed_points" to `doc`.
void addCurvePoints(nlohmann::ordered_json& doc, const BodyModel& model);

}  // namespace bodymodel::detail
