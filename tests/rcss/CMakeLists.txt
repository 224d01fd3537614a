fs_gtest(rcss_test
  SOURCES headers_test.cpp sexp_test.cpp wire_format_test.cpp params_test.cpp server_message_test.cpp
          player_command_test.cpp field_test.cpp rcg_reader_test.cpp
  DEPS fs_rcss ZLIB::ZLIB)

find_package(rapidcheck QUIET)
if(rapidcheck_FOUND)
  fs_gtest(rcss_property_test SOURCES property_test.cpp DEPS fs_rcss rapidcheck)
endif()
