# libFuzzer targets (FS_BUILD_FUZZ=ON, clang only). tools/fuzz.sh runs every bin/fuzz_NAME over tests/fuzz/NAME/.
# tools/test.sh builds them in its sanitizer tree (build-asan: Debug, FS_SANITIZE=ON); they also build in a tree of
# their own (FS_BUILD_TESTS=OFF).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FS_BUILD_FUZZ needs clang (CXX=clang++): fuzz targets skipped")
  return()
endif()

set(FS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
# The fuzz-only code is optimised even in a Debug tree: executions per second are what a short fuzz run is worth
# (at -O0 fuzz_messages ran ~4x fewer inputs in 20 s).
set(FS_FUZZ_OPT -O1)

# An instrumented copy of the library under test (coverage + sanitizers); fs_rcss itself stays plain so the
# other programs of the tree still link.
get_target_property(fs_rcss_sources fs_rcss SOURCES)
get_target_property(fs_rcss_dir fs_rcss SOURCE_DIR)
list(TRANSFORM fs_rcss_sources PREPEND ${fs_rcss_dir}/)
add_library(fs_rcss_fuzz STATIC ${fs_rcss_sources})
target_link_libraries(fs_rcss_fuzz PUBLIC fs_common PRIVATE ZLIB::ZLIB)  # as fs_rcss: the .rcg.gz reader
target_compile_options(fs_rcss_fuzz PRIVATE ${FS_FUZZ_OPT} -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)

function(fs_fuzz name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fs_rcss_fuzz)
  target_compile_options(${name} PRIVATE ${FS_FUZZ_OPT} ${FS_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${FS_FUZZ_FLAGS})
endfunction()

fs_fuzz(fuzz_sexp)
fs_fuzz(fuzz_messages)

# fuzz_server (server module): Stadium::on_datagram without sockets; corpus tests/fuzz/server/.
if(TARGET fs_server_lib AND TARGET fs_sim)
  target_compile_options(fs_server_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_compile_options(fs_sim PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_executable(fuzz_server fuzz_server.cpp)
  target_link_libraries(fuzz_server PRIVATE fs_server_lib)
  target_compile_options(fuzz_server PRIVATE ${FS_FUZZ_FLAGS})
  target_link_options(fuzz_server PRIVATE ${FS_FUZZ_FLAGS})
endif()

# Libraries instrumented above are also linked into the project's ordinary programs in this tree: give every
# executable the sanitizer runtimes so they still link.
function(fs_fuzz_link_runtimes dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE" AND NOT t MATCHES "^fuzz_")
      target_link_options(${t} PRIVATE -fsanitize=address,undefined)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d IN LISTS subdirs)
    fs_fuzz_link_runtimes(${d})
  endforeach()
endfunction()
fs_fuzz_link_runtimes(${PROJECT_SOURCE_DIR})

# `cmake --build build-asan --target fuzz_all` builds only what tools/fuzz.sh runs.
add_custom_target(fuzz_all)
add_dependencies(fuzz_all fuzz_sexp fuzz_messages)
if(TARGET fuzz_server)
  add_dependencies(fuzz_all fuzz_server)
endif()
