// The sim module's benchmark program (c3d_sim_bench): every tests/bench/sim/*.cpp adds to it.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
