"""Smaller defects of issue 46: a LAMMPS that writes no dump, a scene that names its own kind, a
second make run, orphan figures, and the check of a scene of many short chains."""

import copy
import subprocess
import sys

import pytest

from pipeline.runs import result_identities, run_scene
from pipeline.scenes import SPACINGS, chain_lengths, complete_scenes
from tests.conftest import ROOT, exact_chains, made_by_a_run


@pytest.mark.workflow
@pytest.mark.lammps
def test_a_lammps_that_exits_0_without_a_dump_is_named(tmp_path):
    """LAMMPS (a wrapper around the real one) runs, exits 0 and leaves no dump: the simulate job
    fails naming the run directory and the missing dump, not with a bare StopIteration."""
    from tests.conftest import lmp, with_fake_lammps

    r = with_fake_lammps(tmp_path, f'#!/bin/sh\n"{lmp()}" "$@" || exit 1\nrm -f results/ten_particle/n10/dt/chain.*\n')
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "LAMMPS wrote no dump" in out and "results/ten_particle/n10/dt" in out, out[-3000:]
    assert "StopIteration" not in out
    assert not (tmp_path / "results/ten_particle/records_dt.h5").exists()


def test_a_scene_that_names_its_own_kind_keeps_its_identity():
    """kind: ten_particle written out in the scene ten_particle is its default, as k: 1.0 is: every
    run and every result keeps its identity, so no job reruns."""
    from tests.conftest import shipped_config

    def identities(cfg):
        cfg = complete_scenes(cfg)
        runs = {
            (s, n, sp): run_scene(cfg, s, n, sp)["inputs_sha256"]
            for s in cfg["scenes"]
            for n in chain_lengths(cfg["scenes"][s])
            for sp in SPACINGS
        }
        return runs, result_identities(cfg)

    raw = shipped_config()
    named = copy.deepcopy(raw)
    named["scenes"]["ten_particle"]["kind"] = "ten_particle"
    stiff = copy.deepcopy(raw)
    stiff["scenes"]["ten_particle"]["k"] = 1.0  # a default written out: the reference behaviour
    assert identities(named) == identities(raw) == identities(stiff)
    other = copy.deepcopy(raw)
    other["scenes"]["ten_particle"]["k"] = 4.0  # and an edit does change it
    assert (
        identities(other)[1]["results/ten_particle/verdicts.json"]
        != identities(raw)[1]["results/ten_particle/verdicts.json"]
    )


@pytest.mark.workflow
def test_a_second_make_run_names_the_running_one_by_its_pid(tmp_path):
    """A Snakemake running in the work directory (here a stand-in process of that name): make run
    says which pid holds the directory and stops before Snakemake, whose advice (--unlock) would
    break the running one."""
    import subprocess

    import yaml

    from tests.conftest import ROOT, make, tiny_config

    fake = tmp_path / "bin/snakemake"
    fake.parent.mkdir()
    # one process, no child: a shell's child forked for `sleep` carries the script's name until it execs
    fake.write_text(f"#!{sys.executable}\nimport time\ntime.sleep(120)\n")
    fake.chmod(0o755)
    work = tmp_path / "work"
    work.mkdir()
    (work / "tiny.yaml").write_text(yaml.safe_dump(tiny_config()))
    other = subprocess.Popen([str(fake)], cwd=work)
    try:
        r = make(ROOT, "run", f"CONFIG={work / 'tiny.yaml'}", f"WORKDIR={work}")
    finally:
        other.kill()
        other.wait()
    err = r.stdout + r.stderr
    assert r.returncode != 0 and f"Snakemake pid {other.pid} is running there" in err, err[-2000:]
    assert "--unlock" not in r.stderr and not (work / "results").exists()


def test_figures_no_rule_makes_any_more_are_named_and_removed(tmp_path, config):
    """Two scenes' kinds swapped: the old kind's figures left in each scene's directory (and a law's
    compensated figure of a kind no scene has) are named and removed by the preflight; the
    figures the config's rules make are kept."""
    from pipeline.scenes import SCENE_KINDS
    from pipeline.verify import verify

    old = SCENE_KINDS["short_chains"].figures[0]  # what the scene held under its old kind
    kept = SCENE_KINDS["ten_particle"].figures[0]
    folder = tmp_path / "results/ten_particle"
    folder.mkdir(parents=True)
    (folder / old).write_bytes(b"png")
    (folder / kept).write_bytes(b"png")
    (tmp_path / "results/limits").mkdir()
    (tmp_path / "results/limits/no_such_law.png").write_bytes(b"png")
    made_by_a_run(
        tmp_path, f"results/ten_particle/{old}", f"results/ten_particle/{kept}", "results/limits/no_such_law.png"
    )
    lines = verify(config, tmp_path)
    assert len(lines) == 2, lines
    assert f"results/ten_particle/{old}: a figure that no rule" in lines[0] and "kind ten_particle" in lines[0]
    assert lines[0].endswith("removed, since no run makes it again"), lines[0]  # not "rebuilds it"
    assert "results/limits/no_such_law.png" in lines[1]
    assert (folder / kept).exists() and not (folder / old).exists()


def test_the_check_of_many_short_chains_solves_only_the_longest(config, monkeypatch):
    """short_chains at N = 1..200 (the schema's largest): the run-length check solves the longest
    chain, not all 200 (it cost 40 s), and still refuses a run that ends before its last contact
    opens, with the longest chain's time as the bound (bench/config_check.py: the seconds)."""
    import theory.exact
    from pipeline import config as pconfig
    from pipeline import scenes

    solved = []
    exact = theory.exact.exact_chain  # the process's cache: a chain another test solved is free

    def counted(n):
        solved.append(n)
        return exact(n)

    for module in (theory.exact, scenes, pconfig):
        monkeypatch.setattr(module, "exact_chain", counted)
    lengths = list(range(1, 201))
    need = exact(200).last_detachment + 1.0
    config["scenes"]["short_chains"].update(n=lengths, omega_t_end=need + 0.5)
    pconfig.check_config(config)
    sampled = set(scenes._sampled_lengths(config["scenes"]["short_chains"]))
    cases = {c["n"] for c in config["tradeoff"]["cases"].values()}
    ten = set(chain_lengths(config["scenes"]["ten_particle"]))
    assert 200 in solved and set(solved) <= {200, *sampled, *cases, *ten}, sorted(set(solved))
    config["scenes"]["short_chains"]["omega_t_end"] = need - 0.5
    with pytest.raises(pconfig.ConfigError, match=f"allowed range \\[{need:.4f}, inf\\)"):
        pconfig.check_config(config)


@exact_chains
def test_the_last_detachment_grows_with_the_chain():
    """What latest_detachment stands on: each particle more opens the last contact later, by about
    1/omega (here over the default short_chains' range; bench/config_check.py --monotone: 1..200)."""
    from theory.exact import exact_chain, latest_detachment

    last = [exact_chain(n).last_detachment for n in range(2, 21)]  # N = 1 has no contact
    steps = [b - a for a, b in zip(last, last[1:])]
    assert min(steps) > 0.9 and max(steps) < 1.3, steps
    assert latest_detachment([3, 20, 7]) == max(last)


def test_a_stale_lock_is_cleared_without_a_second_snakemake_and_a_running_ones_kept(tmp_path):
    """pipeline.locks removes the lock files a killed Snakemake left (Snakemake's own
    .snakemake/locks, which `snakemake --unlock` deletes), keeps those of a Snakemake running in the
    directory (a stand-in process of that name), and refuses a lock directory that is a link: its
    files may lie outside the work directory."""
    import subprocess
    import sys
    import time

    from pipeline.locks import main as locks_main
    from pipeline.locks import running_pid
    from tests.conftest import stale_lock

    work = tmp_path / "work"
    locks = stale_lock(work)
    fake = tmp_path / "bin/snakemake"
    fake.parent.mkdir()
    # one process, no child: a shell's child forked for `sleep` carries the script's name until it execs
    fake.write_text(f"#!{sys.executable}\nimport time\ntime.sleep(120)\n")
    fake.chmod(0o755)
    other = subprocess.Popen([str(fake)], cwd=work)
    try:
        deadline = time.time() + 60
        while running_pid(work.resolve()) != other.pid and time.time() < deadline:  # until its exec is done
            time.sleep(0.01)
        assert running_pid(work.resolve()) == other.pid, (other.pid, other.poll())
        assert locks_main(["locks", str(work)]) == 0
        assert sorted(p.name for p in locks.iterdir()) == ["0.input.lock", "0.output.lock"]
    finally:
        other.kill()
        other.wait()
    assert locks_main(["locks", str(work)]) == 0 and not any(locks.iterdir())
    assert locks_main(["locks", str(tmp_path / "nowhere")]) == 0  # a work directory not made yet

    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "0.output.lock").write_text("someone else's file\n")
    locks.rmdir()
    locks.symlink_to(outside)
    assert locks_main(["locks", str(work)]) == 1
    assert (outside / "0.output.lock").read_text() == "someone else's file\n"


