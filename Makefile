# Thin wrapper over CMake. Every target runs the set-up first (a no-op when all is installed).
BUILD ?= build
JOBS ?= $(shell nproc)
DEFAULT_MESH ?= assets/default.obj
PREFIX ?= /usr/local

.PHONY: setup build test check run bench fuzz results format format-check clean install

setup:
	@bash scripts/setup

build: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Debug + ASan/UBSan unit tests (no editor window: the GL-free studio logic tests are in), then a
# short fuzz run per parser. At -O1: at -O0 these tests took three times as long (545 s of test
# time against 167 s; Release: 20 s). -g1: line tables are all the sanitizers' stack traces use,
# and the build takes 28% less CPU than with -g.
check:
	@bash scripts/setup check
	@cmake -S . -B $(BUILD)-check -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g1 -O1" \
	  -DMESHSMOOTH_SANITIZE=ON -DMESHSMOOTH_CUDA=OFF >/dev/null
	@cmake --build $(BUILD)-check -j $(JOBS) --target meshsmooth_tests studio_logic_tests meshsmooth
	cd $(BUILD)-check && ctest --output-on-failure -j $(JOBS) -LE slow
	@bash scripts/fuzz --smoke

# The library, its headers, CMake package, pkg-config file, the Python module and the CLI under
# PREFIX (README, "Use it from your code").
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

run: build
	@bash scripts/run-studio $(BUILD)/bin/meshsmooth-studio $(DEFAULT_MESH)

bench: setup
	@cmake -S . -B $(BUILD)-bench -DCMAKE_BUILD_TYPE=Release -DMESHSMOOTH_BENCH=ON >/dev/null
	@cmake --build $(BUILD)-bench -j $(JOBS)
	@bash scripts/bench $(BUILD)-bench

fuzz:
	@bash scripts/setup fuzz
	@bash scripts/fuzz

results: build
	@bash scripts/setup results
	@bash scripts/results $(BUILD)/bin/meshsmooth
	@bash scripts/surface-results $(BUILD)/bin/meshsmooth

format: setup
	@bash scripts/format

format-check: setup
	@bash scripts/format --check

clean:
	rm -rf $(BUILD) $(BUILD)-check $(BUILD)-bench $(BUILD)-fuzz
