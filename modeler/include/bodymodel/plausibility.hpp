#pragma once
// Plausibility of a session before the work on it: is the body as long as a fish cast can be
// in the units the files were declared in? A session digitized in inches but read as mm gives
// a body of a few millimetres, and the sweep and print mesh then fail in ways that do not
// point at the units.
#include <string>

#include "bodymodel/error.hpp"

namespace bodymodel {

struct PlausibilityOptions {
  // Fish casts: from a small fry (2 cm) to a large tuna or sturgeon (2 m). Below 20 mm a
  // 190 mm body digitized in inches (7.5 "mm") or centimetres (19 "mm") is caught; above
  // 2000 mm one digitized in mm but declared in inches (4826 mm).
  double minBodyLengthMm = 20.0;
  double maxBodyLengthMm = 2000.0;
};

// Throws an Input error at `where` when `bodyLengthMm` (read in `units`, converted to mm) lies
// outside the plausible range, naming the units that would give a plausible length, e.g.
// "the body is 7.5 mm long in mm, not a plausible fish cast (20 to 2000 mm); if the files are
// in inches, use --units in (190.5 mm)".
void requirePlausibleBodyLength(double bodyLengthMm, const std::string& units, const SourceLocation& where,
                                const PlausibilityOptions& options = {});

}  // namespace bodymodel
