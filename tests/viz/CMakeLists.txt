fs_gtest(viz_test
  SOURCES rcg_parser_test.cpp overlay_test.cpp field_canvas_test.cpp replay_page_test.cpp plot_table_test.cpp
  DEPS fs_viz opencv::imgcodecs
  LABELS unit)
# Opens TCP sockets on 127.0.0.1.
fs_gtest(viz_server_test SOURCES replay_server_test.cpp DEPS fs_viz LABELS tool)
# Run fs_view as a process (needs the fs_view binary; a few hundred ms).
fs_gtest(viz_tool_test SOURCES fs_view_tool_test.cpp DEPS fs_viz opencv::imgcodecs LABELS tool)
# Headless Chromium replays a page (a few seconds; skips without chromium).
fs_gtest(viz_browser_test SOURCES browser_test.cpp DEPS fs_viz opencv::imgcodecs LABELS browser)
if(TARGET fs_view)
  add_dependencies(viz_tool_test fs_view)
  add_dependencies(viz_browser_test fs_view)
endif()
