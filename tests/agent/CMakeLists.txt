fs_gtest(agent_test SOURCES skills_test.cpp formation_test.cpp decision_test.cpp player_agent_test.cpp DEPS fs_agent)
