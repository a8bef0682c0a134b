#include "bodymodel/units.hpp"

#include <algorithm>
#include <cctype>

namespace bodymodel {

double unitScaleToMm(const std::string& unit, const SourceLocation& where) {
  std::string u(unit.size(), ' ');
  std::transform(unit.begin(), unit.end(), u.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (u == "mm" || u == "millimetre" || u == "millimeter" || u == "millimetres" || u == "millimeters")
    return 1.0;
  if (u == "cm" || u == "centimetre" || u == "centimeter") return 10.0;
  if (u == "in" || u == "inch" || u == "inches" || u == "\"") return 25.4;
  throwInputError(where, "unknown unit '" + unit + "'; expected mm, cm or in");
}

}  // namespace bodymodel
