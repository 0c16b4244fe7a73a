# One entry point for everything: a fresh clone needs only `make test` or `make run`.
SHELL := /bin/bash
VENV    := .venv
PY      := $(VENV)/bin/python
BUILD   := build
CPPDIR  := $(BUILD)/cpp
STAMP   := $(VENV)/.installed
OUT     := out
APT_PKGS := cmake ninja-build g++ libgtest-dev valgrind

.PHONY: all deps venv cpp test test-cpp test-py run docs open-loop bench clean

all: cpp

# System packages: installed with apt only when a tool is missing (CI machines have them).
deps:
	@missing=""; \
	command -v cmake >/dev/null || missing="$$missing cmake"; \
	command -v ninja >/dev/null || missing="$$missing ninja-build"; \
	command -v g++ >/dev/null || missing="$$missing g++"; \
	command -v valgrind >/dev/null || missing="$$missing valgrind"; \
	[ -f /usr/include/gtest/gtest.h ] || missing="$$missing libgtest-dev"; \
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

test: test-cpp test-py

# The paper's experiment (paper.toml) with PIDFTPPC and the fairly tuned backstepping baseline:
# per-controller logs, summaries, JUnit and figures, overlaid figures and a metrics table.
run: cpp
	$(VENV)/bin/ftc-hil compare scenarios/paper.toml --controllers pidftppc,bsc --out $(OUT)/paper

# The figure and table README.md shows, made by `make run` and copied into docs/.
docs: run
	mkdir -p docs/paper
	cp $(OUT)/paper/angles.png $(OUT)/paper/errors.png $(OUT)/paper/deflections.png \
	   $(OUT)/paper/comparison.md docs/paper/

# The trimmed airframe flown open loop for 60 s (the plant on its own).
open-loop: $(STAMP)
	$(PY) -m ftc_hil.plant.open_loop --out $(OUT)/open_loop

bench: cpp
	$(PY) -m ftc_hil.bench --build $(CPPDIR)

clean:
	rm -rf $(BUILD) $(OUT)
