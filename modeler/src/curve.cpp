#include "bodymodel/curve.hpp"

#include <algorithm>
#include <sstream>
#include <cctype>

#include "bodymodel/mesh.hpp"

namespace bodymodel {

const char* toString(CurveRole role) {
  switch (role) {
    case CurveRole::Unknown: return "unknown";
    case CurveRole::Rail: return "rail";
    case CurveRole::DorsalRail: return "dorsal rail";
    case CurveRole::VentralRail: return "ventral rail";
    case CurveRole::Section: return "section";
  }
  return "unknown";
}

CurveRole roleFromName(const std::string& name) {
  std::string lower(name.size(), ' ');
  std::transform(name.begin(), name.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  auto has = [&](const char* word) { return lower.find(word) != std::string::npos; };
  if (has("dorsal") || has("top rail") || has("upper rail")) return CurveRole::DorsalRail;
  if (has("ventral") || has("bottom rail") || has("lower rail")) return CurveRole::VentralRail;
  if (has("section") || has("xsec") || has("cross") || has("profile") || has("slice"))
    return CurveRole::Section;
  // Plain words for the two edges, as a lab may label them ("back", "belly line", "top").
  std::istringstream words(lower);
  for (std::string w; words >> w;) {
    if (w == "back" || w == "top" || w == "upper") return CurveRole::DorsalRail;
    if (w == "belly" || w == "bottom" || w == "lower") return CurveRole::VentralRail;
  }
  if (has("rail")) return CurveRole::Rail;
  return CurveRole::Unknown;
}

std::size_t Mesh::triangleCount() const {
  std::size_t n = 0;
  for (const Face& f : faces) n += isTriangle(f) ? 1 : 2;
  return n;
}

}  // namespace bodymodel
