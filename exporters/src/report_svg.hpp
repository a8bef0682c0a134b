#pragma once
// SVG figures of the report (private to the exporters layer): body-frame geometry drawn in the
// three views, with every coordinate written to 0.1 px so that a figure is the same bytes for
// the same inputs.
#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "bodymodel/mesh.hpp"

namespace bodymodel::detail::report {

using Point3 = Eigen::Vector3d;

// side: seen from the fish's left (x to the right, z up); top: seen from above (x to the
// right, +y up); front: seen from the snout (the fish's right, +y, on the left, z up).
enum class View { Side, Top, Front };

const char* viewName(View view);  // "side", "top", "front"
// Unit vector from the body toward the viewer.
Point3 towardViewer(View view);

struct Box {
  Point3 min = Point3::Constant(1e300), max = Point3::Constant(-1e300);
  void add(const Point3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return min.x() > max.x(); }
};

// Colour of `value` in [0, max] on a blue-green-yellow ramp (viridis stops), "#rrggbb".
std::string rampColour(double value, double max);
// A grey of lightness `shade` in [0, 1] tinted toward `tint` ("#rrggbb").
std::string shaded(double shade, std::array<int, 3> tint = {200, 200, 205});

// One figure: a view of a box of the body frame at a fixed scale (px per mm), with a margin.
class Figure {
 public:
  Figure(std::string id, View view, const Box& box, double pxPerMm);

  View view() const { return view_; }
  // "x,y" of a body-frame point, in px.
  std::string at(const Point3& p) const;
  // Drawing position of a body-frame point, px.
  Eigen::Vector2d position(const Point3& p) const;
  // Appends one SVG element (already written).
  void add(std::string_view element) { (body_ += element) += '\n'; }
  // A polygon or polyline through the points; `attributes` go into the tag as written.
  void polygon(const std::vector<Point3>& points, std::string_view attributes, bool closed = true);
  // The faces of a mesh as polygons of class "face", unfilled, in the mesh's order.
  void wireframe(const Mesh& mesh, std::string_view extraClass, std::string_view stroke);
  // A 10 mm (or 50 mm on long bodies) scale bar at the lower left.
  void scaleBar();
  std::string svg() const;  // the whole <svg> element

 private:
  std::string id_;
  View view_;
  double pxPerMm_;
  double left_ = 0, top_ = 0, width_ = 0, height_ = 0;  // of the box in view units, px, margin added
  std::string body_;
};

// A mesh drawn shaded: the faces that face the viewer, far ones first, each lit from the viewer
// and a little from above; `colours`, when given, tints face k (one per face, "#rrggbb").
void shadedFaces(Figure& figure, const Mesh& mesh, const std::vector<std::string>& colours = {});

// A mesh with its vertices merged on a grid of `cellMm` cubes (vertex clustering) and the faces
// that collapse dropped: a light copy of a fine mesh to draw.
Mesh clustered(const Mesh& mesh, double cellMm);

// Text with &, <, >, " and ' written as entities (xml_text.hpp).
std::string escaped(std::string_view text);

}  // namespace bodymodel::detail::report
