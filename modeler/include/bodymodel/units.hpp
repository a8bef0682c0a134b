#pragma once
// Length units of digitizer files and recipes.
#include <string>

#include "bodymodel/error.hpp"

namespace bodymodel {

// Factor that turns a length in `unit` ("mm", "cm", "in"; a few spellings) into mm.
// An unknown unit is an input error at `where`.
double unitScaleToMm(const std::string& unit, const SourceLocation& where = {});

}  // namespace bodymodel
