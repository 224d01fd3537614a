# Expert-defined context state machine (paper §3): JSON model, condition language, hysteresis.
fs_library(fs_context
  SOURCES condition.cpp context_config.cpp context_machine.cpp
  DEPS nlohmann_json::nlohmann_json)
