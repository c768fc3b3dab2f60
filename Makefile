# make demo — install what the command needs, build only it, bake the bundled scenes into out/
# make viewer — install what the viewer needs, build squashpose-viewer
# make test — install everything, build everything, run the whole suite through ctest
# make package — the Debian package (build/squashpose_<version>_<arch>.deb), checked by lintian
# make blender-addon — the Blender add-on as an installable zip, the module inside
# make test-sanitize — the suite again, built with AddressSanitizer + UBSan
# make fuzz — every libFuzzer target for FUZZ_SECONDS each (clang)
# make format — clang-format the C++ sources; make format-check — say which differ (CI)
BUILD ?= build
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
JOBS ?= 2
FUZZ_SECONDS ?= 300
FUZZ_REGRESSION_SECONDS ?= 10
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# CI treats warnings as errors; a user's newer compiler only warns.
ifeq ($(CI),true)
CMAKE_FLAGS += -DSQUASHPOSE_WERROR=ON
endif
# The parts of the build, all on for make build/test/package. make demo turns
# off all but the libraries and the command, make viewer turns the viewer on;
# the same build folder serves all of them, so nothing is compiled twice.
PARTS = VIEWER TESTS BENCH PYTHON
ALL_PARTS = $(foreach p,$(PARTS),-DSQUASHPOSE_BUILD_$(p)=ON)
DEMO_PARTS = $(foreach p,$(PARTS),-DSQUASHPOSE_BUILD_$(p)=OFF)
# Halt on the first report, with a stack; leaks are reports too (but in the
# Python tests, which set their own options: tests/CMakeLists.txt).
SANITIZER_ENV = ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1 \
                UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
CLANG = -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
# The instrumented suite: clang at -O1 with line tables, the optimisation the
# sanitizers' authors recommend; it compiles in about half the time of -O3 and
# keeps assert() on. The Python module is instrumented too and its tests run
# in Debian's python3 with ASan's runtime preloaded (tests/CMakeLists.txt:
# clang's runtime, leaks off there, as CPython frees little at exit). Blender's
# tests stay with the plain build: Blender brings its own malloc (jemalloc),
# which the preloaded runtime would have to displace inside a program that is
# not ours, and they are the suite's slowest tests; the module they drive is
# checked here through its own tests. The install test stays too: it builds the
# tutorials against the installed, uninstrumented package.
SANITIZE_FLAGS = $(CLANG) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
                 -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
                 -DSQUASHPOSE_SANITIZE=ON -DSQUASHPOSE_BUILD_BENCH=OFF
SANITIZE_EXCLUDED_LABELS = blender|install
FUZZ_FLAGS = $(CLANG) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSQUASHPOSE_FUZZ=ON \
             -DSQUASHPOSE_BUILD_VIEWER=OFF -DSQUASHPOSE_BUILD_TESTS=OFF -DSQUASHPOSE_BUILD_BENCH=OFF
FUZZ_TARGETS = fuzz_cage fuzz_scene fuzz_obj_frame fuzz_samples_csv fuzz_limit_table fuzz_sample_spec fuzz_gltf

.PHONY: all bootstrap configure build test test-sanitize format format-check fuzz-build fuzz fuzz-regression demo viewer package bench blender-addon clean

all: build

bootstrap:
	@scripts/bootstrap

configure: bootstrap
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) $(ALL_PARTS)

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

test-sanitize: bootstrap
	@cmake -S . -B $(SANITIZE_BUILD) $(filter-out -DCMAKE_BUILD_TYPE=%,$(CMAKE_FLAGS)) $(SANITIZE_FLAGS)
	@cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	@$(SANITIZER_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j$(JOBS) \
	  -LE '$(SANITIZE_EXCLUDED_LABELS)'

fuzz-build: bootstrap
	@cmake -S . -B $(FUZZ_BUILD) $(FUZZ_FLAGS)
	@cmake --build $(FUZZ_BUILD) -j$(JOBS) --target $(FUZZ_TARGETS)

fuzz: fuzz-build
	@scripts/fuzz $(FUZZ_BUILD) $(FUZZ_SECONDS)

fuzz-regression: fuzz-build
	@scripts/fuzz $(FUZZ_BUILD) $(FUZZ_REGRESSION_SECONDS) --regression

# The first run: only the command, so that a fresh machine bakes within
# minutes (docs/getting-started.md has the measured time).
demo:
	@scripts/bootstrap --demo
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) $(DEMO_PARTS)
	@cmake --build $(BUILD) -j$(JOBS) --target squashpose
	@scripts/demo $(BUILD)

viewer:
	@scripts/bootstrap --viewer
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DSQUASHPOSE_BUILD_VIEWER=ON
	@cmake --build $(BUILD) -j$(JOBS) --target squashpose-viewer
	@echo "viewer: $(BUILD)/viewer/squashpose-viewer assets/ball/ball.json"

# CPack's DEB generator over the install rules (cmake/Packaging.cmake), then
# lintian; the warnings kept are listed in docs/packaging.md.
package: build
	@cd $(BUILD) && cpack -G DEB
	@lintian --fail-on error $(BUILD)/squashpose_*.deb
	@ls -l $(BUILD)/squashpose_*.deb

bench: build
	@scripts/bench $(BUILD)

# The add-on zip as Blender's "Install add-on" expects (blender/CMakeLists.txt).
blender-addon: configure
	@cmake --build $(BUILD) -j$(JOBS) --target blender_addon
	@echo "blender-addon: $(BUILD)/squashpose_blender.zip"

format: bootstrap
	@scripts/format

format-check: bootstrap
	@scripts/format --check

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD) out
