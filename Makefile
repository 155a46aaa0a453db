# quatkit: make venv | build | wheel | test | scipy-suite | docs | demo | bench
# Everything is bootstrapped from python3 + cargo: the venv, the extension, the test tools.

PYTHON ?= python3
VENV   := .venv
VPY    := $(abspath $(VENV))/bin/python
STAMP  := $(VENV)/.deps-stamp
export PYO3_PYTHON := $(VPY)
export VIRTUAL_ENV := $(abspath $(VENV))
PIP    := $(VPY) -m pip -q --disable-pip-version-check
# The wheel users install, and the venv that tests it: the wheel, numpy, pytest, hypothesis.
WHEELS := target/wheels
WVENV  := target/wheel-venv
WVPY   := $(abspath $(WVENV))/bin/python
SEED   := --hypothesis-seed=20261213

.PHONY: venv build test test-rust lint test-python scipy-suite docs demo bench bench-scale clean

venv: $(STAMP)

$(STAMP): pyproject.toml Makefile
	$(PYTHON) -m venv $(VENV)
	$(PIP) install "maturin>=1.5,<2" "numpy>=1.24" "pytest>=7.4" "hypothesis>=6.80" "scipy==1.17.1" "matplotlib>=3.7" \
		"dask[array]>=2024.8" "distributed>=2024.8" "pyarrow>=15" "zarr>=3.0,<4" "sphinx>=7.2,<9" "numpydoc>=1.6"
	touch $@

# Release build of the extension (quatkit._core) installed into the venv, editable.
build: venv
	$(VENV)/bin/maturin develop --release --quiet

# The wheel `make test` installs and tests: the stable ABI of CPython 3.10+ (pyo3's abi3-py310, the `abi3`
# feature of quatkit-py), one wheel for every CPython from 3.10 on. `--compatibility pypi`
# makes maturin check the library's glibc symbols and tag the wheel with the oldest
# manylinux policy they allow (manylinux_2_35 on this Debian 12 machine); a wheel PyPI would
# refuse (a plain `linux` tag) fails the build. The dev build (`make build`) is not abi3:
# pyo3's limited-API paths cost 3-16 % on single calls (README, "Installing").
.PHONY: wheel doc test-wheel test-python-extras
wheel: venv
	rm -rf $(WHEELS)
	$(VENV)/bin/maturin build --release --quiet --features abi3 --compatibility pypi --out $(WHEELS)

# The same wheel for glibc >= 2.17 (manylinux2014), the one to publish: linked by zig against
# that glibc's symbols (ziglang from PyPI, installed into the venv on first use), checked by
# maturin. A separate build of everything (another linker: its own target dir, so the two
# builds do not rebuild each other), so not part of `make test`.
.PHONY: wheel-manylinux2014
wheel-manylinux2014: venv
	$(VPY) -c "import ziglang" 2>/dev/null || $(PIP) install "ziglang>=0.13"
	rm -rf $(WHEELS)-manylinux2014
	PATH="$(abspath $(VENV))/bin:$$PATH" CARGO_TARGET_DIR=target/manylinux2014 $(VENV)/bin/maturin build --release --quiet --features abi3 \
		--zig --compatibility manylinux2014 --out $(WHEELS)-manylinux2014

# The core's tests (with every optional feature: a superset of the default build, which
# clippy checks), rustdoc, clippy, the pytest suite against the installed wheel, and the
# tests that need optional Python packages against the dev build. --show-output prints the
# worst errors the accuracy tests measured ([accuracy] lines), the drift and the KS
# statistics. The proptest seed is fixed here so that CI is reproducible; plain `cargo test`
# explores new cases every run.
test: test-rust lint doc test-wheel test-python-extras scipy-suite docs

test-rust:
	PROPTEST_RNG_SEED=20261213 cargo test --workspace --exclude quatkit-py --all-features -- --show-output

