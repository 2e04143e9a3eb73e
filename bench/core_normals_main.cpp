// The entry point of pv_bench_core (Google Benchmark); one per binary.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
