#pragma once
// The body frame from the two rails: origin at the snout tip, +x toward the tail tip,
// +z dorsal, +y toward the fish's right (right-handed), millimetres. Every later stage works
// in this frame.
#include <Eigen/Geometry>
#include <vector>

#include "bodymodel/arc_length.hpp"  // pointAtArcFraction, which the frame is found with
#include "bodymodel/curve.hpp"
#include "bodymodel/curve_model.hpp"

namespace bodymodel {

struct BodyFrameFit {
  Eigen::Isometry3d digitizerToBody = Eigen::Isometry3d::Identity();
  bool reverseDorsal = false;   // reverse the dorsal rail's points so that it runs snout -> tail
  bool reverseVentral = false;  // likewise for the ventral rail
  double lengthMm = 0.0;        // snout tip to tail tip
  double snoutGapMm = 0.0;      // distance between the two rails' snout ends
  double tailGapMm = 0.0;       // distance between the two rails' tail ends
};

// Finds the frame from the dorsal and ventral rail points (digitizer frame, mm, in the
// order they were traced). The snout is the end given by `snout`; with SnoutEnd::Auto it
// is the end nearer the body's greatest height. Throws a geometry error when the rails
// coincide or do not run side by side.
BodyFrameFit findBodyFrame(const std::vector<Point3>& dorsal, const std::vector<Point3>& ventral,
                           SnoutEnd snout);

}  // namespace bodymodel
