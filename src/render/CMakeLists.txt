# whirl_render: Cairo (PNG, SVG, PDF) for 2D figures, OSMesa for 3D scenes, and a null 3D renderer.
add_library(whirl_render STATIC
  text.cpp
  layout.cpp
  dense_layer.cpp
  painter.cpp
  svg_text.cpp
  svg_ids.cpp
  output_file.cpp
  cairo_renderer.cpp
  png_resolution.cpp
  pdf_document.cpp
  null_renderer.cpp
  osmesa_renderer.cpp
  scene_png.cpp)
target_include_directories(whirl_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_render PUBLIC whirl_figure PkgConfig::CAIRO PRIVATE PkgConfig::OSMESA whirl_warnings)
