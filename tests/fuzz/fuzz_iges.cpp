// Fuzz target of the IGES reader: any bytes give a session or a bodymodel::Error, never a crash.
// (OpenCASCADE reads IGES only from files, so each input goes through a temporary file.)
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/digitizer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    bodymodel::readIgesCurves(in, "fuzz.igs", {});
  } catch (const bodymodel::Error&) {
    // bad input is expected; anything else escapes and counts as a crash
  }
  return 0;
}
