# The two quick-start commands and their parts. Every target installs what it needs first.
BUILD ?= build
JOBS ?= 2

SAN_BUILD ?= build-san
FUZZ_SECONDS ?= 60

.PHONY: deps configure build build-app run case-paper test sanitize fuzz bench format clean

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	cmake --build $(BUILD) -j $(JOBS)

build-app: configure
	cmake --build $(BUILD) -j $(JOBS) --target rockdem

# Main job: calibrate the paper's sandstone (the built-in default case) and show the table.
run: build-app
	bash cases/sandstone/calibrate.sh $(BUILD)/rockdem results/sandstone $(JOBS)

# The sandstone with the paper's own micro-parameters through UCS and Brazilian.
case-paper: build-app
	bash cases/sandstone/run.sh $(BUILD)/rockdem results/sandstone-paper

# ctest runs tests side by side (-j): one OpenMP thread each avoids oversubscribing the cores
# (two-thread processes side by side made the suite 2-3x slower).
TEST_ENV := OMP_NUM_THREADS=1
# Short allocation stack traces, no fill and a small quarantine: the kernel allocates per step
# and ASan's defaults made that the bottleneck. Leak checking stays on, with no suppression.
# LLVM 14's OpenMP runtime loses the blocks of a "hot" thread team that it resizes (tests that
# compare 3, 5 or 7 threads against 1), which LeakSanitizer reports; hot teams off
# (KMP_HOT_TEAMS_MAX_LEVEL=0) it frees them. The suppression used before, leak:libomp.so, also
# hid any leak of ours allocated inside a parallel region, whose stack passes through libomp.
SAN_TEST_ENV := $(TEST_ENV) KMP_HOT_TEAMS_MAX_LEVEL=0 \
  ASAN_OPTIONS=malloc_context_size=4:max_malloc_fill_size=0:quarantine_size_mb=16 \
  UBSAN_OPTIONS=print_stacktrace=1

test: build
	cd $(BUILD) && $(TEST_ENV) ctest --output-on-failure -j $(JOBS)

# Left out of the sanitized pass only: long runs of code that shorter tests already take
# through the sanitizers: the shipped-params verification of the granite, while the sandstone's
# stays; the full-size round-trip and screening calibrations, while Resume and
# Unreachable run whole calibrations; the thread-count check, while BalancedRuns runs both
# thread counts. Sanitized, they were a third of CI's time. They still run in `make test`.
# SAN_SKIP= runs everything.
SAN_SKIP ?= ShippedParams.ReproducesItsVerification/granite|Calibration.(RoundTrip|Screening)[A-Za-z]*|Lab.SameSeedSameResultAnyThreadCount|Lab.FlatJointsSameResultAnyThreadCount

# The whole test suite again, built with clang's AddressSanitizer + UndefinedBehaviorSanitizer
# (a separate build folder); any report fails the test that triggered it.
sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g" \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DROCKDEM_SANITIZE=ON -DROCKDEM_FUZZ=ON > /dev/null
	cmake --build $(SAN_BUILD) -j $(JOBS)
	cd $(SAN_BUILD) && $(SAN_TEST_ENV) ctest --output-on-failure -j $(JOBS) $(if $(SAN_SKIP),-E '$(SAN_SKIP)')

# Bounded libFuzzer runs of the config, packing and STL readers (FUZZ_SECONDS each), from the
# seeds in tests/fuzz/seeds; a crash leaves its input in $(SAN_BUILD)/fuzz-<target>-crash-*
# (copy it to tests/fuzz/regressions/<target>/ once fixed).
fuzz: sanitize
	bash scripts/fuzz.sh $(SAN_BUILD) $(FUZZ_SECONDS)

bench: build-app
	$(BUILD)/rockdem bench --threads 1
	$(BUILD)/rockdem bench --threads 2

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD) $(SAN_BUILD) results
