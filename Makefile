# Planar Sections — the commands of README.md's Quick start.
#   make demo    install what is missing, build, slice the built-in elephant into out/demo/ and
#                its automatic minimal sections into out/demo-mps/
#   make test    install what is missing, build, run every test layer
#   make addon   build dist/planar_sections-<version>.zip for Blender's "Install add-on from file"
SHELL := /bin/bash
BUILD ?= build
BLENDER ?= blender
PY := /usr/bin/python3
JOBS ?= $(shell nproc)
OUT ?= out
TEST_OUT ?= test-output
export CCACHE_DIR ?= $(CURDIR)/.ccache

.PHONY: all deps meshes build demo test test-native test-python test-blender test-ui addon bench clean

all: build

deps:
	@bash scripts/install-deps.sh

meshes:
	@bash scripts/fetch-meshes.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	bin/planar-sections slice data/models/elephant.off --up Y --style xyz --count 4 --thickness 0.02 --out $(OUT)/demo
	bin/planar-sections generate data/models/elephant.off --up Y --style mps --preview --out $(OUT)/demo-mps
	@echo "demo: outputs in $(OUT)/demo (sections.blend, report.json) and $(OUT)/demo-mps (minimal sections: also plane_space.png, preview.png)"

test: build meshes
	$(MAKE) test-native test-python test-blender test-ui

test-native:
	cd $(BUILD) && ctest --output-on-failure

test-python:
	cd $(CURDIR) && $(PY) -m pytest -q native/python/tests

test-blender:
	mkdir -p $(TEST_OUT)
	$(BLENDER) -b --factory-startup --python-exit-code 1 --python blender_tests/run_tests.py -- -q blender_tests

test-ui:
	mkdir -p $(TEST_OUT)
	bash blender_tests/ui/run_ui_tests.sh $(TEST_OUT)

addon: build
	$(PY) scripts/make_addon_zip.py --out dist

bench: build meshes
	$(BLENDER) -b --factory-startup --python-exit-code 1 --python benchmarks/bench_slicing.py -- --out docs/benchmarks.md

clean:
	rm -rf $(BUILD) dist $(OUT) $(TEST_OUT)
