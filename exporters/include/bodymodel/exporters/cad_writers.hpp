#pragma once
// CAD writers: STEP (AP214) and IGES 5.3 through Open CASCADE, in millimetres. The headers
// carry a fixed date (2000-01-01) instead of the time of writing, the file's own name and
// the specimen name, so the same shape gives the same bytes on every run.
#include <TopoDS_Shape.hxx>

#include <filesystem>
#include <string>

namespace bodymodel {

struct CadWriteOptions {
  std::string specimen;  // STEP: FILE_DESCRIPTION; IGES: product identification; empty → "bodymodel surface"
};

// Throws bodymodel::Error: Io naming the path when the file cannot be written, Geometry
// when the shape is null or cannot be translated.
void writeStep(const TopoDS_Shape& shape, const std::filesystem::path& path, const CadWriteOptions& options = {});

// IGES with B-rep solids (entity 186, "write.iges.brep.mode" 1), so a solid reads back
// as a solid.
void writeIges(const TopoDS_Shape& shape, const std::filesystem::path& path, const CadWriteOptions& options = {});

}  // namespace bodymodel
