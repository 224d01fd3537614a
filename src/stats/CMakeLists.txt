# Match figures from a game log alone (score, touches, passes, shots, possession, offences), for any server.
fs_library(fs_stats_lib SOURCES match_stats.cpp DEPS fs_rcss nlohmann_json::nlohmann_json)
