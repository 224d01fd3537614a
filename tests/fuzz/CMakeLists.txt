# libFuzzer targets (FS_BUILD_FUZZ=ON, clang only). tools/fuzz.sh runs every bin/fuzz_NAME over tests/fuzz/NAME/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FS_BUILD_FUZZ needs clang (CXX=clang++): fuzz targets skipped")
  return()
endif()

set(FS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
# The library under test gets coverage instrumentation and the sanitizers too (the whole build-fuzz tree is clang).
target_compile_options(fs_rcss PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)

function(fs_fuzz name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fs_rcss)
  target_compile_options(${name} PRIVATE ${FS_FUZZ_FLAGS})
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
