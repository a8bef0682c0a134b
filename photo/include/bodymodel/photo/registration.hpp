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
// placement is refined (scale kept) by a rigid point-to-line fit of the photo's snout and dorsal edge on the
// model's over the head (anchorStart…anchorEndFraction of the length; the belly is left out, a
// distension may start there): the cast's bends are in the trunk, and the correction is
// measured from the head, which stays where it was digitized.
//
// A top photo (registerDorsalPhoto) is registered the same way to the model's dorsal projection
// (body frame x–y: the top view of the sections, its edges the fish's right and left sides),
// held on both edges of the head (a lateral bend and a width change are both in the trunk). A
// fish is nearly symmetric left to right, so its outline seen from below (a mirrored top photo)
// fits almost as well as from above: it is an Input error only when the mirrored placement fits
// clearly better (its RMS below mirrorMargin of the proper one's); a symmetric outline cannot
// tell, and then it does not matter either (its mirror image is itself).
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
  double mirrorMargin = 0.8;          // top photo: mirrored when its RMS is below this share of the proper one's
};

struct Registration {
  Eigen::Matrix3d gridToBody = Eigen::Matrix3d::Identity();  // homogeneous 2-D similarity: grid mm → body (x, z) mm
  double scale = 1.0;             // photo mm per model mm
  double rmsMm = 0.0;             // trimmed RMS distance of the outline to the model's after registration, body mm
  double mirroredRmsMm = 0.0;     // the best mirrored placement's (larger unless the photo is mirrored)
  double photoLengthMm = 0.0;     // the fish's length on the photo (along the body axis, grid mm)
  std::vector<Eigen::Vector2d> outlineBody;  // the photo outline in the body frame (x, z); top photo (x, y)
};

// `modelOutline`: the model's closed lateral outline (x–z); `bodyLengthMm` its length. Throws
// an Input error naming `photo` when the mirrored outline fits better (the other side of the
// fish) or the outline has too few points.
Registration registerLateralPhoto(const std::vector<Eigen::Vector2d>& modelOutline, double bodyLengthMm,
                                  const std::vector<Eigen::Vector2d>& photoOutlineMm, const std::string& photo,
                                  const RegistrationOptions& options = {});

// The same for a top photo: `modelOutline` the model's closed dorsal projection (x–y, the fish's
// right side +y), gridToBody maps grid mm to body (x, y). Throws an Input error naming `photo`
// when the mirrored outline fits clearly better (the fish seen from below).
Registration registerDorsalPhoto(const std::vector<Eigen::Vector2d>& modelOutline, double bodyLengthMm,
                                 const std::vector<Eigen::Vector2d>& photoOutlineMm, const std::string& photo,
                                 const RegistrationOptions& options = {});

}  // namespace bodymodel::photo
