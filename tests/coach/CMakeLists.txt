fs_gtest(coach_test SOURCES type_choice_test.cpp coach_agent_test.cpp DEPS fs_coach_lib LABELS unit)
