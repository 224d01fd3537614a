fs_gtest(agent_test SOURCES skills_test.cpp formation_test.cpp decision_test.cpp player_agent_test.cpp context_source_test.cpp context_blend_test.cpp attack_line_test.cpp team_assignment_test.cpp team_voice_test.cpp goalie_test.cpp defence_test.cpp formation_focus_test.cpp DEPS fs_agent)
# Trains a small formation with fs_learn (0.3 s release, ~8 s under ASan): not a unit test.
fs_gtest(agent_learned_test SOURCES learned_formation_test.cpp DEPS fs_agent LABELS tool)
fs_gtest(agent_sim_match_test SOURCES sim_match_test.cpp DEPS fs_agent fs_sim LABELS match)
# Needs fs_server and fs_player built (FS_BIN_DIR); skips otherwise.
fs_gtest(agent_server_match_test SOURCES server_match_test.cpp LABELS match)
# fs_player's command line and exits against a real fs_server (refused, server gone): ~6 s, label tool.
fs_gtest(agent_player_process_test SOURCES player_process_test.cpp LABELS tool)
if(TARGET fs_server AND TARGET fs_player)
  add_dependencies(agent_server_match_test fs_server fs_player)
  add_dependencies(agent_player_process_test fs_server fs_player)
endif()
# The ball skills against the in-process engine (interception, smart kick, hold, planner): ~seconds.
fs_gtest(agent_skills_test SOURCES ball_skills_test.cpp keeper_reach_test.cpp DEPS fs_agent fs_scenario fs_sim)
