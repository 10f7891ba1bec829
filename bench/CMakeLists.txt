# bench/: Release benchmarks (figures in docs/performance.md)
