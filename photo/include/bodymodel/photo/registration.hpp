#pragma once
// Registration of a lateral reference photo to the model: the similarity (scale, rotation,
// translation) that takes the photo's silhouette outline (grid-plane mm) onto the model's
// lateral projection (body frame x–z, mm; the faired rails are its edges).
//
// How: the photo outline is resampled by arc length; four starts from its principal axes and
// its extremes (the snout at either end of the axis, taken as it is or mirrored) are each
// refined by trimmed ICP (closest points on the model's outline, the closest `trimFraction` of
// the pairs fitted by Umeyama's similarity each step, so that the cast's distortions do not
// pull the fit). The best proper placement is the registration; when a mirrored one fits
// better, the photo shows the other side of the fish (an Input error naming it). Finally the
// placement is refined (scale kept) by rigid ICP of the photo's snout and dorsal edge on the
// model's over the head (anchorStart…anchorEndFraction of the length; the belly is left out, a
// distension may start there): the cast's bends are in the trunk, and the correction is
// measured from the head, which stays where it was digitized.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace bodymodel::photo {

struct RegistrationOptions {
  double spacingMm = 0.5;         // the photo outline is resampled at this spacing
  double trimFraction = 0.8;      // the closest share of point pairs fitted in each ICP step
  int iterations = 60;            // ICP steps per start (fewer when it has converged)
  double anchorStartFraction = 0.03;  // the head, from this fraction of the length
  double anchorEndFraction = 0.25;    // ... to this one, holds the placement
};

struct Registration {
  Eigen::Matrix3d gridToBody = Eigen::Matrix3d::Identity();  // homogeneous 2-D similarity: grid mm → body (x, z) mm
  double scale = 1.0;             // photo mm per model mm
  double rmsMm = 0.0;             // trimmed RMS distance of the outline to the model's after registration, body mm
  double mirroredRmsMm = 0.0;     // the best mirrored placement's (larger unless the photo is mirrored)
  double photoLengthMm = 0.0;     // the fish's length on the photo (along the body axis, grid mm)
  std::vector<Eigen::Vector2d> outlineBody;  // the photo outline in the body frame (x, z)
};

// `modelOutline`: the model's closed lateral outline (x–z); `bodyLengthMm` its length. Throws
// an Input error naming `photo` when the mirrored outline fits better (the other side of the
// fish) or the outline has too few points.
Registration registerLateralPhoto(const std::vector<Eigen::Vector2d>& modelOutline, double bodyLengthMm,
                                  const std::vector<Eigen::Vector2d>& photoOutlineMm, const std::string& photo,
                                  const RegistrationOptions& options = {});

}  // namespace bodymodel::photo
