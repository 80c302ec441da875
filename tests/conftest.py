"""Shared fixtures: running a small LAMMPS chain in a temporary directory."""

from __future__ import annotations

import copy
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from filelock import FileLock

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent

#: The tests that solve the long exact chains in their own process (theory.exact.exact_chain
#: keeps each chain once per process): one xdist group, so that `make test` and `make test-fast`
#: (--dist loadgroup) give them to one worker, which solves each chain once.
exact_chains = pytest.mark.xdist_group("exact_chains")
#: The tests that read the long preset's dry run (the long_dry_run fixture): one xdist group, so
#: that one worker runs it, once.
long_dry_run_group = pytest.mark.xdist_group("long_dry_run")


def shipped_config() -> dict:
    """config.yaml as the workflow runs it: every scene completed from its kind's row."""
    from pipeline.scenes import complete_scenes

    return complete_scenes(yaml.safe_load((ROOT / "config.yaml").read_text()))


@pytest.fixture(scope="session")
def default_config() -> dict:
    return shipped_config()


@pytest.fixture
def config(default_config) -> dict:
    return copy.deepcopy(default_config)


@pytest.fixture(scope="session")
def long_dry_run() -> subprocess.CompletedProcess:
    """``snakemake -n --cores 1 --config preset=long`` in the project, on its config.yaml (the
    Snakefile's default): the long preset's plan, as a user's first look at it prints it."""
    return subprocess.run(
        [str(BIN / "snakemake"), "-n", "--cores", "1", "--config", "preset=long"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )


def lmp() -> str:
    exe = BIN / "lmp"
    return str(exe) if exe.exists() else shutil.which("lmp")


def run_chain(tmp: Path, scene: dict, name: str = "ten_particle", launcher=()) -> Path:
    """Generate and run one chain in tmp; return the run directory."""
    from lammps_inputs.chain import write_input_files

    tmp.mkdir(parents=True, exist_ok=True)
    write_input_files({"name": name, "spacing": "dt", "scene": scene, "inputs_sha256": "test"}, tmp)
    subprocess.run(
        [*launcher, lmp(), "-in", "chain.in", "-log", "lammps.log", "-screen", "none"],
        cwd=tmp,
        check=True,
        capture_output=True,
    )
    return tmp


@pytest.fixture
def ten_scene(default_config) -> dict:
    from pipeline.runs import resolved_scene

    # At the standard preset's step (the scene itself runs finer): the step the window and
    # the tests' reference numbers use.
    return {
        **resolved_scene(default_config, "ten_particle"),
        "omega_dt": default_config["presets"]["standard"]["omega_dt"],
    }


def dump_of(run: Path) -> Path:
    """The trajectory dump a run wrote: binary by default, text when asked."""
    return next(p for p in (run / "chain.bin", run / "chain.dump") if p.exists())


def tiny_config() -> dict:
    """Every scene of config.yaml, reduced: short runs and chains, still long enough for their claims."""
    cfg = shipped_config()
    for ten in ("ten_particle", "ten_stiff"):
        cfg["scenes"][ten].update(omega_dt=0.01, frame_interval=0.05, omega_t_end=12.5, contact_model="pair")
    # 22 is a wavelength longer than 10 particles, 24 the limit set beside it (fig4.full_wavelength).
    cfg["scenes"]["short_chains"].update(n=[6, 7, 10, 11, 12, 13, 14, 22, 24], omega_t_end=26.7)
    cfg["scenes"]["pulse"].update(
        n=230,
        omega_t_end=200.0,  # pulse.energy_shed's last window
        frame_times=[10, 20, 40, 55, 70, 100],
        fit_range=[20, 100],
        rebound_fit_range=[10, 60],
        omega_dt=0.02,
    )
    # At the preset's step (every other scene sets its own): the scene make tradeoff's presets rerun.
    cfg["scenes"]["flyoff"].update(n=[50, 100, 150])
    # The wave passes 30 particles of the fit range, 8 blocks of passages of 3 or 4 each.
    cfg["scenes"]["hertz"].update(n=60, omega_t_end=120.0, fit_range=[30.0, 120.0])
    cfg["scenes"]["hertz_quadratic"].update(n=60, omega_t_end=240.0, fit_range=[60.0, 240.0])
    cfg["presets"] = {"fast": {"omega_dt": 0.04}, "standard": {"omega_dt": 0.01}}
    cfg["tradeoff"].update(omega_dts=[0.01, 0.02, 0.04])
    cfg["tradeoff"]["cases"] = {"ten_particle": cfg["tradeoff"]["cases"]["ten_particle"]}
    # N = 1000 is where the chord law's count (19) and the paper's 1.7413 N^(1/3) (17) part by two.
    cfg["window"].update(omega_t=1000.0, flyoff_n=[100, 300, 1000], samples_per_decade=6)
    cfg["similarity"]["exact_chain"] = 300  # the energy to 2e-5, in a second
    return cfg


#: A project path with a space, a quote and parentheses: every make target and rule must work there.
AWKWARD = "it's a (test) dir"


def awkward_copy(tmp: Path) -> Path:
    """The project's files (tracked and new, not ignored) copied under an awkward path, its .venv
    a link to this one's: what a user gets from `git clone ... "it's a (test) dir"`."""
    files = subprocess.run(
        ["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split("\0")
    dest = tmp / AWKWARD / "project"
    for rel in filter(None, files):
        if (ROOT / rel).is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / rel, dest / rel)
    (dest / ".venv").symlink_to(ROOT / ".venv")
    return dest


def make(project: Path, target: str, *assignments: str, env: dict | None = None):
    """``make TARGET`` in ``project`` with its .venv taken as set up (a linked one is never rebuilt),
    with ``env`` added to the environment."""
    return subprocess.run(
        ["make", "-C", str(project), "-o", ".venv/.installed", target, *assignments],
        capture_output=True,
        text=True,
        env={**os.environ, **(env or {})},
    )


#: A locale whose default text encoding is ASCII, Python's UTF-8 modes off.
C_LOCALE = {"LC_ALL": "C", "LANG": "C", "PYTHONUTF8": "0", "PYTHONCOERCECLOCALE": "0"}


def _shared_tmp(tmp_path_factory) -> Path:
    """A directory every pytest-xdist worker of this session sees (the session's own without xdist)."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def _tiny_project(shared: Path) -> Path:
    """Where the tiny workflow's copy of the project lives (an awkward path)."""
    return shared / "clone" / AWKWARD / "project"


#: The project's packages, shadowed in the tiny workflow's work directory by packages that refuse to load.
SHADOWED = ("analysis", "theory", "lammps_inputs", "pipeline")
SHADOW_WORDS = "a job imported a package of the work directory"


@pytest.fixture(scope="session")
def tiny_workflow(tmp_path_factory) -> Path:
    """The tiny workflow, made once for the whole session (by whichever worker asks first, the
    others wait for it) by `make run` from a copy of the project under a path with a space, a
    quote and parentheses, into a work directory named the same way.  Read-only: a test that runs
    Snakemake on it or changes it takes ``tiny_copy``.  `make report` runs in the tests that read
    report.html, each on its own copy, so that the session's one shared build stays short."""
    shared = _shared_tmp(tmp_path_factory)
    work = shared / "wf" / AWKWARD
    with FileLock(shared / "tiny_workflow.lock"):
        if not (work / "built").exists():
            shutil.rmtree(shared / "wf", ignore_errors=True)
            shutil.rmtree(shared / "clone", ignore_errors=True)
            project = awkward_copy(shared / "clone")
            assert project == _tiny_project(shared)
            work.mkdir(parents=True)
            (work / "tiny.yaml").write_text(yaml.safe_dump(tiny_config()))
            # A package of the project's name in the work directory, where the jobs run: a job that
            # imported it would fail the build (test_a_job_never_imports_the_work_directorys_code).
            for name in SHADOWED:
                (work / name).mkdir()
                (work / name / "__init__.py").write_text(f"raise SystemExit('{SHADOW_WORDS}')\n")
            # In the C locale, where Python's default text encoding is ASCII and the report's words are
            # not: make's own PYTHONUTF8 holds for every job (test_snakemake_called_directly_in_the_c_locale_...
            # starts Snakemake without make).
            r = make(project, "run", f"CONFIG={work / 'tiny.yaml'}", f"WORKDIR={work}", env=C_LOCALE)
            assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
            (work / "built").touch()
    return work


@pytest.fixture(scope="session")
def tiny_project(tiny_workflow, tmp_path_factory) -> Path:
    """The copy of the project (under an awkward path) that made the tiny workflow."""
    return _tiny_project(_shared_tmp(tmp_path_factory))


def copy_of_workflow(src: Path, dest: Path) -> Path:
    """A work directory copied with its Snakemake records and file times: up to date as the
    original was, and Snakemake treats it as the same results."""

    def ignore(folder, names):  # the build's marks, and the packages that shadow the project's (SHADOWED)
        top = Path(folder) == Path(src)
        return [n for n in names if n in ("built", "locks") or (top and n in SHADOWED)]

    shutil.copytree(src, dest, symlinks=True, ignore=ignore)
    return dest


@pytest.fixture
def tiny_copy(tiny_workflow, tmp_path) -> Path:
    """A private copy of the session's tiny workflow, for a test that reruns or damages it."""
    return copy_of_workflow(tiny_workflow, tmp_path / AWKWARD)


def incomplete_outputs(work: Path) -> set[str]:
    """The outputs Snakemake has marked as being made in ``work`` (.snakemake/incomplete: a job
    started and not finished), as paths relative to it."""
    from base64 import urlsafe_b64decode

    root = work / ".snakemake/incomplete"
    out = set()
    for marker in root.rglob("*") if root.is_dir() else ():
        if marker.is_file() and marker.name != "migration_underway":
            parts = marker.relative_to(root).parts  # a long key is split, "@" before all but the last
            out.add(urlsafe_b64decode("".join(p.removeprefix("@") for p in parts)).decode())
    return out


def make_run_killed_when(
    work: Path, configfile: Path, ready, log: Path, timeout: float = 300.0, meanwhile=None
) -> bool:
    """``make run`` on ``work``, its whole process group (make, Snakemake, the jobs) SIGKILLed as
    soon as ``ready()`` holds, after ``meanwhile()`` where given; its output goes to ``log``.
    Returns False when the run ended first."""
    import signal
    import time

    with log.open("w") as out:
        proc = subprocess.Popen(
            ["make", "run", f"CONFIG={configfile}", f"WORKDIR={work}"],
            cwd=ROOT,
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        try:
            deadline = time.time() + timeout
            while time.time() < deadline and proc.poll() is None and not ready():
                time.sleep(0.05)
            if meanwhile is not None and proc.poll() is None:
                meanwhile()
        finally:  # a failing ``meanwhile`` leaves no run behind
            ended = proc.poll() is not None
            if not ended:
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    return not ended


def snakemake(workdir, configfile, *extra, cores: int = 2):
    """The workflow's Snakefile run in ``workdir`` on ``configfile`` (targets go in ``extra``, before it)."""
    return subprocess.run(
        [
            str(BIN / "snakemake"),
            "--cores",
            str(cores),
            "-s",
            str(ROOT / "Snakefile"),
            "-d",
            str(workdir),
            *extra,
            "--configfile",
            str(configfile),
        ],
        capture_output=True,
        text=True,
    )


def with_fake_lammps(tmp_path: Path, script: str, target: str = "results/ten_particle/records_dt.h5"):
    """The tiny config's ``target`` made through Snakemake with ``script`` (a shell script) as
    lammps.command: how a test puts a LAMMPS that fails, or lies, in the workflow's place.  Its
    help (``-h``, which the config check asks for) is the real LAMMPS's: the script's lies are in its runs."""
    fake = tmp_path / "fake_lmp"
    shebang, _, body = script.partition("\n")
    fake.write_text(f'{shebang}\n[ "$1" = -h ] && exec "{lmp()}" -h\n{body}')
    fake.chmod(0o755)
    cfg = tiny_config()
    cfg["lammps"]["command"] = str(fake)
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    return snakemake(tmp_path, tmp_path / "c.yaml", target)


def stale_lock(workdir: Path) -> Path:
    """The lock files a killed Snakemake leaves in ``workdir`` (its .snakemake/locks, which
    `snakemake --unlock` deletes): what pipeline.locks must clear."""
    locks = workdir / ".snakemake/locks"
    locks.mkdir(parents=True)
    for name in ("0.input.lock", "0.output.lock"):
        (locks / name).write_text("results/verdicts.json\n")
    return locks


def made_by_a_run(workdir: Path, *rels: str) -> None:
    """Results a test writes by hand, recorded in the work directory's manifest as the hooks of the
    run that made them would record them (pipeline.manifest): the preflight believes no other."""
    from pipeline.manifest import record_made

    record_made(workdir, rels)


def refused(config, *fragments, key: str | None = None) -> str:
    """check_config refuses ``config`` with a message holding every fragment (key, value, range);
    every problem carries its key, which its sentence names, and ``key`` is among them."""
    from pipeline.config import ConfigError, check_config

    with pytest.raises(ConfigError) as e:
        check_config(config)
    for frag in fragments:
        assert frag in str(e.value), str(e.value)
    for p in e.value.problems:
        assert p.key and (p.key in p.text or p.key.rsplit(".", 1)[0] in p.text), p
    if key is not None:
        assert key in e.value.keys, (key, e.value.keys)
    return str(e.value)


def pytest_collection_modifyitems(config, items):
    """The longest tests first: one that reads the tiny workflow (its worker builds it), those
    that run LAMMPS or Snakemake without it (the other worker's work while the build runs), the
    others that read it, then the rest, each in file order.  pytest-xdist hands tests out in this
    order, so the short ones fill the end of the run and neither worker is left waiting for the
    other's last long test, or for the build."""

    def rank(item):
        names = {m.name for m in item.iter_markers()}
        if {"tiny_workflow", "work"} & set(item.fixturenames):  # work: a README command's copy of it
            return 2
        return 1 if names & {"workflow", "lammps"} else 3

    items.sort(key=rank)
    first = next((i for i, item in enumerate(items) if rank(item) == 2), None)
    if first is not None:
        items.insert(0, items.pop(first))
