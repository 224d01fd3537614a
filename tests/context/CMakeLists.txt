fs_gtest(context_test
  SOURCES condition_test.cpp context_machine_test.cpp context_config_test.cpp
  DEPS fs_context)
target_compile_definitions(context_test PRIVATE FS_FORMATIONS_DIR="${PROJECT_SOURCE_DIR}/formations")
