# Benchmarks (not tests): see bench/README.md and bench/results.md.
