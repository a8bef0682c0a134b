#pragma once
// The poseable tracking model: a grid mesh of the body with its rings, midline and rigid
// anterior body, posed by the 8 degrees of freedom of one video field (docs/tracking.md).
//
// Posing applies, in this fixed order (all lengths mm, angles degrees, body frame: origin at
// the snout tip, +x toward the tail tip, +y the fish's right, +z dorsal):
//   1. scale     about the snout: x by Scale::length, y by Scale::width, z by Scale::height;
//   2. bends     behind the rigid anterior body, the midline follows a cubic that leaves the
//                rigid body and moves the tail tip by `lateral` along +y and `dv` along +z;
//                each ring moves with its midline point and turns with the midline's tangent;
//   3. rotation  about the snout: R = Rz(yaw) · Ry(pitch) · Rx(roll) (right-handed: yaw turns
//                +x toward +y, pitch turns +z toward +x, roll turns +y toward +z);
//   4. translation of the snout to (x, y, z).
#include <Eigen/Core>
#include <span>
#include <string_view>
#include <vector>

#include "bodymodel/grid_mesh.hpp"
#include "bodymodel/mesh.hpp"

namespace bodymodel::tracking {

// One field's degrees of freedom. Zero everywhere is the rest pose.
struct Dof {
  double x = 0.0, y = 0.0, z = 0.0;                    // the snout's position, mm
  double yawDeg = 0.0, pitchDeg = 0.0, rollDeg = 0.0;  // degrees, about z, y and x
  double lateralMm = 0.0;                              // lateral bend: tail tip moved along +y, mm
  double dvMm = 0.0;                                   // dorso-ventral bend: tail tip moved along +z, mm
};

inline constexpr int kDofCount = 8;
// The DOF names in column order: x y z yaw pitch roll lateral dv.
std::span<const std::string_view> dofNames();
using DofRow = Eigen::Matrix<double, 1, kDofCount>;
using DofMatrix = Eigen::Matrix<double, Eigen::Dynamic, kDofCount>;  // one field per row
DofRow toRow(const Dof& dof);
Dof dofFromRow(const DofRow& row);

// Per-axis scale factors, applied about the snout before anything else.
struct Scale {
  double length = 1.0;  // x
  double width = 1.0;   // y
  double height = 1.0;  // z
};
inline Scale uniformScale(double s) { return {s, s, s}; }

// A grid mesh (the layout makeGridMesh writes: node 0 the snout pole, then L−1 rings of A nodes
// from the dorsal node toward the right, the last node the tail pole) with what posing needs.
struct TrackingModel {
  Mesh rest;                              // body frame, mm
  GridMeshOptions grid;                   // L stations × A around
  std::vector<Eigen::Vector3d> midline;   // L+1 section centroids: snout pole, rings 1..L−1, tail pole
  double lengthMm = 0.0;                  // x of the tail tip (the tail pole); the snout is at x = 0
  double rigidFraction = 0.4;             // the rigid anterior body as a fraction of lengthMm
  double rigidLengthMm = 0.0;             // rigidFraction · lengthMm: rings with station x ≤ this do not bend
  Eigen::Vector3d tailTip = Eigen::Vector3d::Zero();  // the tail pole; the bends' axis runs through it along x

  std::size_t nodeCount() const { return rest.vertices.size(); }
  // Station x of ring k (0 = snout pole, L = tail pole): its midline point's x.
  double stationMm(int k) const { return midline[static_cast<std::size_t>(k)].x(); }
  // The ring (0 .. L) that node i belongs to.
  int ringOf(std::size_t node) const;
};

// A tracking model of a grid mesh with L×A = `grid`. The midline is each ring's centroid
// (area centroid seen along x, mean x), unless `midline` gives the L+1 section centroids (as
// the surface gives them). Throws an Input error when the mesh does not have the grid's layout
// or rigidFraction is not within (0, 1).
TrackingModel makeTrackingModel(Mesh gridMesh, const GridMeshOptions& grid, double rigidFraction = 0.4,
                                std::vector<Eigen::Vector3d> midline = {});

// Largest bend, as a fraction of the bending part's length (L − rigid length): the tail tip
// cannot move farther sideways than the bending part is long.
inline constexpr double kMaxBendFraction = 0.95;

// The vertices of the model's mesh in one pose. Throws an Input error for a DOF that is not
// finite, a scale that is not positive, or a bend beyond kMaxBendFraction.
std::vector<Eigen::Vector3d> poseVertices(const TrackingModel& model, const Dof& dof, const Scale& scale = {});
// The same as a mesh (the rest mesh's faces).
Mesh poseMesh(const TrackingModel& model, const Dof& dof, const Scale& scale = {});

// Many fields at once: `out` receives F × N × 3 doubles (field, node, x/y/z), F = dof.rows().
// The same numbers as poseVertices for every field; an error names the row (from 0).
void poseFields(const TrackingModel& model, const Eigen::Ref<const DofMatrix>& dof, const Scale& scale, std::span<double> out);
std::vector<double> poseFields(const TrackingModel& model, const Eigen::Ref<const DofMatrix>& dof, const Scale& scale = {});

}  // namespace bodymodel::tracking
