# fs_bench(NAME SOURCES... DEPS ...): a Google Benchmark program in build/bin/.
function(fs_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fs_common ${ARG_DEPS} benchmark::benchmark)
endfunction()

foreach(module rcss sim server learn assign agent viz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
