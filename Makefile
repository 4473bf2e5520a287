# redplan — the two entry points of the README. Both install missing Debian packages first.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= $(shell nproc)
PAPER_MISSION := missions/paper/lunar-transterra.xml

.PHONY: all deps configure build run test fuzz-long clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job: solve the bundled paper mission and print the plan.
run: build
	@bash scripts/run-main-job.sh $(BUILD_DIR)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# Each fuzzer (mission reader, OWL reader) for >= 1 000 000 executions; long (on the loaded 2-core
# box under nice: 28 min for the mission reader, hours for the OWL reader at about 100 inputs/s;
# benchmarks/results/fuzz-long.md), so not part of `make test` (which fuzzes 60 s each).
fuzz-long: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target fuzz-long

clean:
	@rm -rf $(BUILD_DIR)
