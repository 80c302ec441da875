"""No wrong verdict from a legal-looking config, no stale success after a fault, clear errors.

Each test provokes one failure a user met: a refusal names the key and the value; a
detection corrupts a file the way it happens and expects the named error or a rebuild.
"""

import json
import shlex
import shutil
import subprocess
import sys

import numpy as np
import pytest
import yaml

from tests.conftest import ROOT, dump_of, long_dry_run_group, run_chain, snakemake, with_fake_lammps

# ---------------------------------------------------------------- 1. sampling is part of the uncertainty


def test_the_sampling_error_enters_the_uncertainty():
    """Every other frame dropped: the difference joins the record's uncertainty."""
    from analysis.judging.compare import every_other_frame, sampling_error, scene_record
    from analysis.observables.short_chain import t_star
    from theory import registry
    from theory.exact import solve_chain

    times = np.arange(0, 13.0, 0.2)
    sol = solve_chain(10, times=times)
    run = {"time": times, "displacement": sol.displacements, "velocity": sol.velocities}
    full, sparse = t_star({10: run}, None), t_star({10: every_other_frame(run)}, None)
    samp = float(sampling_error(full, sparse))
    assert samp > abs(full - sol.t_star)  # a bound for the error of the frames as read
    entry = registry.claim("n10.t_star")
    r = scene_record(entry, sol.t_star, full, full, {}, error_bound=0.0, sampling=samp)
    assert r["uncertainty"] == pytest.approx(samp) and "sampling" in r["tolerance_reason"]


# ---------------------------------------------------------------- 2. chains too short for their claims


# ---------------------------------------------------------------- 3. N = 1 through the workflow


@pytest.mark.lammps
def test_a_single_particle_runs_and_is_stored(tmp_path, ten_scene):
    """N = 1: LAMMPS gives a lone particle no temperature, and the store neither calls its run
    diverged nor loses its exact v0.  (No scene or tradeoff case of one particle is run by the
    workflow: the short chains need the 6- and 7-chains, a tradeoff case has no step error to
    measure, tests/test_config.py.)"""
    from analysis.reading.conversion import run_record

    run = run_chain(tmp_path / "n1/dt", dict(ten_scene, n=1, omega_t_end=2.0))
    meta = json.loads((run / "scene.json").read_text())
    data, _ = run_record(dump_of(run), run / "lammps.log", run / "chain.in", "ten_particle", meta["scene"], "x")
    assert np.all(data["velocity"] == 1.0)  # a free particle, in units of v0: exact


# ---------------------------------------------------------------- 4. a truncated dump


