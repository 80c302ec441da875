"""Provenance that is checked: every stored file carries the identity of the run that made it (the
sha256 of that run's inputs alone), a job's parameters hold only its run, and one `make run`
verifies every stored file before Snakemake builds its DAG, so that it rebuilds what fails."""

import copy
import json
import re
import shutil

import h5py
import numpy as np
import pytest
import yaml

from tests.conftest import ROOT, made_by_a_run, make, snakemake, tiny_config

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]


def _runs_of(config: dict) -> dict:
    """Every run of a config with its identity: scene runs, window runs and tradeoff runs."""
    from pipeline.runs import run_scene, tradeoff_run, window_cases, window_run
    from pipeline.scenes import SPACINGS, chain_lengths

    out = {}
    for scene in config["scenes"]:
        for n in chain_lengths(config["scenes"][scene]):
            for sp in SPACINGS:
                out[f"{scene}/n{n}/{sp}"] = run_scene(config, scene, n, sp)["inputs_sha256"]
    for case in window_cases(config):
        for sp in SPACINGS:
            out[f"window/{case}/{sp}"] = window_run(config, case, sp)["inputs_sha256"]
    for case in config["tradeoff"]["cases"]:
        for odt in config["tradeoff"]["omega_dts"]:
            out[f"tradeoff/{case}/{odt}"] = tradeoff_run(config, case, odt)["inputs_sha256"]
    return out


def test_a_runs_identity_is_its_inputs_alone():
    """A why or an x- key changes no run; a scene's physics changes that scene's runs and no other."""
    base = tiny_config()
    before = _runs_of(base)
    words = copy.deepcopy(base)
    words["scenes"]["pulse"]["why"] = "another reason"
    words["window"]["why"] = "another reason"
    words["x-note"] = {"anything": 1}
    assert _runs_of(words) == before
    physics = copy.deepcopy(base)
    physics["scenes"]["pulse"]["k"] = 4.0
    after = _runs_of(physics)
    changed = {key for key in before if before[key] != after[key]}
    assert changed and all(key.startswith("pulse/") for key in changed)


def test_a_cosmetic_edit_plans_no_job(tiny_copy):
    """An x- key or a scene's why plans no job: no job reads a why (report.md points to the config
    for it, and the HTML report fills it in when make report builds it).  Nor does a default
    written out, a value (k: 1.0) or a scene's own kind (kind: ten_particle in ten_particle)."""
    cfg = yaml.safe_load((tiny_copy / "tiny.yaml").read_text())
    cfg["scenes"]["ten_particle"]["kind"] = "ten_particle"
    cfg["scenes"]["short_chains"]["k"] = 1.0
    cfg["x-comment"] = {"note": "a key for anchors and notes"}
    cfg["scenes"]["flyoff"]["why"] = "a new reason"
    cfg["window"]["why"] = "another new reason"
    (tiny_copy / "x.yaml").write_text(yaml.safe_dump(cfg))
    r = snakemake(tiny_copy, tiny_copy / "x.yaml", "-n")
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout[-2000:]


def _rewrite_with_identity(path, identity: str) -> None:
    """The records file rewritten as a run of another config would have made it: valid checksums,
    its runs' inputs_sha256 another's."""
    from analysis.records.store import read_runs, write_run_records

    runs = read_runs(path)
    rewritten = {}
    for name, rec in runs.items():
        data = {k: rec[k] for k in ("time", "displacement", "velocity")}
        if rec["thermo"]:
            data["thermo"] = rec["thermo"]
        rewritten[name] = (data, {**rec["attrs"], "inputs_sha256": identity})
    write_run_records(path, rewritten)


def numbers(work) -> dict:
    return {
        r["claim"]: {k: v for k, v in r.items() if k != "cost"}
        for r in json.loads((work / "results/verdicts.json").read_text())
    }


