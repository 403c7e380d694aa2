# hexapose entry points: make demo | make test | make page | make bench | make fuzz
# Needs python3 (>= 3.11), cargo and GNU make; node with npm for `make test` and `make page`
# (the page's bundle is kept built in python/hexapose/serve/static/); everything else comes from
# PyPI (requirements-dev.txt), crates.io (Cargo.lock) and npm (web/package-lock.json); the
# browser tests' chromium from Debian's packages (installed by `make test` when missing).

SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := test
.DELETE_ON_ERROR:

PYTHON ?= python3
VENV := $(CURDIR)/.venv
VENV_BIN := $(VENV)/bin
STAMP := $(VENV)/.requirements-stamp
MATURIN_STAMP := $(VENV)/.maturin-stamp
WEB_STAMP := web/node_modules/.lock-stamp
STATIC := python/hexapose/serve/static
CHROMIUM ?= /usr/bin/chromium
# Python's bytecode written on first import, whatever the calling shell says: a machine that
# sets PYTHONDONTWRITEBYTECODE (this one's image does) has every Python process compile every
# module it imports from source, again and again: 0.5 s of a 0.7 s `hexapose --version`, in
# each process a test starts (the links' real-time run: 150 -> 126 s). .venv and the
# checkout's __pycache__ folders are this Makefile's own (`make clean` removes them).
unexport PYTHONDONTWRITEBYTECODE
# CI must build exactly what Cargo.lock says; locally cargo may update it
CARGO_LOCKED := $(if $(CI),--locked,)

header = @printf '\n==> %s\n' "$(1)"

.PHONY: venv web page browser build extension test test-rust-build test-rust test-nostd test-python test-python-only test-realtime-page test-realtime-links demo docs-images bench fuzz clean distclean

## venv: .venv with the pinned tools; reinstalls only when requirements change
venv: $(STAMP)

# maturin alone first (its pin in requirements-dev.txt), so that the extension compiles while
# pip fetches and unpacks the rest (a minute of network and disk on a fresh machine), not after
$(MATURIN_STAMP): requirements-dev.txt
	$(call header,venv: $(VENV) (maturin))
	@test -x $(VENV_BIN)/python || $(PYTHON) -m venv $(VENV)
	$(VENV_BIN)/python -m pip install --disable-pip-version-check --no-compile -q "$$(grep -E '^maturin==' requirements-dev.txt)"
	@touch $@

# --no-compile: Python compiles a module when it is first imported, and most of the 0.9 GB
# installed never is (pip compiling all of it was 11 of its 42 CPU s, on the path to maturin)
$(STAMP): requirements-dev.txt $(MATURIN_STAMP)
	$(call header,venv: $(VENV))
	$(VENV_BIN)/python -m pip install --disable-pip-version-check --no-compile -q -r requirements-dev.txt
	@touch $@

## web: web/node_modules from web/package-lock.json (npm ci, only when the lock changed)
web: $(WEB_STAMP)

$(WEB_STAMP): web/package-lock.json web/package.json
	$(call header,web: npm ci in web/)
	@command -v npm >/dev/null || { echo "make: npm (node) is needed to bundle the page of hexapose serve"; exit 1; }
	cd web && npm ci --no-audit --no-fund
	@touch $@

## page: bundle web/src into $(STATIC)/page.js and page.css, which git keeps (so that
## `pip install .` and a wheel have the page with no node on the installing machine): run it
## after every change to web/src or to web's packages, and commit the two files with it; a test
## of `make test` (tests/test_page_bundle.py) bundles again and fails on a stale copy
page: $(WEB_STAMP)
	$(call header,page: esbuild web/src -> $(STATIC)/page.js and page.css)
	cd web && npm run --silent build

## browser: Debian's chromium for the browser tests (apt-get, only when it is missing)
browser:
	@test -x $(CHROMIUM) || { printf '\n==> %s\n' "browser: apt-get install chromium" && \
		apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium; }
	@test -x $(CHROMIUM) || { echo "make: $(CHROMIUM) is still missing (the browser tests need it)"; exit 1; }

