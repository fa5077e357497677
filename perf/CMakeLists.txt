# Google Benchmark suite (see perf/README in docs)
