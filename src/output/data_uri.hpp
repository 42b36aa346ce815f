// data: URIs, so the HTML report carries its images and downloads inline and references nothing outside.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace whirl {

std::string base64(std::string_view bytes);
std::string data_uri(std::string_view mime, std::string_view bytes);  // "data:<mime>;base64,…"

// The bytes as a gzip file (RFC 1952, no name, time 0: the same bytes give the same file).
std::string gzip(std::string_view bytes);

// How the page offers one data table: small tables as they are (a browser opens them), larger ones
// gzip-compressed (downloaded as NAME.gz, which every desktop opens), and the largest as a link to the file
// beside the page (`beside`), which only works with the report folder. Caps: max_plain_table bytes of text,
// max_gzip_table bytes compressed.
inline constexpr std::size_t max_plain_table = 24 << 10;
inline constexpr std::size_t max_gzip_table = 40 << 10;
struct TableLink {
  std::string href;      // a data: URI, or the path beside the page
  std::string download;  // the download's file name ("" for a link beside the page)
  bool beside = false;
  std::size_t embedded_bytes = 0;  // what the page carries for it (its base64 length)
};
// `path` is the table's path in the report folder ("data/pd-sweep-up.csv"); `text` its content, "" when not
// held in memory (then it can only be beside the page).
TableLink table_link(const std::string& path, std::string_view text, std::string_view mime = "text/csv");

// The same choice within a budget for the whole page: a table is embedded only while what the page embeds stays
// within `budget_bytes`; past it, tables stay beside the page. Asked twice for one path, it answers the same
// (and spends nothing the second time).
class TableEmbedder {
 public:
  explicit TableEmbedder(std::size_t budget_bytes) : left_(budget_bytes) {}
  TableLink link(const std::string& path, std::string_view text, std::string_view mime = "text/csv");
  std::size_t left() const { return left_; }

 private:
  std::size_t left_;
  std::vector<std::pair<std::string, TableLink>> done_;
};

}  // namespace whirl
