fs_bench(learn_bench SOURCES learn_bench.cpp DEPS fs_learn)
# /work/shared (data) is found via $FS_SHARED_DIR, else next to the source tree.
get_filename_component(_fs_shared ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
target_compile_definitions(learn_bench PRIVATE FS_DEFAULT_SHARED_DIR="${_fs_shared}")
