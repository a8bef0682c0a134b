#include "bodymodel/tracking/pose.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "bodymodel/error.hpp"
#include "bend_table.hpp"

namespace bodymodel::tracking {
namespace {

constexpr std::string_view kDofNames[kDofCount] = {"x", "y", "z", "yaw", "pitch", "roll", "lateral", "dv"};

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

// The rigid motion of one ring in one field: posed = M · rest + b.
struct RingMotion {
  Matrix3 m;
  Vector3 b;
};

Matrix3 rotation(double yawDeg, double pitchDeg, double rollDeg) {
  constexpr double kRad = std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(yawDeg * kRad, Vector3::UnitZ()) * Eigen::AngleAxisd(pitchDeg * kRad, Vector3::UnitY()) *
          Eigen::AngleAxisd(rollDeg * kRad, Vector3::UnitX()))
      .toRotationMatrix();
}

void checkScale(const Scale& s) {
  for (double f : {s.length, s.width, s.height})
    if (!(f > 0.0 && std::isfinite(f)))
      throwInputError({}, fmt::format("pose: scale factors must be positive numbers, found {}, {}, {}", s.length, s.width, s.height));
}

// What every field of one model and scale shares.
struct PoseSetup {
  Matrix3 scale;                   // diagonal
  double rigidMm, bendingMm;       // scaled rigid length and length of the bending part
  double axisY, axisZ;             // the bends' axis: the line through the scaled tail tip along x
  std::vector<double> sigma;       // per ring 0..L: station in the bending part, 0 at the rigid end, 1 at the tail tip
  std::vector<std::size_t> first;  // per ring: its first node; first[L + 1] = node count
};

PoseSetup setup(const TrackingModel& model, const Scale& scale) {
  checkScale(scale);
  PoseSetup s;
  s.scale = Vector3(scale.length, scale.width, scale.height).asDiagonal();
  s.rigidMm = scale.length * model.rigidLengthMm;
  s.bendingMm = scale.length * (model.lengthMm - model.rigidLengthMm);
  s.axisY = scale.width * model.tailTip.y();
  s.axisZ = scale.height * model.tailTip.z();
  const int L = model.grid.stations, A = model.grid.around;
  s.sigma.resize(static_cast<std::size_t>(L) + 1);
  s.first.resize(static_cast<std::size_t>(L) + 2);
  for (int k = 0; k <= L; ++k) {
    s.sigma[static_cast<std::size_t>(k)] = (model.stationMm(k) - model.rigidLengthMm) / (model.lengthMm - model.rigidLengthMm);
    s.first[static_cast<std::size_t>(k)] = k == 0 ? 0 : static_cast<std::size_t>(1 + (k - 1) * A);
  }
  s.first[static_cast<std::size_t>(L)] = model.nodeCount() - 1;
  s.first[static_cast<std::size_t>(L) + 1] = model.nodeCount();
  return s;
}

// The ring motions of one field.
void ringMotions(const PoseSetup& s, const DofRow& d, std::vector<RingMotion>& motions) {
  for (int i = 0; i < kDofCount; ++i)
    if (!std::isfinite(d[i])) throwInputError({}, fmt::format("pose: DOF '{}' is {}, expected a finite number", kDofNames[i], d[i]));
  const Matrix3 global = rotation(d[3], d[4], d[5]);
  const Vector3 snout(d[0], d[1], d[2]);
  const Matrix3 rigid = global * s.scale;
  const double amplitude = std::sqrt(d[6] * d[6] + d[7] * d[7]);
  const double alpha = amplitude / s.bendingMm;
  if (alpha > kMaxBendFraction)
    throwInputError({}, fmt::format("pose: bends of lateral {} mm and dv {} mm move the tail tip {:.4g} mm, more than {} of the "
                                    "bending part's {:.4g} mm",
                                    d[6], d[7], amplitude, kMaxBendFraction, s.bendingMm));
  const BendRow row = bendRow(alpha);
  // The bending plane holds +x and e = (0, ey, ez); rings turn about n = x × e.
  const double ey = amplitude > 0 ? d[6] / amplitude : 0.0, ez = amplitude > 0 ? d[7] / amplitude : 0.0;
  Matrix3 k;  // [n]× with n = (0, −ez, ey)
  k << 0, -ey, -ez, ey, 0, 0, ez, 0, 0;
  const Matrix3 k2 = k * k;
  // A ring turned by θ: T = I + sin θ·K + (1 − cos θ)·K² (Rodrigues), so its motion
  //   M = G T S,  b = t + G (B − T A)
  // (G the rotation, S the scale, A and B its axis point before and after the bend) is a sum of
  // terms that are the same for every ring of the field, weighted by the ring's sin θ, cos θ and
  // bent axis point: they are made once here.
  const Matrix3 gk = global * k, gk2 = global * k2;
  const Matrix3 gks = gk * s.scale, gk2s = gk2 * s.scale;
  const Vector3 p0(s.rigidMm, s.axisY, s.axisZ);  // where the axis leaves the rigid body
  const Vector3 gx = global.col(0), ge = global * Vector3(0, ey, ez);
  const Vector3 gkp0 = gk * p0, gk2p0 = gk2 * p0, gkx = gk.col(0), gk2x = gk2.col(0);
  for (std::size_t r = 0; r < s.sigma.size(); ++r) {
    RingMotion& out = motions[r];
    if (amplitude == 0.0 || !(s.sigma[r] > 0.0)) {
      out.m = rigid;
      out.b = snout;
      continue;
    }
    const BendPoint p = row.at(s.sigma[r]);
    const double versine = 1.0 - p.cos;
    out.m = rigid + p.sin * gks + versine * gk2s;
    // B = p0 + ℓ·X·x + ℓ·Y·e and A = p0 + ℓ·σ·x, so G(B − T A) = ℓX·Gx + ℓY·Ge − sinθ·GK p0
    // − (1 − cos θ)·GK² p0 − ℓσ·(Gx + sinθ·GK x + (1 − cos θ)·GK² x).
    const double along = s.bendingMm * s.sigma[r];
    out.b = snout + (s.bendingMm * p.x - along) * gx + (s.bendingMm * p.y) * ge - p.sin * gkp0 - versine * gk2p0 -
            along * (p.sin * gkx + versine * gk2x);
  }
}

void poseInto(const TrackingModel& model, const PoseSetup& s, const std::vector<RingMotion>& motions, double* out) {
  const double* rest = model.rest.vertices.front().data();
  for (std::size_t r = 0; r < motions.size(); ++r) {
    const Matrix3& m = motions[r].m;
    const Vector3& b = motions[r].b;
    for (std::size_t i = s.first[r]; i < s.first[r + 1]; ++i) {
      const double x = rest[3 * i], y = rest[3 * i + 1], z = rest[3 * i + 2];
      out[3 * i] = m(0, 0) * x + m(0, 1) * y + m(0, 2) * z + b[0];
      out[3 * i + 1] = m(1, 0) * x + m(1, 1) * y + m(1, 2) * z + b[1];
      out[3 * i + 2] = m(2, 0) * x + m(2, 1) * y + m(2, 2) * z + b[2];
    }
  }
}

}  // namespace

