# fs_viz: game-log/overlay readers, field pictures and plots (OpenCV), the HTML replay page and its server.
fs_library(fs_viz
  SOURCES sexpr.cpp game_log.cpp rcg_parser.cpp csv.cpp trace_csv.cpp overlay.cpp file_io.cpp
          field_canvas.cpp line_plot.cpp
  DEPS opencv::core opencv::imgproc opencv::imgcodecs ZLIB::ZLIB nlohmann_json::nlohmann_json)