@pytest.mark.lammps
def test_a_dump_cut_at_a_frame_boundary_is_refused(tmp_path, ten_scene, monkeypatch):
    from analysis.reading.conversion import IncompleteRunError, run_record
    from lammps_inputs.chain import frame_steps

    run = run_chain(tmp_path / "results/ten_particle/n10/dt", dict(ten_scene, omega_t_end=12.0))
    dump = dump_of(run)
    data = dump.read_bytes()
    frames = len(frame_steps(json.loads((run / "scene.json").read_text())["scene"]))
    assert len(data) % frames == 0
    dump.write_bytes(data[: -len(data) // frames])  # the last frame, exactly
    meta = json.loads((run / "scene.json").read_text())
    with pytest.raises(IncompleteRunError, match=str(dump)):
        run_record(dump, run / "lammps.log", run / "chain.in", "ten_particle", meta["scene"], "x")
    dump.write_bytes(data[: len(data) // 2 + 5])  # mid-frame: the message names the file
    from analysis.reading.binary_dump import BinaryDumpError

    with pytest.raises(BinaryDumpError, match=str(dump)):
        run_record(dump, run / "lammps.log", run / "chain.in", "ten_particle", meta["scene"], "x")
    # The store job (rule store, in the work directory): no records file, the dump and its log
    # removed, the dump named; the same run handed to the command from outside results/ is left.
    from analysis.__main__ import run as analysis_cli

    monkeypatch.chdir(tmp_path)
    elsewhere = shutil.copytree(run, tmp_path / "mine")
    assert analysis_cli(["store", "mine.h5", "--runs", "mine"]) == 1
    assert not (tmp_path / "mine.h5").exists() and (elsewhere / dump.name).exists()
    out = "results/ten_particle/records_dt.h5"
    assert analysis_cli(["store", out, "--runs", "results/ten_particle/n10/dt"]) == 1
    assert not (tmp_path / out).exists() and not dump.exists() and not (run / "lammps.log").exists()


# ---------------------------------------------------------------- 6-8. non-finite, integer, duplicate keys


# ---------------------------------------------------------------- 9. the cost guard


def test_the_exact_solver_cli_is_bounded():
    r = subprocess.run([sys.executable, "-m", "theory", "exact", "--n", "1000000"], capture_output=True, text=True)
    assert r.returncode == 2 and "allowed range [1, 20000]" in r.stderr and len(r.stderr.splitlines()) == 1


# ---------------------------------------------------------------- 10. the module command lines


def _cli(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, cwd=ROOT)


def test_lammps_inputs_cli_refuses_bad_meta(tmp_path):
    from lammps_inputs.chain import unit_scene

    scene = unit_scene(10, 13.0, frame_interval=0.05)
    meta = {"name": "ten_particle", "spacing": "dt", "inputs_sha256": "x", "scene": scene}
    for bad, frag in (
        ("{bad", "Expecting property name"),
        (json.dumps({"scene": {}}), "META.name: missing key"),
        (json.dumps({**meta, "scene": {**meta["scene"], "omega_t_end": -1000}}), "scene.omega_t_end = -1000"),
        (json.dumps({**meta, "scene": {k: v for k, v in meta["scene"].items() if k != "k"}}), "scene.k: missing key"),
    ):
        r = _cli("-m", "lammps_inputs", bad, str(tmp_path))
        assert r.returncode == 2 and frag in r.stderr and len(r.stderr.splitlines()) == 1, r.stderr
    assert not (tmp_path / "chain.in").exists()
    assert _cli("-m", "lammps_inputs", json.dumps(meta), str(tmp_path)).returncode == 0
    assert "usage" in _cli("-m", "lammps_inputs", "--help").stdout


def test_config_cli(tmp_path):
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["scenes"]["pulse"]["omega_t_end"] = float("nan")
    (tmp_path / "nan.yaml").write_text(yaml.safe_dump(cfg))
    r = _cli("-m", "pipeline.config", str(tmp_path / "nan.yaml"))
    assert r.returncode == 2 and "scenes.pulse.omega_t_end = nan" in r.stderr
    r = _cli("-m", "pipeline.config")
    assert r.returncode == 2 and "usage" in r.stderr
    assert _cli("-m", "pipeline.config", "config.yaml").returncode == 0


@pytest.mark.parametrize("value", ["1e7", "inf", "nan", "-5"])
def test_bench_window_refuses_horizons_the_config_refuses(value):
    r = _cli("bench/window.py", "--omega-t", value, "--json")
    assert r.returncode == 2 and "allowed range (0, 1e+06]" in r.stderr


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["bench/contact_models.py", "-5"], "allowed N in [2, 10^6]"),
        (["bench/contact_power.py", "-1"], "STEPS = -1: allowed range [1, 10^6]"),
        (["bench/stability.py", "nan"], "allowed a whole number in [1, 10^9]"),
        (["bench/stability.py", "inf"], "allowed a whole number in [1, 10^9]"),
        (["bench/horizon.py", "config.yaml", "config.yaml"], "not a results/verdicts.json"),
        (["bench/jobs.py", ".", "--log", "/nonexistent.log"], "--log /nonexistent.log: no such file"),
        (["bench/window.py", "--omega-t", "100", "--omega-dt", "1e-300"], "allowed at most 2^31 - 1"),
        (["bench/exact_solver.py", "99999999"], "allowed: a whole number in [1, 100000]"),
        (["bench/make_run.py", "--configfile", "/nonexistent.yaml", "--skip-workflow"], "no such file"),
        (["bench/versus.py", "no_such_commit", "--skip-run", "--skip-tests"], "no commit of this repository"),
    ],
)
def test_every_bench_script_refuses_bad_arguments_in_one_line(args, fragment):
    """A bench script handed a bad argument (negative, NaN, inf, too large, a file of another kind,
    a missing file, no commit) refuses it before any run, in one line, without a traceback."""
    r = _cli(*args)
    assert r.returncode != 0 and fragment in r.stderr and "Traceback" not in r.stderr, r.stderr[-2000:]


def test_bench_versus_refuses_two_trees_whose_venvs_differ():
    """bench/versus.py times code, not packages: a .venv with the SLURM executor (pandas at every
    Snakemake start) beside one without is named, in one sentence with its remedy; equal sets pass.
    The tests' own seconds are pytest's durations, summed."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("versus", ROOT / "bench/versus.py")
    versus = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(versus)
    here = versus.venv_packages(ROOT)
    assert {"granular-chain-validation", "snakemake"} <= here and "pip" not in here
    assert versus.unlike_venvs(here, set(here)) is None
    said = versus.unlike_venvs(here | {"pandas"}, here - {"pandas"})
    assert "this tree's .venv has pandas that the base's has not" in said and "make venv" in said
    said = versus.unlike_venvs(here - {"pandas"}, here | {"pandas"})
    assert "the base's has pandas that this tree's has not" in said
    report = "============ slowest durations ============\n2.50s call     tests/a.py::t\n0.25s setup    tests/a.py::t\n"
    report += "0.01s teardown tests/a.py::t\n(3 durations < 0.005s hidden)\n=== 1 passed in 3.1s ===\n"
    assert versus.test_seconds(report) == pytest.approx(2.76)


# ---------------------------------------------------------------- 11. --config merges into config.yaml


@pytest.mark.workflow
@long_dry_run_group
def test_config_override_merges_into_the_default_config(long_dry_run):
    r = long_dry_run
    assert r.returncode == 0, r.stderr[-2000:]
    assert "flyoff_n100000" in r.stdout + r.stderr  # the long preset's horizon, on config.yaml's scenes


# ---------------------------------------------------------------- 12. LAMMPS's own message


@pytest.mark.workflow
def test_lammps_message_reaches_the_rule_log_and_the_error(tmp_path):
    r = with_fake_lammps(
        tmp_path,
        "#!/bin/sh\n# like LAMMPS: the error goes to the -log file, nothing to the screen\n"
        'while [ $# -gt 0 ]; do [ "$1" = -log ] && log=$2; shift; done\n'
        "echo 'ERROR: Lost atoms: original 10 current 9 (fake)' > \"$log\"; exit 1\n",
    )
    assert r.returncode != 0 and "ERROR: Lost atoms" in r.stdout + r.stderr
    assert "ERROR: Lost atoms" in (tmp_path / "results/ten_particle/logs/simulate.txt").read_text()


# ---------------------------------------------------------------- 14-15. interpreter and warnings


def test_a_wrong_python_is_refused_before_a_venv_is_made(tmp_path):
    for f in ("Makefile", "pyproject.toml", "requirements.lock"):
        shutil.copy(ROOT / f, tmp_path / f)
    fake = tmp_path / "python3.10"
    fake.write_text(
        f'#!/bin/sh\nexec {shlex.quote(sys.executable)} -c "import sys; sys.version_info = (3, 10, 0); '
        f'sys.argv = sys.argv[1:]; exec(sys.argv[0])" "$2"\n'
    )
    fake.chmod(0o755)
    r = subprocess.run(["make", "venv", f"PYTHON={fake}"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0 and "needs Python 3.11" in r.stdout + r.stderr
    assert not (tmp_path / ".venv").exists()
    (tmp_path / ".venv/bin").mkdir(parents=True)
    shutil.copy(fake, tmp_path / ".venv/bin/python")
    r = subprocess.run(["make", "venv"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0 and "remove .venv" in r.stdout + r.stderr


@pytest.mark.workflow
@long_dry_run_group
def test_a_dry_run_prints_no_schema_warning(long_dry_run):
    r = long_dry_run
    assert r.returncode == 0 and "No validator found" not in r.stdout + r.stderr


# ---------------------------------------------------------------- 16. names, paths and a bounded check


@pytest.mark.workflow
def test_a_hostile_preset_name_executes_nothing_and_is_refused_without_a_traceback(tmp_path):
    """The probe's preset that once ran `touch` inside the report rule of a plain make run."""
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["presets"]["'$(touch pwned) #"] = {"omega_dt": 0.01}
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    r = snakemake(tmp_path, tmp_path / "c.yaml", "-n")
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "is not an identifier" in out
    assert "Traceback" not in out and 'File "' not in out
    assert not (tmp_path / "pwned").exists() and not (ROOT / "pwned").exists()


def _shell_templates() -> dict[str, str]:
    """Every shell command of the rules: rule name (or the constant's name) -> its template text."""
    import re

    out = {}
    for smk in sorted((ROOT / "rules").glob("*.smk")):
        text = smk.read_text()
        for m in re.finditer(r"^(\w+_SHELL) = (\(.*?\n\)|'.*?'$|\".*?\"$)", text, re.M | re.S):
            out[m.group(1)] = "".join(a or b for a, b in re.findall(r"'([^']*)'|\"([^\"]*)\"", m.group(2)))
        for m in re.finditer(r"^rule (\w+):\n(.*?)(?=^rule |\Z)", text, re.M | re.S):
            shell = re.search(r"^    shell:\n((?:        .*\n?)+)", m.group(2), re.M)
            assert shell, f"rule {m.group(1)} ({smk.name}) has no shell command"
            body = shell.group(1).strip()
            if re.fullmatch(r"\w+_SHELL", body):
                out[f"rule {m.group(1)}"] = body
                continue
            out[f"rule {m.group(1)}"] = "".join(a or b for a, b in re.findall(r"'([^']*)'|\"([^\"]*)\"", body))
    return out


def test_every_shell_command_quotes_what_it_interpolates():
    """No wildcard, param, input, output or log reaches a shell unquoted: each {...} carries :q."""
    import re

    templates = _shell_templates()
    rules = {k: v for k, v in templates.items() if k.startswith("rule ")}
    text = "".join(p.read_text() for p in (ROOT / "rules").glob("*.smk"))
    with_shell = re.findall(r"^rule (\w+):(?:(?!^rule ).)*?^    shell:", text, re.S | re.M)
    assert with_shell and set(rules) == {f"rule {name}" for name in with_shell}
    for name, text in templates.items():
        if re.fullmatch(r"\w+_SHELL", text):
            assert text in templates, f"{name} uses {text}, which is not a checked shell template"
            continue
        fields = re.findall(r"\{([^{}]+)\}", text.replace("{{", "").replace("}}", ""))
        assert fields, name
        bare = [f for f in fields if not f.endswith(":q")]
        assert not bare, f"{name} interpolates {bare} into its shell command unquoted"


def test_the_quoting_test_can_fail(tmp_path, monkeypatch):
    """The static check above flags an unquoted field (a rule file written the old way)."""
    import re

    text = 'rule x:\n    shell:\n        "python -m analysis compare {wildcards.scene} {output:q}"\n'
    body = re.search(r"^    shell:\n((?:        .*\n?)+)", text, re.M).group(1)
    fields = re.findall(r"\{([^{}]+)\}", "".join(re.findall(r'"([^"]*)"', body)))
    assert [f for f in fields if not f.endswith(":q")] == ["wildcards.scene"]


def test_a_path_outside_the_work_directory_is_refused(tmp_path):
    from pipeline.runs import inside_workdir

    assert inside_workdir("results/presets/fast", tmp_path) == "results/presets/fast"
    for bad in ("results/presets/../../../x", "/etc/x", "../x"):
        with pytest.raises(ValueError, match="outside the work directory"):
            inside_workdir(bad, tmp_path)


# ---------------------------------------------------------------- four kills in a row, then one make run

#: The jobs killed mid-run, one make run each, in this order: (the job's log, an output it marks as
#: being made).  Each is a different rule, so each kill leaves a different job cut short.
KILLED_JOBS = (
    ("results/ten_particle/logs/simulate.txt", "results/ten_particle/records_2dt.h5"),
    ("results/logs/compare.txt", "results/ten_particle/verdicts.json"),
    ("results/logs/verdicts.txt", "results/verdicts.json"),
    ("results/logs/report.txt", "results/report.md"),
)


@pytest.mark.workflow
@pytest.mark.lammps
def test_four_kills_in_a_row_then_one_make_run_give_the_uninterrupted_verdicts(tiny_workflow, tiny_copy):
    """A copy of the tiny workflow with one records file gone (so that a LAMMPS job, the scenes'
    comparison, the verdicts and the report all run again): four make runs, each SIGKILLed with
    its whole process group while a different job runs (its command started: its log rewritten,
    its output marked incomplete), then one make run.  It says nothing of --unlock, leaves no
    lock and no incomplete job, and gives the verdicts of the session's uninterrupted run.  During
    the second, a second make run in the same directory names the running Snakemake.  No
    fixture serves: the kills and the reruns are what is tested (on the cheapest scene to rerun)."""
    import time

    from tests.conftest import incomplete_outputs, make, make_run_killed_when

    cfg = tiny_copy / "tiny.yaml"
    (tiny_copy / "results/ten_particle/records_2dt.h5").unlink()

    def second_make_run():
        """While the comparison runs, a second make run names the running Snakemake's pid and
        touches nothing (Snakemake's own advice, --unlock, would break the running one)."""
        from pipeline.locks import running_pid

        pid = running_pid(tiny_copy.resolve())
        r = make(ROOT, "run", f"CONFIG={cfg}", f"WORKDIR={tiny_copy}")
        err = r.stdout + r.stderr
        assert pid is not None and r.returncode != 0 and f"Snakemake pid {pid} is running there" in err, err[-2000:]
        assert "--unlock" not in err

    outputs = []
    for i, (log, output) in enumerate(KILLED_JOBS):
        started = time.time()

        def running(log=tiny_copy / log, output=output, started=started):
            return output in incomplete_outputs(tiny_copy) and log.exists() and log.stat().st_mtime >= started

        text = tiny_copy / f"killed_{i}.txt"
        meanwhile = second_make_run if i == 1 else None
        assert make_run_killed_when(tiny_copy, cfg, running, text, meanwhile=meanwhile), f"{output}'s job ended first"
        outputs.append(text.read_text())
        assert output in incomplete_outputs(tiny_copy), f"{output}'s job finished before the kill"
    r = make(ROOT, "run", f"CONFIG={cfg}", f"WORKDIR={tiny_copy}")
    out = r.stdout + r.stderr
    assert r.returncode == 0 and "--unlock" not in out, "\n".join(outputs)[-3000:] + out[-3000:]
    locks = tiny_copy / ".snakemake/locks"
    assert not incomplete_outputs(tiny_copy) and not (locks.is_dir() and any(locks.iterdir()))
    strip = lambda path: [{k: v for k, v in x.items() if k != "cost"} for x in json.loads(path.read_text())]  # noqa: E731
    assert strip(tiny_copy / "results/verdicts.json") == strip(tiny_workflow / "results/verdicts.json")


def test_make_clean_never_removes_a_work_directory_a_run_is_working_in(tmp_path):
    """make clean takes the run lock of the work directory (and of its long run) for its removal: with
    a run holding it, clean removes nothing and says so; once the run ends, clean removes all."""
    import os

    from pipeline.verify import hold_run_lock
    from tests.conftest import make

    for held in ("", "long"):
        work = tmp_path / f"w{held}"
        (work / "results").mkdir(parents=True)
        (work / "results/verdicts.json").write_text("[]")
        fd, why = hold_run_lock(work / held)
        assert fd is not None, why
        r = make(ROOT, "clean", f"WORKDIR={work}")
        assert r.returncode != 0 and "a run is working in" in r.stderr, r.stderr
        assert (work / "results/verdicts.json").exists()
        os.close(fd)
        assert make(ROOT, "clean", f"WORKDIR={work}").returncode == 0
        assert not (work / "results").exists() and not (work / ".snakemake").exists()


def test_a_job_that_cannot_write_its_output_says_so_in_one_line(tmp_path, monkeypatch, capsys):
    """An OS error of a job (a full disk, a folder that is a file) ends it in one line naming the
    file and the OS's reason, not a traceback."""
    import analysis.__main__ as cli
    from analysis.records.files import write_text

    blocked = tmp_path / "a_file"
    blocked.write_text("x")
    monkeypatch.setattr(cli, "main", lambda argv=None: write_text(blocked / "out.json", "{}"))
    assert cli.run([]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"could not write {blocked / 'out.json'}" in err and "Not a directory" in err, err
    monkeypatch.setattr(cli, "main", lambda argv=None: open(tmp_path / "none" / "x"))  # noqa: SIM115
    assert cli.run([]) == 1
    assert capsys.readouterr().err == f"python -m analysis: {tmp_path / 'none' / 'x'}: No such file or directory\n"
