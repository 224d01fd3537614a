# Engine marking scenarios (fs_agent defenders seeing through fs_sim's sensors): ~6 s CPU in Release, label match (engine runs, not unit-fast).
fs_gtest(scenario_test SOURCES engine_marking_test.cpp DEPS fs_scenario LABELS match)
# A full closed-loop match (learned + contexts + marking vs SBSP, see-based): label match.
fs_gtest(scenario_match_test SOURCES seeing_match_test.cpp DEPS fs_scenario LABELS match)
# Random shots at our goalie on the in-process engine (see-based goalie): new vs previous goalie, label match.
fs_gtest(scenario_goalie_test SOURCES goalie_shots_test.cpp DEPS fs_scenario LABELS match)
# Build-up under pressure: our defenders with the ball in our third against scripted pressers, label match.
fs_gtest(scenario_build_up_test SOURCES build_up_test.cpp DEPS fs_scenario LABELS match)
# fs_skills' command line (the goalie-shot figure and refused options): a few seconds, label tool.
fs_gtest(fs_skills_tool_test SOURCES fs_skills_tool_test.cpp LABELS tool)
if(TARGET fs_skills)
  add_dependencies(fs_skills_tool_test fs_skills)
endif()
