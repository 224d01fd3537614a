fs_gtest(viz_test
  SOURCES rcg_parser_test.cpp overlay_test.cpp field_canvas_test.cpp replay_page_test.cpp
  DEPS fs_viz opencv::imgcodecs
  LABELS unit)
# Opens TCP sockets on 127.0.0.1.
fs_gtest(viz_server_test SOURCES replay_server_test.cpp DEPS fs_viz LABELS tool)
