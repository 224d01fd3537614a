fs_gtest(agent_test SOURCES skills_test.cpp formation_test.cpp decision_test.cpp player_agent_test.cpp DEPS fs_agent)
fs_gtest(agent_sim_match_test SOURCES sim_match_test.cpp DEPS fs_agent fs_sim LABELS match)
