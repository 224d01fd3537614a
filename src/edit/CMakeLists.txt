# fs_edit_lib: fs_edit's window mode without the window: document (open/save/autosave rules), session (hit
# test, drag, keys), preview (nets, Delaunay) and the picture. Only the app calls OpenCV highgui.
fs_library(fs_edit_lib
  SOURCES document.cpp key_map.cpp session.cpp preview.cpp editor_view.cpp
  DEPS fs_learn fs_viz opencv::core opencv::imgproc)
