#include "bodymodel/print_mesh.hpp"

#include "bodymodel/parallel.hpp"

#include <Geom_BSplineSurface.hxx>

#include <algorithm>
#include <cmath>
#include <limits>
#include <exception>
#include <fmt/format.h>
#include <thread>

#include "bodymodel/bspline_basis.hpp"
#include "bodymodel/error.hpp"
#include "surface_evaluator.hpp"

namespace bodymodel {
namespace {

using detail::IsoVCurve;
using detail::SurfaceEvaluator;
using detail::SurfacePoint;
using detail::Vec3;

// Share of the tolerance given to the chords around a ring and to the chords along the
// body; a triangle's error is about the sum of the two (hypotenuse of a quadratic bowl).
constexpr double kRingShare = 0.5;
constexpr double kStationShare = 0.5;
constexpr int kMeridians = 48;        // u samples where station spacing is checked
constexpr int kMinRingIntervals = 8;  // every ring has at least this many nodes
constexpr int kMaxDepth = 40;         // bisection depth guard
constexpr int kMaxRefinementPasses = 8;

// Distance from a mesh point to the surface, to first order: the offset from the surface
// point at the same parameters, along the surface normal there (parameter drift along the
// surface does not count). At a pole the normal is undefined and the full offset is used.
double chordDeviation(const SurfacePoint& s, const Vec3& meshPoint) {
  const Vec3 n = s.normal();
  const Vec3 d = meshPoint - s.p;
  return n.isZero() ? d.norm() : std::abs(n.dot(d));
}

// The breaks merged with `minimum` uniform intervals of [lo, hi]: where bisection starts.
std::vector<double> seedParams(const std::vector<double>& breaks, double lo, double hi, int minimum) {
  std::vector<double> out = breaks;
  for (int k = 0; k <= minimum; ++k) out.push_back(lo + (hi - lo) * k / minimum);
  out = sortedDistinct(std::move(out), 1e-9 * (hi - lo));
  out.back() = hi;
  return out;
}

// ---- stations along the body -------------------------------------------------------------

struct StationLine {
  double v;
  std::vector<Vec3> points;  // at the kMeridians sample u
};

// Where bisection starts. At the surface's knots (and uniform seeds): no feature between two
// knots is missed. A triangle budget below one node per knot gets uniform seeds only.
enum class Seeds { AtKnots, Uniform };
constexpr int kMinStationIntervals = 8;         // with Seeds::AtKnots
constexpr int kMinUniformStationIntervals = 6;  // with Seeds::Uniform: 5 rings of 8 nodes, 80 triangles

const std::vector<double>& noBreaks() {
  static const std::vector<double> none;
  return none;
}

class StationPlacer {
 public:
  StationPlacer(const SurfaceEvaluator& s, double tol, Seeds seeds) : s_(s), tol_(tol), seeds_(seeds) {
    for (int k = 0; k < kMeridians; ++k) us_.push_back(s.u0() + s.uPeriod() * k / kMeridians);
  }

  std::vector<double> place() {
    const std::vector<double> seeds =
        seeds_ == Seeds::AtKnots ? seedParams(s_.vBreaks(), s_.v0(), s_.v1(), kMinStationIntervals)
                                 : seedParams(noBreaks(), s_.v0(), s_.v1(), kMinUniformStationIntervals);
    std::vector<double> out{seeds.front()};
    StationLine a = line(seeds.front());
    for (std::size_t i = 1; i < seeds.size(); ++i) {
      StationLine b = line(seeds[i]);
      split(a, b, 0, out);
      a = std::move(b);
    }
    return out;
  }

 private:
  StationLine line(double v) const {
    const IsoVCurve iso = s_.isoV(v);
    StationLine l{v, {}};
    for (double u : us_) l.points.push_back(s_.point(iso, u));
    return l;
  }

  // Appends the stations after a up to and including b, bisecting while a chord is off.
  void split(const StationLine& a, const StationLine& b, int depth, std::vector<double>& out) const {
    double worst = 0.0;
    StationLine mid{0.5 * (a.v + b.v), {}};
    for (double t : {0.25, 0.5, 0.75}) {
      const IsoVCurve iso = s_.isoV(a.v + t * (b.v - a.v));
      for (std::size_t k = 0; k < us_.size(); ++k) {
        const SurfacePoint sp = s_.eval(iso, us_[k]);
        worst = std::max(worst, chordDeviation(sp, (1 - t) * a.points[k] + t * b.points[k]));
        if (t == 0.5) mid.points.push_back(sp.p);
      }
    }
    if (worst > tol_ && depth < kMaxDepth) {
      split(a, mid, depth + 1, out);
      split(mid, b, depth + 1, out);
    } else {
      out.push_back(b.v);
    }
  }

