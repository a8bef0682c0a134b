// 3MF: a zip package of three parts — [Content_Types].xml, _rels/.rels and the model
// 3D/3dmodel.model (one object, one mesh, in millimetres, one build item). Written here
// rather than through assimp, whose exporter took 0.36 s for the sample's 81,510-triangle
// print mesh (most of it in its bundled deflate) and kept 6 significant digits (1 µm at
// 190 mm, a quarter of the print tolerance); this one writes each coordinate with 10
// significant digits of its double (3MF numbers are decimal text, not float32: 1 nm at
// 190 mm), as the ASCII STL writer does.
#include <fmt/compile.h>
#include <fmt/format.h>

#include <future>
#include <iterator>
#include <ostream>
#include <string>

#include "bodymodel/exporters/mesh_writers.hpp"
#include "bodymodel/text_file.hpp"
#include "mesh_writers_common.hpp"
#include "xml_text.hpp"
#include "zip_package.hpp"

namespace bodymodel {
namespace {

constexpr std::string_view kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\n"
    "<Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\n"
    "<Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>\n"
    "</Types>\n";

constexpr std::string_view kRelationships =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\n"
    "<Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/>\n"
    "</Relationships>\n";


constexpr std::size_t kBesideTriangles = 20000;  // meshes this large are formatted on two threads

// The format strings are compiled (FMT_COMPILE): the same text, written in two thirds of the
// time of one parsed at run time. Each coordinate has 10 significant digits of its double.
std::string modelXml(const Mesh& mesh, const MeshWriteOptions& options) {
  const auto triangles = detail::splitIntoTriangles(mesh);
  // A large mesh's triangles are formatted beside its vertices.
  const bool beside = options.threads != 1 && triangles.size() >= kBesideTriangles;
  const std::launch launch = beside ? std::launch::async : std::launch::deferred;
  std::future<std::string> trianglesXml = std::async(launch, [&] {
    fmt::memory_buffer text;
    text.reserve(triangles.size() * 45);
    auto to = std::back_inserter(text);
    for (const auto& t : triangles) fmt::format_to(to, FMT_COMPILE("<triangle v1=\"{}\" v2=\"{}\" v3=\"{}\"/>\n"), t[0], t[1], t[2]);
    return fmt::to_string(text);
  });
  fmt::memory_buffer xml;
  xml.reserve(mesh.vertices.size() * 60 + triangles.size() * 45 + 1024);  // the triangles' text is appended
  auto out = std::back_inserter(xml);
  fmt::format_to(out,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<model unit=\"millimeter\" xml:lang=\"en-US\" "
                 "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
                 "<metadata name=\"Title\">{0}</metadata>\n"
                 "<resources>\n<object id=\"1\" type=\"model\" name=\"{0}\">\n<mesh>\n<vertices>\n",
                 detail::xmlEscaped(detail::specimenLabel(options)));
  for (const Eigen::Vector3d& p : mesh.vertices)
    fmt::format_to(out, FMT_COMPILE("<vertex x=\"{:.10g}\" y=\"{:.10g}\" z=\"{:.10g}\"/>\n"), p.x(), p.y(), p.z());
  fmt::format_to(out, "</vertices>\n<triangles>\n");
  const std::string trianglesText = trianglesXml.get();
  xml.append(trianglesText.data(), trianglesText.data() + trianglesText.size());
  fmt::format_to(out, "</triangles>\n</mesh>\n</object>\n</resources>\n<build>\n<item objectid=\"1\"/>\n</build>\n</model>\n");
  return fmt::to_string(xml);
}

}  // namespace

void write3mf(const Mesh& mesh, std::ostream& out, const MeshWriteOptions& options) {
  detail::checkMeshIndices(mesh);
  detail::ZipPackage package(1, options.threads != 1);
  package.add("[Content_Types].xml", kContentTypes);
  package.add("_rels/.rels", kRelationships);
  package.add("3D/3dmodel.model", modelXml(mesh, options));
  const std::string bytes = package.finish();
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(ErrorKind::Io, "writing the 3MF stream failed");
}

void write3mf(const Mesh& mesh, const std::filesystem::path& path, const MeshWriteOptions& options) {
  writeFileWith(path, [&](std::ostream& out) { write3mf(mesh, out, options); });
}

}  // namespace bodymodel
