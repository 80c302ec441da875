# Two commands do all the set-up on a fresh machine:  make run  and  make test.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
SLURM_STAMP := $(VENV)/.installed-slurm
CORES  ?= $(shell nproc)
# Python keeps the project's compiled modules (__pycache__/, which git ignores) also where the
# environment asks it not to (PYTHONDONTWRITEBYTECODE, set on some machines and images): else
# every job of a run, and every Snakemake, compiles the modules it imports again.
export PYTHONDONTWRITEBYTECODE :=
# Every text file the workflow reads or writes is UTF-8, whatever the locale (LC_ALL=C would make
# Python's default ASCII, and the report's first words hold a "≈").
export PYTHONUTF8 := 1

.PHONY: run run-long test test-fast lint venv venv-slurm clean report tradeoff test-slurm test-browser unlock-stale

venv: $(STAMP)

# The interpreter the pins were resolved for; a .venv of another version is refused, not reused.
NEED_PY := 3.11
define check_python
	@$(1) -c 'import sys; v = "%d.%d" % sys.version_info[:2]; sys.exit(0 if v == "$(NEED_PY)" else \
	  "$(1) is Python " + v + "; this project needs Python $(NEED_PY) (make PYTHON=python$(NEED_PY) ...$(2))")'
endef

# Rebuilt only when the pinned dependencies change: a no-op when up to date.
$(STAMP): pyproject.toml requirements.lock
	$(call check_python,$(PYTHON),)
	test ! -x $(BIN)/python || $(BIN)/python -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' || \
	  { echo "$(VENV) holds Python $$($(BIN)/python -V 2>&1); this project needs $(NEED_PY): remove $(VENV) and rerun"; exit 1; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c requirements.lock -e ".[test]"
	touch $(STAMP)

# The SLURM executor plugin on top (pyproject.toml's slurm extra): for a cluster (docs/cluster.md)
# and make test-slurm.  Redone after the set-up above is, since that one may change the pins.
venv-slurm: $(SLURM_STAMP)

