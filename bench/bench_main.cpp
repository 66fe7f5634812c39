// Google Benchmark entry point for every bench/*.cpp. Shared data is read from ../shared/data; benchmarks
// whose data is missing report an error instead of a time.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
