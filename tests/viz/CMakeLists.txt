fs_gtest(viz_test
  SOURCES rcg_parser_test.cpp overlay_test.cpp field_canvas_test.cpp
  DEPS fs_viz opencv::imgcodecs
  LABELS unit)
