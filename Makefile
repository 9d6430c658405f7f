# dustsph: the two commands a new user needs are `make reproduce` and `make test`.
# Both first run `deps`, which installs the system libraries when missing.

CARGO ?= cargo
SUDO := $(shell [ "$$(id -u)" = "0" ] || echo sudo)
OUT ?= reports

.PHONY: deps pydeps testdeps reproduce test bench verify clean

deps:
	@if pkg-config --exists hdf5 2>/dev/null; then \
	  echo "deps: libhdf5 found ($$(pkg-config --modversion hdf5))"; \
	elif command -v apt-get >/dev/null 2>&1; then \
	  echo "deps: installing libhdf5-dev and pkg-config through apt"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq libhdf5-dev pkg-config; \
	else \
	  echo "deps: HDF5 not found and apt-get is missing: install the HDF5 C library with headers (package libhdf5-dev or hdf5-devel) and pkg-config, then rerun"; \
	  exit 1; \
	fi
	@command -v $(CARGO) >/dev/null 2>&1 || { echo "deps: cargo not found: install the Rust toolchain (rustup) first"; exit 1; }

# Python for the tests that read snapshots as users do: h5py, yt, pynbody
# and sarracen (which needs scikit-learn). pip first (user, then past PEP
# 668); apt's python3-h5py is the fallback for h5py alone.
PYMODULES = h5py yt pynbody sarracen sklearn
pydeps:
	@missing=""; for m in $(PYMODULES); do python3 -c "import $$m" 2>/dev/null || missing="$$missing $$m"; done; \
	if [ -z "$$missing" ]; then \
	  echo "pydeps: $(PYMODULES) found"; \
	else \
	  pkgs=$$(echo $$missing | sed 's/sklearn/scikit-learn/'); \
	  if ! python3 -m pip --version >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then \
	    $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq python3-pip; \
	  fi; \
	  echo "pydeps: installing $$pkgs through pip"; \
	  python3 -m pip install --quiet --user $$pkgs 2>/dev/null \
	    || python3 -m pip install --quiet --user --break-system-packages $$pkgs 2>/dev/null \
	    || { command -v apt-get >/dev/null 2>&1 && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq python3-h5py python3-sklearn && python3 -m pip install --quiet --user --break-system-packages yt pynbody sarracen; } \
	    || { echo "pydeps: could not install $$pkgs (pip install $$pkgs)"; exit 1; }; \
	fi

# The paper's two matrices at PROFILE (quick by default: minutes on 2 cores)
# through the run cache RUNS; the report audits both (report mode: printed,
# written, never fatal) and draws the figures; the drift-peak study (3 mm,
# 3 cm, 300 um between the paper's sizes) is run and audited; then every
# verification experiment.
#
# PROFILE=paper runs nothing: its runs take hours (start them with
# `dustsph run experiments/paper/lowres.yaml --profile paper --runs DIR`,
# they resume from their checkpoints). The runs done in RUNS are measured
# and their reductions rewritten under reports/paper/reduced; every other
# run is redrawn and re-audited from its committed reduction there, and the
# report says which.
#
# At any other PROFILE (the default), the paper-resolution report is also
# redrawn, from the committed reductions alone (PAPER_RUNS, a run cache
# that does not exist, so nothing is measured or run): a new user's first
# command shows the paper's figures at its resolution beside the quick
# profile's. `make reproduce PAPER_RUNS=$$RUNS` measures the paper runs
# done in the cache instead.
PROFILE ?= quick
PAPER_RUNS ?= $(OUT)/paper/.no-run-cache
# the run cache: outside the work tree and the temporary directory, so that
# checkpoints outlive a fresh checkout and a reboot (dustsph's own default)
RUNS ?= $(or $(DUSTSPH_RUNS),$(or $(XDG_CACHE_HOME),$(HOME)/.cache)/dustsph)
BIN = ./target/release/dustsph
reproduce: deps
	$(CARGO) build --release
ifeq ($(PROFILE),paper)
	@echo "reproduce: PROFILE=paper runs nothing; the runs done in $(RUNS) are measured, the others are read from $(OUT)/paper/reduced"
	$(BIN) report --profile paper --runs $(RUNS) --reports $(OUT)
	$(BIN) audit experiments/paper/drift_peak.yaml --profile paper --runs $(RUNS) --reports $(OUT) --report-only --no-run
	@echo "reproduce: report in $(OUT)/paper/index.html (and report.md)"
else
	$(BIN) run experiments/paper/lowres.yaml --profile $(PROFILE) --runs $(RUNS)
	$(BIN) run experiments/paper/highres.yaml --profile $(PROFILE) --runs $(RUNS)
	mkdir -p $(OUT)/$(PROFILE)
	$(BIN) status experiments/paper/lowres.yaml --profile $(PROFILE) --runs $(RUNS) > $(OUT)/$(PROFILE)/status_lowres.txt
	$(BIN) status experiments/paper/highres.yaml --profile $(PROFILE) --runs $(RUNS) > $(OUT)/$(PROFILE)/status_highres.txt
	$(BIN) report --profile $(PROFILE) --runs $(RUNS) --reports $(OUT)
	$(BIN) run experiments/paper/drift_peak.yaml --profile $(PROFILE) --runs $(RUNS)
	$(BIN) audit experiments/paper/drift_peak.yaml --profile $(PROFILE) --runs $(RUNS) --reports $(OUT) --report-only
	mkdir -p $(OUT)/runs
	@rm -f $(OUT)/verification.txt.tmp; for f in experiments/verification/*.yaml; do \
	  if grep -q '^stages:' $$f; then echo "== $$f: a study (its test measures it), not one experiment"; continue; fi; \
	  echo "== $$f"; $(BIN) verify $$f > $(OUT)/line.tmp || exit 1; \
	  cat $(OUT)/line.tmp; cat $(OUT)/line.tmp >> $(OUT)/verification.txt.tmp; \
	done; rm -f $(OUT)/line.tmp; mv $(OUT)/verification.txt.tmp $(OUT)/verification.txt
	$(BIN) verification --reports $(OUT)
	@echo "reproduce: redrawing the paper-resolution report from $(OUT)/paper/reduced (no run)"
	$(BIN) report --profile paper --runs $(PAPER_RUNS) --reports $(OUT)
	$(BIN) audit experiments/paper/drift_peak.yaml --profile paper --runs $(PAPER_RUNS) --reports $(OUT) --report-only --no-run
	@echo "reproduce: report in $(OUT)/$(PROFILE)/index.html (and report.md), the paper's resolution in $(OUT)/paper/index.html; verification errors in $(OUT)/verification.txt, figures in $(OUT)/verification/index.html"
endif

# headless Chromium renders the smoke report in the test suite; splash
# (Daniel Price's SPH plotter, Debian's package) renders the Phantom export
testdeps:
	@for c in chromium splash; do \
	  if command -v $$c >/dev/null 2>&1 || { [ $$c = chromium ] && command -v chromium-browser >/dev/null 2>&1; }; then \
	    echo "testdeps: $$c found"; \
	  elif command -v apt-get >/dev/null 2>&1; then \
	    echo "testdeps: installing $$c through apt"; \
	    $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$c || exit 1; \
	  else \
	    echo "testdeps: $$c missing and apt-get is missing: install $$c"; exit 1; \
	  fi; \
	done

test: deps pydeps testdeps
	$(CARGO) fmt --check
	$(CARGO) clippy --all-targets --release -- -D warnings
	$(CARGO) test --release

bench: deps
	$(CARGO) build --release
	./target/release/dustsph bench --runs $(RUNS)

clean:
	$(CARGO) clean
