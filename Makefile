# Two commands do everything on a fresh machine:
#   make run   - venv + pinned deps, colcon build, run the paper scenario
#   make test  - same set-up, then ruff and mypy (make lint) and the whole pytest suite
# The fast loop while editing: make test-fast (the pure cores and codecs, no build; under 30 s).
# Both are idempotent: the venv is rebuilt only when requirements.txt changes.

SHELL := /bin/bash
.SHELLFLAGS := -o pipefail -c
PYTHON ?= python3
QUIET_PIP := 2>&1 | { grep -v "is ignored: it is neither a file nor a directory" || true; }
VENV   := .venv
PY     := $(VENV)/bin/python
PKGS   := rover_bag rover_common rover_sim rover_observer rover_guidance rover_slam rover_control rover_bringup
SRCPATH := $(subst $(eval) ,:,$(addprefix $(CURDIR)/src/,$(PKGS)))
export PYTHONPATH := $(SRCPATH)
export AMENT_PREFIX_PATH := $(CURDIR)/install:$(CURDIR)/$(VENV)
# Bytecode is cached out of the source tree (git-ignored .pycache/): every process the tests
# start then imports compiled modules instead of compiling numpy, rclpy and ours again.
unexport PYTHONDONTWRITEBYTECODE
export PYTHONPYCACHEPREFIX := $(CURDIR)/.pycache

.PHONY: venv dask-extra build run reference headless lint test test-fast test-ros bench campaign clean

# The packages are installed with uv (pinned below; pip when uv cannot run): it fetches in
# parallel and takes about 20 s where pip takes about 5 minutes on this 2-core machine.
UV_VERSION := 0.13.15
UV := $(VENV)/bin/uv
PIP_INSTALL = { $(UV) pip install -q --python $(PY) -r $(1) || $(PY) -m pip install -q -r $(1) $(QUIET_PIP); }

venv: $(VENV)/.stamp
$(VENV)/.stamp: requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q uv==$(UV_VERSION) $(QUIET_PIP) || true
	$(call PIP_INSTALL,requirements.txt)
	touch $@

# The optional Dask engine of the campaign; `make test` installs it (its engine test needs it).
dask-extra: $(VENV)/.dask-stamp
$(VENV)/.dask-stamp: $(VENV)/.stamp requirements-dask.txt
	$(call PIP_INSTALL,requirements-dask.txt)
	touch $@

# colcon build into build/ and install/ (the layout `ros2 run` reads).
build: $(VENV)/.stamp install/.stamp
install/.stamp: $(VENV)/.stamp $(shell find src -type f -not -path '*/__pycache__/*' 2>/dev/null)
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH $(VENV)/bin/colcon --log-base build/log build --base-paths src --build-base build --install-base install --merge-install >build.log 2>&1 || (cat build.log; exit 1)
	touch $@

# The paper scenario on the node graph (one process, lockstep), recorded to MCAP, with figures.
run: build
	$(PY) -m rover_bringup.launcher --record bags/paper_run.mcap --json bags/paper_run.summary.json
	$(PY) -m rover_bringup.figures bags/paper_run.mcap

# The committed reference run (bags/reference/): regenerate it on purpose when behaviour changes;
# `make run` writes bags/paper_run.* instead, which git ignores, so `git status` stays clean.
reference: build
	$(PY) -m rover_bringup.launcher --record bags/reference/paper_run.mcap --json bags/reference/paper_run.summary.json
	$(PY) -m rover_bringup.figures bags/reference/paper_run.mcap

headless: venv
	$(PY) -m rover_bringup.headless --out bags/paper_run_headless

# ruff (pyflakes, pycodestyle, pep257 docstrings; ruff.toml) and mypy on the pure cores
# (mypy.ini) at 0 findings, before the tests.
lint: venv
	$(VENV)/bin/ruff check src test bench
	$(VENV)/bin/mypy

# Everything: lint, then every test (markers core, ros, process; test/support/kinds.py).
# colcon and the lint run at once (colcon builds its packages in a dependency chain and leaves
# a core idle); the tests in TEST_JOBS pytest-xdist workers, whole modules each, the longest
# first (test/support/schedule.py), every worker on a DDS domain of its own. Two workers keep
# the 2 cores 150-158 % busy (6 min 15 s to 7 min 23 s on a fresh clone); three were slower.
TEST_JOBS ?= 3
test: dask-extra
	$(MAKE) --no-print-directory -j2 build lint
	$(PY) -m pytest -q -n $(TEST_JOBS) --dist loadscope test

# The pure cores and codecs without the slow tests (marker core): no DDS, no process, no build.
test-fast: venv
	$(PY) -m pytest -q -m 'core and not slow' test

# The in-process rclpy/DDS tests (marker ros).
test-ros: build
	$(PY) -m pytest -q -m ros test

# Random worlds (both ranges) on the headless runner, scored on the true state.
CAMPAIGN_N ?= 300
CAMPAIGN_SEED ?= 1
campaign: venv
	$(PY) -m rover_bringup.campaign --n $(CAMPAIGN_N) --seed $(CAMPAIGN_SEED) --jobs 2 --out bags/campaign

bench: build
	$(PY) bench/bench_graph.py

clean:
	rm -rf build install log build.log .pycache
