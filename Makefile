# One entry point for everything: a fresh clone needs only `make test` or `make run`.
SHELL := /bin/bash
VENV    := .venv
PY      := $(VENV)/bin/python
BUILD   := build
CPPDIR  := $(BUILD)/cpp
STAMP   := $(VENV)/.installed
OUT     := out
APT_PKGS := cmake ninja-build g++ libgtest-dev valgrind astyle chromium

.PHONY: all deps venv cpp lint test test-cpp test-py run docs open-loop bench bench-campaign-long bench-docs campaigns envelope experiments format format-check clean fuzz-deps fuzz-build fuzz-ci fuzz fuzz-seeds

all: cpp

# System packages: installed with apt only when a tool is missing (CI machines have them).
deps:
	@missing=""; \
	command -v cmake >/dev/null || missing="$$missing cmake"; \
	command -v ninja >/dev/null || missing="$$missing ninja-build"; \
	command -v g++ >/dev/null || missing="$$missing g++"; \
	command -v valgrind >/dev/null || missing="$$missing valgrind"; \
	command -v astyle >/dev/null || missing="$$missing astyle"; \
	[ -f /usr/include/gtest/gtest.h ] || missing="$$missing libgtest-dev"; \
	command -v chromium >/dev/null || missing="$$missing chromium"; \
	if [ -n "$$missing" ]; then \
	  echo "installing system packages:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && $$SUDO apt-get install -y -qq $$missing; \
	fi

$(STAMP): harness/pyproject.toml
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install -q --disable-pip-version-check -e 'harness[test]'
	touch $@

venv: $(STAMP)

# The C++ build: core library, its GoogleTest suites, ftppc_sitl, benchmarks.
# MAVLink C headers are generated from pymavlink's XML inside this build.
cpp: deps $(STAMP)
	cmake -S px4_module -B $(CPPDIR) -G Ninja -DCMAKE_BUILD_TYPE=Release \
	  -DPython3_EXECUTABLE=$(abspath $(PY)) >/dev/null
	cmake --build $(CPPDIR)

test-cpp: cpp
	ctest --test-dir $(CPPDIR) --output-on-failure

test-py: cpp
	$(PY) -m pytest -q tests

# ruff on every Python file (harness, tests, px4_module's tools), mypy --strict on the harness
# package; both configured in harness/pyproject.toml, caches under build/.
lint: $(STAMP)
	$(VENV)/bin/ruff check --config harness/pyproject.toml harness tests px4_module
	cd harness && $(abspath $(VENV))/bin/mypy

test: format-check lint test-cpp test-py fuzz-ci

# Coverage-guided fuzzing (px4_module/fuzz/README.md): libFuzzer with ASan + UBSan, built by
# clang in its own build dir. fuzz-ci: a fixed budget (runs, seed) per target, part of
# `make test`; fuzz: FUZZ_SECONDS per target, FUZZ_MERGE=1 merges new coverage into the
# repo corpus. Both write their figures to build/bench/fuzz.json.
FUZZDIR := $(BUILD)/fuzz
FUZZ_CXX ?= clang++
FUZZ_CC ?= clang
FUZZ_SECONDS ?= 600
FUZZ_PROBE := extern "C" int LLVMFuzzerTestOneInput(const unsigned char *, unsigned long) { return 0; }

# clang and its libFuzzer runtime (Debian: clang, libclang-rt-<major>-dev), when missing.
fuzz-deps:
	@SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	if ! command -v $(FUZZ_CXX) >/dev/null; then \
	  echo "installing system packages: clang"; \
	  $$SUDO apt-get update -qq && $$SUDO apt-get install -y -qq clang; \
	fi; \
	if ! echo '$(FUZZ_PROBE)' | $(FUZZ_CXX) -x c++ -fsanitize=fuzzer,address,undefined - -o /dev/null 2>/dev/null; then \
	  rt=libclang-rt-$$($(FUZZ_CXX) -dumpversion | cut -d. -f1)-dev; \
	  echo "installing system packages: $$rt"; \
	  $$SUDO apt-get update -qq && $$SUDO apt-get install -y -qq $$rt; \
	fi

fuzz-build: fuzz-deps $(STAMP)
	CC=$(FUZZ_CC) CXX=$(FUZZ_CXX) cmake -S px4_module -B $(FUZZDIR) -G Ninja -DCMAKE_BUILD_TYPE=Debug \
	  -DFTPPC_FUZZ=ON -DPython3_EXECUTABLE=$(abspath $(PY)) >/dev/null
	cmake --build $(FUZZDIR) --target ftppc_fuzz

fuzz-ci: fuzz-build
	$(PY) px4_module/fuzz/run.py --build $(FUZZDIR) --budget ci

fuzz: fuzz-build
	$(PY) px4_module/fuzz/run.py --build $(FUZZDIR) --budget long --seconds $(FUZZ_SECONDS) \
	  $(if $(FUZZ_MERGE),--merge)

# The seed corpus, captured from a paper.toml run (px4_module/fuzz/capture_seeds.py).
fuzz-seeds: cpp fuzz-build
	$(PY) px4_module/fuzz/capture_seeds.py --ftc-hil $(VENV)/bin/ftc-hil --sitl $(CPPDIR)/ftppc_sitl \
	  --fuzz-build $(FUZZDIR)

