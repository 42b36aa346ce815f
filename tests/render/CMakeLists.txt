whirl_test(render_tests
  SOURCES png_test.cpp svg_pdf_test.cpp layout_test.cpp cascade_render_test.cpp png_resolution_test.cpp
          output_file_test.cpp svg_ids_test.cpp
  LIBS whirl_render whirl_figure PkgConfig::CAIRO)
target_compile_options(render_tests PRIVATE -Wno-missing-field-initializers)  # designated initializers omit defaults on purpose
