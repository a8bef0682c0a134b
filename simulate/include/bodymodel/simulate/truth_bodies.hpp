#pragma once
// Truth bodies for the operator simulator (operator_session.hpp), as closed triangle-and-quad
// meshes in the body frame (origin at the snout tip, +x toward the tail, +z dorsal, +y the
// fish's right, mm), numbered like the tracking meshes (node 0 the snout pole, rings from the
// dorsal rail toward +y, the tail pole last):
//  - the simulated species (parametric_body.hpp): the knifefish A. albifrons, an eel and a
//    stout, deep 120 mm body;
//  - bodies of real proportions from X-ray outlines (full width and upper and lower edge along
//    the body), with a superellipse section at every station.
#include <filesystem>
#include <string>
#include <vector>

#include "bodymodel/mesh.hpp"
#include "bodymodel/simulate/parametric_body.hpp"

namespace bodymodel {

// A 300 mm eel: long, low, with a rounder section than the knifefish and a pointed tail.
BodyParameters eelParameters();
// A stout, deep-bodied 120 mm fish with a blunt snout and a tall caudal peduncle.
BodyParameters stoutParameters();

// One X-ray outline of a real fish, in mm, along the body from the snout.
struct OutlineProfile {
  std::string name;
  double lengthMm = 0.0;
  std::vector<double> x;      // stations, increasing, from 0 to about lengthMm
  std::vector<double> width;  // full body width at x
  std::vector<double> upper;  // dorsal edge height at x
  std::vector<double> lower;  // ventral edge height at x (below upper)
};

// The outlines of a KRM shape file (TOML, `[[shape]]` tables with name, length and arrays
// x_b, w_b, z_bU, z_bL in metres), converted to mm. Throws an Input error naming the file when
// it cannot be read or a shape lacks those arrays or their lengths differ.
std::vector<OutlineProfile> readKrmOutlines(const std::filesystem::path& path);

struct OutlineBodyOptions {
  double smoothingMm = 0.01;        // Gaussian smoothing of the outline, as a fraction of the length:
                                    // removes the X-ray tracing's pixel steps, keeps the shape
  double exponentDorsal = 2.3;      // superellipse exponent of the upper half (2: an ellipse; > 2 fuller)
  double exponentVentral = 2.0;     // ... of the lower half (< 2 toward a keel)
  double snoutClosure = 0.012;      // the outline closes to a point over about this fraction of the
  double tailClosure = 0.006;       //   length at the snout and the tail (the tracings end open)
  int rings = 400;                  // rings between the poles (cosine-spaced in x)
  int around = 128;                 // nodes per ring
};

// The closed body of an outline: at each station a superellipse section with the outline's
// width and upper and lower edges. Throws a Geometry error when the outline is too short.
Mesh outlineBodyMesh(const OutlineProfile& outline, const OutlineBodyOptions& options = {});

}  // namespace bodymodel
