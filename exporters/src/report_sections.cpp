#include "report_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "report_svg.hpp"
#include "report_viewer.hpp"

namespace bodymodel::detail::report {
namespace {
using json = nlohmann::ordered_json;

// Numbers as the tables show them: fixed decimals, so the page is the same bytes each time.
std::string number(const json& v, int decimals = 3) {
  if (v.is_number_float()) return fmt::format("{:.{}f}", v.get<double>(), decimals);
  if (v.is_number()) return fmt::format("{}", v.get<long long>());
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_string()) return escaped(v.get<std::string>());
  if (v.is_null()) return "–";
  return escaped(v.dump());
}

const json& field(const json& doc, const char* key) {
  static const json kNull;
  return doc.is_object() && doc.contains(key) ? doc[key] : kNull;
}

std::string row(std::initializer_list<std::string> cells, const char* tag = "td") {
  std::string r = "<tr>";
  for (const auto& c : cells) r += fmt::format("<{0}>{1}</{0}>", tag, c);
  return r + "</tr>\n";
}

std::string figure(const Figure& f, const std::string& caption) {
  return fmt::format("<figure>\n{}<figcaption>{}</figcaption></figure>\n", f.svg(), caption);
}

Point3 point(const json& xyz) { return {xyz[0].get<double>(), xyz[1].get<double>(), xyz[2].get<double>()}; }

const char* roleColour(const std::string& role) {
  if (role == "dorsal rail") return "#d62728";
  if (role == "ventral rail") return "#1f77b4";
  if (role == "section") return "#2ca02c";
  return "#7f7f7f";
}

// The file name and line of "dir/file.txt:12" ("file.txt:12"): short labels for the figures.
std::string shortPlace(const std::string& at) {
  const auto slash = at.find_last_of('/');
  return slash == std::string::npos ? at : at.substr(slash + 1);
}

struct DigitizedPointView {
  std::string at;
  Point3 position;
  double surfaceMm = -1;  // < 0: not measured
};

std::vector<DigitizedPointView> digitizedPoints(const json& curve) {
  std::vector<DigitizedPointView> points;
  for (const auto& p : field(curve, "points")) {
    const json& d = field(p, "surface_mm");
    points.push_back({field(p, "at").get<std::string>(), point(p["mm"]), d.is_number() ? d.get<double>() : -1.0});
  }
  return points;
}

// curves.json's figures of each curve, and points.json's points of each curve.
const json& curveList(const ReportFolder& f) { return field(f.curves, "curves"); }
const json& pointCurves(const ReportFolder& f) { return field(f.points, "curves"); }

Box meshBox(const Mesh& mesh) {
  Box box;
  for (const auto& v : mesh.vertices) box.add(v);
  return box;
}

std::string missing(const std::string& what) { return fmt::format("<p class=\"missing\">{}</p>\n", escaped(what)); }

}  // namespace

double figureScale(const ReportFolder& f) {
  const json& length = field(f.manifest, "body_length_mm");
  const double mm = length.is_number() && length.get<double>() > 0 ? length.get<double>() : 100.0;
  return 860.0 / mm;
}

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = std::uint32_t{static_cast<unsigned char>(bytes[i])} << 16 |
                            (i + 1 < bytes.size() ? std::uint32_t{static_cast<unsigned char>(bytes[i + 1])} << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint32_t{static_cast<unsigned char>(bytes[i + 2])} : 0);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

