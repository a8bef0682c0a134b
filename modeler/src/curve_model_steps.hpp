#pragma once
// The steps of buildCurveSet, one function each, so that tests can run them one at a time
// (internal to the modeler). buildCurveSet runs them in this order:
//   1. classifyCurves: generated names, roles (options, names, then shape), cleaning, point counts;
//   2. pickRails: exactly two rails and at least two sections; which rail is dorsal;
//   3. orientRails: the body frame from the rails (body_frame.hpp), rails turned snout -> tail;
//   4. fairCurve: every curve faired in the body frame, rails first;
//   5. placeSection: a section's rail contacts, its refit through them, one turn around the axis;
//   6. orderSections, then checkSectionNumbers and checkSectionsDoNotCross.
// Every step throws an input error naming the curve's file:line when its check fails.
#include <Eigen/Geometry>
#include <vector>

#include "bodymodel/body_frame.hpp"
#include "bodymodel/curve_model.hpp"

namespace bodymodel::detail {

// A digitized curve after step 1.
struct ClassifiedCurve {
  DigitizedCurve curve;  // cleaned; named; role Section, Rail, DorsalRail or VentralRail
  bool closed = false;   // a section loop
  double rawGapMm = 0.0; // distance between the first and last raw points
  bool roleByShape = false;  // no name or [roles] entry gave the role: closed or open decided it
};

struct ClassifiedCurves {
  std::vector<ClassifiedCurve> curves;  // session order, empty curves left out
  SourceLocation firstSource;           // where the session starts, for errors about it as a whole
};

// Step 1. Cleaning warnings go to `warnings`.
ClassifiedCurves classifyCurves(const DigitizedSession& session, const CurveModelOptions& options, Warnings& warnings);

// Step 2: indices into the classified curves. Sets the two rails' roles to DorsalRail and
// VentralRail: by name, else by options.up (the rail farther along it is dorsal), else the
// first rail is dorsal.
struct RailChoice {
  std::size_t dorsal = 0, ventral = 0;
  std::vector<std::size_t> sections;  // session order
};
RailChoice pickRails(std::vector<ClassifiedCurve>& curves, const CurveModelOptions& options, const SourceLocation& firstSource,
                     Warnings& warnings);

// Step 3: finds the body frame from the two rails (digitizer frame) and reverses their points
// where needed so that both run snout -> tail. With the snout on auto, sections numbered the
// other way from the height profile's snout turn it round (a warning says so). Warns about
// rail ends that do not meet; a body length implausible for the units is an error.
BodyFrameFit orientRails(ClassifiedCurve& dorsal, ClassifiedCurve& ventral, const std::vector<const ClassifiedCurve*>& sections,
                         const CurveModelOptions& options,
                         const SourceLocation& firstSource, Warnings& warnings);

// Step 4: the curve's points taken into the body frame and faired (periodic when closed).
FairedCurve fairCurve(const ClassifiedCurve& curve, const Eigen::Isometry3d& toBody, const CurveModelOptions& options);

// A faired rail sampled densely once (at parameters j / kSamples), with the samples ordered by
// x, for the closest-approach searches of every section against it.
struct RailSamples {
  static constexpr int kSamples = 2048;
  explicit RailSamples(const FairedCurve& rail);
  const FairedCurve* rail;
  std::vector<Point3> points;   // kSamples + 1
  std::vector<int> byX;         // indices into points, x ascending
  std::vector<double> sortedX;  // points[byX[k]].x()
};
struct RailSampling {
  RailSamples dorsal, ventral;
};

// Closest approach of a faired section to a faired rail (its gapMm; not the trace gap): the
// closest pair among 256 section samples and the rail's samples, then alternating projections.
RailContact railContact(const FairedCurve& section, const RailSamples& rail);
RailContact railContact(const FairedCurve& section, const FairedCurve& rail);

// Winding number of a section around the body axis through the midpoint of its rail contacts.
int windingAroundAxis(const FairedCurve& section);

// Step 5: faired, with its rail contacts checked against the section's trace, refitted through
// them (so that the curve network intersects, as the sweep needs), and checked to go once
// around the body. `rails` holds the faired dorsalRail and ventralRail.
FairedCurve placeSection(const ClassifiedCurve& section, const CurveSet& rails, const RailSampling& sampling,
                         const CurveModelOptions& options, Warnings& warnings);

// Step 6: snout -> tail by station (stable: equal stations keep their order).
void orderSections(std::vector<FairedCurve>& sections);
// When at least three sections are all numbered ("section 7"), the numbers must rise or fall
// steadily from snout to tail.
void checkSectionNumbers(const std::vector<FairedCurve>& sections);
// Neighbouring sections (ordered) must not intersect: at every angle around the body axis the
// later one lies farther toward the tail.
void checkSectionsDoNotCross(const std::vector<FairedCurve>& sections);

}  // namespace bodymodel::detail