#: The damages that one run recovers from at once, each in a file of its own and each named by the
#: preflight: (the file under results/, the words that say why).  A window record in the wrong place,
#: a records file of one spacing over the other, a records file of another config, a flipped bit, a
#: scene's verdicts of another config.  Beside them, a dump cut short with its records file gone.
#: They sit in the cheapest scenes to rebuild (the ten-particle chain, the fly-off chains, one window
#: run).  The README's make report runs on them, after a killed make run
#: (tests/test_readme_commands.py, test_every_readme_command_runs).
EVERY_DAMAGE = (
    ("window/flyoff_n300/dt/window.h5", "made from other inputs"),
    ("flyoff/records_2dt.h5", "holds the runs"),
    ("ten_particle/records_dt.h5", "made from other inputs"),
    ("flyoff/records_dt.h5", "does not match its checksum"),
    ("ten_particle/verdicts.json", "made from other runs"),
)


def damage_everything(work) -> None:
    """Every damage of EVERY_DAMAGE in ``work``, and ten_particle's dump at 2 dt cut short with its
    records file removed."""
    res = work / "results"
    shutil.copy2(res / "window/flyoff_n100/dt/window.h5", res / "window/flyoff_n300/dt/window.h5")
    shutil.copy2(res / "flyoff/records_dt.h5", res / "flyoff/records_2dt.h5")
    _rewrite_with_identity(res / "ten_particle/records_dt.h5", "0" * 64)
    with h5py.File(res / "flyoff/records_dt.h5", "r+") as f:
        ds = f["n50_dt/velocity"]
        ds[-1, -1] = np.nextafter(ds[-1, -1], 2.0)  # one digit in the 16th place, its sha256 unchanged
    scene = res / "ten_particle/verdicts.json"  # valid JSON, as another config's compare job would write it
    scene.write_text(json.dumps([{**r, "inputs_sha256": "0" * 64} for r in json.loads(scene.read_text())]))
    dump = res / "ten_particle/n10/2dt/chain.bin"
    dump.write_bytes(dump.read_bytes()[:-1000])
    (res / "ten_particle/records_2dt.h5").unlink()


def check_every_damage_rebuilt(work, out: str) -> None:
    """Each damage of damage_everything named in ``out`` (the runs' output) and made again."""
    res = work / "results"
    for damaged, why in EVERY_DAMAGE:
        assert f"results/{damaged}" in out and why in out, (damaged, out[-4000:])
        assert (res / damaged).exists(), f"{damaged} was removed and not made again"
    # A records file removed beside its cut dump: the simulate job runs the chains again.
    assert (res / "ten_particle/records_2dt.h5").exists()
    assert (res / "ten_particle/n10/2dt/chain.bin").stat().st_size > 1000


