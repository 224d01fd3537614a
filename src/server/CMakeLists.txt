# fs_server_lib: the bundled rcssserver-compatible server (protocol layer over fs::sim::Engine, Asio UDP).
set(FS_SERVER_SOURCES
  server_options.cpp
  handshake.cpp
  log_names.cpp
  udp_socket.cpp
)
if(TARGET fs_sim)
  list(APPEND FS_SERVER_SOURCES
    text_log.cpp
    game_log.cpp
    stadium.cpp
    stadium_commands.cpp
    stadium_kept.cpp
    stadium_cycle.cpp
    stadium_sensors.cpp
    game_loop.cpp
    engine_setup.cpp
  )
  set(FS_SERVER_SIM_DEP fs_sim)
  # The .rcg writer of fs_sim (until it has landed on this branch the server runs without a game log).
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/fs/sim/rcg_writer.h)
    set(FS_SERVER_HAVE_RCG ON)
  endif()
endif()
fs_library(fs_server_lib SOURCES ${FS_SERVER_SOURCES}
  DEPS fs_rcss ${FS_SERVER_SIM_DEP} Boost::boost Threads::Threads spdlog::spdlog)
if(FS_SERVER_HAVE_RCG)
  target_compile_definitions(fs_server_lib PUBLIC FS_SERVER_HAVE_RCG)
endif()
