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
target_link_libraries(whirl_render PUBLIC whirl_figure PkgConfig::CAIRO PRIVATE whirl_warnings)
# OSMesa is opened on the first 3D render (dlopen), not linked: linking it makes every whirl process load
# libLLVM at start-up (docs/architecture.md). Its headers give the function types; the path found here is
# the library opened.
find_library(WHIRL_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBDIR} REQUIRED)
target_include_directories(whirl_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(whirl_render PRIVATE ${CMAKE_DL_LIBS})
set_source_files_properties(osmesa_renderer.cpp PROPERTIES COMPILE_DEFINITIONS
  "WHIRL_OSMESA_LIBRARY=\"${WHIRL_OSMESA_LIBRARY}\"")