def test_a_job_refuses_a_damaged_record_or_one_of_another_place_without_the_preflight(tiny_copy):
    """Snakemake run directly (no make run, so no preflight): the job that reads a records file cut
    in half, a window record copied from another case, or one whose seventh digit of a rebound
    velocity was flipped, names it and removes it; the next run rebuilds each and the verdicts on
    them, with the same series and verdicts.  Nothing is reported as done while stale: a scene's
    verdicts.json and the window's series gone while the report is newer are planned by the first
    run (Snakemake alone would call the report up to date; every result the report stands on is a
    target of `all`) and made again."""
    from tests.test_workflow import _flip, numbers

    # The copy is up to date (test_rerun_does_nothing_and_keeps_results): were it not, a record
    # would be rebuilt before anything read it, and the first run below would not fail.
    res = tiny_copy / "results"
    before = json.loads((res / "window/asymptotics.json").read_text())["law_series"]
    verdicts = numbers(tiny_copy)
    cut = res / "flyoff/records_dt.h5"  # the scene with the fewest jobs downstream
    data = cut.read_bytes()
    cut.write_bytes(data[: len(data) // 2])
    target = res / "window/flyoff_n300/2dt/window.h5"
    shutil.copy2(res / "window/flyoff_n1000/2dt/window.h5", target)
    flipped = res / "window/pulse/dt/window.h5"
    _flip(flipped, "rebound/velocity", (50,), byte=0, bit=3)
    (res / "window/asymptotics.json").unlink()
    missing = res / "short_chains/verdicts.json"  # no damage upstream of it: missing alone
    missing.unlink()
    first = snakemake(tiny_copy, tiny_copy / "tiny.yaml", "--show-failed-logs", "--keep-going")
    out = first.stdout + first.stderr
    # A job names and removes every refused file it reads, not the first alone (store.read_each).
    assert first.returncode != 0 and "results/flyoff/records_dt.h5" in out, out[-3000:]
    assert "flyoff_n300/2dt/window.h5: " in out and "made from other inputs" in out
    assert "pulse/dt/window.h5: " in out and "dataset /rebound/velocity does not match its checksum" in out
    assert not cut.exists() and not target.exists() and not flipped.exists()
    # The rebuild, of what was removed and of the verdicts on it: the figures and the report after
    # damage are rebuilt by the README's make report (test_every_readme_command_runs).
    removed = [cut, target, flipped, res / "window/asymptotics.json", missing, res / "verdicts.json"]
    r = snakemake(
        tiny_copy,
        tiny_copy / "tiny.yaml",
        "--show-failed-logs",
        "--keep-going",
        *(str(p.relative_to(tiny_copy)) for p in removed),
    )
    assert r.returncode == 0 and target.exists() and flipped.exists() and cut.exists(), (r.stdout + r.stderr)[-3000:]
    # The first run planned the compare job (one for every scene), which the second ran again.
    made = re.search(r"output: [^\n]*results/short_chains/verdicts\.json", out)
    assert missing.exists() and made
    assert json.loads((res / "window/asymptotics.json").read_text())["law_series"] == before
    assert numbers(tiny_copy) == verdicts


def test_the_compare_job_refuses_the_damaged_records_of_every_scene_at_once(tiny_copy):
    """The one compare job reads every scene's records: two scenes' records cut in half are both
    named and removed in one run, and no scene's verdicts.json is written from the rest."""
    import subprocess
    import sys

    res = tiny_copy / "results"
    scenes = [
        {
            "scene": s,
            "kind": s,
            "out": f"results/{s}/verdicts_again.json",
            "runs": [f"results/{s}/records_dt.h5", f"results/{s}/records_2dt.h5"],
            "exact": False,
        }
        for s in ("ten_particle", "pulse", "short_chains")
    ]
    cut = [res / "ten_particle/records_dt.h5", res / "short_chains/records_2dt.h5"]
    for path in cut:
        data = path.read_bytes()
        path.write_bytes(data[: len(data) // 2])
    r = subprocess.run(
        [sys.executable, "-m", "analysis", "compare", json.dumps(scenes)],
        cwd=tiny_copy,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr[-3000:]
    for path in cut:
        assert f"{path.relative_to(tiny_copy)}: " in r.stderr and not path.exists(), r.stderr
    assert r.stderr.count("removed it, so that the next run rebuilds it") == 2
    assert not any((tiny_copy / s["out"]).exists() for s in scenes)


@pytest.mark.parametrize(
    "name, text, fragment",
    [
        ("yte.yaml", '__use_yte__: true\npreset: ?__import__("os").system("touch {hit}") and "standard"\n', "YTE"),
        ("dup.conf", "preset: standard\npreset: fast\n", "appears twice"),
        ("dup.YAML", "preset: standard\npreset: fast\n", "appears twice"),
        ("latin.yaml", b"preset: caf\xe9\n", "not UTF-8"),
    ],
)
def test_make_run_refuses_a_config_before_snakemake_reads_it(tmp_path, name, text, fragment):
    hit = tmp_path / "hit"
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text.format(hit=hit))
    r = make(ROOT, "run", f"CONFIG={path}", f"WORKDIR={tmp_path}")
    err = r.stdout + r.stderr
    assert r.returncode != 0 and fragment in err and str(path) in err and "Traceback" not in err, err[-2000:]
    assert not hit.exists() and not (tmp_path / ".snakemake").exists()


@pytest.mark.parametrize("what", ["missing", "directory"])
def test_a_missing_or_directory_config_is_one_line(tmp_path, what):
    path = tmp_path / "cfg.yaml"
    if what == "directory":
        path.mkdir()
    r = make(ROOT, "run", f"CONFIG={path}", f"WORKDIR={tmp_path}")
    err = r.stderr
    assert r.returncode != 0 and str(path) in err and "Traceback" not in err
    assert ("no such file" if what == "missing" else "a directory") in err


def test_an_empty_mapping_override_is_refused(tmp_path):
    import subprocess

    from tests.conftest import BIN

    (tmp_path / "tiny.yaml").write_text(yaml.safe_dump(tiny_config()))
    args = [str(BIN / "snakemake"), "-n", "--cores", "1", "-s", str(ROOT / "Snakefile"), "-d", str(tmp_path)]
    r = subprocess.run(
        [*args, "--configfile", str(tmp_path / "tiny.yaml"), "--config", "scenes={}"], capture_output=True, text=True
    )
    err = r.stdout + r.stderr
    assert r.returncode != 0 and "--config scenes={}" in err and "Traceback" not in err, err[-2000:]


def test_a_lammps_that_exits_0_with_a_cut_dump_fails_its_own_job(tmp_path):
    """A LAMMPS (here a wrapper around the real one) that cuts its dump and exits 0: the simulate
    job's store step reads every dump in full, fails naming the dump and removes it, and no
    records file is left for a later job to read."""
    from tests.conftest import lmp, with_fake_lammps

    r = with_fake_lammps(
        tmp_path,
        "#!/bin/sh\n"
        f'"{lmp()}" "$@" || exit 1\n'
        'f=results/ten_particle/n10/dt/chain.bin; head -c $(( $(wc -c < "$f") - 1000 )) "$f" > "$f.cut"'
        ' && mv "$f.cut" "$f"\n',
    )
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "cut inside frame" in out and "results/ten_particle/n10/dt/chain.bin" in out, out[
        -3000:
    ]
    assert not (tmp_path / "results/ten_particle/n10/dt/chain.bin").exists()
    assert not (tmp_path / "results/ten_particle/records_dt.h5").exists()


def test_the_preflight_removes_exact_chains_of_other_lengths(tmp_path, config):
    """results/similarity/exact_chains.json holds the chains the config's comparisons read, or it is
    named and removed before Snakemake runs (a file of another config's chain lengths)."""
    from pipeline.runs import exact_chains
    from pipeline.verify import verify

    path = tmp_path / "results/similarity/exact_chains.json"
    path.parent.mkdir(parents=True)
    ns = exact_chains(config)
    assert ns and all(n <= 2000 for n in ns)
    good = {"source": "theory.exact", "chains": [{"n": n, "final_velocities": [0.0] * n} for n in ns]}
    path.write_text(json.dumps(good))
    made_by_a_run(tmp_path, "results/similarity/exact_chains.json")
    assert verify(config, tmp_path) == [] and path.exists()
    path.write_text(json.dumps({**good, "chains": good["chains"][:-1]}))
    (line,) = verify(config, tmp_path)
    assert "similarity/exact_chains.json" in line and f"asks for {ns}" in line and not path.exists()


def test_the_preflight_removes_scene_theory_of_other_arguments_or_claims(tmp_path, config):
    """results/scene_theory.json (the theory job's) holds theory values for every scene, each
    computed for the arguments the config hands it and for the registry's claims of its kind, and
    those of the claims judged from other records, or it is named and removed before Snakemake
    runs: values of another config's chains, or of a registry with a claim fewer, are never read
    as this run's."""
    from analysis.judging.compare import measured_claims
    from analysis.judging.verdicts import judged_from_records
    from pipeline.config import theory_code_sha256
    from pipeline.runs import scene_theory_inputs
    from pipeline.verify import verify
    from theory import registry

    path = tmp_path / "results/scene_theory.json"
    path.parent.mkdir(parents=True)
    inputs = scene_theory_inputs(config)
    good = {
        "scenes": {
            s["scene"]: {
                "kind": s["kind"],
                "given": s["given"],
                "claims": {e["id"]: {"theory": 0.0} for e in measured_claims(s["kind"])},
            }
            for s in inputs
        }
    }
    good["records"] = {e["id"]: 0.0 for e in registry.claims() if judged_from_records(e)}
    good["code_sha256"] = theory_code_sha256()
    path.write_text(json.dumps(good))
    made_by_a_run(tmp_path, "results/scene_theory.json")
    assert verify(config, tmp_path) == [] and path.exists()
    pulse = good["scenes"]["pulse"]
    for bad, why in (
        ({**pulse, "given": {**pulse["given"], "chain_lengths": [10]}}, "another kind or arguments"),
        ({**pulse, "claims": dict(list(pulse["claims"].items())[:-1])}, "theory/claims.toml"),
    ):
        path.write_text(json.dumps({**good, "scenes": {**good["scenes"], "pulse": bad}}))
        (line,) = verify(config, tmp_path)
        assert "results/scene_theory.json" in line and why in line and "removed" in line and not path.exists()
    path.write_text(json.dumps({**good, "records": dict(list(good["records"].items())[1:])}))
    (line,) = verify(config, tmp_path)
    assert "claims judged from other records" in line and not path.exists()
    path.write_text(json.dumps({**good, "code_sha256": "0" * 64}))  # made before an edit of theory/
    (line,) = verify(config, tmp_path)
    assert "another version of theory/" in line and not path.exists()


def test_the_manifests_lock_is_never_taken_through_a_link(tmp_path):
    """The manifest's own lock, a link elsewhere: the link goes and the lock is a file of the work
    directory's own (the file it led to had been created outside)."""
    from pipeline.manifest import MANIFEST, record_made

    work = tmp_path / "work"
    (work / "results").mkdir(parents=True)
    lock = work / (MANIFEST + ".lock")
    lock.parent.mkdir(parents=True)
    lock.symlink_to(tmp_path / "outside_lock")
    record_made(work, {})
    assert not (tmp_path / "outside_lock").exists()
    assert lock.is_file() and not lock.is_symlink()


def test_json_nested_beyond_the_parsers_recursion_is_named_and_removed(tmp_path, config):
    """A result, the manifest or a job's JSON input nested 200000 deep (the parser recurses once a
    level; it had raised a RecursionError on every run): named as not valid JSON, and the result
    removed so that the run rebuilds it."""
    from analysis.records.files import StoredJSONError, read_json
    from pipeline.manifest import MANIFEST, read_manifest
    from pipeline.verify import verify

    work = tmp_path / "work"
    (work / "results").mkdir(parents=True)
    (work / "results/verdicts.json").write_text("[" * 200000)
    (line,) = [x for x in verify(config, work) if "verdicts.json" in x]
    assert "nested too deep to be read" in line and "removed" in line, line
    assert not (work / "results/verdicts.json").exists()
    (work / MANIFEST).parent.mkdir(parents=True, exist_ok=True)
    (work / MANIFEST).write_text("{" * 200000)
    assert read_manifest(work) is None
    (tmp_path / "in.json").write_text("[" * 200000)
    with pytest.raises(StoredJSONError, match="nested too deep to be read"):
        read_json(tmp_path / "in.json")


def test_an_edit_of_the_code_a_job_runs_makes_its_outputs_again(tiny_copy, tmp_path):
    """Each job carries the stamp of the code it runs (pipeline.config.code_sha256, its ``code``
    param): after an edit of a figure's code (a git pull) the jobs after the runs are planned again
    and no LAMMPS run is; after an edit of the LAMMPS input's writer, the runs are too.  A result an
    older code made is never kept as this code's."""
    import os
    import subprocess

    from tests.conftest import awkward_copy

    project = awkward_copy(tmp_path / "p")

    def planned():
        r = subprocess.run(
            [
                str(project / ".venv/bin/snakemake"),
                "-n",
                "--cores",
                "2",
                "-s",
                str(project / "Snakefile"),
                "-d",
                str(tiny_copy),
                "--configfile",
                str(tiny_copy / "tiny.yaml"),
            ],
            capture_output=True,
            text=True,
            env={**os.environ, "PYTHONPATH": str(project)},
        )
        assert r.returncode == 0, r.stderr[-2000:]
        return set(re.findall(r"^rule (\w+):", r.stdout, re.M))

    assert planned() == set()
    with open(project / "analysis/figures/plot.py", "a") as f:
        f.write("# an edit\n")
    jobs = planned()
    assert {"plot", "compare", "verdicts", "report"} <= jobs and "simulate" not in jobs, jobs
    with open(project / "lammps_inputs/chain.py", "a") as f:
        f.write("# an edit\n")
    assert "simulate" in planned()
