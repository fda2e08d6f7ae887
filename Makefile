# The two commands: `make run` (install, build the olfsearch command alone in Release, run
# the paper comparison) and `make test` (install, build everything, run the whole suite).
# See README.md.

BUILD      ?= build
SAN_BUILD  ?= build-sanitize
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
OUT        ?= out
CMAKE_ARGS ?=

.PHONY: run test bench sanitize deps build build-cli clean

# The quick reproduction (every figure and claim, small), then the paper's four
# strategies side by side from the two starts of its Fig. 4.
run: build-cli
	$(BUILD)/cli/olfsearch reproduce --quick --out $(OUT)
	$(BUILD)/cli/olfsearch compare --policies passive,max-likelihood,cone,pruned --start 0,50 --episodes 1000
	$(BUILD)/cli/olfsearch compare --policies passive,max-likelihood,cone,pruned --start 10,50 --episodes 1000

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/bench/olfsearch_bench --benchmark_counters_tabular=true

sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOLFSEARCH_SANITIZE=ON \
	      -DOLFSEARCH_BUILD_BENCHMARKS=OFF $(CMAKE_ARGS)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS) -LE slow

deps:
	@scripts/install-deps

# What `make run` runs and nothing else: no test binaries, no benchmarks. The plotting is
# Python (docs/plots), nothing to build.
build-cli: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DOLFSEARCH_BUILD_TESTS=OFF \
	      -DOLFSEARCH_BUILD_BENCHMARKS=OFF $(CMAKE_ARGS)
	cmake --build $(BUILD) -j $(JOBS) --target olfsearch

# Everything: the command, the test suite and the benchmarks (the same build folder, so a
# `make test` after `make run` reuses what it built).
build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DOLFSEARCH_BUILD_TESTS=ON \
	      -DOLFSEARCH_BUILD_BENCHMARKS=ON $(CMAKE_ARGS)
	cmake --build $(BUILD) -j $(JOBS)

clean:
	rm -rf $(BUILD) $(SAN_BUILD)
