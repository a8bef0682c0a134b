#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/simulate/random.hpp"
#include "bodymodel/simulate/simulate_cast.hpp"
#include "bodymodel/simulate/truth_bodies.hpp"

namespace bodymodel {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kMinSpacingMm = 1.3;  // stylus point spacing: uniform in [min, max] mm of arc
constexpr double kMaxSpacingMm = 3.7;
constexpr double kStationJitterMm = 0.2;

// Random stream ids (see mixSeed): one per purpose, so options do not shift each other's draws.
enum Stream : std::uint64_t { kPose = 1, kStations = 2, kOrder = 3, kRails = 4, kSections = 100, kNoise = 1000 };

// A curve sampled densely in its own parameter, with cumulative arc length, so that points
// can be placed at arc-length positions and then evaluated exactly on the curve.
struct ArcTable {
  std::function<Point3(double)> curve;
  std::vector<double> param, length;

  ArcTable(std::function<Point3(double)> f, double p0, double p1, int samples) : curve(std::move(f)) {
    Point3 previous = curve(p0);
    double total = 0.0;
    for (int i = 0; i <= samples; ++i) {
      const double p = p0 + (p1 - p0) * i / samples;
      const Point3 q = curve(p);
      total += (q - previous).norm();
      previous = q;
      param.push_back(p);
      length.push_back(total);
    }
  }
  double total() const { return length.back(); }
  Point3 at(double arc) const {
    arc = std::clamp(arc, 0.0, total());
    const auto it = std::upper_bound(length.begin(), length.end(), arc);
    const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - length.begin(), 1), length.size() - 1);
    const double span = length[i] - length[i - 1];
    const double f = span > 0.0 ? (arc - length[i - 1]) / span : 0.0;
    return curve(param[i - 1] + f * (param[i] - param[i - 1]));
  }
};

// Arc positions 0 = a_0 < a_1 < ... along a curve of length `total`, steps uniform in
// [min, max]; the last gap (to `total`) is also within [min, max]. For an open curve the caller
// appends `total` itself; for a closed loop that gap is the closure gap.
std::vector<double> stylusPositions(double total, SimRandom& rng) {
  std::vector<double> arcs{0.0};
  double s = 0.0;
  while (total - s > kMaxSpacingMm) {
    const double remaining = total - s;
    double step = rng.uniform(kMinSpacingMm, kMaxSpacingMm);
    if (remaining - step < kMinSpacingMm) step = 0.5 * remaining;  // split the rest in two valid gaps
    s += step;
    arcs.push_back(s);
  }
  return arcs;
}

// Map from s ∈ [0,1] to stations on [x0, x1]: interval density grows from dMin to dMax like
// 1 − exp(−s/τ), τ chosen so that the mean density is (x1 − x0)/14 with (dMin, dMax) = (2.3, 9.6):
// 15 sections get intervals of about 3.0 … 9.5 mm.
double stationMap(double s, double x0, double x1) {
  const double dMin = 2.3, dMax = 9.6, target = (x1 - x0) / 14.0;
  auto rampMean = [](double tau) { const double e = 1.0 - std::exp(-1.0 / tau); return (1.0 - tau * e) / e; };
  double lo = 0.01, hi = 10.0;  // rampMean falls from 1 (tau → 0) to 1/2 (tau → ∞)
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (dMin + (dMax - dMin) * rampMean(mid) > target) lo = mid; else hi = mid;
  }
  const double tau = 0.5 * (lo + hi), e = 1.0 - std::exp(-1.0 / tau);
  auto integral = [&](double t) { return dMin * t + (dMax - dMin) * (t - tau * (1.0 - std::exp(-t / tau))) / e; };
  return x0 + (x1 - x0) * integral(s) / integral(1.0);
}

Eigen::Quaterniond uniformRotation(SimRandom& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2),
                            b * std::sin(2 * kPi * u3)).normalized();
}

Point3 uniformDirection(SimRandom& rng) {
  const double z = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2 * kPi), r = std::sqrt(1.0 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}
}  // namespace

void validate(const SimulateOptions& o) {
  auto bad = [](const std::string& what) { throwInputError({}, what); };
  if (o.sectionCount < 2 || o.sectionCount > 60)
    bad("section count " + std::to_string(o.sectionCount) + " is out of range: expected 2..60");
  if (!(o.noiseMm >= 0.0 && o.noiseMm <= 5.0)) bad("noise must be between 0 and 5 mm");
  if (o.units != "mm" && o.units != "in") bad("units '" + o.units + "' are not supported: expected mm or in");
  if (!(std::abs(o.bendMm) <= 50.0)) bad("bend must be between -50 and 50 mm");
  if (!(std::abs(o.lateralBendMm) <= 50.0)) bad("lateral bend must be between -50 and 50 mm");
  speciesParameters(o.species);
  if (!(o.distension >= 0.0 && o.distension <= 0.3)) bad("distension must be between 0 and 0.3 (a fraction of body height)");
  if (!(std::abs(o.widthChange) <= 0.3)) bad("width change must be between -0.3 and 0.3 (a fraction of the body's width)");
}

