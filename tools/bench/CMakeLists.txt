# Benchmarks (Google Benchmark and plain timing harnesses) arrive with the issues that name figures.
