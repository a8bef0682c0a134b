#include "bodymodel/plausibility.hpp"

#include <fmt/format.h>

#include "bodymodel/units.hpp"

namespace bodymodel {
namespace {

struct UnitChoice {
  const char* option;  // as --units takes it
  const char* words;   // as the message says it
};
// MicroScribe digitizers work in inches or millimetres; centimetres come last.
constexpr UnitChoice kUnits[] = {{"in", "inches"}, {"mm", "millimetres"}, {"cm", "centimetres"}};

}  // namespace

void requirePlausibleBodyLength(double bodyLengthMm, const std::string& units, const SourceLocation& where,
                                const PlausibilityOptions& options) {
  if (bodyLengthMm >= options.minBodyLengthMm && bodyLengthMm <= options.maxBodyLengthMm) return;
  const double declaredScale = unitScaleToMm(units, where);
  std::string fixes;
  for (const UnitChoice& unit : kUnits) {
    const double scale = unitScaleToMm(unit.option);
    if (scale == declaredScale) continue;
    const double length = bodyLengthMm / declaredScale * scale;
    if (length < options.minBodyLengthMm || length > options.maxBodyLengthMm) continue;
    fixes += fmt::format("{}if the files are in {}, use --units {} ({:.1f} mm)", fixes.empty() ? "" : "; ", unit.words,
                         unit.option, length);
  }
  if (fixes.empty()) fixes = "check the units (--units mm, cm or in) and the scale of the digitizer";
  throwInputError(where, fmt::format("the body is {:.1f} mm long in {}, not a plausible fish cast ({:g} to {:g} mm); {}",
                                     bodyLengthMm, units, options.minBodyLengthMm, options.maxBodyLengthMm, fixes));
}

}  // namespace bodymodel
