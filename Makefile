# make demo — install what is missing, build, bake the bundled scenes into out/
# make test — install what is missing, build, run the whole suite through ctest
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# CI treats warnings as errors; a user's newer compiler only warns.
ifeq ($(CI),true)
CMAKE_FLAGS += -DSQUASHPOSE_WERROR=ON
endif

.PHONY: all bootstrap configure build test demo bench clean

all: build

bootstrap:
	@scripts/bootstrap

configure: bootstrap
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

demo: build
	@scripts/demo $(BUILD)

bench: build
	@scripts/bench $(BUILD)

clean:
	rm -rf $(BUILD) out