## build: compile the extension (release) and install hexapose into .venv (the page is kept built:
## `make page` bundles it again)
build: venv extension
	$(call header,build: maturin develop --release)
	VIRTUAL_ENV=$(VENV) $(VENV_BIN)/maturin develop --release $(CARGO_LOCKED)

# the extension compiled in place (python/hexapose/_core.abi3.so) beside pip's install of the
# rest; `build` then finds cargo's build fresh and only installs the package into .venv
extension: $(MATURIN_STAMP)
	$(call header,build: maturin develop --release --skip-install (the extension))
	VIRTUAL_ENV=$(VENV) $(VENV_BIN)/maturin develop --release --skip-install $(CARGO_LOCKED)

## test: every test, stopping at the first failing stage. The core's test build, its tests (none
## on the wall clock) and the no_std build run beside `build` (-j3): pip and npm mostly wait on
## the network and the disk (the extension compiles meanwhile: `extension`), and maturin's
## fat-LTO release link runs on one core, so the core's build and tests take the other. Each
## stage's output is kept together (--output-sync) and a failing one stops the run, named; the
## pytest runs start when all of them have passed.
test:
	@$(MAKE) --no-print-directory -j3 --output-sync=target test-rust build web browser test-nostd
	@$(MAKE) --no-print-directory test-python-only

# the core's tests build into a target directory of their own: cargo locks its target directory
# for the whole of a build, so in target/ they would wait for maturin's build to end
RUST_TEST_TARGET := target/core-tests
# CI builds a fresh clone once: cargo's incremental cache of the core's crates (on by default in
# the test and dev profiles) would be written and never read, about 15 % of their compile time
CARGO_ONCE := $(if $(CI),CARGO_INCREMENTAL=0,)
# (the benchmarks' package, hexapose-bench, is not built: criterion and its dependencies were a
# quarter of the test build's CPU, 106 -> 80 s; `make bench` builds it)
RUST_TESTS := $(CARGO_ONCE) cargo test --workspace --exclude hexapose-py --exclude hexapose-bench --target-dir $(RUST_TEST_TARGET) $(CARGO_LOCKED)

