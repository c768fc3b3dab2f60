# make demo — install what is missing, build, bake the bundled scenes into out/
# make test — install what is missing, build, run the whole suite through ctest
# make blender-addon — the Blender add-on as an installable zip, the module inside
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# CI treats warnings as errors; a user's newer compiler only warns.
ifeq ($(CI),true)
CMAKE_FLAGS += -DSQUASHPOSE_WERROR=ON
endif

.PHONY: all bootstrap configure build test demo bench blender-addon clean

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

# The add-on folder with the compiled module beside its Python files, zipped
# as Blender's "Install add-on" expects (one top-level folder).
ADDON_STAGE = $(BUILD)/blender-addon
blender-addon: configure
	@cmake --build $(BUILD) -j$(JOBS) --target squashpose_python
	@rm -rf $(ADDON_STAGE) && mkdir -p $(ADDON_STAGE)/squashpose_blender
	@cp blender/squashpose_blender/*.py $(ADDON_STAGE)/squashpose_blender/
	@cp $(BUILD)/python/squashpose*.so $(ADDON_STAGE)/squashpose_blender/
	@rm -f $(BUILD)/squashpose_blender.zip
	@cd $(ADDON_STAGE) && /usr/bin/python3 -m zipfile -c ../squashpose_blender.zip squashpose_blender
	@echo "blender-addon: $(BUILD)/squashpose_blender.zip"

clean:
	rm -rf $(BUILD) out
