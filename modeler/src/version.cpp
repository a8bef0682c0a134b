// The library's version, compiled in from the generated header (cmake/version.hpp.in).
#include "bodymodel/version.hpp"

namespace bodymodel {

const char* versionString() { return BODYMODEL_VERSION_STRING; }

}  // namespace bodymodel
