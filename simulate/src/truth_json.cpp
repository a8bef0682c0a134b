#include <cmath>
#include <nlohmann/json.hpp>

#include "bodymodel/simulate/truth_json.hpp"

namespace bodymodel {
namespace {
using ordered_json = nlohmann::ordered_json;

template <class Matrix>
ordered_json rows(const Matrix& m) {
  ordered_json out = ordered_json::array();
  for (int r = 0; r < m.rows(); ++r) {
    ordered_json row = ordered_json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

ordered_json shapeJson(const SectionShape& s) {
  return {{"half_width_ratio", s.halfWidthRatio}, {"keel_power", s.keelPower}, {"dorsal_power", s.dorsalPower},
          {"roundness", s.roundness}};
}
ordered_json photoJson(const PhotoTruth& photo) {
  ordered_json outline = ordered_json::array();
  for (const auto& q : photo.outlinePx)  // 1/1000 px is far below any test's tolerance
    outline.push_back({std::round(q.x() * 1000.0) / 1000.0, std::round(q.y() * 1000.0) / 1000.0});
  ordered_json out = {{"file", photo.file},
                      {"width", photo.width},
                      {"height", photo.height},
                      {"channels", photo.channels},
                      {"bit_depth", photo.bitDepth},
                      {"px_per_mm", photo.pxPerMm},
                      {"grid_mm", photo.gridMm},
                      {"view", photo.view == PhotoView::Lateral ? "lateral: the undistorted x-z silhouette, snout left, dorsal up"
                                                                 : "dorsal: the undistorted x-y silhouette seen from above, snout left, "
                                                                   "the fish's right (+y) up; body_to_grid maps body (x, y)"},
                      {"pixel_convention", "x right, y down, pixel centres at integer coordinates (OpenCV)"},
                      {"body_to_grid", rows(photo.bodyToGrid)},
                      {"grid_to_pixel", rows(photo.gridToPixel)},
                      {"body_to_pixel", rows(photo.bodyToPixel)},
                      {"mapping_note", "3x3 row-major homogeneous: [px, py, w] = M * [x_mm, z_mm, 1], ideal pixel = (px/w, py/w); "
                                       "then the lens distortion gives the image pixel"},
                      {"lens_distortion", {{"k1", photo.lens.k1},
                                           {"centre_px", {photo.lens.centre.x(), photo.lens.centre.y()}},
                                           {"radius_px", photo.lens.radius},
                                           {"model", "image = c + (ideal - c)*(1 + k1*r^2), r = |ideal - c|/radius_px"}}},
                      {"outline_px", outline},
                      {"outline_note", photo.view == PhotoView::Lateral
                                           ? "the silhouette in image pixels: dorsal edge snout -> tail, then ventral edge tail -> snout"
                                           : "the silhouette in image pixels: right side (+y) snout -> tail, then left side tail -> snout"}};
  if (photo.cameraHeightMm > 0.0)
    out["parallax"] = {
        {"camera_height_mm", photo.cameraHeightMm},
        {"lift_mm", photo.liftMm},
        {"nadir_grid_mm", {photo.nadirGridMm.x(), photo.nadirGridMm.y()}},
        {"model", photo.view == PhotoView::Lateral
                      ? "the outline lies d = half-width(x) + lift_mm above the grid (the widest point's |y|); the camera sees "
                        "a grid-plane point g of it at c + (g - c)*D/(D - d), c = nadir_grid_mm, D = camera_height_mm; "
                        "body_to_grid places the true (orthographic) outline, outline_px is what the camera sees"
                      : "the outline lies d = z_widest(x) - z_v(x) + lift_mm above the grid (the widest point above the "
                        "ventral edge); seen at c + (g - c)*D/(D - d); outline_px is what the camera sees"}};
  return out;
}
}  // namespace

std::string simulationTruthJson(const SimulatedCast& cast, const TruthFiles& files,
                                const std::optional<PhotoTruth>& photo, const std::optional<PhotoTruth>& dorsalPhoto) {
  const SimulateOptions& o = cast.options;
  const BodyParameters& b = cast.body;
  const ParametricBody body(b);
  ordered_json j;
  j["format"] = "bodymodel simulation truth";
  j["version"] = 1;
  j["species"] = "Apteronotus albifrons";
  j["seed"] = o.seed;
  j["units"] = o.units;
  j["mm_per_file_unit"] = cast.mmPerFileUnit;
  j["frame"] = "body frame: origin at the snout tip, +x toward the tail, +z dorsal, +y the fish's right; mm";
  j["body"] = {
      {"length_mm", b.lengthMm},
      {"max_height_mm", b.maxHeightMm},
      {"peak_fraction", b.peakFraction},
      {"tip_height_mm", b.tipHeightMm},
      {"tip_closure_mm", b.tipClosureMm},
      {"dorsal_fraction", {b.dorsalFraction0, b.dorsalFraction1}},
      {"shape_span_mm", {b.shapeStartMm, b.shapeEndMm}},
      {"shape_warp", b.shapeWarp},
      {"head_shape", shapeJson(b.head)},
      {"trunk_shape", shapeJson(b.trunk)},
      {"height_model", "h(x) = H*(sqrt(t)*(1-t)^b + k*t)*sqrt(1-exp(-(L-x)/l)), t = x/L; z_d = (a0 - a1*sin(pi*t))*h; z_v = z_d - h"},
      {"section_model", "w = (1+cos(theta))/2, eta = A*sin(theta)/2*(w+eps)^p*(1-w+eps)^q, y = h*eta, z = z_v + h*w; "
                        "shape blends head -> trunk (C2) between shape_span_mm, constant outside"},
      {"surface_parameters", "u in [0,1): theta = 2*pi*u, u = 0 dorsal rail, 0.5 ventral rail, increasing toward +y; "
                             "v in [0,1]: x = L*(1 - cos(pi*v))/2"},
  };
  j["options"] = {{"section_count", o.sectionCount}, {"noise_mm", o.noiseMm},      {"units", o.units},
                  {"labelled", o.labelled},         {"shuffle_curves", o.shuffleCurves},
                  {"random_directions", o.randomDirections}, {"bend_mm", o.bendMm}, {"distension", o.distension}};
  if (o.species != "albifrons") j["options"]["species"] = o.species;  // (absent: albifrons, as before species were added)
  if (o.lateralBendMm != 0.0) j["options"]["lateral_bend_mm"] = o.lateralBendMm;
  if (o.widthChange != 0.0) j["options"]["width_change"] = o.widthChange;
  j["noise"] = {{"rms_3d_mm", o.noiseMm},
                {"per_axis_sigma_mm", o.noiseMm / std::sqrt(3.0)},
                {"definition", "noise_mm is the 3-D RMS of the position error: independent Gaussian noise on each "
                               "digitizer axis with sigma = noise_mm / sqrt(3), added in mm before the unit conversion"}};
  j["distortions"] = {
      {"bend_mm", o.bendMm},
      {"bend_model", "stations past x = 50 mm rotate so the body axis follows z = bend_mm*((x-50)/(L-50))^3; the tail tip moves by bend_mm"},
      {"distension", o.distension},
      {"distension_model", "z -= distension*h(x)*(4s(1-s))^3*(1-w)^2, s = (x-25)/35 in [0,1], w the height fraction"},
      {"note", "truth.obj and the photo show the undistorted body; only the traced cast is distorted"}};
  if (o.species != "albifrons")
    j["distortions"]["scaled_to_length"] = "x 25, 35 and 50 mm above are of the 190 mm albifrons: for a body of length L they are "
                                           "L*25/190, L*35/190 and L*50/190";
  if (o.lateralBendMm != 0.0) {
    j["distortions"]["lateral_bend_mm"] = o.lateralBendMm;
    j["distortions"]["lateral_bend_model"] = "as bend_mm in y: the axis follows y = lateral_bend_mm*((x-x0)/(L-x0))^3 past x0 = L*50/190";
  }
  if (o.widthChange != 0.0) {
    j["distortions"]["width_change"] = o.widthChange;
    j["distortions"]["width_change_model"] = "before the bends: y *= 1 + width_change*(4s(1-s))^3, s = (x - L*25/190)/(L*85/190) in [0,1]";
  }
  ordered_json pose;
  pose["body_to_digitizer"] = rows(cast.bodyToDigitizer.matrix());
  pose["note"] = "4x4 row-major, body mm -> digitizer mm; file coordinates = digitizer mm / mm_per_file_unit";
  j["pose"] = pose;
  j["stations_mm"] = cast.stationsMm;

  // Where each curve sits in the session file (same layout as the session writer).
  ordered_json curves = ordered_json::array();
  std::size_t line = 1;
  for (std::size_t i = 0; i < cast.truth.size(); ++i) {
    const SimulatedCurveTruth& t = cast.truth[i];
    if (i > 0) ++line;  // blank line between curves
    ordered_json c;
    c["name"] = cast.session.curves[i].name;
    c["role"] = toString(t.role);
    if (o.labelled) c["label_line"] = line++;
    c["first_line"] = line;
    line += t.body.size();
    c["last_line"] = line - 1;
    c["points"] = t.body.size();
    if (t.role == CurveRole::Section) {
      c["section_index"] = t.sectionIndex;
      c["station_mm"] = t.stationMm;
      c["direction"] = t.reversed ? "toward -y" : "toward +y";
    } else {
      c["direction"] = t.reversed ? "tail to snout" : "snout to tail";
    }
    curves.push_back(c);
  }
  j["session"] = {{"file", files.session}, {"curves", curves}};
  j["truth_mesh"] = {{"file", files.mesh}, {"grid", {files.meshLongitudinal, files.meshAround}},
                     {"frame", "body frame, mm"},
                     {"numbering", "node 0 the snout pole, then grid[0]-1 rings at v = i/grid[0] snout to tail, each of "
                                   "grid[1] nodes at u = j/grid[1] from the dorsal rail toward +y, the tail pole last; "
                                   "triangle fans at the poles, quads between, counter-clockwise seen from outside"}};
  if (photo) j["photo"] = photoJson(*photo);
  if (dorsalPhoto) j["photo_dorsal"] = photoJson(*dorsalPhoto);
  return j.dump(2) + "\n";
}

}  // namespace bodymodel
