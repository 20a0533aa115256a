# Two commands do everything on a fresh machine:
#   make run   - venv + pinned deps, colcon build, run the paper scenario
#   make test  - the venv, then colcon, ruff and mypy (make lint) beside the whole pytest suite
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
# The venv starts without pip (ensurepip takes 7 s): $(PYTHON)'s own pip puts uv in it, and uv
# then installs pip too, for the user. Without a pip in $(PYTHON), or without uv, the venv gets
# ensurepip's pip and everything goes through pip.
UV_VERSION := 0.13.15
# pip for the venv's user: the version $(PYTHON)'s ensurepip would have given
PIP_VERSION := $(shell $(PYTHON) -c 'import ensurepip; print(ensurepip.version())' 2>/dev/null)
UV := $(VENV)/bin/uv
ENSURE_PIP = { $(PY) -m pip --version >/dev/null 2>&1 || $(PY) -m ensurepip -q; }
PIP_INSTALL = { $(UV) pip install -q --python $(PY) $(2) -r $(1) || { $(ENSURE_PIP) && $(PY) -m pip install -q -r $(1) $(QUIET_PIP); }; }

venv: $(VENV)/.stamp
$(VENV)/.stamp: requirements.txt
	$(PYTHON) -m venv --without-pip $(VENV)
	$(PYTHON) -m pip --python $(PY) install -q uv==$(UV_VERSION) $(QUIET_PIP) || { $(ENSURE_PIP) && $(PY) -m pip install -q uv==$(UV_VERSION) $(QUIET_PIP); } || true
	$(call PIP_INSTALL,requirements.txt,$(if $(PIP_VERSION),pip==$(PIP_VERSION),pip))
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
# (mypy.ini) at 0 findings (`make test` runs it beside the tests).
lint: venv
	$(VENV)/bin/ruff check src test bench
	$(VENV)/bin/mypy

# Everything: lint and every test (markers core, ros, process; test/support/kinds.py).
# colcon, then ruff + mypy, run in the background while the tests run (they read src/); the
# tests of the colcon install wait for build/make-test.rc, the build's exit code
# (test/support/build.py); the build's and the lint's output follow the tests'. A failed build
# or lint fails `make test`; an interrupt stops the background job too. The tests run in
# TEST_JOBS pytest-xdist workers, whole modules each, the longest first
# (test/support/schedule.py), every worker on a DDS domain of its own; three keep the 2 cores
# busy beside the real-time tests that mostly wait (docs/results.md, "The test suite").
# `make test TESTS=test/test_x.py` runs a part of the suite the same way.
TEST_JOBS ?= 3
TESTS ?= test
BUILD_RC := $(CURDIR)/build/make-test.rc
test: dask-extra
	@mkdir -p build && rm -f $(BUILD_RC) build/make-test.log
	@set -m; trap 'kill -TERM -- -$$setup 2>/dev/null' INT TERM; \
	{ $(MAKE) --no-print-directory build >build/make-test.log 2>&1; b=$$?; \
	   echo $$b >$(BUILD_RC).part && mv $(BUILD_RC).part $(BUILD_RC); [ $$b -lt 128 ] || exit $$b; \
	   $(MAKE) --no-print-directory lint >>build/make-test.log 2>&1; l=$$?; exit $$((b || l)); } & \
	setup=$$!; set +m; \
	ROVER_BUILD_RC=$(BUILD_RC) $(PY) -m pytest -q -n $(TEST_JOBS) --dist loadscope $(TESTS); t=$$?; \
	wait $$setup; s=$$?; cat build/make-test.log; \
	if [ $$s -ne 0 ]; then echo "make test: the build or the lint failed (above)"; fi; \
	exit $$((t || s))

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
