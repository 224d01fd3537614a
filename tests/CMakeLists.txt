# One folder per module, each with its own CMakeLists.txt (tests/<module>/<name>_test.cpp).
foreach(module common rcss sim server world learn context assign agent coach scenario stats viz edit eval apps interop tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
