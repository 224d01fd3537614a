fs_bench(viz_bench SOURCES viz_bench.cpp DEPS fs_viz)
target_compile_definitions(viz_bench PRIVATE FS_VIZ_FIXTURE="${PROJECT_SOURCE_DIR}/tests/data/viz/synthetic_game.rcg.gz")
