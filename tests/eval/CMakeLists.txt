fs_gtest(eval_motion_test SOURCES motion_metrics_test.cpp DEPS fs_eval_lib)
fs_gtest(fs_eval_tool_test SOURCES fs_eval_tool_test.cpp LABELS tool)