std::string summarySection(const ReportFolder& f) {
  const json& m = f.manifest;
  const json& q = field(m, "quality");
  const json& print = field(q, "print");
  const json& cp = field(field(m, "surface"), "control_points");
  std::string t = "<section id=\"summary\"><h2>Summary</h2>\n<table class=\"pairs\">\n";
  t += row({"specimen", number(field(m, "specimen"))});
  t += row({"tool", number(field(m, "tool"))});
  t += row({"body length", number(field(m, "body_length_mm"), 2) + " mm"});
  if (cp.is_array() && cp.size() == 2) t += row({"surface", fmt::format("{} × {} control points", number(cp[0]), number(cp[1]))});
  t += row({"digitized points to surface", fmt::format("RMS {} mm, max {} mm ({} points)", number(field(q, "rms_mm")),
                                                          number(field(q, "max_mm")), number(field(q, "points")))});
  t += row({"print mesh", fmt::format("{} triangles, largest chord error {} mm (tolerance {} mm), watertight: {}",
                                      number(field(print, "triangles")), number(field(print, "max_chord_mm"), 4),
                                      number(field(print, "tolerance_mm"), 4), number(field(print, "watertight")))});
  t += row({"solid volume", number(field(field(q, "solid"), "volume_mm3"), 1) + " mm³"});
  const json& warnings = field(m, "warnings");
  const json& count = field(m, "warning_count");
  t += row({"warnings", count.is_number() ? number(count) : fmt::format("{}", warnings.size())});
  return t + "</table></section>\n";
}

std::string viewerSection(const ReportFolder& f) {
  std::string t = "<section id=\"view-3d\"><h2>3-D view</h2>\n";
  const Mesh& surface = f.high.mesh.faces.empty() ? f.low.mesh : f.high.mesh;
  if (surface.faces.empty()) return t + missing("No grid mesh file in the folder: nothing to show.") + "</section>\n";
  t += viewerHtml(surface, f.low.mesh, f.high.mesh);
  t += fmt::format("<p>The surface is the {} mesh, shaded; the wireframes are the grid meshes. At rest it is the side view.</p>\n",
                   f.high.mesh.faces.empty() ? "low" : "high");
  return t + "</section>\n";
}

std::string curvesSection(const ReportFolder& f, double pxPerMm) {
  std::string t = "<section id=\"curves\"><h2>Digitized curves</h2>\n";
  const json& curves = pointCurves(f);
  if (!curves.is_array() || curves.empty()) return t + missing("No points.json in the folder: no points to draw.") + "</section>\n";
  const json& removed = field(f.points, "removed_points");
  Box box;
  for (const auto& c : curves)
    for (const auto& p : digitizedPoints(c)) box.add(p.position);
  for (const auto& r : removed) box.add(point(r["mm"]));
  for (View view : {View::Side, View::Top, View::Front}) {
    // The front view is short: drawn larger, at most about 300 px high.
    const double scale = view == View::Front ? std::min(pxPerMm * 3, 300.0 / std::max(1e-9, box.max.z() - box.min.z())) : pxPerMm;
    Figure fig(fmt::format("fig-curves-{}", viewName(view)), view, box, scale);
    for (const auto& c : curves) {
      std::vector<Point3> points;
      for (const auto& p : digitizedPoints(c)) points.push_back(p.position);
      const std::string role = field(c, "role").get<std::string>();
      fig.polygon(points,
                  fmt::format("class=\"curve\" data-curve=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\"",
                              escaped(field(c, "name").get<std::string>()), roleColour(role)),
                  role == "section");
    }
    for (const auto& r : removed) {
      const Eigen::Vector2d q = fig.position(point(r["mm"]));
      fig.add(fmt::format("<g class=\"removed\"><path d=\"M{:.1f},{:.1f}l8,8m0,-8l-8,8\" stroke=\"#e377c2\" stroke-width=\"2\"/>"
                          "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#8c1d6e\">{}</text></g>",
                          q.x() - 4, q.y() - 4, q.x() + 6, q.y() - 6, escaped(shortPlace(field(r, "at").get<std::string>()))));
    }
    fig.scaleBar();
    static const std::map<View, std::string> kCaption = {
        {View::Side, "Side view (x–z), seen from the fish's left."},
        {View::Top, "Top view (x–y), seen from above; the fish's right (+y) up."},
        {View::Front, "Front view (y–z), seen from the snout; the fish's right (+y) on the left."}};
    t += figure(fig, kCaption.at(view));
  }
  t += "<p class=\"legend\"><span style=\"color:#d62728\">■ dorsal rail</span> <span style=\"color:#1f77b4\">■ ventral rail</span> "
       "<span style=\"color:#2ca02c\">■ sections</span> <span style=\"color:#7f7f7f\">■ other</span> "
       "<span style=\"color:#e377c2\">✕ removed point</span></p>\n";
  if (removed.empty()) {
    t += "<p>No point was removed: no duplicate, no stylus slip.</p>\n";
  } else {
    t += "<table id=\"removed-points\">\n" + row({"point", "curve", "why"}, "th");
    for (const auto& r : removed) t += row({number(field(r, "at")), number(field(r, "curve")), number(field(r, "why"))});
    t += "</table>\n";
  }
  return t + "</section>\n";
}

