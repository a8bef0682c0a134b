#include "zip_package.hpp"

#include <zlib.h>

#include <cstdint>
#include <future>

#include "bodymodel/error.hpp"

namespace bodymodel::detail {
namespace {

void put16(std::string& out, unsigned v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>((v >> 8) & 0xff));
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

constexpr unsigned kDeflate = 8;
constexpr unsigned kVersion = 20;    // 2.0: deflate
constexpr unsigned kDosTime = 0;     // 00:00:00
constexpr unsigned kDosDate = 0x21;  // 1980-01-01
constexpr std::size_t kBesideBytes = 1 << 20;  // entries this large are checksummed on a thread of their own

std::string deflateRaw(std::string_view in, int level) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error(ErrorKind::Internal, "zlib: deflateInit2 failed");
  std::string out(deflateBound(&z, static_cast<uLong>(in.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = static_cast<uInt>(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw Error(ErrorKind::Internal, "zlib: deflate did not finish");
  return out;
}

}  // namespace

void ZipPackage::add(std::string_view name, std::string_view contents) {
  if (contents.size() > 0xffffffffu || body_.size() > 0xffffffffu)
    throw Error(ErrorKind::Internal, "zip package entry over 4 GiB (zip64 is not written)");
  const auto checksum = [contents] {
    return static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(contents.data()), static_cast<uInt>(contents.size())));
  };
  std::future<std::uint32_t> crcTask =
      std::async(beside_ && contents.size() >= kBesideBytes ? std::launch::async : std::launch::deferred, checksum);
  const std::string data = deflateRaw(contents, level_);
  const std::uint32_t crc = crcTask.get();
  const auto offset = static_cast<std::uint32_t>(body_.size());
  const auto header = [&](std::string& out, bool central) {
    put32(out, central ? 0x02014b50u : 0x04034b50u);
    if (central) put16(out, kVersion);  // made by
    put16(out, kVersion);               // needed to extract
    put16(out, 0);                      // flags
    put16(out, kDeflate);
    put16(out, kDosTime);
    put16(out, kDosDate);
    put32(out, crc);
    put32(out, static_cast<std::uint32_t>(data.size()));
    put32(out, static_cast<std::uint32_t>(contents.size()));
    put16(out, static_cast<unsigned>(name.size()));
    put16(out, 0);  // extra field
    if (central) {
      put16(out, 0);  // comment
      put16(out, 0);  // disk
      put16(out, 0);  // internal attributes
      put32(out, 0);  // external attributes
      put32(out, offset);
    }
    out.append(name);
  };
  header(body_, false);
  body_.append(data);
  header(directory_, true);
  ++entries_;
}

std::string ZipPackage::finish() {
  std::string out = body_;
  out.append(directory_);
  put32(out, 0x06054b50u);
  put16(out, 0);  // this disk
  put16(out, 0);  // disk with the directory
  put16(out, static_cast<unsigned>(entries_));
  put16(out, static_cast<unsigned>(entries_));
  put32(out, static_cast<std::uint32_t>(directory_.size()));
  put32(out, static_cast<std::uint32_t>(body_.size()));
  put16(out, 0);  // comment
  return out;
}

}  // namespace bodymodel::detail
