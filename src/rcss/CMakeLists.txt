# The rcssserver protocol: S-expression reader, typed messages both directions, parameters, field geometry,
# the .rcg game log reader.
fs_library(fs_rcss SOURCES
  sexp.cpp
  wire_format.cpp
  types.cpp
  field.cpp
  server_param.cpp
  player_param.cpp
  player_type.cpp
  simple_messages.cpp
  sense_body.cpp
  object_name.cpp
  see.cpp
  hear.cpp
  fullstate.cpp
  server_message.cpp
  player_command.cpp
  player_command_format.cpp
  coach_command.cpp
  rcg_reader.cpp
)
target_link_libraries(fs_rcss PRIVATE ZLIB::ZLIB)  # .rcg.gz
