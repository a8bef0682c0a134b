#pragma once
// Digitized curves as read from a session: named polylines of points that remember
// their source file and line.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "bodymodel/error.hpp"

namespace bodymodel {

using Point3 = Eigen::Vector3d;

struct DigitizedPoint {
  Point3 position = Point3::Zero();  // mm (after unit conversion)
  Point3 stylus = Point3::Zero();    // stylus direction (i j k) when the line had 6 numbers, else zero
  SourceLocation source;             // file:line the point was read from
};

enum class CurveRole {
  Unknown,      // not yet classified
  Rail,         // an open curve along the body; dorsal or ventral decided later
  DorsalRail,
  VentralRail,
  Section,      // a closed cross-section
};

const char* toString(CurveRole role);

struct DigitizedCurve {
  std::string name;                    // as labelled in the file; empty when unnamed
  CurveRole role = CurveRole::Unknown; // from the name when it says so, else Unknown
  SourceLocation source;               // the label line, or the curve's first point
  std::vector<DigitizedPoint> points;
};

// Role a curve name implies ("dorsal rail" -> DorsalRail, "section 7" -> Section, "rail" -> Rail).
// Unknown when the name says nothing about the role.
CurveRole roleFromName(const std::string& name);

struct DigitizedSession {
  std::vector<DigitizedCurve> curves;
  Warnings warnings;
};

}  // namespace bodymodel
