# fs_trivial_clients: the 22-client synch-mode load for bench/server/run_bench.sh (not a Google Benchmark:
# it measures a whole server process over UDP).
add_executable(fs_trivial_clients trivial_clients.cpp)
