# fs_gtest(NAME SOURCES... DEPS ... [LABELS ...]): one GoogleTest binary, its tests registered with ctest.
# Tests run with the source tree's tests/data and ../shared (if present) on hand via environment variables:
#   FS_TEST_DATA  = <source>/tests/data
#   FS_SHARED_DIR = $FS_SHARED_DIR at configure time, else <source>/../shared   (tests that need it skip with a
#                   message when it is absent)
set(FS_TEST_DATA ${PROJECT_SOURCE_DIR}/tests/data)
if(DEFINED ENV{FS_SHARED_DIR})
  set(FS_SHARED_DIR $ENV{FS_SHARED_DIR})
else()
  get_filename_component(FS_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
endif()

function(fs_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fs_common ${ARG_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  # Test code only drives the libraries (which keep -O3); at -O3 gtest's and rapidcheck's inline code made the
  # test files ~half of a Release tree's compile time, and -O1 compiles them in ~55-60% of that time.
  if(CMAKE_BUILD_TYPE MATCHES "Release|RelWithDebInfo")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # The environment goes through the test launcher: gtest_discover_tests flattens a list-valued ENVIRONMENT
  # property, so only the first variable would survive.
  set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR
    "${CMAKE_COMMAND};-E;env;FS_TEST_DATA=${FS_TEST_DATA};FS_SHARED_DIR=${FS_SHARED_DIR};FS_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}")
  # `unit_tests` builds just the unit-test binaries (the sanitizer stage of tools/test.sh); ctest lists a test
  # binary that was not built as <name>_NOT_BUILT, without labels, so `ctest -L unit` skips it.
  if("unit" IN_LIST ARG_LABELS)
    if(NOT TARGET unit_tests)
      add_custom_target(unit_tests)
    endif()
    add_dependencies(unit_tests ${name})
  endif()
endfunction()
