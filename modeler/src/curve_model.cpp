#include "bodymodel/curve_model.hpp"

#include "bodymodel/parallel.hpp"

#include <GCPnts_AbscissaPoint.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <cctype>
#include <cmath>

#include "bodymodel/body_frame.hpp"
#include "bodymodel/bspline_basis.hpp"
#include "bodymodel/curve_cleaning.hpp"
#include "curve_model_steps.hpp"
#include "occ_geometry.hpp"

namespace bodymodel {
namespace detail {
namespace {

std::string where(const SourceLocation& s) { return s.empty() ? std::string("?") : s.str(); }

// Weight of a rail contact among a section's points when the section is refitted: the rail
// is faired from many points, so where it crosses the section it is the better witness
// (it also bridges the gap a person leaves where a section loop closes).
constexpr double kAnchorWeight = 20.0;

bool isRail(CurveRole r) { return r == CurveRole::Rail || r == CurveRole::DorsalRail || r == CurveRole::VentralRail; }

std::vector<Point3> positions(const DigitizedCurve& c) {
  std::vector<Point3> out;
  out.reserve(c.points.size());
  for (const auto& p : c.points) out.push_back(p.position);
  return out;
}

// Number in a section's name ("section 7" -> 7), or -1.
long nameNumber(const std::string& name) {
  const auto digit = std::find_if(name.begin(), name.end(), [](unsigned char ch) { return std::isdigit(ch); });
  if (digit == name.end()) return -1;
  return std::strtol(&*digit, nullptr, 10);
}

// ---- step 1: classify ----------------------------------------------------------------------

// Names, role, cleaning and the point-count checks of one non-empty curve.
ClassifiedCurve classifyCurve(const DigitizedCurve& original, const CurveModelOptions& o, int& unnamed, Warnings& warnings) {
  ClassifiedCurve w;
  w.curve = original;
  DigitizedCurve& c = w.curve;
  if (c.source.empty()) c.source = c.points.front().source;
  if (c.name.empty()) c.name = fmt::format("curve {}", ++unnamed);
  if (const auto it = o.roles.find(c.name); it != o.roles.end()) c.role = it->second;
  else if (c.role == CurveRole::Unknown) c.role = roleFromName(c.name);
  w.rawGapMm = (c.points.back().position - c.points.front().position).norm();
  const double rawLength = polylineLength(c.points, false);
  w.closed = c.role == CurveRole::Section || (c.role == CurveRole::Unknown && w.rawGapMm < o.closedGapFraction * rawLength);
  removeDuplicatePoints(c, o.duplicateDistanceMm, w.closed, warnings);
  if (c.points.size() < 2)
    throwInputError(c.source, fmt::format("curve '{}' is made only of repeated points; expected a traced curve", c.name));
  // A section's slips are looked for once the rails are faired: its points on a rail are then
  // kept, however sharply they stand out (a keel traced along a rail).
  if (!w.closed) removeStylusSlips(c, {o.slipDistanceMm, o.digitizerToleranceMm, {}}, false, warnings);
  if (c.role == CurveRole::Unknown) {
    c.role = w.closed ? CurveRole::Section : CurveRole::Rail;
    w.roleByShape = true;
  }
  if (c.role == CurveRole::Section && c.points.size() < o.minSectionPoints)
    throwInputError(c.source, fmt::format("section '{}' has {} points; expected at least {} points around a cross-section",
                                          c.name, c.points.size(), o.minSectionPoints));
  if (isRail(c.role) && c.points.size() < 4)
    throwInputError(c.source, fmt::format("rail '{}' has {} points; expected at least 4 along the body", c.name, c.points.size()));
  return w;
}

// ---- step 2: pick the rails ----------------------------------------------------------------

// A curve followed, in the same file, by an unlabelled open one that goes on where it stopped
// (within three of its point spacings): a blank line typed inside one curve, a rail or a
// section. Said at that line rather than as "a third rail".
void requireNoSplitCurve(const std::vector<ClassifiedCurve>& work, const std::vector<std::size_t>& rails) {
  for (const std::size_t rail : rails) {
    if (rail == 0) continue;
    const DigitizedCurve& a = work[rail - 1].curve;
    const DigitizedCurve& b = work[rail].curve;
    const SourceLocation& next = b.points.front().source;
    const bool unlabelled = b.source.file == next.file && b.source.line == next.line;
    if (!unlabelled || next.file != a.points.back().source.file || a.points.size() < 2) continue;
    const double spacing = polylineLength(a.points, false) / static_cast<double>(a.points.size() - 1);
    const double gap = (b.points.front().position - a.points.back().position).norm();
    if (gap > 3.0 * spacing) continue;
    const SourceLocation blankLine{next.file, next.line > 1 ? next.line - 1 : next.line, 0};
    if (a.role == CurveRole::Section)
      throwInputError(blankLine,
                      fmt::format("a blank line splits section '{}' in two: its points go on at line {}, {:.2f} mm from "
                                  "where they stopped, and a section is one closed loop; remove the blank line (a blank "
                                  "line ends a curve)",
                                  a.name, next.line, gap));
    throwInputError(blankLine,
                    fmt::format("a blank line splits '{}' in two: the points go on at line {}, {:.2f} mm from where they "
                                "stopped; remove the blank line (a blank line ends a curve), or name the next curve",
                                a.name, next.line, gap));
  }
}

void checkRailAndSectionCounts(const std::vector<ClassifiedCurve>& work, const RailChoice& choice,
                               const std::vector<std::size_t>& rails, const SourceLocation& firstSource) {
  const auto& sections = choice.sections;
  if (rails.empty())
    throwInputError(firstSource, fmt::format("no rails: the session has {} closed curves and no open one; expected two open "
                                             "rails (dorsal and ventral edges)", sections.size()));
  if (rails.size() == 1)
    throwInputError(work[rails[0]].curve.source, fmt::format("only one rail ('{}'); expected two open rails (dorsal and ventral edges)",
                                                             work[rails[0]].curve.name));
  if (rails.size() > 2) {
    requireNoSplitCurve(work, rails);
    const auto& c = work[rails[2]].curve;
    throwInputError(c.source, fmt::format("a third rail '{}'; expected exactly two open curves, the dorsal and ventral rails "
                                          "(the others are '{}' at {} and '{}' at {})",
                                          c.name, work[rails[0]].curve.name, where(work[rails[0]].curve.source),
                                          work[rails[1]].curve.name, where(work[rails[1]].curve.source)));
  }
  if (sections.size() < 2)
    throwInputError(sections.empty() ? firstSource : work[sections[0]].curve.source,
                    fmt::format("{} section(s) found; expected at least 2 closed cross-sections", sections.size()));
}

// Mean of a curve's points along the `up` direction.
double meanAlong(const DigitizedCurve& c, const Eigen::Vector3d& up) {
  double s = 0;
  for (const auto& p : c.points) s += p.position.dot(up);
  return s / c.points.size();
}

// ---- step 5: place a section ---------------------------------------------------------------

// Parameter in [0,1) of the point of a periodic curve closest to p: the best of 200 samples,
// refined by Newton steps.
double periodicParameterOf(const Geom_BSplineCurve& curve, const Point3& p) {
  double guess = 0.0, best = 1e300;
  for (int i = 0; i < 200; ++i) {
    const double d = (toPoint(curve.Value(i / 200.0)) - p).squaredNorm();
    if (d < best) best = d, guess = i / 200.0;
  }
  const double t = closestParameter(curve, p, guess);
  return wrapPeriodic(t);
}

// A point to fit with its weight and whether it was digitized (else an anchor).
struct FitPoints {
  std::vector<Point3> points;
  std::vector<bool> digitized;
  std::vector<double> weights;
};

// The curve's digitized points, with each anchor (point, parameter) inserted where its
// parameter falls among the points' closest parameters on the current curve.
FitPoints withAnchors(const FairedCurve& f, const std::vector<std::pair<Point3, double>>& anchors) {
  FitPoints in;
  for (const auto& p : f.points) in.points.push_back(p.position), in.digitized.push_back(true);
  in.weights.assign(in.points.size(), 1.0);
  if (anchors.empty() || !f.curve) return in;
  std::vector<double> params;
  for (const Point3& p : in.points) params.push_back(periodicParameterOf(*f.curve, p));
  for (const auto& [point, parameter] : anchors) {
    // The interval (cyclic: the last one closes the loop) whose forward arc holds the anchor.
    // Compared as forward arcs, because the parameters of a loop that was not started at the
    // curve's own parameter 0 wrap around inside the list; a step back (noise between two close
    // points) is no interval.
    std::size_t at = params.size();
    for (std::size_t i = 0; i < params.size(); ++i) {
      const double arc = wrapPeriodic(params[(i + 1) % params.size()] - params[i]);
      if (arc < 0.5 && wrapPeriodic(parameter - params[i]) < arc) {
        at = i + 1;
        break;
      }
    }
    const auto offset = static_cast<std::ptrdiff_t>(at);
    params.insert(params.begin() + offset, parameter);
    in.points.insert(in.points.begin() + offset, point);
    in.digitized.insert(in.digitized.begin() + offset, false);
    in.weights.insert(in.weights.begin() + offset, kAnchorWeight);
  }
  return in;
}

// Fits a faired curve to `f.points` (body frame), with optional anchor points that are not
// digitized points (the rail contacts of a section), and fills in the fairing figures of the
// digitized points alone.
void fitCurve(FairedCurve& f, bool closed, const std::vector<std::pair<Point3, double>>& anchors, const CurveModelOptions& o) {
  const FitPoints in = withAnchors(f, anchors);
  const CurveFit fit = closed ? fitClosedCurve(in.points, o.fit, in.weights) : fitOpenCurve(in.points, o.fit, in.weights);
  f.curve = fit.curve;
  double sum = 0.0;
  std::size_t count = 0, index = 0;
  f.fairMaxMm = 0.0;
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    if (!in.digitized[i]) continue;
    const double d = fit.distances[i];
    sum += d * d;
    ++count;
    if (d >= f.fairMaxMm) {
      f.fairMaxMm = d;
      f.worstPoint = f.points[index].source;
    }
    ++index;
  }
  f.fairRmsMm = std::sqrt(sum / std::max<std::size_t>(count, 1));
  GeomAdaptor_Curve adaptor(f.curve);
  f.lengthMm = GCPnts_AbscissaPoint::Length(adaptor);
}

void warnIfRough(const FairedCurve& f, const CurveModelOptions& o, Warnings& warnings) {
  if (f.fairRmsMm > o.digitizerToleranceMm)
    warnings.push_back({f.source, fmt::format("'{}': fairing RMS {:.3f} mm exceeds the digitizer tolerance {:.3f} mm; "
                                              "is the point spacing too coarse for its shape?",
                                              f.name, f.fairRmsMm, o.digitizerToleranceMm)});
}

// How far the rail crossing lies from the polyline of the section's own points.
void traceGap(const FairedCurve& section, RailContact& c) {
  const auto& pts = section.points;
  c.traceGapMm = 1e300;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point3& a = pts[i].position;
    const Point3& b = pts[(i + 1) % pts.size()].position;
    const Point3 ab = b - a;
    const double t = std::clamp((c.point - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    const double d = (a + t * ab - c.point).norm();
    if (d < c.traceGapMm) {
      c.traceGapMm = d;
      c.spacingMm = ab.norm();
    }
  }
}

// The section's trace must pass within the rail-contact distance (plus half its point spacing
// there) of both rail crossings. A point removed as a stylus slip that, but for its slip, would
// lie nearer the crossing than the trace does is named: it may have been the section's point on
// the rail.
void checkTraceMeetsRails(FairedCurve& s, const std::vector<RemovedSlip>& slips, const Eigen::Isometry3d& digitizerToBody,
                          const CurveModelOptions& o) {
  for (const auto& [c, railName] : {std::pair{&s.dorsal, "dorsal"}, std::pair{&s.ventral, "ventral"}}) {
    traceGap(s, *c);
    if (c->traceGapMm <= o.railContactMm + 0.5 * c->spacingMm) continue;
    std::string slipNote;
    double nearest = std::numeric_limits<double>::infinity();
    for (const RemovedSlip& slip : slips) {
      const double d = (digitizerToBody * slip.point.position - c->point).norm();
      if (d - slip.offMm < c->traceGapMm && d < nearest)
        nearest = d, slipNote = fmt::format("; the point at {}, removed as a stylus slip ({:.2f} mm off the curve through the others), "
                                            "lay {:.2f} mm from that rail: if it was no slip, the section meets the rail there "
                                            "(digitize that point again)",
                                            slip.point.source.str(), slip.offMm, d);
    }
    throwInputError(s.source, fmt::format("section '{}' passes {:.2f} mm from the {} rail; expected its points to meet the rail "
                                          "within {:.2f} mm (plus half the {:.2f} mm point spacing there){}",
                                          s.name, c->traceGapMm, railName, o.railContactMm, c->spacingMm, slipNote));
  }
}

// Centre of a section for angles around the body axis: the midpoint of its rail contacts.
Point3 axisPoint(const FairedCurve& s) { return 0.5 * (s.dorsal.point + s.ventral.point); }
// Angle of p around the body axis through `centre`, 0 = dorsal, toward +y positive.
double angleAround(const Point3& centre, const Point3& p) { return std::atan2(p.y() - centre.y(), p.z() - centre.z()); }
constexpr int kAngleSamples = 720;  // samples of a section for angles around the axis

// ---- step 6: order and crossings -----------------------------------------------------------

// x of a section as a function of the angle around the body axis, in `bins` bins (NaN where
// the section has no sample). Used to tell whether two sections cross.
std::vector<double> xByAngle(const FairedCurve& s, int bins) {
  const Point3 centre = axisPoint(s);
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  for (int i = 0; i < kAngleSamples; ++i) {
    const Point3 p = toPoint(s.curve->Value(double(i) / kAngleSamples));
    int b = static_cast<int>(std::floor((angleAround(centre, p) + M_PI) / (2 * M_PI) * bins));
    b = std::clamp(b, 0, bins - 1);
    sum[b] += p.x();
    count[b] += 1;
  }
  std::vector<double> x(bins, std::nan(""));
  for (int b = 0; b < bins; ++b)
    if (count[b] > 0) x[b] = sum[b] / count[b];
  return x;
}

}  // namespace

// Two curves of one name and the same points are one curve pasted twice (hand editing); the
// sweep would see two sections at one station. Same-named curves with other points are fine
// (a lab may label every section just "section").
void requireNoPastedCopies(const std::vector<ClassifiedCurve>& curves) {
  for (std::size_t i = 0; i < curves.size(); ++i)
    for (std::size_t j = i + 1; j < curves.size(); ++j) {
      const DigitizedCurve& a = curves[i].curve;
      const DigitizedCurve& b = curves[j].curve;
      if (a.name != b.name || a.points.size() != b.points.size()) continue;
      bool same = true;
      for (std::size_t k = 0; k < a.points.size() && same; ++k) same = (a.points[k].position - b.points[k].position).norm() < 1e-9;
      if (same)
        throwInputError(b.source, fmt::format("curve '{}' repeats the curve at {} point for point; delete one of the two copies",
                                              b.name, a.source.str()));
    }
}

// Every curve named in [roles] must be one of the session's; a misspelt name would silently
// leave a role to the shape.
void requireRoleNamesExist(const std::vector<ClassifiedCurve>& curves, const CurveModelOptions& o) {
  for (const auto& entry : o.roles) {
    const std::string& name = entry.first;
    if (std::any_of(curves.begin(), curves.end(), [&](const ClassifiedCurve& c) { return c.curve.name == name; })) continue;
    std::vector<std::string> names;
    for (const auto& c : curves) names.push_back("'" + c.curve.name + "'");
    const auto where = o.roleSources.find(name);
    throwInputError(where != o.roleSources.end() ? where->second : SourceLocation{},
                    fmt::format("[roles] names the curve '{}', which the session does not have; its curves are {}", name,
                                fmt::join(names, ", ")));
  }
}

// Roles that no name decided, said once: a user who meant a rail to be a section learns here.
void warnAboutRolesByShape(const std::vector<ClassifiedCurve>& curves, Warnings& warnings) {
  std::vector<std::string> sections, rails;
  SourceLocation first;
  for (const auto& c : curves) {
    if (!c.roleByShape) continue;
    if (first.empty()) first = c.curve.source;
    (c.curve.role == CurveRole::Section ? sections : rails).push_back("'" + c.curve.name + "'");
  }
  if (sections.empty() && rails.empty()) return;
  warnings.push_back({first, fmt::format("roles decided by shape, as no name gives them: {} closed (sections){}{}; name the curves "
                                         "(dorsal, ventral, section N) or set them in [roles]",
                                         sections.size(), sections.empty() ? "" : " " + fmt::format("{}", fmt::join(sections, ", ")),
                                         rails.empty() ? "" : fmt::format(", {} open (rails) {}", rails.size(), fmt::join(rails, ", ")))});
}

ClassifiedCurves classifyCurves(const DigitizedSession& session, const CurveModelOptions& o, Warnings& warnings) {
  ClassifiedCurves out;
  int unnamed = 0;
  for (const DigitizedCurve& original : session.curves) {
    if (original.points.empty()) continue;
    if (out.firstSource.empty()) out.firstSource = original.source.empty() ? original.points.front().source : original.source;
    out.curves.push_back(classifyCurve(original, o, unnamed, warnings));
  }
  if (out.curves.empty()) throwInputError(out.firstSource, "the session holds no points; expected two rails and the sections");
  requireNoPastedCopies(out.curves);
  requireRoleNamesExist(out.curves, o);
  warnAboutRolesByShape(out.curves, warnings);
  return out;
}

RailChoice pickRails(std::vector<ClassifiedCurve>& work, const CurveModelOptions& o, const SourceLocation& firstSource,
                     Warnings& warnings) {
  RailChoice choice;
  std::vector<std::size_t> rails;
  for (std::size_t i = 0; i < work.size(); ++i) (isRail(work[i].curve.role) ? rails : choice.sections).push_back(i);
  checkRailAndSectionCounts(work, choice, rails, firstSource);
  choice.dorsal = rails[0];
  choice.ventral = rails[1];
  const CurveRole r0 = work[rails[0]].curve.role, r1 = work[rails[1]].curve.role;
  if (r0 == r1 && r0 != CurveRole::Rail)
    throwInputError(work[rails[1]].curve.source, fmt::format("rails '{}' and '{}' are both named {}; expected one dorsal and one ventral",
                                                             work[rails[0]].curve.name, work[rails[1]].curve.name, toString(r0)));
  if (r0 == CurveRole::VentralRail || r1 == CurveRole::DorsalRail) {
    std::swap(choice.dorsal, choice.ventral);
  } else if (r0 == CurveRole::Rail && r1 == CurveRole::Rail && o.up) {
    if (meanAlong(work[rails[1]].curve, *o.up) > meanAlong(work[rails[0]].curve, *o.up)) std::swap(choice.dorsal, choice.ventral);
  } else if (r0 == CurveRole::Rail && r1 == CurveRole::Rail) {
    warnings.push_back({work[rails[0]].curve.source,
                        fmt::format("'{}' is taken as the dorsal rail and '{}' as the ventral one because of their order; name "
                                    "them (dorsal, ventral), set them in [roles], or give input.up", work[rails[0]].curve.name,
                                    work[rails[1]].curve.name)});
  }
  work[choice.dorsal].curve.role = CurveRole::DorsalRail;
  work[choice.ventral].curve.role = CurveRole::VentralRail;
  return choice;
}

// With the snout found by the height profile: +1 when the numbers in the sections' names grow
// from that snout toward the tail, -1 when they grow the other way, 0 when fewer than three
// sections are numbered or the numbers do not say.
int sectionNumberDirection(const BodyFrameFit& frame, const std::vector<const ClassifiedCurve*>& sections) {
  std::vector<std::pair<double, long>> byX;  // (station x in the frame, number)
  for (const ClassifiedCurve* c : sections) {
    const long number = nameNumber(c->curve.name);
    if (number < 0 || c->curve.points.empty()) continue;
    Point3 centre = Point3::Zero();
    for (const auto& p : c->curve.points) centre += p.position;
    byX.emplace_back((frame.digitizerToBody * (centre / static_cast<double>(c->curve.points.size()))).x(), number);
  }
  if (byX.size() < 3) return 0;
  std::sort(byX.begin(), byX.end());
  int up = 0, down = 0;
  for (std::size_t k = 1; k < byX.size(); ++k) (byX[k].second > byX[k - 1].second ? up : down) += 1;
  return up > 2 * down ? 1 : down > 2 * up ? -1 : 0;
}

BodyFrameFit orientRails(ClassifiedCurve& dorsal, ClassifiedCurve& ventral, const std::vector<const ClassifiedCurve*>& sections,
                         const CurveModelOptions& o, const SourceLocation& firstSource, Warnings& warnings) {
  BodyFrameFit frame = findBodyFrame(positions(dorsal.curve), positions(ventral.curve), o.snout);
  // The tallest part of most fish lies nearer the snout, but not of all (an archerfish's lies
  // at 0.64 of its length): sections numbered from the snout, as the names say, outvote it.
  if (o.snout == SnoutEnd::Auto && sectionNumberDirection(frame, sections) < 0) {
    frame = findBodyFrame(positions(dorsal.curve), positions(ventral.curve), frame.reverseDorsal ? SnoutEnd::RailStart : SnoutEnd::RailEnd);
    warnings.push_back({dorsal.curve.source, "the snout is taken at the end where the section numbers start (section names "
                                             "are numbered from the snout), not at the end nearer the tallest part of the body; "
                                             "set input.snout (rail-start or rail-end) to choose"});
  }
  if (frame.reverseDorsal) std::reverse(dorsal.curve.points.begin(), dorsal.curve.points.end());
  if (frame.reverseVentral) std::reverse(ventral.curve.points.begin(), ventral.curve.points.end());
  requirePlausibleBodyLength(frame.lengthMm, o.units, o.unitsSource.empty() ? firstSource : o.unitsSource, o.plausibility);
  for (auto [gap, end] : {std::pair{frame.snoutGapMm, "snout"}, std::pair{frame.tailGapMm, "tail"}})
    if (gap > 2 * o.railContactMm)
      warnings.push_back({dorsal.curve.source, fmt::format("the rails end {:.2f} mm apart at the {}; expected them to meet", gap, end)});
  return frame;
}

FairedCurve fairCurve(const ClassifiedCurve& c, const Eigen::Isometry3d& toBody, const CurveModelOptions& o) {
  FairedCurve f;
  f.name = c.curve.name;
  f.role = c.curve.role;
  f.source = c.curve.source;
  f.closureGapMm = c.rawGapMm;
  f.points = c.curve.points;
  for (auto& p : f.points) {
    p.position = toBody * p.position;
    if (p.stylus.squaredNorm() > 0) p.stylus = toBody.linear() * p.stylus;
  }
  fitCurve(f, c.closed, {}, o);
  return f;
}

RailSamples::RailSamples(const FairedCurve& r) : rail(&r), points(kSamples + 1), byX(kSamples + 1) {
  for (int j = 0; j <= kSamples; ++j) points[j] = toPoint(r.curve->Value(double(j) / kSamples));
  std::iota(byX.begin(), byX.end(), 0);
  std::stable_sort(byX.begin(), byX.end(), [&](int a, int b) { return points[a].x() < points[b].x(); });
  sortedX.reserve(byX.size());
  for (int j : byX) sortedX.push_back(points[j].x());
}

RailContact railContact(const FairedCurve& section, const RailSamples& rail) {
  // The closest (section sample, rail sample) pair, first in (section, rail) order among equals,
  // as an exhaustive scan finds it; a rail sample whose x alone is farther than the best pair
  // so far cannot win, so each section sample scans outward in x from its own x only.
  constexpr int kSectionSamples = 256;
  double bestD = 1e300, bestS = 0, bestR = 0;
  int bestI = -1, bestJ = -1;
  const auto consider = [&](int i, int j, const Point3& p) {
    const double d = (rail.points[j] - p).squaredNorm();
    if (d < bestD || (d == bestD && i == bestI && j < bestJ))
      bestD = d, bestI = i, bestJ = j, bestS = double(i) / kSectionSamples, bestR = double(j) / RailSamples::kSamples;
  };
  const int n = static_cast<int>(rail.byX.size());
  for (int i = 0; i < kSectionSamples; ++i) {
    const Point3 p = toPoint(section.curve->Value(double(i) / kSectionSamples));
    const int start = static_cast<int>(std::lower_bound(rail.sortedX.begin(), rail.sortedX.end(), p.x()) - rail.sortedX.begin());
    for (int k = start; k < n; ++k) {
      const double dx = rail.sortedX[k] - p.x();
      if (dx * dx > bestD) break;
      consider(i, rail.byX[k], p);
    }
    for (int k = start - 1; k >= 0; --k) {
      const double dx = p.x() - rail.sortedX[k];
      if (dx * dx > bestD) break;
      consider(i, rail.byX[k], p);
    }
  }
  const Geom_BSplineCurve& railCurve = *rail.rail->curve;
  for (int iter = 0; iter < 8; ++iter) {
    bestR = closestParameter(railCurve, toPoint(section.curve->Value(bestS)), bestR);
    bestS = closestParameter(*section.curve, toPoint(railCurve.Value(bestR)), bestS);
  }
  RailContact c;
  c.sectionParameter = wrapPeriodic(bestS);
  c.railParameter = bestR;
  c.point = toPoint(railCurve.Value(bestR));
  c.gapMm = (toPoint(section.curve->Value(bestS)) - c.point).norm();
  return c;
}

RailContact railContact(const FairedCurve& section, const FairedCurve& rail) { return railContact(section, RailSamples(rail)); }

int windingAroundAxis(const FairedCurve& s) {
  const Point3 centre = axisPoint(s);
  double total = 0.0, previous = 0.0;
  for (int i = 0; i <= kAngleSamples; ++i) {
    const double angle = angleAround(centre, toPoint(s.curve->Value(double(i % kAngleSamples) / kAngleSamples)));
    if (i > 0) {
      double step = angle - previous;
      if (step > M_PI) step -= 2 * M_PI;
      if (step < -M_PI) step += 2 * M_PI;
      total += step;
    }
    previous = angle;
  }
  return static_cast<int>(std::lround(total / (2 * M_PI)));
}

// True when p (digitizer frame) lies within the rail-contact distance of either faired rail.
bool onARail(const Point3& p, const CurveSet& rails, const RailSampling& sampling, const CurveModelOptions& o) {
  const Point3 q = rails.digitizerToBody * p;
  for (const RailSamples* rail : {&sampling.dorsal, &sampling.ventral}) {
    const int start = static_cast<int>(std::lower_bound(rail->sortedX.begin(), rail->sortedX.end(), q.x() - o.railContactMm) - rail->sortedX.begin());
    for (int k = start; k < static_cast<int>(rail->byX.size()) && rail->sortedX[k] <= q.x() + o.railContactMm; ++k)
      if ((rail->points[rail->byX[k]] - q).norm() <= o.railContactMm) return true;
  }
  return false;
}

FairedCurve placeSection(const ClassifiedCurve& classified, const CurveSet& rails, const RailSampling& sampling,
                         const CurveModelOptions& o, Warnings& warnings) {
  ClassifiedCurve section = classified;
  const std::vector<RemovedSlip> slips = removeStylusSlips(
      section.curve, {o.slipDistanceMm, o.digitizerToleranceMm, [&](const Point3& p) { return onARail(p, rails, sampling, o); }}, true,
      warnings);
  if (section.curve.points.size() < o.minSectionPoints)
    throwInputError(section.curve.source, fmt::format("section '{}' has {} points once its stylus slips are removed; expected at least {} "
                                                      "points around a cross-section", section.curve.name, section.curve.points.size(),
                                                      o.minSectionPoints));
  FairedCurve s = fairCurve(section, rails.digitizerToBody, o);
  s.dorsal = railContact(s, sampling.dorsal);
  s.ventral = railContact(s, sampling.ventral);
  checkTraceMeetsRails(s, slips, rails.digitizerToBody, o);
  // Refit through the rail crossings so that the curve network intersects, as a sweep
  // needs; a faired curve alone cuts the corner at a sharp keel or across the closure gap.
  for (int round = 0; round < 2; ++round) {
    fitCurve(s, true, {{s.dorsal.point, s.dorsal.sectionParameter}, {s.ventral.point, s.ventral.sectionParameter}}, o);
    s.dorsal = railContact(s, sampling.dorsal);
    s.ventral = railContact(s, sampling.ventral);
  }
  traceGap(s, s.dorsal);
  traceGap(s, s.ventral);
  warnIfRough(s, o, warnings);
  s.stationMm = 0.5 * (s.dorsal.point.x() + s.ventral.point.x());
  if (std::abs(windingAroundAxis(s)) != 1)
    throwInputError(s.source, fmt::format("section '{}' does not go once around the body between the rails; expected a closed "
                                          "loop around the body axis", s.name));
  return s;
}

void orderSections(std::vector<FairedCurve>& sections) {
  std::stable_sort(sections.begin(), sections.end(), [](const FairedCurve& a, const FairedCurve& b) { return a.stationMm < b.stationMm; });
}

void checkSectionNumbers(const std::vector<FairedCurve>& sections) {
  std::vector<long> numbers;
  for (const auto& s : sections) numbers.push_back(nameNumber(s.name));
  const bool allNumbered = std::all_of(numbers.begin(), numbers.end(), [](long n) { return n >= 0; });
  if (!allNumbered || numbers.size() < 3) return;
  const bool increasing = numbers.back() > numbers.front();
  for (std::size_t k = 1; k < numbers.size(); ++k)
    if ((numbers[k] > numbers[k - 1]) != increasing || numbers[k] == numbers[k - 1]) {
      const auto& s = sections[k];
      throwInputError(s.source, fmt::format("section '{}' lies between '{}' and '{}' along the body (at x = {:.1f} mm); "
                                            "expected the numbers in section names to follow the body from snout to tail",
                                            s.name, sections[k - 1].name,
                                            k + 1 < numbers.size() ? sections[k + 1].name : std::string("the tail"), s.stationMm));
    }
}

void checkSectionsDoNotCross(const std::vector<FairedCurve>& sections) {
  constexpr int kBins = 48;
  std::vector<std::vector<double>> profiles;
  for (const auto& s : sections) profiles.push_back(xByAngle(s, kBins));
  for (std::size_t k = 1; k < sections.size(); ++k) {
    double lowest = 1e300;
    for (int b = 0; b < kBins; ++b)
      if (!std::isnan(profiles[k][b]) && !std::isnan(profiles[k - 1][b]))
        lowest = std::min(lowest, profiles[k][b] - profiles[k - 1][b]);
    if (lowest <= 0.0)
      throwInputError(sections[k].source, fmt::format("section '{}' crosses section '{}' ({}); expected cross-sections that do not intersect",
                                                      sections[k].name, sections[k - 1].name, where(sections[k - 1].source)));
  }
}

}  // namespace detail

CurveSet buildCurveSet(const DigitizedSession& session, const CurveModelOptions& o) {
  using namespace detail;
  CurveSet set;
  set.warnings = session.warnings;
  ClassifiedCurves classified = classifyCurves(session, o, set.warnings);
  std::vector<ClassifiedCurve>& curves = classified.curves;
  const RailChoice rails = pickRails(curves, o, classified.firstSource, set.warnings);
  std::vector<const ClassifiedCurve*> sectionCurves;
  for (std::size_t k : rails.sections) sectionCurves.push_back(&curves[k]);
  const BodyFrameFit frame = orientRails(curves[rails.dorsal], curves[rails.ventral], sectionCurves, o, classified.firstSource, set.warnings);
  set.digitizerToBody = frame.digitizerToBody;
  set.bodyLengthMm = frame.lengthMm;
  // Each rail, then each section, is faired on its own: on several threads, each into its own
  // slot, so the curves and the order of the warnings do not depend on the thread count.
  const int threads = resolveThreads(o.threads);
  FairedCurve* railSlots[2] = {&set.dorsalRail, &set.ventralRail};
  const std::size_t railCurves[2] = {rails.dorsal, rails.ventral};
  parallelFor(2, threads, [&](std::size_t k) { *railSlots[k] = fairCurve(curves[railCurves[k]], set.digitizerToBody, o); }, 1);
  warnIfRough(set.dorsalRail, o, set.warnings);
  warnIfRough(set.ventralRail, o, set.warnings);
  const RailSampling sampling{RailSamples(set.dorsalRail), RailSamples(set.ventralRail)};
  set.sections.resize(rails.sections.size());
  std::vector<Warnings> sectionWarnings(rails.sections.size());
  parallelFor(rails.sections.size(), threads,
              [&](std::size_t k) { set.sections[k] = placeSection(curves[rails.sections[k]], set, sampling, o, sectionWarnings[k]); }, 1);
  for (auto& w : sectionWarnings) set.warnings.insert(set.warnings.end(), w.begin(), w.end());
  orderSections(set.sections);
  checkSectionNumbers(set.sections);
  checkSectionsDoNotCross(set.sections);
  return set;
}

}  // namespace bodymodel
