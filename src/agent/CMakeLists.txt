fs_library(fs_agent SOURCES
  body_command.cpp
  team_voice.cpp
  intercept.cpp
  intercept_table.cpp
  smart_kick.cpp
  action_planner.cpp
  body_skills.cpp
  kick_planner.cpp
  ball_handler.cpp
  formation.cpp
  learned_formation.cpp
  sbsp_dump.cpp
  context_source.cpp
  team_assignment.cpp
  context_blend.cpp
  attack_line.cpp
  stamina_policy.cpp
  tackle.cpp
  keeper_reach.cpp
  goalie.cpp
  defence.cpp
  decision.cpp
  player_agent.cpp
  udp_transport.cpp
  DEPS fs_world fs_learn fs_context fs_assign)