std::string meshesSection(const ReportFolder& f, double pxPerMm) {
  std::string t = "<section id=\"meshes\"><h2>Tracking meshes</h2>\n";
  for (const auto& [name, file] : {std::pair<const char*, const MeshFile*>{"low", &f.low}, {"high", &f.high}}) {
    if (file->mesh.faces.empty()) {
      t += missing(fmt::format("No {} grid mesh file in the folder.", name));
      continue;
    }
    for (View view : {View::Side, View::Top}) {
      Figure fig(fmt::format("fig-{}-{}", name, viewName(view)), view, meshBox(file->mesh), pxPerMm);
      fig.wireframe(file->mesh, "", name == std::string("low") ? "#a01818" : "#26408c");
      fig.scaleBar();
      t += figure(fig, fmt::format("{}: {} faces, {} vertices, {} view (every face drawn, the far side too).", escaped(file->path),
                                   file->mesh.faces.size(), file->mesh.vertices.size(), viewName(view)));
    }
  }
  return t + "</section>\n";
}

std::string printSection(const ReportFolder& f, double pxPerMm) {
  std::string t = "<section id=\"print\"><h2>Print mesh</h2>\n";
  if (f.print.mesh.faces.empty()) return t + missing("No print mesh file in the folder.") + "</section>\n";
  // The print mesh has ~10^5 triangles: drawn from a copy merged on a grid of 1/150 of the body
  // length, which keeps the figure small and looks the same at this scale.
  const Box box = meshBox(f.print.mesh);
  const double cell = std::max(0.05, (box.max.x() - box.min.x()) / 150);
  const Mesh light = clustered(f.print.mesh, cell);
  for (View view : {View::Side, View::Top}) {
    Figure fig(fmt::format("fig-print-{}", viewName(view)), view, box, pxPerMm);
    shadedFaces(fig, light, {});
    fig.scaleBar();
    t += figure(fig, fmt::format("{}: {} triangles, drawn shaded from a copy merged on a {:.2f} mm grid ({} triangles), {} view.",
                                 escaped(f.print.path), f.print.mesh.faces.size(), cell, light.faces.size(), viewName(view)));
  }
  return t + "</section>\n";
}

