# Coons top-level driver. `make run`, `make test`, `make bench`.
# Every target first makes sure the Debian packages are present, then configures and builds.

BUILD      ?= build
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=
COONS      := $(BUILD)/apps/coons/coons

# Debian packages the build, the tests and the benchmarks need.
PACKAGES := cmake make g++ pkg-config \
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev \
  libosd-dev libglm-dev libopenmesh-dev libtbb-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  libpng-dev nlohmann-json3-dev libcli11-dev \
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev \
  libosmesa6-dev libsisl-dev

.PHONY: all deps configure build run test bench clean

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

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCOONS_TESTS=ON -DCOONS_BENCH=ON -DCOONS_CROSSCHECK=ON $(CMAKE_ARGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	@mkdir -p out
	$(COONS) render examples/demo.scad -o out/demo.png
	$(COONS) export examples/demo.scad -o out/demo.obj
	$(COONS) export examples/demo.scad -o out/demo.stl
	$(COONS) info examples/demo.scad

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	bash bench/run_all.sh $(BUILD)

# Rewrites tests/render/golden/*.png from the current renderer (look at them before committing).
.PHONY: golden
golden: configure
	cmake --build $(BUILD) -j $(JOBS) --target coons_update_golden
	$(BUILD)/tests/coons_update_golden

clean:
	rm -rf $(BUILD) out
