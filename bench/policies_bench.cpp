// Benchmarks of policies (filled in by its module).
