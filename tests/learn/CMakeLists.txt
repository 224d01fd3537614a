fs_gtest(learn_unit_test
  SOURCES snapshot_table_test.cpp lm_trainer_test.cpp scheme_test.cpp formation_weights_test.cpp
          formation_model_test.cpp formation_trainer_test.cpp helios_import_test.cpp rcg_import_test.cpp
          snapshot_editor_test.cpp simd_kernels_test.cpp
          simd_train_kernels_test.cpp
  DEPS fs_learn fs_sim Eigen3::Eigen ZLIB::ZLIB
  LABELS unit)
# Model selection trains a grid of recipes: 2 s in release, ~260 s under ASan at -O0, so label tool (the
# release run has it, the sanitizer run of the unit label does not).
fs_gtest(learn_select_test
  SOURCES model_select_test.cpp
  DEPS fs_learn
  LABELS tool)
fs_gtest(learn_tool_test
  SOURCES fs_train_tool_test.cpp
  DEPS fs_learn
  LABELS tool)
fs_gtest(learn_formations_test
  SOURCES shipped_formations_test.cpp
  DEPS fs_learn
  LABELS tool)
# the data pipeline test replays formations/edits/*.txt with fs_edit (it skips when fs_edit is not built)
if(TARGET fs_edit)
  add_dependencies(learn_formations_test fs_edit)
endif()
if(TARGET fs_edit)
  fs_gtest(learn_edit_tool_test
    SOURCES fs_edit_tool_test.cpp
    DEPS fs_learn
    LABELS tool)
endif()
