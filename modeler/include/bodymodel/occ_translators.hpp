#pragma once
// OpenCASCADE's STEP and IGES translators keep process-wide state: the Interface_Static
// parameters (read.iges.bspline.continuity, write.step.schema, ...) and their controllers'
// one-time Init. The importers and the exporters hold this one lock while they use them, so
// that builds and writes on several threads at once (the Python module releases the GIL for
// both) neither race nor see each other's parameters.
#include <mutex>

namespace bodymodel {

std::mutex& occTranslatorMutex();

}  // namespace bodymodel