@pytest.mark.parametrize("cores", ["0", "-1", "1.5", "two", ""])
def test_make_refuses_a_number_of_cores_snakemake_cannot_run_on(cores):
    """CORES=0 had Snakemake wait for ever: every target refuses it, and any other that is no
    whole number of at least 1, in one line before anything runs."""
    r = subprocess.run(["make", "-n", "run", f"CORES={cores}"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode != 0 and "allowed a whole number of cores, at least 1" in r.stderr, r.stderr


@pytest.mark.parametrize("target", ["run", "report", "tradeoff"])
def test_make_refuses_snakeflags_that_would_cut_a_targets_calls(target):
    """--and-then separates a target's Snakemake calls (pipeline.verify --then): given in
    SNAKEFLAGS it had cut the first call short, which then ran on config.yaml in the project."""
    r = subprocess.run(["make", "-n", target, "SNAKEFLAGS=-n --and-then"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode != 0 and "--and-then is no Snakemake option" in r.stderr and "verify" not in r.stdout, r.stderr


def test_two_targets_started_in_the_same_instant_cannot_both_pass(tmp_path):
    """make's preflight holds the work directory's run lock and hands it to the Snakemake that
    replaces it (pipeline.verify --then): a second preflight meanwhile is refused naming that
    process; once it is killed, the kernel has dropped the lock and the next run takes it."""
    import sys
    import time

    from pipeline.verify import RUN_LOCK, hold_run_lock

    work = tmp_path / "work"
    code = (
        "import os, sys; from pathlib import Path; from pipeline.verify import hold_run_lock; "
        "fd, _ = hold_run_lock(Path(sys.argv[1])); os.set_inheritable(fd, True); os.execvp('sleep', ['sleep', '60'])"
    )
    holder = subprocess.Popen([sys.executable, "-c", code, str(work)], cwd=ROOT)
    try:
        deadline = time.time() + 20
        while time.time() < deadline and not ((work / RUN_LOCK).exists() and (work / RUN_LOCK).read_text()):
            time.sleep(0.01)
        fd, why = hold_run_lock(work)
        assert fd is None and f"another run holds {work}: Snakemake pid {holder.pid} is running there" in why, why
    finally:
        holder.kill()
        holder.wait()
    fd, why = hold_run_lock(work)
    assert fd is not None and why == "" and (work / RUN_LOCK).read_text().strip() == str(__import__("os").getpid())


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["compare", '[{"scene": "pulse", "kind": "pulse", "out": "v.json"}]'], "allowed a JSON list of objects"),
        (["compare", '{"a": 1}'], "allowed a JSON list of objects"),
        (["tradeoff", "o.json", "o.png", "--cases", "ten_particle=nan", "--runs", "x.h5"], "PARTICLES a whole number"),
    ],
)
def test_a_job_command_handed_bad_arguments_says_so_in_one_line(tmp_path, args, fragment):
    """The analysis commands a rule runs, called by hand with arguments no rule writes: one line, no traceback."""
    import sys

    r = subprocess.run([sys.executable, "-m", "analysis", *args], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode != 0 and fragment in r.stderr and "Traceback" not in r.stderr, r.stderr