$(SLURM_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -c requirements.lock -e ".[test,slurm]"
	touch $(SLURM_STAMP)

# After a kill: a lock that no running Snakemake holds is cleared, and jobs cut short rerun
# (--rerun-incomplete); a second make run while one is going waits for nothing and fails on the lock.
# --keep-going: a failed job stops only what depends on it, so one run names every failure.
# --scheduler greedy: here only cores are limited, which the greedy choice by priority fills as
# the default ILP scheduler does, without starting a solver at every round of the run.
SNAKEMAKE := $(BIN)/snakemake --cores $(CORES) --rerun-incomplete --show-failed-logs --keep-going --scheduler greedy
CONFIG ?= config.yaml
WORKDIR ?= .
# The two paths a user gives reach each recipe's shell through its environment ("$$CONFIG",
# "$$WORKDIR"), never as text of its command line: a quote, a $ or a backtick in one is a character
# of the path, not shell syntax; and $(value ...) keeps make from expanding a $ in it first.
override CONFIG := $(value CONFIG)
override WORKDIR := $(value WORKDIR)
# A path that begins with "-" would read as an option to the commands it is handed to.
override CONFIG := $(if $(filter -%,$(firstword $(CONFIG))),./$(CONFIG),$(CONFIG))
override WORKDIR := $(if $(filter -%,$(firstword $(WORKDIR))),./$(WORKDIR),$(WORKDIR))
export CONFIG WORKDIR
# Snakemake's HTML report of the work directory, a script for sh -c with Snakemake as $0 (make
# report; make tradeoff where one exists), run inside WORKDIR once it exists: the report's path is
# results/report.html as it stands, since Snakemake expands a $ or a ~ in a path it is given there.
export HTML_REPORT = cfg=$$(realpath "$$CONFIG") && here=$$PWD && case $$0 in /*) sm=$$0 ;; *) sm=$$here/$$0 ;; esac \
  && cd "$$WORKDIR" && exec "$$sm" --cores 1 -s "$$here/Snakefile" -d . --report results/report.html --configfile "$$cfg"
export HTML_REPORT_IF_MADE = test ! -e "$$WORKDIR/results/report.html" || { $(HTML_REPORT); }
# An empty one would put results/ at the root of the file system (make clean would remove it there).
ifeq ($(strip $(WORKDIR)),)
$(error WORKDIR is empty: give a directory, e.g. WORKDIR=mine (default: .))
endif
ifeq ($(realpath $(WORKDIR)),/)
$(error WORKDIR is / (the root of the file system): give a directory of its own, e.g. WORKDIR=mine)
endif
ifeq ($(strip $(CONFIG)),)
$(error CONFIG is empty: give a config file, e.g. CONFIG=my.yaml (default: config.yaml))
endif
# Snakemake with no core waits for ever: a whole number of cores, at least 1.
ifeq ($(strip $(CORES)),)
$(error CORES is empty: allowed a whole number of cores, at least 1 (default: nproc))
endif
ifneq ($(shell expr "$(CORES)" : '[1-9][0-9]*$$'),$(shell printf '%s' "$(CORES)" | wc -c | tr -d ' '))
$(error CORES = '$(CORES)': allowed a whole number of cores, at least 1 (default: nproc))
endif
# pipeline.verify --then splits a target's Snakemake calls at this word: in SNAKEFLAGS it would cut one.
ifneq ($(filter --and-then,$(SNAKEFLAGS)),)
$(error SNAKEFLAGS = '$(SNAKEFLAGS)': --and-then is no Snakemake option (it separates a target's Snakemake calls); allowed: Snakemake's own options)
endif

# A run killed by any target leaves Snakemake's lock, which the next one, whichever it is, would
# otherwise refuse to start on: each clears it (pipeline.verify --then); this target alone too.
unlock-stale: $(STAMP)
	@$(BIN)/python -m pipeline.locks "$$WORKDIR"

# Before Snakemake reads anything: the config checked (a YTE template, a key given twice or bytes
# that are not UTF-8 are refused here), and every stored file of the work directory verified
# (checksums, provenance, JSON that parses, whole dumps); what fails is named and removed, so that
# this one run rebuilds all of it.  With --then, the stale lock a killed run left is cleared and
# the target's Snakemake calls (separated by --and-then, each after the last succeeded) run while
# the work directory's run lock is held, the last in the check's place: a second target started
# in the same instant, or between two calls, is refused, naming the first.
VERIFY := $(BIN)/python -m pipeline.verify

run: $(STAMP)
	$(VERIFY) "$$CONFIG" "$$WORKDIR" --then $(SNAKEMAKE) $(SNAKEFLAGS) -d "$$WORKDIR" --configfile "$$CONFIG"

# The long preset: the moving window to omega t = 10^6 and fly-off chains to N = 10^5
# (docs/speed.md), in long/results/ so that the default results stay.
run-long: $(STAMP)
	$(VERIFY) "$$CONFIG" "$$WORKDIR/long" --preset long --then \
	  $(SNAKEMAKE) $(SNAKEFLAGS) --directory "$$WORKDIR/long" --configfile "$$(realpath "$$CONFIG")" --config preset=long

# Speed against accuracy: results/tradeoff.json and tradeoff.png (also part of make run), and
# the verdicts at every preset (results/tradeoff_verdicts.json), then the report with them (and
# report.html, where make report has made one, so that it shows them too).  The preflight checks
# each preset's stored files too (--preset-runs), on every make tradeoff.
# Every target takes CONFIG= (a config file) and WORKDIR= (where results/ goes).
tradeoff: $(STAMP)
	$(VERIFY) "$$CONFIG" "$$WORKDIR" --preset-runs --then \
	  $(SNAKEMAKE) $(SNAKEFLAGS) -d "$$WORKDIR" tradeoff tradeoff_presets --configfile "$$CONFIG" --and-then \
	  $(SNAKEMAKE) $(SNAKEFLAGS) -d "$$WORKDIR" --forcerun report --configfile "$$CONFIG" --and-then \
	  sh -c "$$HTML_REPORT_IF_MADE" $(BIN)/snakemake

# The HTML report of the results (figures and provenance), brought up to date first: a result that
# the check removed, or one a later edit made stale, is rebuilt before the report reads it.
report: $(STAMP)
	$(VERIFY) "$$CONFIG" "$$WORKDIR" --then $(SNAKEMAKE) $(SNAKEFLAGS) -d "$$WORKDIR" --configfile "$$CONFIG" \
	  --and-then sh -c "$$HTML_REPORT" $(BIN)/snakemake

# On every core (pytest-xdist): the tiny workflow is made once for all workers, and the tests
# that rerun or damage it each take a copy, so no test waits for another's.  --dist loadgroup:
# the tests that solve the long exact chains in their process share one worker, which solves
# each chain once (tests/conftest.py, exact_chains).
test: $(STAMP)
	$(BIN)/python -m pytest -n $(CORES) --dist loadgroup

# Theory, config, limits, verdicts and words: no LAMMPS, no Snakemake run.
test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -n $(CORES) --dist loadgroup -m "not lammps and not workflow"

# ruff: lint and format (pyproject.toml [tool.ruff]).
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# Under the run locks of WORKDIR and its long run (the lock make run's preflight holds for its
# whole run): never beneath a run that is working there.  Standard library only: no .venv needed.
clean:
	@python3 pipeline/under_locks.py "$$WORKDIR/.snakemake/gcv/run.lock" "$$WORKDIR/long/.snakemake/gcv/run.lock" \
	  -- rm -rf "$$WORKDIR/results" "$$WORKDIR/long" "$$WORKDIR/.snakemake" \
	  || { status=$$?; [ $$status = 75 ] && echo "make clean: $$WORKDIR not cleaned" >&2; exit $$status; }

# The workflow through SLURM: installs Debian's SLURM, runs a one-node cluster on
# localhost, compares with a local run, and stops every daemon it started.
test-slurm: $(SLURM_STAMP)
	bash tests/slurm/cluster.sh install
	GCV_SLURM=1 $(BIN)/python -m pytest tests/slurm -v -p no:cacheprovider

# The HTML report in a real browser: installs Debian's chromium when it is missing, renders
# a tiny run's report.html headless in a 1400 x 900 window and checks that it opens at its
# title, with what was found (in words and counts) and the glance figure on the first screen,
# then its verdict table and its images.
test-browser: $(STAMP)
	command -v chromium >/dev/null || (apt-get update -qq && apt-get install -y -qq chromium)
	GCV_BROWSER=1 $(BIN)/python -m pytest tests/browser -v -p no:cacheprovider