std::span<const std::string_view> dofNames() { return kDofNames; }

DofRow toRow(const Dof& d) {
  DofRow r;
  r << d.x, d.y, d.z, d.yawDeg, d.pitchDeg, d.rollDeg, d.lateralMm, d.dvMm;
  return r;
}

Dof dofFromRow(const DofRow& r) { return {r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7]}; }

int TrackingModel::ringOf(std::size_t node) const {
  if (node == 0) return 0;
  if (node + 1 >= nodeCount()) return grid.stations;
  return 1 + static_cast<int>((node - 1) / static_cast<std::size_t>(grid.around));
}

TrackingModel makeTrackingModel(Mesh gridMesh, const GridMeshOptions& grid, double rigidFraction,
                                std::vector<Eigen::Vector3d> midline) {
  const int L = grid.stations, A = grid.around;
  if (L < 2 || A < 3) throwInputError({}, fmt::format("tracking model: a grid needs L ≥ 2 and A ≥ 3, found {}x{}", L, A));
  const std::size_t nodes = static_cast<std::size_t>(L - 1) * A + 2, faces = static_cast<std::size_t>(L) * A;
  if (gridMesh.vertices.size() != nodes || gridMesh.faces.size() != faces)
    throwInputError({}, fmt::format("tracking model: a {}x{} grid mesh has {} nodes and {} faces, found {} and {}", L, A, nodes,
                                    faces, gridMesh.vertices.size(), gridMesh.faces.size()));
  if (!(rigidFraction > 0.0 && rigidFraction < 1.0))
    throwInputError({}, fmt::format("tracking model: rigid fraction must be between 0 and 1 (exclusive), found {}", rigidFraction));
  if (midline.empty()) {
    midline.push_back(gridMesh.vertices.front());
    for (int k = 1; k < L; ++k) {
      // Area centroid of the ring polygon seen along x; the mean x of its nodes.
      double area2 = 0, cy = 0, cz = 0, x = 0;
      for (int i = 0; i < A; ++i) {
        const Vector3& a = gridMesh.vertices[static_cast<std::size_t>(1 + (k - 1) * A + i)];
        const Vector3& b = gridMesh.vertices[static_cast<std::size_t>(1 + (k - 1) * A + (i + 1) % A)];
        const double cross = a.y() * b.z() - b.y() * a.z();
        area2 += cross;
        cy += (a.y() + b.y()) * cross;
        cz += (a.z() + b.z()) * cross;
        x += a.x();
      }
      if (area2 == 0.0) throwInputError({}, fmt::format("tracking model: ring {} of the grid mesh encloses no area", k));
      midline.emplace_back(x / A, cy / (3 * area2), cz / (3 * area2));
    }
    midline.push_back(gridMesh.vertices.back());
  }
  if (midline.size() != static_cast<std::size_t>(L) + 1)
    throwInputError({}, fmt::format("tracking model: {} midline points for {} stations, expected {}", midline.size(), L, L + 1));
  TrackingModel m;
  m.tailTip = gridMesh.vertices.back();
  m.lengthMm = m.tailTip.x();
  if (!(m.lengthMm > 0.0)) throwInputError({}, fmt::format("tracking model: the tail tip is at x = {} mm, expected x > 0", m.lengthMm));
  m.rigidFraction = rigidFraction;
  m.rigidLengthMm = rigidFraction * m.lengthMm;
  m.rest = std::move(gridMesh);
  m.grid = grid;
  m.midline = std::move(midline);
  return m;
}

