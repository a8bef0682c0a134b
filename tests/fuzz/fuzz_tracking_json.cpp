// Fuzz target of the tracking.json reader: any bytes give a tracking model or a
// bodymodel::Error, never a crash; a model that reads also poses.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/tracking/tracking_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const bodymodel::tracking::TrackingModel model = bodymodel::tracking::readTrackingJson(in, "fuzz.json");
    bodymodel::tracking::Dof dof;
    dof.yawDeg = 30;
    dof.lateralMm = 0.1 * (model.lengthMm - model.rigidLengthMm);
    bodymodel::tracking::poseVertices(model, dof);
  } catch (const bodymodel::Error&) {
    // bad input is expected; anything else escapes and counts as a crash
  }
  return 0;
}
