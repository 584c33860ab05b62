# snmotion: two commands on a fresh machine with Python 3.11 and a C compiler.
#   make run    set up .venv if needed and run the main job
#   make test   set up .venv if needed and run the whole test suite
#   make ports-test  the ports' own tests in their toolchains (generated/go; SNM_VECTORS=DIR for other vectors)
#   make bench  benchmarks (timings live here, never in tests)
#   make bench-peers  n = 3 against OpenCV, PoseLib, COLMAP (installs the extra `bench`), robust estimation too
#   make bench-native n = 3 against OpenCV's C++ library in one process (installs Debian's libopencv-dev)
#   make notebooks  execute the paper-proof notebooks into HTML (build/notebooks)
#   make docs   build the documentation site, strictly (build/site)
#   make docs-check  look at the built site in headless chromium (installs Debian's chromium; not in CI)

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.snmotion-installed

.PHONY: run test ports-test bench bench-peers bench-native notebooks docs docs-check setup clean

$(STAMP): pyproject.toml setup.py snmotion/_native.c $(wildcard snmotion/_lanes*.c snmotion/_lanes.h) snmotion/_estimate.c $(wildcard generated/c/*.c generated/c/*.h)
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev,notebooks]'
	@touch $(STAMP)

setup: $(STAMP)

run: $(STAMP)
	$(PY) -m snmotion report
	$(PY) -m snmotion codegen
	$(PY) -m snmotion vectors
	@git diff --quiet -- generated 2>/dev/null || echo "note: generated/ differs from the committed files (see git diff generated)"
	$(PY) -m snmotion run
	$(PY) -m snmotion check --trials 300

bench: $(STAMP)
	$(PY) bench/bench_derive_report.py 3
	$(PY) bench/bench_reference.py
	$(PY) bench/bench_c.py --update-doc docs/performance.md
	$(PY) bench/bench_python.py
	$(PY) bench/bench_package.py --update-doc docs/performance.md

BENCH_STAMP := $(VENV)/.snmotion-bench-installed

$(BENCH_STAMP): $(STAMP) pyproject.toml
	$(PY) -m pip install --quiet -e '.[dev,notebooks,bench]'
	@touch $(BENCH_STAMP)

bench-peers: $(BENCH_STAMP)
	$(PY) bench/bench_peers.py --count 2000 --update-doc docs/peers.md
	$(PY) bench/bench_noise.py --count 500 --update-doc docs/many-points.md
	@mkdir -p build
	$(PY) bench/bench_robust.py --count 30 --markdown build/bench_robust.md

bench-native: $(STAMP)
	@pkg-config --exists opencv4 || apt-get install -y -q --no-install-recommends libopencv-dev pkg-config || \
	  sudo apt-get install -y -q --no-install-recommends libopencv-dev pkg-config
	$(PY) bench/bench_native.py --count 2000 --update-doc docs/performance.md

test: $(STAMP)
	$(PY) -m pytest -n 2 --durations=15

# the ports' tests also run in `make test` (tests/test_ports.py); this runs them alone
ports-test: $(STAMP)
	$(PY) -m pytest -q tests/test_ports.py

docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(PY) -m mkdocs build --strict

docs-check: docs
	@command -v chromium >/dev/null || (apt-get install -y -q chromium || sudo apt-get install -y -q chromium)
	$(PY) docs/check_site.py

notebooks: $(STAMP)
	@mkdir -p build/notebooks
	for f in notebooks/*.py; do \
	  $(PY) -m jupytext --to ipynb --output build/notebooks/$$(basename $$f .py).ipynb $$f && \
	  $(PY) -m jupyter nbconvert --execute --to html --output-dir build/notebooks build/notebooks/$$(basename $$f .py).ipynb || exit 1; \
	done
	@echo "HTML in build/notebooks/"

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache
