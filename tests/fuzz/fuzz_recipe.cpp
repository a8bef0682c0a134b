// Fuzz target of the recipe reader: any bytes give a recipe or a bodymodel::Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "bodymodel/error.hpp"
#include "bodymodel/importers/recipe_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    bodymodel::readRecipe(in, "fuzz.toml", "/nonexistent");
  } catch (const bodymodel::Error&) {
    // bad input is expected; anything else escapes and counts as a crash
  }
  return 0;
}
