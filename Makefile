# Two commands do all the set-up on a fresh machine:  make run  and  make test.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
CORES  ?= $(shell nproc)

.PHONY: run run-long test venv clean report tradeoff test-slurm test-browser

venv: $(STAMP)

# Rebuilt only when the pinned dependencies change: a no-op when up to date.
$(STAMP): pyproject.toml requirements.lock
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c requirements.lock -e .
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile config.yaml

# The long preset: the moving window to omega t = 10^6 and fly-off chains to N = 10^5
# (about 7 min on 2 cores), in long/results/ so that the default results stay.
run-long: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile config.yaml --config preset=long --directory long

# Speed against accuracy: results/tradeoff.json and tradeoff.png (also part of make run).
tradeoff: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --configfile config.yaml tradeoff

# The HTML report of the last run (figures and provenance), after make run.
report: $(STAMP)
	$(BIN)/snakemake --cores 1 --configfile config.yaml --report results/report.html

test: $(STAMP)
	$(BIN)/python -m pytest

clean:
	rm -rf results long .snakemake

# The workflow through SLURM: installs Debian's SLURM, runs a one-node cluster on
# localhost, compares with a local run, and stops every daemon it started.
test-slurm: $(STAMP)
	bash tests/slurm/cluster.sh install
	GCV_SLURM=1 $(BIN)/python -m pytest tests/slurm -v -p no:cacheprovider

# The HTML report in a real browser: installs Debian's chromium when it is missing, renders
# a tiny run's report.html headless and checks its verdict table and images.
test-browser: $(STAMP)
	command -v chromium >/dev/null || (apt-get update -qq && apt-get install -y -qq chromium)
	GCV_BROWSER=1 $(BIN)/python -m pytest tests/browser -v -p no:cacheprovider