std::string fitSection(const ReportFolder& f, double pxPerMm) {
  std::string t = "<section id=\"fit\"><h2>Surface against the digitized points</h2>\n";
  const Mesh& surface = f.high.mesh.faces.empty() ? f.low.mesh : f.high.mesh;
  std::vector<DigitizedPointView> points;
  for (const auto& c : pointCurves(f))
    for (const auto& p : digitizedPoints(c))
      if (p.surfaceMm >= 0) points.push_back(p);
  if (surface.faces.empty() || points.empty())
    return t + missing("No grid mesh or no measured points in the folder.") + "</section>\n";
  double maxMm = 0;
  for (const auto& p : points) maxMm = std::max(maxMm, p.surfaceMm);
  // Each face takes the distances of the points near it, weighted by the inverse square of how
  // far they are (up to 4 points within 12 mm); a face with none near stays grey.
  constexpr double kNearMm = 12;
  std::vector<std::string> colours;
  std::vector<std::pair<double, std::size_t>> near;
  for (const auto& face : surface.faces) {
    Point3 c = Point3::Zero();
    int n = 0;
    for (std::uint32_t i : face) {
      if (i == Mesh::kNone) continue;
      c += surface.vertices[i];
      ++n;
    }
    c /= n;
    near.clear();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double d = (points[k].position - c).norm();
      if (d < kNearMm) near.push_back({d, k});
    }
    std::sort(near.begin(), near.end());
    if (near.empty()) {
      colours.push_back("#c8c8c8");
      continue;
    }
    double sum = 0, weights = 0;
    for (std::size_t k = 0; k < std::min<std::size_t>(4, near.size()); ++k) {
      const double w = 1 / (near[k].first * near[k].first + 0.01);
      sum += w * points[near[k].second].surfaceMm;
      weights += w;
    }
    colours.push_back(rampColour(sum / weights, maxMm));
  }
  // The worst points as the manifest lists them, numbered in the figures.
  std::vector<std::pair<std::string, double>> worst;
  for (const auto& w : field(field(f.manifest, "quality"), "worst_points"))
    worst.push_back({field(w, "source").get<std::string>(), field(w, "distance_mm").get<double>()});
  for (View view : {View::Side, View::Top}) {
    Figure fig(fmt::format("fig-fit-{}", viewName(view)), view, meshBox(surface), pxPerMm);
    shadedFaces(fig, surface, colours);
    for (std::size_t k = 0; k < worst.size(); ++k) {
      const auto it = std::find_if(points.begin(), points.end(), [&](const auto& p) { return p.at == worst[k].first; });
      if (it == points.end()) continue;
      const Eigen::Vector2d q = fig.position(it->position);
      fig.add(fmt::format("<g class=\"worst\"><circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"none\" stroke=\"#d00\" stroke-width=\"1.5\"/>"
                          "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"10\" fill=\"#d00\">{}</text></g>",
                          q.x(), q.y(), q.x() + 5, q.y() - 5, k + 1));
    }
    fig.scaleBar();
    t += figure(fig, fmt::format("The {} mesh coloured by the distance of the digitized points near each face to the NURBS surface, {} view; "
                                 "grey: no point within {:.0f} mm. Red circles: the worst points, numbered as in the table.",
                                 f.high.mesh.faces.empty() ? "low" : "high", viewName(view), kNearMm));
  }
  // The colour bar, 0 to the largest distance, in mm.
  std::string bar = "<svg id=\"fig-colour-bar\" class=\"figure\" xmlns=\"http://www.w3.org/2000/svg\" width=\"440\" height=\"44\" viewBox=\"0 0 440 44\">\n";
  constexpr int kSteps = 20;
  for (int i = 0; i < kSteps; ++i)
    bar += fmt::format("<rect x=\"{}\" y=\"4\" width=\"19\" height=\"16\" fill=\"{}\"/>\n", 20 + 19 * i,
                       rampColour((i + 0.5) / kSteps * maxMm, maxMm));
  for (int i = 0; i <= 4; ++i)
    bar += fmt::format("<text x=\"{}\" y=\"36\" font-size=\"11\" text-anchor=\"middle\">{:.3f}</text>\n", 20 + 95 * i, maxMm * i / 4);
  bar += "<text x=\"410\" y=\"16\" font-size=\"11\">mm</text>\n</svg>\n";
  t += "<figure>" + bar + "<figcaption>Distance of a digitized point to the NURBS surface, mm.</figcaption></figure>\n";
  t += "<table id=\"worst-points\">\n" + row({"#", "point", "curve", "distance mm"}, "th");
  std::size_t k = 0;
  for (const auto& w : field(field(f.manifest, "quality"), "worst_points"))
    t += row({fmt::format("{}", ++k), number(field(w, "source")), number(field(w, "curve")), number(field(w, "distance_mm"))});
  return t + "</table></section>\n";
}

namespace {

// The cells of one CSV line: commas split, double quotes group ("" is a quote).
std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) cells.emplace_back();
    else if (c != '\r') cells.back() += c;
  }
  return cells;
}

}  // namespace

namespace {

// A CSV file as an HTML table, its first line the header.
std::string csvTable(const std::string& id, const std::string& text) {
  std::string t = "<table id=\"" + id + "\">\n";
  std::size_t start = 0;
  bool header = true;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty() || line == "\r") continue;
    std::string r = "<tr>";
    for (const auto& cell : csvCells(line)) r += fmt::format("<{0}>{1}</{0}>", header ? "th" : "td", escaped(cell));
    t += r + "</tr>\n";
    header = false;
  }
  return t + "</table>\n";
}

