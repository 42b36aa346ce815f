whirl_test(figure_tests
  SOURCES ticks_test.cpp naming_test.cpp palette_test.cpp markup_test.cpp builders_test.cpp figure_csv_test.cpp
          cascade_scene_test.cpp waterfall_figure_test.cpp spectrum_grid_test.cpp map_figures_test.cpp census_figures_test.cpp
          transient_figures_test.cpp figure_kinds_test.cpp
  LIBS whirl_figure)
target_compile_options(figure_tests PRIVATE -Wno-missing-field-initializers)  # C++20 designated initializers leave defaulted members out on purpose

whirl_test(diff_figure_tests
  SOURCES diff_figure_test.cpp
  LIBS whirl_figure)
