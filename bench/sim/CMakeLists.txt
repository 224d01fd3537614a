fs_bench(sim_engine_bench SOURCES engine_bench.cpp DEPS fs_sim)