test-rust-build:
	$(call header,test: cargo test --no-run (the core's tests, built))
	$(RUST_TESTS) --no-run

# MAKEFLAGS cleared: under `make test`'s -j3, rustdoc (the doc-tests) would warn that it cannot
# reach make's jobserver, whose descriptors make passes to recursive makes only
test-rust: test-rust-build
	$(call header,test: cargo test (core))
	MAKEFLAGS= $(RUST_TESTS)

# the no_std build in a target directory of its own too, so that it runs beside the others (it
# shares no artifact with the test build: other features, other profile)
test-nostd:
	$(call header,test: cargo build -p hexapose --no-default-features (no_std))
	$(CARGO_ONCE) cargo build -p hexapose --no-default-features --target-dir target/core-nostd $(CARGO_LOCKED)

# pytest in two phases, both of which must pass: every test not marked `realtime` in parallel
# (pytest-xdist, PYTEST_WORKERS processes: one per core; `--dist worksteal`: an idle worker takes
# the not-yet-started tests of a busy one, and tests/conftest.py orders the longest modules of
# the last run first, so that the phase does not end on one long test), then the `realtime` ones
# (the wall clock: the virtual robot's pty links, real-time drives, the server's loop, the
# browser; marked on each test, and by tests/conftest.py on every test of the virtual robot) in
# two runs side by side, each one test at a time: the page's (the server's loop and chromium:
# the test_serve* modules; CPU-bound, about one core) and the links' (every other: the virtual
# robot's serial links, the real-time drives, the installed wheel; about half a core). The
# served virtual robot (test_serve.py) beside the browser tests lost its loop's frames for 10 s
# in two of three runs: it stays in the page's run, one after them.
# The parallel phase's load is over before them, so that it cannot make them late (the whole
# parallel run beside them failed 7 of 41 on this 2-core machine: docs/performance.md). Each
# run's output is printed whole when it ends (--output-sync). pytest's exit 5 ("no tests
# collected", e.g. -k matching none of one run) is no failure.
PYTEST_WORKERS ?= auto
PYTEST_ARGS ?=
REALTIME_PAGE := tests/test_serve*.py
# (-p no:cacheprovider: the two runs would write pytest's cache at once; only the parallel
# phase's module times are used, by its ordering)
REALTIME_PYTEST := $(VENV_BIN)/python -m pytest -p no:xdist -p no:cacheprovider -m realtime $(PYTEST_ARGS)
test-python: build web browser
	@$(MAKE) --no-print-directory test-python-only

# the two phases on what is built (`make test` builds first, beside the core's test build)
test-python-only:
	$(call header,test: pytest -n $(PYTEST_WORKERS) -m 'not realtime' (in parallel))
	$(VENV_BIN)/python -m pytest -n $(PYTEST_WORKERS) --dist worksteal -m "not realtime" $(PYTEST_ARGS) || test $$? -eq 5
	@$(MAKE) --no-print-directory -j2 --output-sync=target test-realtime-page test-realtime-links

test-realtime-page:
	$(call header,test: pytest -m realtime: the page's tests one at a time (beside the links'))
	$(REALTIME_PYTEST) $(wildcard $(REALTIME_PAGE)) || test $$? -eq 5

test-realtime-links:
	$(call header,test: pytest -m realtime: the links' and the drives' tests one at a time (beside the page's))
	$(REALTIME_PYTEST) $(addprefix --ignore=,$(wildcard $(REALTIME_PAGE))) || test $$? -eq 5

## demo: the paper's scenario on the default robot
demo: build
	$(call header,demo: hexapose demo)
	$(VENV_BIN)/hexapose demo

## docs-images: the page's screenshots in docs/images (serve-WxH.png) from its browser test
docs-images: build web browser
	$(call header,docs-images: tests/test_serve_browser_sizes.py with HEXAPOSE_DOCS_IMAGES=1)
	HEXAPOSE_DOCS_IMAGES=1 $(VENV_BIN)/python -m pytest -p no:xdist -q tests/test_serve_browser_sizes.py

## bench: Rust core benchmarks, instruction counts (if valgrind is installed), the Python-level
## ones and the default experiment's wall time; writes the figures into docs/performance.md
bench: build
	$(call header,bench: cargo bench -p hexapose-bench)
	cargo bench -p hexapose-bench $(CARGO_LOCKED)
	@tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	if command -v valgrind >/dev/null; then \
		printf '\n==> %s\n' "bench: benches/callgrind.sh" && \
		benches/callgrind.sh --markdown | tee "$$tmp/callgrind.md"; \
	fi && \
	printf '\n==> %s\n' "bench: benches/bench_python.py" && \
	$(VENV_BIN)/python benches/bench_python.py --markdown | tee "$$tmp/python.md" && \
	printf '\n==> %s\n' "bench: the default experiment (3 runs), docs/performance.md" && \
	$(VENV_BIN)/python benches/write_performance.py --python-md "$$tmp/python.md" \
		$$(test -s "$$tmp/callgrind.md" && echo --callgrind-md "$$tmp/callgrind.md") \
		--hexapose $(VENV_BIN)/hexapose --experiment-runs 3

## fuzz: FUZZ_N (default 100000) robot-file mutants through load, solve, export, MuJoCo, plan
## and walk; crashes and reproducers into fuzz-out/, the figures into docs/robustness.md.
## Not part of `make test` (about 10 to 20 minutes on 2 cores)
FUZZ_N ?= 100000
FUZZ_SEED ?= 9
fuzz: build
	$(call header,fuzz: fuzz/fuzz_robot_file.py -n $(FUZZ_N) --seed $(FUZZ_SEED))
	$(VENV_BIN)/python fuzz/fuzz_robot_file.py -n $(FUZZ_N) --seed $(FUZZ_SEED) --out fuzz-out \
		--docs docs/robustness.md

## clean: build outputs and caches (keeps .venv; see distclean)
clean:
	$(call header,clean)
	cargo clean
	rm -rf .pytest_cache .hypothesis build dist fuzz-out
	rm -f python/hexapose/_core*.so python/hexapose/_core*.pyd
	find . -name __pycache__ -type d -not -path './.venv/*' -prune -exec rm -rf {} +

## distclean: clean, and remove .venv too
distclean: clean
	rm -rf $(VENV)