BodyParameters speciesParameters(const std::string& species) {
  if (species == "albifrons") return albifronsParameters();
  if (species == "eel") return eelParameters();
  if (species == "stout") return stoutParameters();
  throwInputError({}, "unknown species '" + species + "': expected albifrons, eel or stout");
}

Point3 distortCast(const ParametricBody& body, const Point3& p, double bendMm, double distension, double lateralBendMm,
                   double widthChange) {
  Point3 q = p;
  const double L = body.length();
  if (widthChange != 0.0) {
    const double s = (q.x() - L * 25.0 / 190.0) / (L * 85.0 / 190.0);  // C2 bump over the trunk
    if (s > 0.0 && s < 1.0) q.y() *= 1.0 + widthChange * std::pow(4.0 * s * (1.0 - s), 3.0);
  }
  // Written as L·25/190 (not L·(25/190)) so that the 190 mm albifrons gets exactly 25, 60 and 50.
  const double bumpStart = L * 25.0 / 190.0, bumpEnd = L * 60.0 / 190.0;
  if (distension != 0.0) {
    const double s = (q.x() - bumpStart) / (bumpEnd - bumpStart);  // C2 bump
    if (s > 0.0 && s < 1.0) {
      const double bump = std::pow(4.0 * s * (1.0 - s), 3.0);
      const double h = body.height(q.x());
      const double w = h > 0.0 ? std::clamp((q.z() - body.ventralZ(q.x())) / h, 0.0, 1.0) : 1.0;
      q.z() -= distension * h * bump * (1.0 - w) * (1.0 - w);
    }
  }
  const double x0 = L * 50.0 / 190.0, span = L - x0;
  if (bendMm != 0.0 && q.x() > x0) {
    const double s = (q.x() - x0) / span;
    const double axisZ = bendMm * s * s * s;
    const double slope = 3.0 * bendMm * s * s / span;
    const double phi = std::atan(slope);
    q = Point3(q.x() - q.z() * std::sin(phi), q.y(), axisZ + q.z() * std::cos(phi));
  }
  if (lateralBendMm != 0.0 && p.x() > x0) {  // stations keep their place along the body (p.x)
    const double s = (p.x() - x0) / span;
    const double axisY = lateralBendMm * s * s * s;
    const double phi = std::atan(3.0 * lateralBendMm * s * s / span);
    q = Point3(q.x() - q.y() * std::sin(phi), axisY + q.y() * std::cos(phi), q.z());
  }
  return q;
}

Point3 digitizerToBody(const SimulatedCast& cast, const Point3& digitizerPoint) {
  return cast.bodyToDigitizer.inverse() * (digitizerPoint * cast.mmPerFileUnit);
}