  const SurfaceEvaluator& s_;
  double tol_;
  Seeds seeds_;
  std::vector<double> us_;
};

// ---- nodes around a ring -----------------------------------------------------------------

struct Ring {
  double v = 0.0;
  std::vector<double> u;   // ascending from u0, all < u0 + period
  std::vector<Vec3> p;     // S(u[i], v)
  std::vector<double> edgeError;  // chord error of edge i (node i to i+1), measured at its midpoint
};

void splitRing(const SurfaceEvaluator& s, const IsoVCurve& iso, double tol, double ua, const Vec3& pa,
               double ub, const Vec3& pb, int depth, Ring& ring) {
  const double um = 0.5 * (ua + ub);
  const SurfacePoint sm = s.eval(iso, um);
  const double error = chordDeviation(sm, 0.5 * (pa + pb));
  if (error > tol && depth < kMaxDepth) {
    splitRing(s, iso, tol, ua, pa, um, sm.p, depth + 1, ring);
    splitRing(s, iso, tol, um, sm.p, ub, pb, depth + 1, ring);
  } else {
    ring.edgeError.push_back(error);
    ring.u.push_back(ub);
    ring.p.push_back(pb);
  }
}

Ring makeRing(const SurfaceEvaluator& s, double v, double tol, Seeds where = Seeds::AtKnots) {
  const IsoVCurve iso = s.isoV(v);
  const double u0 = s.u0(), u1 = s.u0() + s.uPeriod();
  const std::vector<double> seeds = seedParams(where == Seeds::AtKnots ? s.uBreaks() : noBreaks(), u0, u1, kMinRingIntervals);
  Ring ring;
  ring.v = v;
  ring.u.push_back(u0);
  ring.p.push_back(s.point(iso, u0));
  for (std::size_t i = 1; i < seeds.size(); ++i) {
    const Vec3 pb = i + 1 == seeds.size() ? ring.p.front() : s.point(iso, seeds[i]);
    splitRing(s, iso, tol, ring.u.back(), ring.p.back(), seeds[i], pb, 0, ring);
  }
  ring.u.pop_back();  // the last node is the seam node again
  ring.p.pop_back();
  // edgeError[i] belongs to the interval ending at node i+1: already in order.
  return ring;
}

// Inserts the midpoint of ring interval i (between node i and i+1, wrapping).
void bisectRingInterval(const SurfaceEvaluator& s, Ring& ring, std::size_t i) {
  const double ua = ring.u[i];
  const double ub = i + 1 < ring.u.size() ? ring.u[i + 1] : s.u0() + s.uPeriod();
  const double um = 0.5 * (ua + ub);
  const IsoVCurve iso = s.isoV(ring.v);
  const Vec3 pa = ring.p[i], pb = ring.p[(i + 1) % ring.p.size()], pm = s.point(iso, um);
  const auto at = static_cast<std::ptrdiff_t>(i) + 1;
  ring.u.insert(ring.u.begin() + at, um);
  ring.p.insert(ring.p.begin() + at, pm);
  ring.edgeError[i] = chordDeviation(s.eval(iso, 0.5 * (ua + um)), 0.5 * (pa + pm));
  ring.edgeError.insert(ring.edgeError.begin() + at, chordDeviation(s.eval(iso, 0.5 * (um + ub)), 0.5 * (pm + pb)));
}

// ---- stitching and measuring -------------------------------------------------------------

// A ring as the stitcher sees it: a pole is a ring of one node.
struct RingView {
  const Ring* ring = nullptr;  // null for a pole
  double v = 0.0;
  Vec3 pole;
  std::uint32_t first = 0;  // index of the first node in the mesh
  std::size_t size() const { return ring ? ring->u.size() : 1; }
};

// Where a band's worst sample lies, to decide what to refine.
struct Defect {
  std::size_t band = 0;
  double error = 0.0;
  bool onRing = false;   // on an edge of ring `ringSide` (0 = lower, 1 = upper)
  int ringSide = 0;
  double u = 0.0;        // parameter of the sample
};

struct BandResult {
  std::vector<Mesh::Face> faces;
  double maxError = 0.0;
  std::vector<Defect> defects;
};

class BandStitcher {
 public:
  BandStitcher(const SurfaceEvaluator& s, double tol) : s_(s), tol_(tol), period_(s.uPeriod()) {}

