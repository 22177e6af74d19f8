# platoonsim: the two commands a new machine needs are `make reproduce` and `make test`.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: deps configure build test test-all test-asan test-tsan fuzz reproduce bench clean

deps:
	@bash scripts/install_deps.sh

# Configure once; afterwards the build re-runs CMake by itself when a CMakeLists.txt changes.
configure: deps
	@test -f $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# The test suite (labels unit, scenario, cli); long checks carry the label "slow".
test: build
	@ctest --test-dir $(BUILD) -LE slow -j$(JOBS) --output-on-failure

test-all: build
	@ctest --test-dir $(BUILD) -j$(JOBS) --output-on-failure

# The whole suite under AddressSanitizer and UBSan (slow to build: about 6 minutes here).
test-asan: deps
	@cmake --preset debug-asan > /dev/null && cmake --build --preset debug-asan
	@ctest --preset debug-asan -j$(JOBS) --output-on-failure

# The tests of the step and the reading on threads under ThreadSanitizer (about 6 minutes to
# build here, 4 to run).
test-tsan: deps
	@cmake --preset tsan > /dev/null && cmake --build --preset tsan
	@ctest --preset tsan -j$(JOBS) --output-on-failure

# libFuzzer on every input reader (clang, ASan + UBSan), FUZZ_SECONDS per target, two at a
# time; corpora and crash inputs in build-fuzz/ (docs/reliability.md).
FUZZ_SECONDS ?= 60
fuzz:
	@bash scripts/install_deps.sh fuzz
	@cmake --preset fuzz > /dev/null && cmake --build --preset fuzz
	@bash scripts/fuzz.sh build-fuzz $(FUZZ_SECONDS) $(JOBS)

# The paper's experiments on the embedded default scenarios, into results/.
reproduce: build
	@$(BUILD)/platoonsim reproduce --out results

bench: build
	@$(BUILD)/platoonsim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
	  --benchmark_out=bench/latest.csv --benchmark_out_format=csv

clean:
	@rm -rf $(BUILD)
