#include "render/svg_ids.hpp"

#include <gtest/gtest.h>

#include "render/cairo_renderer.hpp"

namespace whirl {
namespace {

TEST(SvgIds, SurfacesAndImagesAreNumberedPerDocumentInOrderOfDefinition) {
  const std::string cairo =
      "<svg><defs><image id=\"image1991\" xlink:href=\"data:\"/><image id=\"image1988\"/></defs>"
      "<g id=\"surface1987\"><use xlink:href=\"#image1988\"/><use xlink:href=\"#image1991\"/>"
      "<g clip-path=\"url(#clip3)\"><text>surface1987 #image19</text></g></g></svg>";
  EXPECT_EQ(number_svg_ids(cairo),
            "<svg><defs><image id=\"image1\" xlink:href=\"data:\"/><image id=\"image2\"/></defs>"
            "<g id=\"surface1\"><use xlink:href=\"#image2\"/><use xlink:href=\"#image1\"/>"
            "<g clip-path=\"url(#clip3)\"><text>surface1987 #image19</text></g></g></svg>")
      << "text that is not an id reference and ids the document does not define stay as they are";
}

TEST(SvgIds, ADocumentWithoutCounterIdsIsUnchanged) {
  const std::string svg = "<svg><clipPath id=\"clip1\"/><g clip-path=\"url(#clip1)\"/></svg>";
  EXPECT_EQ(number_svg_ids(svg), svg);
}

// Cairo's counter runs on with every surface the process creates; the SVG of a figure must not.
TEST(SvgIds, AFiguresSvgIsTheSameWhateverWasDrawnBeforeIt) {
  Figure fig = make_figure();
  fig.axes.resize(1);
  ScatterSeries dense;  // enough points to be embedded as an image
  for (int i = 0; i < 6000; ++i) {
    dense.x.push_back(i % 97);
    dense.y.push_back(i % 89);
  }
  fig.axes[0].series.push_back(dense);
  const std::string first = render_svg(fig);
  for (int i = 0; i < 3; ++i) render_png(fig);
  const std::string again = render_svg(fig);
  EXPECT_EQ(first, again);
  EXPECT_NE(first.find("id=\"surface1\""), std::string::npos);
  EXPECT_NE(first.find("<image id=\"image1\""), std::string::npos);
}

}  // namespace
}  // namespace whirl