  // Triangulates the band between rings A (lower v) and B and measures its chord error.
  void stitch(const RingView& A, const RingView& B, std::size_t band, BandResult& out) const {
    const double dv = B.v - A.v;
    const IsoVCurve cut[3] = {s_.isoV(A.v + dv / 3), s_.isoV(A.v + dv / 2), s_.isoV(A.v + 2 * dv / 3)};
    const double cutT[3] = {1.0 / 3, 0.5, 2.0 / 3};
    const std::size_t n = A.size(), m = B.size();
    auto uA = [&](std::size_t i) { return A.ring ? (i < n ? A.ring->u[i] : A.ring->u[0] + period_) : 0.0; };
    auto uB = [&](std::size_t j) { return B.ring ? (j < m ? B.ring->u[j] : B.ring->u[0] + period_) : 0.0; };
    auto pA = [&](std::size_t i) -> const Vec3& { return A.ring ? A.ring->p[i % n] : A.pole; };
    auto pB = [&](std::size_t j) -> const Vec3& { return B.ring ? B.ring->p[j % m] : B.pole; };
    auto idA = [&](std::size_t i) { return A.first + static_cast<std::uint32_t>(i % n); };
    auto idB = [&](std::size_t j) { return B.first + static_cast<std::uint32_t>(j % m); };

    Defect worst{band, -1.0, false, 0, 0.0};
    auto measure = [&](const IsoVCurve& iso, double u, const Vec3& meshPoint, bool onRing, int side) {
      const double e = chordDeviation(s_.eval(iso, u), meshPoint);
      if (e > worst.error) worst = {band, e, onRing, side, u};
    };
    // A triangle's centroid lies on the cut at t = 1/3 when its edge is on ring A, at
    // t = 2/3 when on ring B; its ring edge is measured with the ring, its two other edges
    // as the diagonals they are created as (each diagonal is shared by two triangles).
    auto sampleCentroid = [&](double uam, const Vec3& am, double ubm, const Vec3& bm, int k) {
      const double t = cutT[k];
      measure(cut[k], (1 - t) * uam + t * ubm, (1 - t) * am + t * bm, false, 0);
    };
    // For a pole the u of the apex follows the opposite side (the collapsed edge).
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
      bool advanceA;
      if (!A.ring) advanceA = false;
      else if (!B.ring) advanceA = true;
      else if (i == n) advanceA = false;
      else if (j == m) advanceA = true;
      else {
        const double na = uA(i + 1), nb = uB(j + 1);
        const double eps = 1e-12 * period_;
        if (na < nb - eps) advanceA = true;
        else if (nb < na - eps) advanceA = false;
        else advanceA = (pA(i + 1) - pB(j)).squaredNorm() <= (pA(i) - pB(j + 1)).squaredNorm();
      }
      if (!A.ring && j == m) break;
      if (!B.ring && i == n) break;
      if (advanceA) {
        // Outward = S_v × S_u: (u, v) → (u, v + dv) → (u + du, v).
        out.faces.push_back({idA(i), idB(j), idA(i + 1), Mesh::kNone});
        const double ub = B.ring ? uB(j) : 0.5 * (uA(i) + uA(i + 1));
        sampleCentroid(0.5 * (uA(i) + uA(i + 1)), 0.5 * (pA(i) + pA(i + 1)), ub, pB(j), 0);
        // the new diagonal (a_{i+1}, b_j)
        const double ubd = B.ring ? uB(j) : uA(i + 1);
        measure(cut[1], 0.5 * (uA(i + 1) + ubd), 0.5 * (pA(i + 1) + pB(j)), false, 0);
        ++i;
      } else {
        out.faces.push_back({idA(i), idB(j), idB(j + 1), Mesh::kNone});
        const double ua = A.ring ? uA(i) : 0.5 * (uB(j) + uB(j + 1));
        sampleCentroid(ua, pA(i), 0.5 * (uB(j) + uB(j + 1)), 0.5 * (pB(j) + pB(j + 1)), 2);
        const double uad = A.ring ? uA(i) : uB(j + 1);
        measure(cut[1], 0.5 * (uad + uB(j + 1)), 0.5 * (pA(i) + pB(j + 1)), false, 0);
        ++j;
      }
      if (worst.error > tol_) {
        out.defects.push_back(worst);
        out.maxError = std::max(out.maxError, worst.error);
        worst.error = -1.0;
      }
    }
    out.maxError = std::max(out.maxError, worst.error);
  }

