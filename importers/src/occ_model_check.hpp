#pragma once
// What the STEP and IGES readers (curves for sessions, solids for `inspect`) check of the
// model OpenCASCADE loaded, before they transfer it. Private to importers/src.
#include <string>
#include <string_view>

class XSControl_Reader;

namespace bodymodel::detail {

// Rejects a model in which OCC's loader flagged an entity (a parameter of the wrong type, an
// unresolved reference): OCC's transfer dereferences the fields it left empty and crashes.
// The input error names the entity, its line when `stepText` holds the STEP file's text, and
// says "expected EXPECTED".
void requireCleanModel(const XSControl_Reader& reader, std::string_view stepText, const std::string& format,
                       const std::string& sourceName, const std::string& expected);

}  // namespace bodymodel::detail