SimulatedCast simulateCast(const SimulateOptions& options) {
  validate(options);
  SimulatedCast result;
  result.options = options;
  result.body = speciesParameters(options.species);
  result.mmPerFileUnit = options.units == "in" ? 25.4 : 1.0;
  const ParametricBody body(result.body);
  const double L = body.length();
  const std::uint64_t seed = options.seed;

  // Stations: a fixed map of k/(n−1), interior ones jittered.
  {
    SimRandom rng(mixSeed(seed, kStations));
    const int n = options.sectionCount;
    for (int k = 0; k < n; ++k) {
      double x = stationMap(static_cast<double>(k) / (n - 1), result.body.shapeStartMm, result.body.shapeEndMm);
      const double jitter = rng.uniform(-kStationJitterMm, kStationJitterMm);
      // Jitter shrinks with the intervals so that dense station sets keep their order.
      if (k > 0 && k < n - 1) x += jitter * std::min(1.0, 14.0 / (n - 1));
      result.stationsMm.push_back(x);
    }
  }

  std::vector<SimulatedCurveTruth> curves;
  std::vector<std::string> names;
  // Rails: snout tip to tail tip, both ends included.
  {
    SimRandom rng(mixSeed(seed, kRails));
    for (int r = 0; r < 2; ++r) {
      const bool dorsal = r == 0;
      ArcTable table([&](double s) {
        const double x = L * 0.5 * (1.0 - std::cos(kPi * s));
        return dorsal ? body.dorsalRail(x) : body.ventralRail(x);
      }, 0.0, 1.0, 6000);
      std::vector<double> arcs = stylusPositions(table.total(), rng);
      arcs.push_back(table.total());
      SimulatedCurveTruth truth;
      truth.role = dorsal ? CurveRole::DorsalRail : CurveRole::VentralRail;
      truth.reversed = options.randomDirections && rng.coin();
      for (double a : arcs) truth.body.push_back(table.at(truth.reversed ? table.total() - a : a));
      curves.push_back(std::move(truth));
      names.push_back(dorsal ? "dorsal rail" : "ventral rail");
    }
  }
  // Sections: non-planar closed loops around each station.
  for (int k = 0; k < options.sectionCount; ++k) {
    SimRandom rng(mixSeed(seed, kSections + static_cast<std::uint64_t>(k)));
    const double station = result.stationsMm[static_cast<std::size_t>(k)];
    double c[3], phase[3];
    for (int i = 0; i < 3; ++i) c[i] = rng.uniform(0.3, 1.0), phase[i] = rng.uniform(0.0, 2 * kPi);
    auto rawWobble = [&](double t) {
      return c[0] * std::sin(t + phase[0]) + c[1] * std::sin(2 * t + phase[1]) + 0.6 * c[2] * std::sin(3 * t + phase[2]);
    };
    double peak = 0.0;
    for (int i = 0; i < 720; ++i) peak = std::max(peak, std::abs(rawWobble(2 * kPi * i / 720)));
    // Peak wobble 0.7–1.0 mm, less where sections are closer than 3.3 mm, so that
    // neighbouring sections never cross (a person draws them apart on the cast).
    double interval = 1e9;
    if (k > 0) interval = std::min(interval, station - result.stationsMm[static_cast<std::size_t>(k - 1)]);
    if (k + 1 < options.sectionCount) interval = std::min(interval, result.stationsMm[static_cast<std::size_t>(k + 1)] - station);
    const double amplitude = rng.uniform(0.7, 1.0) * std::min(1.0, 0.3 * interval) / peak;
    ArcTable table([&](double t) { return body.pointAtX(station + amplitude * rawWobble(t), t); }, 0.0, 2 * kPi, 2880);
    const double total = table.total();
    const double start = rng.uniform(-2.0, 2.0);
    SimulatedCurveTruth truth;
    truth.role = CurveRole::Section;
    truth.sectionIndex = k;
    truth.stationMm = station;
    truth.reversed = options.randomDirections && rng.coin();
    for (double a : stylusPositions(total, rng)) {
      double arc = std::fmod(start + (truth.reversed ? -a : a), total);
      if (arc < 0.0) arc += total;
      truth.body.push_back(table.at(arc));
    }
    curves.push_back(std::move(truth));
    names.push_back("section " + std::to_string(k + 1));
  }

  // Distortions, pose, noise, units.
  SimRandom poseRng(mixSeed(seed, kPose));
  const Eigen::Quaterniond rotation = uniformRotation(poseRng);
  const Point3 translation = uniformDirection(poseRng) * poseRng.uniform(200.0, 400.0);
  result.bodyToDigitizer = Eigen::Translation3d(translation) * rotation;
  const double sigma = options.noiseMm / std::sqrt(3.0);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    SimRandom noise(mixSeed(seed, kNoise + i));
    SimulatedCurveTruth& truth = curves[i];
    DigitizedCurve curve;
    curve.name = names[i];
    curve.role = truth.role;
    for (const Point3& p : truth.body) {
      truth.cast.push_back(distortCast(body, p, options.bendMm, options.distension, options.lateralBendMm, options.widthChange));
      Point3 q = result.bodyToDigitizer * truth.cast.back();
      const double ex = noise.normal(), ey = noise.normal(), ez = noise.normal();
      q += sigma * Point3(ex, ey, ez);
      DigitizedPoint point;
      point.position = q / result.mmPerFileUnit;
      curve.points.push_back(point);
    }
    result.session.curves.push_back(std::move(curve));
  }
  result.truth = std::move(curves);

  // A person's order (rails, then sections snout → tail) unless shuffled.
  if (options.shuffleCurves) {
    SimRandom rng(mixSeed(seed, kOrder));
    for (std::size_t i = result.truth.size(); i > 1; --i) {
      const std::size_t j = rng.below(i);
      std::swap(result.truth[i - 1], result.truth[j]);
      std::swap(result.session.curves[i - 1], result.session.curves[j]);
    }
  }
  return result;
}

}  // namespace bodymodel
