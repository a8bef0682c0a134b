#include "bodymodel/recipe.hpp"

namespace bodymodel {

CurveModelOptions curveModelOptions(const Recipe& recipe) {
  CurveModelOptions o;
  o.digitizerToleranceMm = recipe.digitizerMm;
  o.railContactMm = recipe.railContactMm;
  o.up = recipe.up;
  o.snout = recipe.snout;
  o.roles = recipe.roles;
  return o;
}

SweepOptions sweepOptions(const Recipe& recipe) {
  SweepOptions o;
  o.toleranceMm = recipe.surfaceMm;
  o.maintainHeight = recipe.maintainHeight;
  return o;
}

}  // namespace bodymodel