std::vector<Eigen::Vector3d> poseVertices(const TrackingModel& model, const Dof& dof, const Scale& scale) {
  const PoseSetup s = setup(model, scale);
  std::vector<RingMotion> motions(s.sigma.size());
  ringMotions(s, toRow(dof), motions);
  std::vector<Eigen::Vector3d> out(model.nodeCount());
  poseInto(model, s, motions, out.front().data());
  return out;
}

Mesh poseMesh(const TrackingModel& model, const Dof& dof, const Scale& scale) {
  Mesh m;
  m.vertices = poseVertices(model, dof, scale);
  m.faces = model.rest.faces;
  return m;
}

void poseFields(const TrackingModel& model, const Eigen::Ref<const DofMatrix>& dof, const Scale& scale, std::span<double> out) {
  const std::size_t stride = 3 * model.nodeCount();
  if (out.size() != static_cast<std::size_t>(dof.rows()) * stride)
    throw Error(ErrorKind::Internal, fmt::format("poseFields: {} doubles for {} fields of {} nodes", out.size(), dof.rows(),
                                                 model.nodeCount()));
  const PoseSetup s = setup(model, scale);
  std::vector<RingMotion> motions(s.sigma.size());
  for (Eigen::Index f = 0; f < dof.rows(); ++f) {
    try {
      ringMotions(s, dof.row(f), motions);
    } catch (const Error& e) {
      throwInputError({}, fmt::format("row {} of the DOF (from 0): {}", f, e.message()));
    }
    poseInto(model, s, motions, out.data() + static_cast<std::size_t>(f) * stride);
  }
}

std::vector<double> poseFields(const TrackingModel& model, const Eigen::Ref<const DofMatrix>& dof, const Scale& scale) {
  std::vector<double> out(static_cast<std::size_t>(dof.rows()) * 3 * model.nodeCount());
  poseFields(model, dof, scale, out);
  return out;
}

}  // namespace bodymodel::tracking