# clippy on every crate and target, with default and with all features, warnings as errors
# (the bindings need the venv's Python); the core also type-checks for aarch64 (NEON dispatch)
# when that target is installed or installable.
lint: venv
	cargo clippy --workspace --all-targets --quiet -- -D warnings
	cargo clippy --workspace --all-targets --all-features --quiet -- -D warnings
	if rustup target list --installed 2>/dev/null | grep -q aarch64-unknown-linux-gnu || rustup target add aarch64-unknown-linux-gnu >/dev/null 2>&1; then \
		cargo check -p quatkit --target aarch64-unknown-linux-gnu --quiet; \
	else echo "lint: aarch64-unknown-linux-gnu target not installable here; NEON check skipped"; fi

# The core's API docs as docs.rs builds them (all features), warnings as errors.
doc:
	RUSTDOCFLAGS="-D warnings" cargo doc -p quatkit --all-features --no-deps --quiet

# The whole pytest suite against the editable dev build (the developer's loop).
test-python: build
	$(VPY) -m pytest -q tests $(SEED)

# The whole suite against the wheel, installed into a fresh venv that holds only what the
# wheel pulls in (numpy) and the test runners: a packaging mistake (a missing module or
# data file, a wrong dependency, a broken tag) fails here. `-I` keeps the working directory
# off sys.path, and the first check makes sure that quatkit is the installed one. Tests that
# need scipy or matplotlib skip here (pytest.importorskip / plot.available()).
test-wheel: wheel
	rm -rf $(WVENV)
	$(PYTHON) -m venv $(WVENV)
	$(WVPY) -m pip -q --disable-pip-version-check install $(WHEELS)/quatkit-*.whl
	$(WVPY) -m pip -q --disable-pip-version-check install "pytest>=7.4" "hypothesis>=6.80"
	cd $(WVENV) && $(WVPY) -I -c "import quatkit, sys; f = quatkit._core.__file__; \
		assert f.startswith('$(abspath $(WVENV))/') and '.abi3.' in f, f; print('testing the wheel:', f)"
	$(WVPY) -I -m pytest -q -p no:cacheprovider tests $(SEED)

# What the wheel venv skips, against the dev build, which has the optional packages: every
# test file that skips without one (pytest.importorskip, plot.available()), whole.
EXTRAS_TESTS = $(shell grep -l -e importorskip -e 'plot.available()' tests/test_*.py)
test-python-extras: build
	$(VPY) -m pytest -q $(EXTRAS_TESTS) $(SEED)

# scipy's own tests of scipy.spatial.transform (the scipy pinned in `venv`), run against
# quatkit.compat.scipy from a temporary copy; fails on a failure not in its DEVIATIONS list.
scipy-suite: build
	$(VPY) tools/scipy_suite.py

# The HTML reference (Sphinx: autodoc of the built package, numpydoc; the lecture walk-through
# and its figures made at build time, the guides' examples run) in docs/_build/html; any
# warning is an error (unresolved references and undocumented exports included: docs/conf.py),
# all of them reported (--keep-going). -E: a fresh environment, so that every page, example
# and API entry is made from the extension just built (Sphinx cannot see it change).
docs: build
	$(VPY) -m sphinx -W --keep-going -E -b html -q docs docs/_build/html

demo: build
	$(VPY) -m quatkit demo

# Benchmarks: installs the comparison libraries into the venv if missing; rewrites README's
# performance section from the results (bench/readme_table.py).
bench: build
	$(VPY) -c "import quaternion, quaternionic" 2>/dev/null || $(PIP) install "numpy-quaternion>=2023.0" "quaternionic>=1.0"
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE $(VPY) bench/bench_python.py
	$(VPY) -c "import pytransform3d" 2>/dev/null || $(PIP) install "pytransform3d>=3.6"
	$(VPY) -c "import dqrobotics" 2>/dev/null || $(PIP) install dqrobotics || echo "dqrobotics: no wheel for this Python, measured without it"
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE $(VPY) bench/bench_rigid.py
	cargo bench -p quatkit --bench core --quiet -- --noplot
	$(VPY) bench/readme_table.py

# Orientation files and Dask at scale (10^7-row Parquet, 10^6-row CSV, a 32 GB Zarr store: needs
# ~40 GB of free disk and ~30 min here); not part of `make test`. Figures in bench/README.md.
bench-scale: build
	$(VPY) -c "import pandas" 2>/dev/null || $(PIP) install "pandas>=2.0"
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE $(VPY) bench/bench_scale.py

clean:
	rm -rf $(VENV) target