std::string pairsTable(const json& c) {
  std::string t = "<table class=\"pairs\">\n";
  for (const auto& [key, value] : c.items())
    if (!value.is_structured()) t += row({escaped(key), number(value)});
  return t + "</table>\n";
}

}  // namespace

std::string correctionSection(const ReportFolder& f) {
  std::string t = "<section id=\"correction\"><h2>Photo correction</h2>\n";
  const json& c = field(f.manifest, "correction");
  const json& d = field(f.manifest, "correction_dorsal");
  const bool dorsal = f.dorsalCorrectionsCsv || f.dorsalCorrectionPng || d.is_object();
  if (!f.correctionsCsv && !f.correctionPng && !c.is_object() && !dorsal)
    return t + "<p id=\"no-correction\">No reference photo given.</p>\n</section>\n";
  if (c.is_object()) t += pairsTable(c);
  if (f.correctionPng)
    t += "<figure><img id=\"fig-correction\" alt=\"correction\" src=\"data:image/png;base64," + base64(*f.correctionPng) +
         "\"><figcaption>correction.png: the digitized outline against the photo's silhouette.</figcaption></figure>\n";
  if (f.correctionsCsv) t += csvTable("corrections", *f.correctionsCsv) + "<p>corrections.csv: one row per station.</p>\n";
  if (!dorsal) return t + "</section>\n";
  t += "<h3 id=\"correction-dorsal\">Top photo: lateral bend and width</h3>\n";
  if (d.is_object()) t += pairsTable(d);
  if (f.dorsalCorrectionPng)
    t += "<figure><img id=\"fig-correction-dorsal\" alt=\"correction against the top photo\" src=\"data:image/png;base64," +
         base64(*f.dorsalCorrectionPng) +
         "\"><figcaption>correction-dorsal.png: the model's top outline against the top photo's silhouette.</figcaption></figure>\n";
  if (f.dorsalCorrectionsCsv)
    t += csvTable("corrections-dorsal", *f.dorsalCorrectionsCsv) + "<p>corrections-dorsal.csv: one row per station.</p>\n";
  return t + "</section>\n";
}

std::string posesSection(const ReportFolder& f, double pxPerMm) {
  std::string t = "<section id=\"poses\"><h2>Tracking model, posed</h2>\n";
  if (!f.tracking) return t + missing("No tracking.json in the folder.") + "</section>\n";
  const tracking::TrackingModel& model = *f.tracking;
  const double bending = model.lengthMm - model.rigidLengthMm;
  tracking::Dof lateral, dv;
  lateral.lateralMm = std::round(0.2 * bending);  // a clear bend, well inside kMaxBendFraction
  dv.dvMm = std::round(0.1 * bending);
  const Mesh rest = tracking::poseMesh(model, {});
  const Mesh bentSideways = tracking::poseMesh(model, lateral);
  const Mesh bentDown = tracking::poseMesh(model, dv);
  struct Panel {
    const char* id;
    View view;
    const Mesh* bent;
    const char* cls;
    std::string caption;
  };
  const std::vector<Panel> panels{
      {"fig-pose-top", View::Top, &bentSideways, "pose-lateral",
       fmt::format("Top view: rest (grey) and a lateral bend of {:.0f} mm at the tail tip (red, --dof lateral={:.0f}).",
                   lateral.lateralMm, lateral.lateralMm)},
      {"fig-pose-side", View::Side, &bentDown, "pose-dv",
       fmt::format("Side view: rest (grey) and a dorso-ventral bend of {:.0f} mm at the tail tip (red, --dof dv={:.0f}).",
                   dv.dvMm, dv.dvMm)}};
  for (const Panel& p : panels) {
    Box box = meshBox(rest);
    for (const auto& v : p.bent->vertices) box.add(v);
    Figure fig(p.id, p.view, box, pxPerMm);
    fig.wireframe(rest, "pose-rest", "#9a9a9a");
    fig.wireframe(*p.bent, p.cls, "#c0392b");
    // The rigid anterior body ends here: a dashed line across at its station.
    const Eigen::Vector2d a = fig.position({model.rigidLengthMm, box.min.y(), box.min.z()});
    const Eigen::Vector2d b = fig.position({model.rigidLengthMm, box.max.y(), box.max.z()});
    fig.add(fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#555\" stroke-dasharray=\"4 3\"/>",
                        a.x(), a.y(), b.x(), b.y()));
    fig.scaleBar();
    t += figure(fig, escaped(p.caption) + fmt::format(" Dashed: the end of the rigid anterior body ({:.1f} mm).", model.rigidLengthMm));
  }
  t += fmt::format("<p>tracking.json: {} × {} grid, {} faces, body length {:.2f} mm.</p>\n", model.grid.stations, model.grid.around,
                   rest.faces.size(), model.lengthMm);
  return t + "</section>\n";
}