# The paper's experiment (paper.toml) with PIDFTPPC and the fairly tuned backstepping baseline:
# per-controller logs, summaries, JUnit and figures, overlaid figures and a metrics table.
run: cpp
	$(VENV)/bin/ftc-hil compare scenarios/paper.toml --controllers pidftppc,bsc --out $(OUT)/paper

# The scenario matrix of scenarios/README.md (every shipped scenario, every controller).
MATRIX_SCENARIOS := paper bank_manoeuvres_faults stuck_rudder turn_faults turbulence
MATRIX_CONTROLLERS := pidftppc,pidftppc_literal,bsc,bsc_soft,cascade

# The figures and result tables README.md and scenarios/README.md show: `make run` and the
# matrix, their JSON kept in docs/, each table written from it (tests/test_doc_tables.py checks).
docs: run
	$(VENV)/bin/ftc-hil matrix $(MATRIX_SCENARIOS:%=scenarios/%.toml) --controllers $(MATRIX_CONTROLLERS) \
	  --no-figures --no-progress --out $(OUT)/matrix
	mkdir -p docs/paper docs/results
	cp $(OUT)/paper/angles.png $(OUT)/paper/errors.png $(OUT)/paper/deflections.png \
	   $(OUT)/paper/comparison.md $(OUT)/paper/comparison.json docs/paper/
	cp $(OUT)/matrix/matrix.json docs/results/
	$(PY) -m ftc_hil.report.doc_tables

# The trimmed airframe flown open loop for 60 s (the plant on its own).
open-loop: $(STAMP)
	$(PY) -m ftc_hil.plant.open_loop --out $(OUT)/open_loop

# The open choices of the core (px4_module/src/modules/ftppc_control/core/DESIGN.md section 5)
# measured on its reduced plant: prints what DESIGN.md quotes, asserts what each choice rests on.
experiments: cpp
	$(CPPDIR)/ftppc_experiments

bench: cpp
	$(PY) -m ftc_hil.bench --build $(CPPDIR)

# The campaign goal: 1,000 sixty-second runs with 2 local workers (a few minutes here; see README Speed).
bench-campaign-long: cpp
	$(PY) -m ftc_hil.bench --build $(CPPDIR) --only campaign_long

# README's Speed table and DESIGN.md's cost table: `make bench`'s figures kept in docs/results/bench.json.
bench-docs: bench
	mkdir -p docs/results
	cp $(BUILD)/bench/all.json docs/results/bench.json
	$(PY) -m ftc_hil.report.doc_tables

# C++ formatted as PX4 formats it: PX4's astylerc (px4_module/tools/astylerc) with the
# Artistic Style version PX4 checks with (3.1, Debian's astyle package).
ASTYLE := astyle --options=px4_module/tools/astylerc
CXX_SOURCES = $(shell git ls-files --cached --others --exclude-standard -- 'px4_module/*.cpp' 'px4_module/*.hpp' 'px4_module/*.h')
ASTYLE_VERSION_OK = $(ASTYLE) --version | grep -q 'Version 3\.1$$' || { echo "astyle 3.1 needed (PX4's), found: $$($(ASTYLE) --version)"; exit 2; }

format: deps
	@$(ASTYLE_VERSION_OK)
	@$(ASTYLE) --formatted $(CXX_SOURCES)

format-check: deps
	@$(ASTYLE_VERSION_OK)
	@python3 px4_module/tools/license_header.py --check
	@out=$$($(ASTYLE) --dry-run --formatted $(CXX_SOURCES)); \
	if [ -n "$$out" ]; then echo "$$out" | sed 's/^Formatted  */not formatted as PX4 formats it (make format): /'; exit 1; fi

# The shipped campaigns (scenarios/campaigns/): long, so not part of `make test`. --resume: a
# rerun flies only what the store lacks (a new build or changed campaign flies again).
# CAMPAIGN_BUILD: the ftppc_sitl build they fly (another build dir keeps a store's runs valid
# while the checkout's own build changes).
CAMPAIGN_OUT := $(OUT)/campaigns
CAMPAIGN_BUILD ?= $(CPPDIR)
envelope: cpp
	$(VENV)/bin/ftc-hil campaign scenarios/campaigns/envelope_paper.toml --out $(CAMPAIGN_OUT)/envelope_paper --resume \
	  --build $(CAMPAIGN_BUILD)
	mkdir -p docs/campaigns
	cp $(CAMPAIGN_OUT)/envelope_paper/envelope.png docs/campaigns/envelope_paper.png
	cp $(CAMPAIGN_OUT)/envelope_paper/envelope.md docs/campaigns/envelope_paper.md
	$(PY) -m ftc_hil.campaign.readme envelope docs/campaigns/envelope_paper.md

campaigns: envelope
	$(VENV)/bin/ftc-hil campaign scenarios/campaigns/monte_carlo_paper.toml --out $(CAMPAIGN_OUT)/monte_carlo_paper \
	  --resume --build $(CAMPAIGN_BUILD)
	cp $(CAMPAIGN_OUT)/monte_carlo_paper/spread.png docs/campaigns/monte_carlo_paper_spread.png
	cp $(CAMPAIGN_OUT)/monte_carlo_paper/verdicts.md docs/campaigns/monte_carlo_paper_verdicts.md
	$(PY) -m ftc_hil.campaign.readme monte_carlo docs/campaigns/monte_carlo_paper_verdicts.md

clean:
	rm -rf $(BUILD) $(OUT)
