# Front door for users and CI: `make demo` and `make test` set up, build and run.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# `make test` (what CI runs) treats warnings in covernet's own code as errors;
# WERROR=OFF for a compiler that warns where GCC 12 does not. Plain `make build`
# and a bare cmake leave COVERNET_WERROR at its default, OFF.
WERROR ?= ON

.PHONY: deps build demo test test-long bench clean

deps:
	./deploy/install-deps.sh

build: deps
	cmake -S . -B $(BUILD_DIR) $(WERROR_FLAG) $(CMAKE_FLAGS)
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	./deploy/demo.sh $(BUILD_DIR)

test: WERROR_FLAG = -DCOVERNET_WERROR=$(WERROR)
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -LE long

# Tests too slow for CI's budget (label `long`: plan-scatter over 200 seeds); docs/testing.md.
test-long: WERROR_FLAG = -DCOVERNET_WERROR=$(WERROR)
test-long: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -L long

bench: build
	$(BUILD_DIR)/bin/covernet-bench

clean:
	rm -rf $(BUILD_DIR)