std::string qualitySection(const ReportFolder& f) {
  const json& q = field(f.manifest, "quality");
  std::string t = "<section id=\"quality\"><h2>Quality figures</h2>\n<table class=\"pairs\">\n";
  for (const char* key : {"rms_mm", "max_mm", "points", "surface_to_curves_max_mm", "surface_to_swept_grid_max_mm",
                          "surface_tolerance_mm", "surface_within_tolerance", "surface_beyond_rails_mm"})
    if (q.contains(key)) t += row({key, number(q[key])});
  for (const char* group : {"print", "solid"})
    for (const auto& [key, value] : field(q, group).items()) t += row({fmt::format("{}.{}", group, key), number(value, 4)});
  t += "</table>\n<table id=\"curve-quality\">\n" + row({"curve", "role", "points", "surface RMS mm", "surface max mm", "fairing RMS mm", "fairing max mm"}, "th");
  std::map<std::string, const json*> faired;
  for (const auto& c : curveList(f)) faired[field(c, "name").get<std::string>()] = &c;
  for (const auto& c : field(q, "curves")) {
    const auto it = faired.find(field(c, "curve").get<std::string>());
    const json& fc = it == faired.end() ? json() : *it->second;
    t += row({number(field(c, "curve")), number(field(c, "role")), number(field(c, "points")), number(field(c, "rms_mm")),
              number(field(c, "max_mm")), number(field(fc, "fair_rms_mm")), number(field(fc, "fair_max_mm"))});
  }
  return t + "</table></section>\n";
}

std::string warningsSection(const ReportFolder& f) {
  std::string t = "<section id=\"warnings\"><h2>Warnings</h2>\n";
  const json& list = field(f.manifest, "warnings");
  if (!list.is_array() || list.empty()) return t + "<p>No warnings.</p>\n</section>\n";
  t += "<ul id=\"warning-list\">\n";
  for (const auto& w : list) t += "<li>" + number(w) + "</li>\n";
  t += "</ul>\n";
  if (field(f.manifest, "warnings_file").is_string())
    t += fmt::format("<p>{} warnings in all; the first of each kind are listed; every one is in warnings.txt.</p>\n",
                     number(field(f.manifest, "warning_count")));
  return t + "</section>\n";
}

std::string timingsSection(const ReportFolder& f) {
  std::string t = "<section id=\"timings\"><h2>Per-stage timings</h2>\n<table id=\"timing-table\">\n" + row({"stage", "ms"}, "th");
  for (const auto& [stage, ms] : field(f.manifest, "timings_ms").items()) t += row({escaped(stage), number(ms, 1)});
  return t + "</table>\n<p>Wall-clock times of the build that made this folder; stages on other threads overlap.</p></section>\n";
}

std::string inputsSection(const ReportFolder& f) {
  std::string t = "<section id=\"inputs\"><h2>Inputs and tool</h2>\n<table id=\"input-table\">\n" + row({"input", "SHA-256"}, "th");
  const json& sums = field(f.manifest, "input_checksums");
  if (sums.is_array() && !sums.empty())
    for (const auto& s : sums) t += row({number(field(s, "path")), "<code>" + number(field(s, "sha256")) + "</code>"});
  else
    for (const auto& p : field(f.manifest, "inputs")) t += row({number(p), "not recorded by this build"});
  t += "</table>\n";
  t += fmt::format("<p>Made by {}.</p>\n", number(field(f.manifest, "tool")));
  return t + "</section>\n";
}

}  // namespace bodymodel::detail::report
