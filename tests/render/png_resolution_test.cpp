#include "render/png_resolution.hpp"

#include <gtest/gtest.h>

#include "figure/builders.hpp"
#include "png_phys.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "sample_figures.hpp"

namespace whirl {
namespace {

// The PNG's IHDR width: bytes 16..19.
std::uint32_t png_width(const std::string& png) {
  std::uint32_t v = 0;
  for (int i = 16; i < 20; ++i) v = (v << 8) | static_cast<unsigned char>(png[static_cast<std::size_t>(i)]);
  return v;
}

TEST(PngResolution, RoundTripsThroughThePhysChunk) {
  const std::string plain = render_png(make_figure(), 72.0);
  const std::string tagged = with_png_resolution(plain, 600);
  ASSERT_TRUE(test::png_dpi(tagged));
  EXPECT_NEAR(*test::png_dpi(tagged), 600, 0.02);  // 23622 px/m
  // Replacing, not adding: one pHYs however often it is written.
  const std::string again = with_png_resolution(tagged, 300);
  EXPECT_NEAR(*test::png_dpi(again), 300, 0.02);
  EXPECT_EQ(again.size(), tagged.size());
  // Placed right after IHDR (offset 8 + 25).
  EXPECT_EQ(tagged.substr(8 + 25 + 4, 4), "pHYs");
  EXPECT_EQ(with_png_resolution("not a png", 300), "not a png");
}

TEST(PngResolution, PhysChunkCarriesAValidCrc) {
  if (std::system("command -v pngcheck >/dev/null 2>&1") != 0 && std::system("command -v python3 >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "neither pngcheck nor python3 to decode the PNG";
  const std::string png = render_png(make_figure(Preset::journal_column), 300.0);
  const std::string path = ::testing::TempDir() + "whirl-phys.png";
  write_output_file(path, png);
  // zlib's crc32 (python3) as the independent check of every chunk's CRC.
  const std::string cmd =
      "python3 -c \"import sys,zlib,struct;d=open('" + path +
      "','rb').read();i=8\nwhile i<len(d):\n n=struct.unpack('>I',d[i:i+4])[0];t=d[i+4:i+8];"
      "c=struct.unpack('>I',d[i+8+n:i+12+n])[0]\n if zlib.crc32(t+d[i+8:i+8+n])!=c: sys.exit(1)\n i+=12+n\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST(PngResolution, RenderedPngsStateTheirDpiAndJournalSizes) {
  for (const auto& [kind, fig] : test::every_2d_figure(Preset::journal_column)) {
    RenderOptions options;
    options.dpi = journal_min_dpi;
    const std::string png = render_png(fig, options);
    ASSERT_TRUE(test::png_dpi(png)) << kind;
    EXPECT_GE(*test::png_dpi(png), journal_min_dpi - 0.05) << kind;
    EXPECT_EQ(png_width(png), 1050u) << kind;  // 3.5 in × 300 dpi
  }
}

}  // namespace
}  // namespace whirl
