// Benchmarks of eval (filled in by its module).
