#include "bodymodel/simulate/truth_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <toml++/toml.h>

#include "bodymodel/error.hpp"

namespace bodymodel {
namespace {
constexpr double kPi = std::numbers::pi;

std::vector<double> numberArray(const toml::table& shape, const char* key, const std::filesystem::path& path,
                                const std::string& name) {
  const toml::array* array = shape[key].as_array();
  if (!array) throwInputError({path.string(), 0, 0}, path.string() + ": shape '" + name + "' has no array '" + key + "'");
  std::vector<double> values;
  values.reserve(array->size());
  for (const auto& item : *array) {
    const auto value = item.value<double>();
    if (!value) throwInputError({path.string(), 0, 0}, path.string() + ": shape '" + name + "': '" + key + "' holds a value that is no number");
    values.push_back(*value * 1000.0);  // metres -> mm
  }
  return values;
}

// f resampled on a uniform grid of `step` over [0, length] (linear, held constant past the ends).
std::vector<double> resample(const std::vector<double>& x, const std::vector<double>& f, double length, double step) {
  const int n = static_cast<int>(std::ceil(length / step)) + 1;
  std::vector<double> out(static_cast<std::size_t>(n));
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double xi = std::min(length, i * step);
    while (k + 2 < x.size() && x[k + 1] < xi) ++k;
    const double t = std::clamp((xi - x[k]) / std::max(x[k + 1] - x[k], 1e-12), 0.0, 1.0);
    out[static_cast<std::size_t>(i)] = f[k] + t * (f[k + 1] - f[k]);
  }
  return out;
}

// Gaussian smoothing with sigma in samples; the ends are held (nearest-sample padding).
std::vector<double> smooth(const std::vector<double>& f, double sigma) {
  if (sigma < 0.5) return f;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) sum += kernel[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
  const int n = static_cast<int>(f.size());
  std::vector<double> out(f.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    double acc = 0.0;
    for (int j = -radius; j <= radius; ++j) acc += kernel[static_cast<std::size_t>(j + radius)] * f[static_cast<std::size_t>(std::clamp(i + j, 0, n - 1))];
    out[static_cast<std::size_t>(i)] = acc / sum;
  }
  return out;
}

double sampleAt(const std::vector<double>& f, double x, double step) {
  const double s = std::clamp(x / step, 0.0, static_cast<double>(f.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(s), f.size() - 2);
  const double t = s - static_cast<double>(i);
  return f[i] + t * (f[i + 1] - f[i]);
}

// sign(c)·|c|^e: the superellipse's coordinate function.
double signedPower(double c, double e) { return std::copysign(std::pow(std::abs(c), e), c); }
}  // namespace

BodyParameters eelParameters() {
  BodyParameters p;
  p.lengthMm = 300.0;
  p.maxHeightMm = 22.0;
  p.peakFraction = 0.35;
  p.tipHeightMm = 0.8;
  p.tipClosureMm = 2.0;
  p.dorsalFraction0 = 0.5;
  p.dorsalFraction1 = 0.05;
  p.shapeStartMm = 4.0;
  p.shapeEndMm = 200.0;
  p.head = {0.36, 0.10, 0.0, 0.20};
  p.trunk = {0.28, 0.20, -0.05, 0.40};
  return p;
}

BodyParameters stoutParameters() {
  BodyParameters p;
  p.lengthMm = 120.0;
  p.maxHeightMm = 40.0;
  p.peakFraction = 0.38;
  p.tipHeightMm = 3.0;
  p.tipClosureMm = 2.5;
  p.dorsalFraction0 = 0.5;
  p.dorsalFraction1 = 0.08;
  p.shapeStartMm = 3.0;
  p.shapeEndMm = 70.0;
  p.head = {0.32, 0.20, 0.0, 0.15};
  p.trunk = {0.25, 0.35, -0.10, 0.30};
  return p;
}

std::vector<OutlineProfile> readKrmOutlines(const std::filesystem::path& path) {
  toml::table document;
  try {
    document = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throwInputError({path.string(), 0, 0}, path.string() + ": " + std::string(e.description()));
  }
  const toml::array* shapes = document["shape"].as_array();
  if (!shapes) throwInputError({path.string(), 0, 0}, path.string() + ": no [[shape]] tables");
  std::vector<OutlineProfile> outlines;
  for (const auto& node : *shapes) {
    const toml::table* shape = node.as_table();
    if (!shape) continue;
    OutlineProfile o;
    o.name = (*shape)["name"].value_or(std::string("unnamed"));
    o.lengthMm = (*shape)["length"].value_or(0.0) * 1000.0;
    o.x = numberArray(*shape, "x_b", path, o.name);
    o.width = numberArray(*shape, "w_b", path, o.name);
    o.upper = numberArray(*shape, "z_bU", path, o.name);
    o.lower = numberArray(*shape, "z_bL", path, o.name);
    if (o.width.size() != o.x.size() || o.upper.size() != o.x.size() || o.lower.size() != o.x.size())
      throwInputError({path.string(), 0, 0}, path.string() + ": shape '" + o.name + "': x_b, w_b, z_bU and z_bL differ in length");
    outlines.push_back(std::move(o));
  }
  return outlines;
}

Mesh outlineBodyMesh(const OutlineProfile& outline, const OutlineBodyOptions& options) {
  if (outline.x.size() < 4 || options.rings < 2 || options.around < 3) throwGeometryError("outline '" + outline.name + "' is too short for a body");
  const double length = outline.x.back() - outline.x.front();
  if (!(length > 0.0)) throwGeometryError("outline '" + outline.name + "' has no length");
  std::vector<double> x(outline.x);
  for (double& v : x) v -= outline.x.front();
  const double step = 0.25;
  const double sigma = options.smoothingMm * length / step;
  const auto width = smooth(resample(x, outline.width, length, step), sigma);
  const auto upper = smooth(resample(x, outline.upper, length, step), sigma);
  const auto lower = smooth(resample(x, outline.lower, length, step), sigma);
  auto closure = [&](double xi) {
    return std::sqrt(std::max(0.0, 1.0 - std::exp(-xi / (options.snoutClosure * length)))) *
           std::sqrt(std::max(0.0, 1.0 - std::exp(-(length - xi) / (options.tailClosure * length))));
  };
  auto centre = [&](double xi) { return 0.5 * (sampleAt(upper, xi, step) + sampleAt(lower, xi, step)); };
  const auto R = static_cast<std::uint32_t>(options.rings), A = static_cast<std::uint32_t>(options.around);
  Mesh mesh;
  mesh.vertices.push_back(Point3(0.0, 0.0, centre(0.0)));
  for (std::uint32_t i = 1; i < R; ++i) {
    const double xi = 0.5 * length * (1.0 - std::cos(kPi * i / R));
    const double c = closure(xi);
    const double a = 0.5 * std::max(sampleAt(width, xi, step), 0.0) * c;
    const double b = 0.5 * std::max(sampleAt(upper, xi, step) - sampleAt(lower, xi, step), 0.0) * c;
    const double zc = centre(xi);
    for (std::uint32_t j = 0; j < A; ++j) {
      const double theta = 2.0 * kPi * j / A;
      const double cz = std::cos(theta), sy = std::sin(theta);
      const double n = cz >= 0.0 ? options.exponentDorsal : options.exponentVentral;
      mesh.vertices.push_back(Point3(xi, a * signedPower(sy, 2.0 / n), zc + b * signedPower(cz, 2.0 / n)));
    }
  }
  mesh.vertices.push_back(Point3(length, 0.0, centre(length)));
  const auto tail = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  auto node = [&](std::uint32_t ring, std::uint32_t j) { return 1 + ring * A + (j % A); };
  for (std::uint32_t j = 0; j < A; ++j) mesh.faces.push_back({0, node(0, j), node(0, j + 1), Mesh::kNone});
  for (std::uint32_t i = 0; i + 2 < R; ++i)
    for (std::uint32_t j = 0; j < A; ++j) mesh.faces.push_back({node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)});
  for (std::uint32_t j = 0; j < A; ++j) mesh.faces.push_back({tail, node(R - 2, j + 1), node(R - 2, j), Mesh::kNone});
  return mesh;
}

}  // namespace bodymodel