 private:
  const SurfaceEvaluator& s_;
  double tol_;
  double period_;
};

struct Layout {
  std::vector<double> stations;  // v of the poles and rings, snout → tail
  std::vector<Ring> rings;       // rings[k] at stations[k + 1]
};

Layout makeLayout(const SurfaceEvaluator& s, double tol, int threads, Seeds seeds = Seeds::AtKnots) {
  Layout layout;
  layout.stations = StationPlacer(s, kStationShare * tol, seeds).place();
  const std::size_t count = layout.stations.size() - 2;
  layout.rings.resize(count);
  parallelFor(count, threads,
              [&](std::size_t k) { layout.rings[k] = makeRing(s, layout.stations[k + 1], kRingShare * tol, seeds); });
  return layout;
}

std::size_t layoutTriangles(const Layout& layout) {
  std::size_t nodes = 0;
  for (const Ring& r : layout.rings) nodes += r.u.size();
  return 2 * nodes;  // each ring node opens one triangle in the band below and one above
}

struct Assembled {
  Mesh mesh;
  double maxError = 0.0;
  std::vector<Defect> defects;
};

Assembled assemble(const SurfaceEvaluator& s, const Layout& layout, double tol, int threads) {
  Assembled out;
  const std::size_t R = layout.rings.size();
  std::vector<RingView> views(R + 2);
  views[0].v = layout.stations.front();
  views[0].pole = s.point(s.isoV(views[0].v), s.u0());
  out.mesh.vertices.push_back(views[0].pole);
  for (std::size_t k = 0; k < R; ++k) {
    views[k + 1].ring = &layout.rings[k];
    views[k + 1].v = layout.rings[k].v;
    views[k + 1].first = static_cast<std::uint32_t>(out.mesh.vertices.size());
    out.mesh.vertices.insert(out.mesh.vertices.end(), layout.rings[k].p.begin(), layout.rings[k].p.end());
  }
  views[R + 1].v = layout.stations.back();
  views[R + 1].pole = s.point(s.isoV(views[R + 1].v), s.u0());
  views[R + 1].first = static_cast<std::uint32_t>(out.mesh.vertices.size());
  out.mesh.vertices.push_back(views[R + 1].pole);

  const BandStitcher stitcher(s, tol);
  std::vector<BandResult> bands(R + 1);
  parallelFor(bands.size(), threads, [&](std::size_t b) { stitcher.stitch(views[b], views[b + 1], b, bands[b]); });
  out.mesh.faces.reserve(layoutTriangles(layout));
  // Ring edges were measured when the rings were made; report them with the band above.
  for (std::size_t k = 0; k < R; ++k) {
    const Ring& r = layout.rings[k];
    for (std::size_t i = 0; i < r.edgeError.size(); ++i) {
      out.maxError = std::max(out.maxError, r.edgeError[i]);
      if (r.edgeError[i] > tol) {
        const double ub = i + 1 < r.u.size() ? r.u[i + 1] : s.u0() + s.uPeriod();
        out.defects.push_back({k + 1, r.edgeError[i], true, 0, 0.5 * (r.u[i] + ub)});
      }
    }
  }
  for (BandResult& b : bands) {
    out.mesh.faces.insert(out.mesh.faces.end(), b.faces.begin(), b.faces.end());
    out.maxError = std::max(out.maxError, b.maxError);
    out.defects.insert(out.defects.end(), b.defects.begin(), b.defects.end());
  }
  return out;
}

std::size_t ringIntervalAt(const Ring& ring, double u, double u0, double period) {
  double t = std::fmod(u - u0, period);
  if (t < 0) t += period;
  auto it = std::upper_bound(ring.u.begin(), ring.u.end(), u0 + t);
  return it == ring.u.begin() ? 0 : static_cast<std::size_t>(it - ring.u.begin()) - 1;
}

// Refines the layout where the measured chord error exceeded the tolerance: an error on a
// ring edge bisects that ring interval; an error inside a band bisects the band (a new ring)
// when the chord along the body is the larger part of it, otherwise the ring intervals.
void refine(const SurfaceEvaluator& s, Layout& layout, const std::vector<Defect>& defects, double tol) {
  const std::size_t R = layout.rings.size();
  std::vector<std::vector<std::size_t>> ringSplits(R);
  std::vector<bool> bandSplit(R + 1, false);
  for (const Defect& d : defects) {
    const std::size_t lower = d.band, upper = d.band + 1;  // view indices; rings are view − 1
    auto splitRingAt = [&](std::size_t view) {
      if (view == 0 || view == R + 1) return;
      const Ring& r = layout.rings[view - 1];
      ringSplits[view - 1].push_back(ringIntervalAt(r, d.u, s.u0(), s.uPeriod()));
    };
    if (d.onRing) {
      splitRingAt(d.ringSide == 0 ? lower : upper);
      continue;
    }
    const double va = layout.stations[lower], vb = layout.stations[upper];
    const Vec3 pa = s.point(d.u, va), pb = s.point(d.u, vb);
    const double along = chordDeviation(s.eval(d.u, 0.5 * (va + vb)), 0.5 * (pa + pb));
    if (along > 0.5 * d.error || along > kStationShare * tol) {
      bandSplit[d.band] = true;
    } else {
      splitRingAt(lower);
      splitRingAt(upper);
    }
  }
  for (std::size_t k = 0; k < R; ++k) {
    auto& splits = ringSplits[k];
    std::sort(splits.begin(), splits.end());
    splits.erase(std::unique(splits.begin(), splits.end()), splits.end());
    for (auto it = splits.rbegin(); it != splits.rend(); ++it) bisectRingInterval(s, layout.rings[k], *it);
  }
  Layout next;
  next.stations.push_back(layout.stations.front());
  for (std::size_t b = 0; b <= R; ++b) {
    if (bandSplit[b]) {
      const double vm = 0.5 * (layout.stations[b] + layout.stations[b + 1]);
      next.stations.push_back(vm);
      next.rings.push_back(makeRing(s, vm, kRingShare * tol));
    }
    next.stations.push_back(layout.stations[b + 1]);
    if (b < R) next.rings.push_back(std::move(layout.rings[b]));
  }
  layout = std::move(next);
}

// Adds nodes to the longest ring edges until the mesh has `wanted` triangles (±1).
void padToCount(const SurfaceEvaluator& s, Layout& layout, std::size_t wanted) {
  while (layoutTriangles(layout) + 2 <= wanted) {
    std::size_t bestRing = 0, bestEdge = 0;
    double best = -1.0;
    for (std::size_t k = 0; k < layout.rings.size(); ++k) {
      const Ring& r = layout.rings[k];
      for (std::size_t i = 0; i < r.p.size(); ++i) {
        const double len = (r.p[(i + 1) % r.p.size()] - r.p[i]).squaredNorm();
        if (len > best) best = len, bestRing = k, bestEdge = i;
      }
    }
    bisectRingInterval(s, layout.rings[bestRing], bestEdge);
  }
}

PrintMesh finish(Assembled&& a, const Layout& layout, double tol, int passes) {
  PrintMesh out;
  out.mesh = std::move(a.mesh);
  out.max_chord_mm = a.maxError;
  out.tolerance_mm = tol;
  out.triangles = out.mesh.faces.size();
  out.vertices = out.mesh.vertices.size();
  out.rings = layout.rings.size();
  out.min_ring_nodes = out.rings ? layout.rings.front().u.size() : 0;
  for (const Ring& r : layout.rings) {
    out.min_ring_nodes = std::min(out.min_ring_nodes, r.u.size());
    out.max_ring_nodes = std::max(out.max_ring_nodes, r.u.size());
  }
  out.refinement_passes = passes;
  return out;
}

}  // namespace

