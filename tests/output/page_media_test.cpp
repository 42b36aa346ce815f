#include "output/page_media.hpp"

#include <cairo.h>
#include <zlib.h>

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "output/data_uri.hpp"

namespace whirl {
namespace {

std::string gunzip(const std::string& packed) {
  z_stream z{};
  EXPECT_EQ(inflateInit2(&z, 15 + 16), Z_OK);
  std::string out(1 << 20, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
  z.avail_in = static_cast<uInt>(packed.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  inflateEnd(&z);
  return out;
}

std::string unbase64_uri(const std::string& uri) {
  const std::string b64 = uri.substr(uri.find(',') + 1);
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (char c : b64) {
    const auto v = alphabet.find(c);
    if (v == std::string::npos) continue;
    bits = (bits << 6) | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xff);
    }
  }
  return out;
}

TEST(PageMedia, AStrokedPathDrawsEachSegmentOnceAtATenthOfAPoint) {
  // A closed triangle traced twice, as a periodic orbit recorded over two periods is.
  const std::string svg =
      "<path style=\"fill:none;stroke:rgb(0%,0%,0%);\" d=\"M 0 0 L 10.04 0 L 10.04 10 L 0 0 L 10.04 0 L 10.04 10 \"/>";
  EXPECT_EQ(compact_svg_paths(svg), "<path style=\"fill:none;stroke:rgb(0%,0%,0%);\" d=\"M0 0h10v10l-10-10\"/>");
  // Negative and fractional coordinates keep their sign and tenth; curves are kept, rounded, and written relative to
  // the point before them: (-0.5, 2.3) then (1, 1) − (-0.5, 2.3) = (1.5, -1.3), (2, 2) → (2.5, -0.3), (3.3, -4.1) →
  // (3.8, -6.4).
  EXPECT_EQ(compact_svg_paths("<path style=\"fill:none;\" d=\"M -0.46 2.25 C 1 1 2 2 3.333 -4.06 \"/>"),
            "<path style=\"fill:none;\" d=\"M-.5 2.3c1.5-1.3 2.5-.3 3.8-6.4\"/>");
  // A dot as Cairo writes it, then the next one 0.4 pt to the right: the second is a relative move.
  EXPECT_EQ(compact_svg_paths("<path style=\"fill:rgb(0%,0%,0%);\" d=\"M 49.4 391.8 C 49.4 393.1 47.5 393.1 47.5 391.8 "
                              "Z M 49.8 391.8 C 49.8 393.1 47.9 393.1 47.9 391.8 Z\"/>"),
            "<path style=\"fill:rgb(0%,0%,0%);\" d=\"M49.4 391.8c0 1.3-1.9 1.3-1.9 0Zm.4 0c0 1.3-1.9 1.3-1.9 0Z\"/>");
}

TEST(PageMedia, AFilledPathKeepsItsSharedEdges) {
  // Two cells sharing an edge: leaving the second copy of it out would open the second cell.
  const std::string svg = "<path style=\"fill:rgb(10%,20%,30%);\" d=\"M 0 0 L 1 0 L 1 1 Z M 1 0 L 0 0 L 0 -1 Z \"/>";
  EXPECT_EQ(compact_svg_paths(svg), "<path style=\"fill:rgb(10%,20%,30%);\" d=\"M0 0h1v1Zm1 0h-1v-1Z\"/>");
}

// A PNG of `width` × `height` pixels with fine detail (stripes), so the smaller image is also the smaller file.
std::string striped_png(int width, int height) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(s);
  for (int i = 0; i < width; i += 2) {
    cairo_set_source_rgb(cr, (i % 7) / 7.0, (i % 5) / 5.0, (i % 3) / 3.0);
    cairo_rectangle(cr, i, 0, 1, height);
    cairo_fill(cr);
  }
  cairo_destroy(cr);
  std::string png;
  cairo_surface_write_to_png_stream(
      s,
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  cairo_surface_destroy(s);
  return png;
}

// A PNG's width and height from its IHDR chunk.
std::pair<unsigned, unsigned> png_size(const std::string& png) {
  if (png.size() < 24) return {0, 0};
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  return {be32(16), be32(20)};
}

TEST(PageMedia, ADownscaledPngHasTheScaledSize) {
  const std::string png = striped_png(200, 100);
  const std::string small = downscale_png(png, 0.5);
  EXPECT_EQ(png_size(small), std::make_pair(100u, 50u));
  EXPECT_EQ(downscale_png(png, 1.0), png);                  // no upscaling
  EXPECT_EQ(downscale_png("not a png", 0.5), "not a png");  // unreadable: unchanged
}

// An embedded image placed at 0.5 pt per pixel holds 2 pixels per point; at 1 pixel per point the page needs half
// of them each way. The <image>'s width and height (its size on the page) stay; an image drawn at no more than
// 1/0.95 of the pixels it needs, one no <use> places, and malformed markup are left as they are.
TEST(PageMedia, EmbeddedImagesAreReencodedAtThePagesPixelsPerPoint) {
  const std::string png = striped_png(200, 100);
  const auto svg = [&](const std::string& matrix) {
    return "<svg><defs><image id=\"image7\" width=\"200\" height=\"100\" xlink:href=\"data:image/png;base64," +
           base64(png) + "\"/></defs><use xlink:href=\"#image7\" transform=\"matrix(" + matrix + ")\"/></svg>";
  };
  const std::string shrunk = shrink_svg_images(svg("0.5,0,0,0.5,10,20"), 1.0);
  const std::size_t at = shrunk.find("base64,") + 7;
  const std::string embedded = unbase64_uri(shrunk.substr(at - 1, shrunk.find('"', at) - at + 1));  // from the ','

  EXPECT_EQ(png_size(embedded), std::make_pair(100u, 50u));
  EXPECT_NE(shrunk.find("<image id=\"image7\" width=\"200\" height=\"100\""), std::string::npos);
  EXPECT_NE(shrunk.find("<use xlink:href=\"#image7\" transform=\"matrix(0.5,0,0,0.5,10,20)\"/></svg>"),
            std::string::npos);
  EXPECT_LT(shrunk.size(), svg("0.5,0,0,0.5,10,20").size());

  EXPECT_EQ(shrink_svg_images(svg("0.5,0,0,0.5,10,20"), 1.9), svg("0.5,0,0,0.5,10,20"));  // scale 0.95: kept
  EXPECT_EQ(shrink_svg_images(svg("1,0,0,1,0,0"), 2.0), svg("1,0,0,1,0,0"));              // needs more: kept
  const std::string unplaced = "<image id=\"a\" xlink:href=\"data:image/png;base64," + base64(png) + "\"/>";
  EXPECT_EQ(shrink_svg_images(unplaced, 0.25), unplaced);  // no <use>: its scale is unknown, taken as 1
  const std::string cut = "<image id=\"a\" xlink:href=\"data:image/png;base64,AAAA";
  EXPECT_EQ(shrink_svg_images(cut, 0.25), cut);
}

TEST(TableLink, SmallTablesPlainLargerOnesCompressedTheLargestBeside) {
  const std::string small = "omega,x\n0.1,0.2\n";
  const TableLink plain = table_link("data/a.csv", small);
  EXPECT_EQ(plain.download, "a.csv");
  EXPECT_FALSE(plain.beside);
  EXPECT_EQ(unbase64_uri(plain.href), small);
  std::string repetitive;
  while (repetitive.size() < 200000) repetitive += "0.55,period-5,0.123456,-0.654321\n";
  const TableLink packed = table_link("data/b.csv", repetitive);
  EXPECT_EQ(packed.download, "b.csv.gz");
  EXPECT_EQ(packed.href.rfind("data:application/gzip;base64,", 0), 0u);
  EXPECT_EQ(gunzip(unbase64_uri(packed.href)), repetitive);  // the same bytes come back
  std::mt19937 random(7);
  std::string noise;
  while (noise.size() < 200000) noise += std::to_string(random()) + ",";
  const TableLink beside = table_link("data/c.csv", noise);
  EXPECT_TRUE(beside.beside);
  EXPECT_EQ(beside.href, "data/c.csv");
  EXPECT_TRUE(table_link("data/d.csv", "").beside);  // not in memory: only beside
}

TEST(TableLink, TheEmbedderKeepsWithinItsBudgetAndAnswersAPathOnce) {
  const std::string small(10000, 'x');
  TableEmbedder tables(20000);
  const TableLink first = tables.link("data/a.csv", small);
  EXPECT_FALSE(first.beside);
  EXPECT_EQ(tables.left(), 20000 - first.embedded_bytes);
  EXPECT_EQ(tables.link("data/a.csv", small).href, first.href);  // asked again: the same, nothing spent
  EXPECT_EQ(tables.left(), 20000 - first.embedded_bytes);
  EXPECT_TRUE(tables.link("data/b.csv", small).beside);  // over what is left
}

}  // namespace
}  // namespace whirl
