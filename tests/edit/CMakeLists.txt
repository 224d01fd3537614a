fs_gtest(edit_unit_test
  SOURCES document_test.cpp session_test.cpp editor_view_test.cpp
  DEPS fs_edit_lib
  LABELS unit)
# The real fs_edit window on an Xvfb display, driven with xdotool, screenshot compared with a reference.
# Skips when Xvfb or xdotool is missing (tools/setup.sh installs them). A few seconds.
if(TARGET fs_edit)
  fs_gtest(edit_window_test SOURCES window_test.cpp DEPS fs_edit_lib opencv::imgcodecs LABELS browser)
  add_dependencies(edit_window_test fs_edit)
endif()
