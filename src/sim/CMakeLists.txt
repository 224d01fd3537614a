fs_library(fs_sim
  SOURCES
    body_sensor.cpp
    engine.cpp
    engine_commands.cpp
    engine_physics.cpp
    engine_audio.cpp
    format.cpp
    match.cpp
    rcg_writer.cpp
    trace_writer.cpp
    visual_sensor.cpp
    referee.cpp
    referee_foul.cpp
    referee_setplay.cpp
  DEPS fs_rcss)
