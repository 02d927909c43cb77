# Coons top-level driver. `make run`, `make test`, `make bench`.
# Every target first makes sure the Debian packages are present, then configures and builds.

BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=
COONS      := $(BUILD)/apps/coons/coons

# The sanitizer pass: the whole suite again, built with AddressSanitizer + UBSan
# (COONS_SANITIZE), optimized (-O2, line tables for the reports). Any finding fails: the code
# is built with -fno-sanitize-recover=all, and a report aborts the process (abort_on_error),
# so that a CLI test expecting exit 1 cannot mistake a report for a bad-input exit.
ASAN_CMAKE_ARGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DCOONS_SANITIZE=ON -DCOONS_TESTS=ON -DCOONS_BENCH=OFF -DCOONS_CROSSCHECK=ON
ASAN_ENV := ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=0:check_initialization_order=1:strict_init_order=1:disable_coredump=1 \
  UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:disable_coredump=1 \
  LSAN_OPTIONS=report_objects=1:suppressions=$(CURDIR)/tests/lsan_suppressions.txt
# ctest labels left out of the sanitizer pass (none today).
ASAN_EXCLUDE_LABELS ?=
# Tests left out of the sanitizer pass (they run in the Release pass): they parse 10,000
# nesting levels, which take about 160 MiB of stack under ASan. ASan cannot unwind an
# exception thrown from more than 64 MiB deep ("ASan is ignoring requested
# __asan_handle_no_return", google/sanitizers#189), so ASan builds of the scene language stop
# nesting and recursing at 48 MiB of stack, below the limits these tests reach.
ASAN_EXCLUDE_TESTS ?= ^DeepNesting\.(ExpressionsNestUpToTheLimitTooWithinAStatement|VectorsAndUnaryOperatorsNestToo)$$

# Debian packages the build, the tests and the benchmarks need.
PACKAGES := cmake make g++ pkg-config \
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev \
  libglm-dev libtbb-dev ccache libpolyclipping-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libpng-dev nlohmann-json3-dev libcli11-dev \
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev \
  libosmesa6-dev libsisl-dev libosd-dev libopenmesh-dev \
  lib3mf-dev libzip-dev libxml2-dev assimp-utils libtinyobjloader-dev \
  libassimp-dev libfreetype-dev libharfbuzz-dev libfontconfig-dev fonts-liberation2 \
  libqhull-dev qhull-bin

.PHONY: all deps node-deps configure build run test check test-release test-asan asan-build bench clean

all: build

deps:
	@missing=$$(for p in $(PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "coons: installing missing packages:" $$missing; \
	    DEBIAN_FRONTEND=noninteractive apt-get update -q && \
	    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $$missing; \
	  else \
	    echo "coons: missing Debian packages. Run as root:"; \
	    echo "  apt-get install -y $$missing"; \
	    exit 1; \
	  fi; \
	fi

# The npm packages of the consumer tests (tests/consumers: glTF-Validator, three.js), from the
# committed lockfile. Nothing runs (and nothing is fetched) when they are installed and the
# lockfile has not changed since; without npm the consumer tests skip.
CONSUMERS := tests/consumers
node-deps:
	@if ! command -v npm >/dev/null 2>&1; then \
	  echo "coons: npm not found: the three.js/glTF-Validator consumer tests will skip"; \
	elif [ ! -f $(CONSUMERS)/node_modules/.package-lock.json ] || \
	     [ $(CONSUMERS)/package-lock.json -nt $(CONSUMERS)/node_modules/.package-lock.json ]; then \
	  npm ci --prefix $(CONSUMERS) --no-audit --no-fund; \
	fi

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCOONS_TESTS=ON -DCOONS_BENCH=ON -DCOONS_CROSSCHECK=ON $(CMAKE_ARGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	@mkdir -p out
	$(COONS) render examples/demo.scad -o out/demo.png
	$(COONS) export examples/demo.scad -o out/demo.obj
	$(COONS) export examples/demo.scad -o out/demo.stl
	$(COONS) export examples/demo.scad -o out/demo.glb
	$(COONS) export examples/demo.scad -o out/demo.3mf
	$(COONS) info examples/demo.scad

# `make test` is what CI runs: the suite in the Release build, then again under the
# sanitizers. `make check` is the quick developer loop: the Release suite only.
test: test-release test-asan

check: test-release

test-release: build node-deps
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

asan-build: deps
	cmake -S . -B $(ASAN_BUILD) $(ASAN_CMAKE_ARGS) $(CMAKE_ARGS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)

test-asan: asan-build node-deps
	cd $(ASAN_BUILD) && $(ASAN_ENV) ctest --output-on-failure -j $(JOBS) --timeout 3000 \
	  $(if $(ASAN_EXCLUDE_LABELS),--label-exclude '$(ASAN_EXCLUDE_LABELS)') \
	  $(if $(ASAN_EXCLUDE_TESTS),--exclude-regex '$(ASAN_EXCLUDE_TESTS)')

bench: build
	bash bench/run_all.sh $(BUILD)

# Rewrites tests/render/golden/*.png from the current renderer (look at them before committing).
.PHONY: golden
golden: configure
	cmake --build $(BUILD) -j $(JOBS) --target coons_update_golden
	$(BUILD)/tests/coons_update_golden

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) out
