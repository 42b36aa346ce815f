# whirl_figure: plain-data figure descriptions (Figure, Scene3D) and their builders. No Cairo, no GL.
add_library(whirl_figure STATIC
  figure.cpp
  palette.cpp
  ticks.cpp
  markup.cpp
  naming.cpp
  figure_csv.cpp
  plot_layout.cpp
  bifurcation_figure.cpp
  diff_figure.cpp
  orbit_figures.cpp
  spectrum_figures.cpp
  spectrum_grid.cpp
  waterfall_figure.cpp
  sweep_figures.cpp
  mathieu_figure.cpp
  camera.cpp
  cascade_scene.cpp
  strike_figures.cpp
  map_figures.cpp
  transient_figures.cpp
  census_figures.cpp
  machine_figures.cpp)
target_include_directories(whirl_figure PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(whirl_figure PUBLIC Eigen3::Eigen whirl_base PRIVATE whirl_warnings)
