# The rcssserver protocol: S-expression reader, typed messages both directions, parameters, field geometry.
fs_library(fs_rcss SOURCES
  sexp.cpp
  wire_format.cpp
  types.cpp
  field.cpp
)
