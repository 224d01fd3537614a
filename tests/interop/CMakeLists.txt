# Our team on the official rcssserver, run alone (a match beside other matches can miss a synch cycle under
# load, which the test counts as a failure); skipped when none is installed; FS_OPPONENT=PATH/start.sh plays
# helios-base or any team with the same start-script options). Needs fs_player, fs_stats and fs_server's
# neighbours built.
add_test(NAME interop_official_server COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/official_server_test.sh)
set_tests_properties(interop_official_server PROPERTIES
  LABELS "interop" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT "FS_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
