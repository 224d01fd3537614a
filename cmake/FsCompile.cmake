# Warnings and sanitizers for every target of the project.
# (-Wno-missing-field-initializers: designated initializers leave members at their defaults on purpose; GCC 12
# warns about that, GCC 13 no longer does)
add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter -Wno-missing-field-initializers)
if(FS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# fs_library(NAME SOURCES... [DEPS ...]): a static library of the project with include/ on its path.
function(fs_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC fs_common ${ARG_DEPS})
endfunction()

# fs_app(NAME SOURCE DEPS...): a thin main in src/apps/, built only when its source exists.
function(fs_app name source)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE fs_common ${ARGN})
    # A main only parses options and calls the libraries, but header-only CLI11 makes it the slowest file to
    # compile at -O3 (~45 s, ~25 s at -O1): nothing in it is worth the optimiser's time.
    if(CMAKE_BUILD_TYPE MATCHES "Release|RelWithDebInfo")
      target_compile_options(${name} PRIVATE -O1)
    endif()
    install(TARGETS ${name} RUNTIME DESTINATION bin)
  endif()
endfunction()
