#pragma once
// The report's 3-D view (private to the exporters layer): a small hand-written WebGL viewer,
// inlined with its meshes so that report.html needs no network and no other file.
#include <string>

#include "bodymodel/mesh.hpp"

namespace bodymodel::detail::report {

// The viewer's HTML: a canvas, its toggles, the meshes as JSON (positions to 0.01 mm) and the
// script. `surface` is drawn shaded, `low` and `high` as wireframes; the user turns it by
// dragging and zooms with the wheel. Without WebGL it says so in place of the picture.
std::string viewerHtml(const Mesh& surface, const Mesh& low, const Mesh& high);

}  // namespace bodymodel::detail::report
