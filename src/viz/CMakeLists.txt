# fs_viz: game logs (fs_rcss reads the .rcg), overlay readers, field pictures and plots (OpenCV), the HTML replay page and its server.
# The viewer template (tools/viewer/) is embedded into the library at build time (cmake/FsEmbed.cmake).
set(viewer_dir ${PROJECT_SOURCE_DIR}/tools/viewer)
set(viewer_header ${CMAKE_CURRENT_BINARY_DIR}/generated/fs/viz/viewer_assets.h)
add_custom_command(
  OUTPUT ${viewer_header}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated/fs/viz
  COMMAND ${CMAKE_COMMAND} -DOUT=${viewer_header} -DNAMESPACE=fs::viz::assets
          "-DINPUTS=kViewerHtml=${viewer_dir}/viewer.html\;kViewerJs=${viewer_dir}/viewer.js\;kViewerCss=${viewer_dir}/viewer.css"
          -P ${PROJECT_SOURCE_DIR}/cmake/FsEmbed.cmake
  DEPENDS ${viewer_dir}/viewer.html ${viewer_dir}/viewer.js ${viewer_dir}/viewer.css
          ${PROJECT_SOURCE_DIR}/cmake/FsEmbed.cmake
  COMMENT "Embedding tools/viewer into fs_viz")

fs_library(fs_viz
  SOURCES game_log.cpp rcg_parser.cpp csv.cpp trace_csv.cpp overlay.cpp file_io.cpp
          field_canvas.cpp field_scenes.cpp line_plot.cpp plot_table.cpp replay_page.cpp replay_server.cpp ${viewer_header}
  DEPS fs_rcss opencv::core opencv::imgproc opencv::imgcodecs nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(fs_viz PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