PrintMesh makePrintMesh(const Geom_BSplineSurface& surface, const PrintMeshOptions& options) {
  if (!(options.maxChordMm > 0.0) || !std::isfinite(options.maxChordMm))
    throwInputError({}, fmt::format("print mesh: the chord tolerance must be a positive number of mm, got {}",
                                    options.maxChordMm));
  if (options.targetTriangles && *options.targetTriangles < PrintMeshOptions::kMinTargetTriangles)
    throwInputError({}, fmt::format("print mesh: target triangle count must be at least {}, got {}",
                                    PrintMeshOptions::kMinTargetTriangles, *options.targetTriangles));
  const int threads = resolveThreads(options.threads);
  const SurfaceEvaluator s(surface);
  if (!(s.u1() > s.u0()) || !(s.v1() > s.v0())) throwGeometryError("print mesh: the surface has an empty parameter range");

  if (!options.targetTriangles) {
    const double tol = options.maxChordMm;
    Layout layout = makeLayout(s, tol, threads);
    Assembled a = assemble(s, layout, tol, threads);
    int passes = 0;
    while (!a.defects.empty() && passes < kMaxRefinementPasses) {
      refine(s, layout, a.defects, tol);
      a = assemble(s, layout, tol, threads);
      ++passes;
    }
    return finish(std::move(a), layout, tol, passes);
  }

  // Triangle count ~ 1/tolerance: secant steps in log space, then pad with single nodes.
  const double wanted = static_cast<double>(*options.targetTriangles);
  constexpr double kCoarsest = std::numeric_limits<double>::infinity();  // no bisection: the seeds alone
  const Seeds seeds = static_cast<double>(layoutTriangles(makeLayout(s, kCoarsest, threads))) > 0.995 * wanted
                          ? Seeds::Uniform
                          : Seeds::AtKnots;
  double tol = options.maxChordMm;
  Layout layout = makeLayout(s, tol, threads, seeds);
  Layout below;  // best layout with fewer triangles than wanted
  bool haveBelow = false;
  // Aim at ½ % so the 1 % promise holds with margin; otherwise pad the closest layout below.
  auto off = [&](const Layout& l) { return std::abs(static_cast<double>(layoutTriangles(l)) - wanted); };
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double count = static_cast<double>(layoutTriangles(layout));
    if (count < wanted && (!haveBelow || count > static_cast<double>(layoutTriangles(below)))) {
      below = layout;
      haveBelow = true;
    }
    if (off(layout) <= 0.005 * wanted) break;
    tol *= std::clamp(count / wanted, 0.25, 4.0);
    layout = makeLayout(s, tol, threads, seeds);
  }
  if (off(layout) > 0.005 * wanted) {
    if (!haveBelow)
      throwGeometryError(fmt::format("print mesh: cannot make as few as {} triangles; the coarsest print mesh of this surface "
                                     "has {}",
                                     *options.targetTriangles, layoutTriangles(makeLayout(s, kCoarsest, threads, seeds))));
    layout = std::move(below);
    padToCount(s, layout, *options.targetTriangles);
  }
  return finish(assemble(s, layout, tol, threads), layout, tol, 0);
}

