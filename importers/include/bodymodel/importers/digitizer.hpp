#pragma once
// Readers of digitizer sessions: MicroScribe text, CSV, OBJ polylines, STEP and IGES curves.
// Every reader parses from a stream and names `sourceName` in errors and point sources, so
// that it can be tested and fuzzed from a string; readDigitizerFile picks one by extension.
//
// Bad input gives one bodymodel::Error (kind Input; Io for files that cannot be read) whose
// message starts with "FILE:LINE:" and says what was expected. The readers check syntax and
// magnitudes only; geometric checks (too few points, missing rails, duplicates) belong to the
// curve model.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "bodymodel/curve.hpp"
#include "bodymodel/recipe.hpp"

namespace bodymodel {

struct ImportOptions {
  double scaleToMm = 1.0;             // multiply every coordinate by this (25.4 for inches)
  double maxAbsCoordinateMm = 5000.0; // |coordinate| beyond this (after scaling) is an absurd magnitude
  std::uintmax_t maxFileBytes = 256ull << 20;  // readDigitizerFile: a larger file is refused (bytes)
};

// MicroScribe text (.txt .asc .dat .xyz): no header; point lines of 3 numbers (x y z) or 6
// (x y z i j k) separated by spaces, tabs and commas, or by ';' with ',' as decimal comma.
// A blank line ends the current curve; a non-numeric line (optionally behind '#', '//' or ';')
// ends it and names the next one.
DigitizedSession readMicroScribeText(std::istream& in, const std::string& sourceName,
                                     const ImportOptions& options = {});

// CSV with a header row naming at least curve,x,y,z (any order, any case; optional i,j,k;
// other columns ignored). Rows form curves by the curve value, in order of first appearance.
DigitizedSession readCurveCsv(std::istream& in, const std::string& sourceName,
                              const ImportOptions& options = {});

// OBJ polylines: 'v x y z', 'l i j ...' (1-based; negative = relative to the last vertex),
// 'o'/'g' name the polylines that follow. Each 'l' is a curve; consecutive 'l' statements under
// one name that continue each other (end index == next start index) are joined.
DigitizedSession readObjPolylines(std::istream& in, const std::string& sourceName,
                                  const ImportOptions& options = {});

// STEP / IGES through OpenCASCADE: every edge becomes a curve sampled about every 1 mm of arc
// length, named after its entity when the file names it. Point sources carry line 0.
DigitizedSession readStepCurves(std::istream& in, const std::string& sourceName,
                                const ImportOptions& options = {});
DigitizedSession readIgesCurves(std::istream& in, const std::string& sourceName,
                                const ImportOptions& options = {});

// Picks the reader by extension: .txt .asc .dat .xyz (text), .csv, .obj, .stp/.step,
// .igs/.iges (case-insensitive). A missing or unreadable file is an Io error naming the path;
// an unknown extension is an Input error.
DigitizedSession readDigitizerFile(const std::filesystem::path& path, const ImportOptions& options = {});

// Reads every file of `input` (in input.units, converted to mm) into one session, curves in
// file order. Errors as readDigitizerFile.
DigitizedSession readSession(const InputOptions& input);

}  // namespace bodymodel
