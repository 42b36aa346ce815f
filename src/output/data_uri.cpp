#include "output/data_uri.hpp"

#include <zlib.h>

#include "base/check.hpp"

namespace whirl {

std::string base64(std::string_view bytes) {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += alphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string data_uri(std::string_view mime, std::string_view bytes) {
  return "data:" + std::string(mime) + ";base64," + base64(bytes);
}

std::string gzip(std::string_view bytes) {
  z_stream z{};
  // windowBits 15 + 16: a gzip wrapper with zlib's default header (no name, time 0, OS unknown).
  const int ok = deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY);
  WHIRL_ASSERT(ok == Z_OK, "zlib deflateInit2 failed");
  std::string out(deflateBound(&z, static_cast<uLong>(bytes.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int done = deflate(&z, Z_FINISH);
  WHIRL_ASSERT(done == Z_STREAM_END, "zlib deflate did not finish within deflateBound");
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

TableLink TableEmbedder::link(const std::string& path, std::string_view text, std::string_view mime) {
  for (const auto& [p, l] : done_)
    if (p == path) return l;
  TableLink l = table_link(path, text, mime);
  if (!l.beside && l.embedded_bytes > left_) l = table_link(path, "", mime);  // over budget: beside the page
  left_ -= l.embedded_bytes;
  done_.emplace_back(path, l);
  return l;
}

TableLink table_link(const std::string& path, std::string_view text, std::string_view mime) {
  const std::string name = path.substr(path.rfind('/') + 1);
  TableLink link;
  if (!text.empty() && text.size() <= max_plain_table) {
    link.href = data_uri(mime, text);
    link.download = name;
  } else if (!text.empty()) {
    const std::string packed = gzip(text);
    if (packed.size() <= max_gzip_table) {
      link.href = data_uri("application/gzip", packed);
      link.download = name + ".gz";
    }
  }
  if (link.href.empty()) {
    link.href = path;
    link.beside = true;
  } else {
    link.embedded_bytes = link.href.size();
  }
  return link;
}

}  // namespace whirl
