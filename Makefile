# The README's two commands: `make run` (the paper's case study) and `make test` (the whole suite).
# Both set up the machine (scripts/setup, idempotent) and build first.
JOBS ?= $(shell nproc)
BUILD := build/release
PEDROUTE := $(BUILD)/pedroute
SCENARIO ?= scenarios/case-study.json
OUT ?= out/case-study
# The paper's case as one configuration of the general study (cases/roca2014/).
STUDY_CONFIG ?= cases/roca2014/study.json

.PHONY: setup build test test-unit run bench python clean
setup:
	@scripts/setup

build: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

test: build
	ctest --preset release -j $(JOBS)

test-unit: build
	ctest --preset release -j $(JOBS) -L unit

run: build
	$(PEDROUTE) study $(SCENARIO) --config $(STUDY_CONFIG) --out $(OUT)

# The Python module: build/release/python/pedroute*.so (docs/python.md); `make build` builds it too.
python: setup
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS) --target pedroute_python
	@echo "PYTHONPATH=$(CURDIR)/$(BUILD)/python /usr/bin/python3"

bench: build
	$(BUILD)/pedroute_bench

clean:
	rm -rf build out
