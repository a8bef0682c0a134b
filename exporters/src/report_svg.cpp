#include "report_svg.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "xml_text.hpp"

namespace bodymodel::detail::report {
namespace {

// Right and up of each view in the body frame (screen y grows downward).
Point3 rightOf(View v) {
  switch (v) {
    case View::Side: return Point3::UnitX();
    case View::Top: return Point3::UnitX();
    case View::Front: return -Point3::UnitY();
  }
  return Point3::UnitX();
}
Point3 upOf(View v) {
  switch (v) {
    case View::Side: return Point3::UnitZ();
    case View::Top: return Point3::UnitY();
    case View::Front: return Point3::UnitZ();
  }
  return Point3::UnitZ();
}

constexpr double kMarginPx = 24;

// -0.0 written as 0.0: the same drawing gives the same bytes whatever the rounding's sign.
std::string px(double v) {
  const double r = std::round(v * 10) / 10;
  return fmt::format("{:.1f}", r == 0 ? 0.0 : r);
}

std::vector<Point3> corners(const Mesh& mesh, const Mesh::Face& f) {
  std::vector<Point3> c;
  for (std::uint32_t i : f)
    if (i != Mesh::kNone) c.push_back(mesh.vertices[i]);
  return c;
}

}  // namespace

const char* viewName(View v) {
  switch (v) {
    case View::Side: return "side";
    case View::Top: return "top";
    case View::Front: return "front";
  }
  return "side";
}

Point3 towardViewer(View v) { return rightOf(v).cross(upOf(v)); }

std::string rampColour(double value, double max) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  const double t = max > 0 ? std::clamp(value / max, 0.0, 1.0) * 4 : 0.0;
  const int k = std::min(3, static_cast<int>(t));
  const double f = t - k;
  std::array<int, 3> c{};
  for (int i = 0; i < 3; ++i) c[i] = static_cast<int>(std::lround(kStops[k][i] + f * (kStops[k + 1][i] - kStops[k][i])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

std::string shaded(double shade, std::array<int, 3> tint) {
  const double s = std::clamp(shade, 0.0, 1.0);
  return fmt::format("#{:02x}{:02x}{:02x}", static_cast<int>(std::lround(tint[0] * s)),
                     static_cast<int>(std::lround(tint[1] * s)), static_cast<int>(std::lround(tint[2] * s)));
}

Figure::Figure(std::string id, View view, const Box& box, double pxPerMm) : id_(std::move(id)), view_(view), pxPerMm_(pxPerMm) {
  double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
  if (!box.empty())
    for (int k = 0; k < 8; ++k) {
      const Point3 p(k & 1 ? box.max.x() : box.min.x(), k & 2 ? box.max.y() : box.min.y(), k & 4 ? box.max.z() : box.min.z());
      const double x = p.dot(rightOf(view)), y = -p.dot(upOf(view));
      minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
  else
    minX = maxX = minY = maxY = 0;
  left_ = minX * pxPerMm_ - kMarginPx;
  top_ = minY * pxPerMm_ - kMarginPx;
  width_ = (maxX - minX) * pxPerMm_ + 2 * kMarginPx;
  height_ = (maxY - minY) * pxPerMm_ + 2 * kMarginPx + 16;  // room for the scale bar
}

Eigen::Vector2d Figure::position(const Point3& p) const {
  return {p.dot(rightOf(view_)) * pxPerMm_ - left_, -p.dot(upOf(view_)) * pxPerMm_ - top_};
}

std::string Figure::at(const Point3& p) const {
  const Eigen::Vector2d q = position(p);
  return px(q.x()) + "," + px(q.y());
}

void Figure::polygon(const std::vector<Point3>& points, std::string_view attributes, bool closed) {
  std::string text = closed ? "<polygon points=\"" : "<polyline points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) (text += i ? " " : "") += at(points[i]);
  text += "\" ";
  text += attributes;
  text += "/>";
  add(text);
}

void Figure::wireframe(const Mesh& mesh, std::string_view extraClass, std::string_view stroke) {
  const std::string attributes = fmt::format("class=\"face{}{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"0.5\"",
                                             extraClass.empty() ? "" : " ", extraClass, stroke);
  for (const auto& f : mesh.faces) polygon(corners(mesh, f), attributes);
}

void Figure::scaleBar() {
  const double mm = width_ / pxPerMm_ > 150 ? 50 : 10;
  const double y = height_ - 10, x0 = kMarginPx, x1 = kMarginPx + mm * pxPerMm_;
  add(fmt::format("<g class=\"scale\"><line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#000\" stroke-width=\"2\"/>"
                  "<text x=\"{}\" y=\"{}\" font-size=\"11\">{:.0f} mm</text></g>",
                  px(x0), px(y), px(x1), px(y), px(x1 + 6), px(y + 4), mm));
}

std::string Figure::svg() const {
  return fmt::format("<svg id=\"{}\" class=\"figure view-{}\" xmlns=\"http://www.w3.org/2000/svg\" font-family=\"sans-serif\" width=\"{}\" height=\"{}\" "
                     "viewBox=\"0 0 {} {}\">\n{}</svg>\n",
                     id_, viewName(view_), px(width_), px(height_), px(width_), px(height_), body_);
}

void shadedFaces(Figure& figure, const Mesh& mesh, const std::vector<std::string>& colours) {
  const Point3 viewer = towardViewer(figure.view());
  const Point3 light = (viewer * 0.8 + Point3::UnitZ() * 0.45 + Point3::UnitX() * -0.2).normalized();
  struct Drawn {
    double depth;
    std::size_t face;
    double shade;
  };
  std::vector<Drawn> drawn;
  for (std::size_t k = 0; k < mesh.faces.size(); ++k) {
    const std::vector<Point3> c = corners(mesh, mesh.faces[k]);
    if (c.size() < 3) continue;
    Point3 normal = Point3::Zero();  // Newell's normal: right for quads that are not flat
    Point3 centroid = Point3::Zero();
    for (std::size_t i = 0; i < c.size(); ++i) {
      normal += c[i].cross(c[(i + 1) % c.size()]);
      centroid += c[i];
    }
    if (normal.norm() == 0 || normal.dot(viewer) <= 0) continue;  // edge-on or facing away
    normal.normalize();
    drawn.push_back({(centroid / static_cast<double>(c.size())).dot(viewer), k, 0.35 + 0.65 * std::max(0.0, normal.dot(light))});
  }
  std::stable_sort(drawn.begin(), drawn.end(), [](const Drawn& a, const Drawn& b) { return a.depth < b.depth; });
  for (const Drawn& d : drawn) {
    std::string fill;
    if (colours.empty()) {
      fill = shaded(d.shade);
    } else {  // the face's colour, darkened by the light
      const std::string& c = colours[d.face];
      const auto channel = [&](int i) { return std::stoi(c.substr(1 + 2 * i, 2), nullptr, 16); };
      fill = shaded(0.45 + 0.55 * d.shade, {channel(0), channel(1), channel(2)});
    }
    figure.polygon(corners(mesh, mesh.faces[d.face]), fmt::format("class=\"shaded\" fill=\"{}\" stroke=\"{}\" stroke-width=\"0.3\"", fill, fill));
  }
}

Mesh clustered(const Mesh& mesh, double cellMm) {
  std::map<std::tuple<long, long, long>, std::uint32_t> cellIndex;
  std::vector<std::uint32_t> clusterOf(mesh.vertices.size());
  std::vector<Point3> sums;
  std::vector<int> counts;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Point3& p = mesh.vertices[i];
    const auto key = std::make_tuple(std::lround(std::floor(p.x() / cellMm)), std::lround(std::floor(p.y() / cellMm)),
                                     std::lround(std::floor(p.z() / cellMm)));
    const auto [it, added] = cellIndex.emplace(key, static_cast<std::uint32_t>(sums.size()));
    if (added) {
      sums.push_back(Point3::Zero());
      counts.push_back(0);
    }
    clusterOf[i] = it->second;
    sums[it->second] += p;
    ++counts[it->second];
  }
  Mesh out;
  for (std::size_t c = 0; c < sums.size(); ++c) out.vertices.push_back(sums[c] / counts[c]);
  std::set<std::array<std::uint32_t, 3>> seen;
  for (const auto& f : mesh.faces) {
    const int n = Mesh::isTriangle(f) ? 3 : 4;
    for (int t = 0; t + 2 < n; ++t) {  // a quad as two triangles a-b-c, a-c-d
      const std::array<std::uint32_t, 3> tri{clusterOf[f[0]], clusterOf[f[t + 1]], clusterOf[f[t + 2]]};
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
      std::array<std::uint32_t, 3> key = tri;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) continue;
      out.faces.push_back({tri[0], tri[1], tri[2], Mesh::kNone});
    }
  }
  return out;
}

std::string escaped(std::string_view text) { return xmlEscaped(text); }

}  // namespace bodymodel::detail::report
