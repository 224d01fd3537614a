# Headless scenarios on the in-process engine: fs_agent players perceiving through fs_sim's sensors, scripted
# opponents, marking scenarios for fs_tune and closed-loop matches measuring the players' agreement.
fs_library(fs_scenario
  SOURCES seeing_player.cpp scripted_attack.cpp engine_marking.cpp seeing_match.cpp skill_scenarios.cpp goalie_shots.cpp
    build_up.cpp
  DEPS fs_agent fs_sim fs_assign Threads::Threads)