std::size_t uniformGridTriangles(const Geom_BSplineSurface& surface, double maxChordMm) {
  const SurfaceEvaluator s(surface);
  // Uniform counts that meet the same per-direction budgets as the adaptive mesh.
  auto worstAlongV = [&](int intervals) {
    double worst = 0.0;
    for (int k = 0; k < intervals; ++k) {
      const double va = s.v0() + (s.v1() - s.v0()) * k / intervals, vb = s.v0() + (s.v1() - s.v0()) * (k + 1) / intervals;
      const IsoVCurve a = s.isoV(va), b = s.isoV(vb), m = s.isoV(0.5 * (va + vb));
      for (int q = 0; q < kMeridians; ++q) {
        const double u = s.u0() + s.uPeriod() * q / kMeridians;
        worst = std::max(worst, chordDeviation(s.eval(m, u), 0.5 * (s.point(a, u) + s.point(b, u))));
      }
    }
    return worst;
  };
  auto smallest = [](auto&& worst, double tol) {
    int hi = 8;
    while (worst(hi) > tol && hi < (1 << 20)) hi *= 2;
    int lo = hi / 2;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      (worst(mid) > tol ? lo : hi) = mid;
    }
    return hi;
  };
  const int nv = smallest(worstAlongV, kStationShare * maxChordMm);
  auto worstAroundU = [&](int intervals) {
    double worst = 0.0;
    for (int k = 1; k < nv; ++k) {
      const IsoVCurve line = s.isoV(s.v0() + (s.v1() - s.v0()) * k / nv);
      for (int q = 0; q < intervals; ++q) {
        const double ua = s.u0() + s.uPeriod() * q / intervals, ub = s.u0() + s.uPeriod() * (q + 1) / intervals;
        worst = std::max(worst, chordDeviation(s.eval(line, 0.5 * (ua + ub)), 0.5 * (s.point(line, ua) + s.point(line, ub))));
      }
    }
    return worst;
  };
  const int nu = smallest(worstAroundU, kRingShare * maxChordMm);
  return 2 * static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv - 1);
}

}  // namespace bodymodel
