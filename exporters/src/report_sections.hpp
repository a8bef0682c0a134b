#pragma once
// The sections of report.html (private to the exporters layer), each made from what the output
// folder holds (ReportFolder, read by report.cpp). Each returns its HTML, figures included.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bodymodel/mesh.hpp"
#include "bodymodel/tracking/pose.hpp"

namespace bodymodel::detail::report {

struct MeshFile {
  std::string path;  // relative to the folder; empty when the folder has none
  Mesh mesh;
};

struct ReportFolder {
  nlohmann::ordered_json manifest;
  nlohmann::ordered_json curves;  // curves.json; null when the folder has none
  nlohmann::ordered_json points;  // points.json; null when the folder has none
  MeshFile low, high, print;
  std::optional<tracking::TrackingModel> tracking;
  std::optional<std::string> correctionsCsv;  // corrections.csv as read
  std::optional<std::string> correctionPng;   // correction.png's bytes
  std::optional<std::string> dorsalCorrectionsCsv;  // corrections-dorsal.csv as read
  std::optional<std::string> dorsalCorrectionPng;   // correction-dorsal.png's bytes
};

// Drawing scale shared by the figures: px per mm, from the body's length.
double figureScale(const ReportFolder& folder);

std::string summarySection(const ReportFolder& folder);
std::string viewerSection(const ReportFolder& folder);
std::string curvesSection(const ReportFolder& folder, double pxPerMm);
std::string meshesSection(const ReportFolder& folder, double pxPerMm);
std::string printSection(const ReportFolder& folder, double pxPerMm);
std::string fitSection(const ReportFolder& folder, double pxPerMm);
std::string correctionSection(const ReportFolder& folder);
std::string posesSection(const ReportFolder& folder, double pxPerMm);
std::string qualitySection(const ReportFolder& folder);
std::string warningsSection(const ReportFolder& folder);
std::string timingsSection(const ReportFolder& folder);
std::string inputsSection(const ReportFolder& folder);

// RFC 4648 base64 of `bytes`, for data: URIs.
std::string base64(const std::string& bytes);

}  // namespace bodymodel::detail::report
