"""Every stored result checked for the identity of its runs where it is read, not by make run's
preflight alone: the verdicts job called through Snakemake directly refuses a scene's verdicts
copied from another scene, and make tradeoff checks each preset's stored files on every run."""

import json
import shutil
import subprocess

import pytest

from analysis.records.identity import inputs_hash
from pipeline.runs import expected_scene
from tests.conftest import ROOT, made_by_a_run, snakemake, stale_lock, tiny_config

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]


def _variant_identity() -> str:
    """The identity a variant ten_stiff (kind ten_particle, k = 4) gives its verdicts."""
    from pipeline.scenes import complete_scenes

    cfg = tiny_config()
    cfg["scenes"]["ten_stiff"] = {**cfg["scenes"]["ten_particle"], "kind": "ten_particle", "k": 4.0}
    return inputs_hash(expected_scene(complete_scenes(cfg), "ten_stiff"))


def test_the_verdicts_job_refuses_a_scene_verdicts_file_of_another_scene(tiny_copy):
    """A variant's verdicts copied over ten_particle's (its records carry the variant's scene and
    identity), with Snakemake called directly: the verdicts job names the file and removes it, and
    the next run rebuilds it and the same verdicts.  Before, rc 0 and verdicts.json carried the
    other scene's records."""
    res = tiny_copy / "results"
    before = json.loads((res / "verdicts.json").read_text())
    path = res / "ten_particle/verdicts.json"
    foreign = [{**r, "scene": "ten_stiff", "inputs_sha256": _variant_identity()} for r in json.loads(path.read_text())]
    path.write_text(json.dumps(foreign))  # newer than verdicts.json: the verdicts job runs
    r = snakemake(tiny_copy, tiny_copy / "tiny.yaml", "--show-failed-logs", "results/verdicts.json")
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "results/ten_particle/verdicts.json: made from other runs" in out, out[-3000:]
    assert not path.exists()
    r = snakemake(tiny_copy, tiny_copy / "tiny.yaml", "results/verdicts.json")
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    strip = lambda rows: [{k: v for k, v in x.items() if k != "cost"} for x in rows]  # noqa: E731
    assert strip(json.loads((res / "verdicts.json").read_text())) == strip(before)
    assert all(rec["scene"] == "ten_particle" for rec in json.loads(path.read_text()))


def _preset_config() -> tuple[dict, dict]:
    """The tiny config and the same at its fast preset (the preset run make tradeoff keeps)."""
    from pipeline.scenes import complete_scenes

    cfg = complete_scenes(tiny_config())
    return cfg, {**cfg, "preset": "fast"}


def _sound_preset_verdicts(preset: dict) -> list[dict]:
    """A verdicts.json that passes the preset's identity check: each scene's record carries the
    identity the preset's config gives that scene."""
    from pipeline.runs import result_identities

    ids = result_identities(preset)["results/verdicts.json"]
    return [{"claim": f"{scene}.x", "scene": scene, "inputs_sha256": ids[scene]} for scene in sorted(ids)]


@pytest.mark.parametrize("copied", ["results/verdicts.json", "results/flyoff/records_dt.h5"])
def test_make_tradeoffs_preflight_checks_every_presets_stored_files(tiny_copy, copied):
    """A file of the main run copied into the fast preset's directory (its verdicts, or a records
    file whose runs differ at the preset's step): the preflight names the preset and removes its
    verdicts.json, so that make tradeoff runs the preset again, whose own preflight removes the
    copy.  Before, only the main results/ was checked and the copy was believed."""
    from pipeline.verify import verify_presets

    cfg, preset = _preset_config()
    pdir = tiny_copy / "results/presets/fast"
    (pdir / "results").mkdir(parents=True)
    verdicts = pdir / "results/verdicts.json"
    verdicts.write_text(json.dumps(_sound_preset_verdicts(preset)))
    made_by_a_run(pdir, "results/verdicts.json")
    assert verify_presets(cfg, tiny_copy) == [] and verdicts.exists()  # a sound preset run is kept
    (pdir / copied).parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(tiny_copy / copied, pdir / copied)
    (line,) = verify_presets(cfg, tiny_copy)
    assert line.startswith(f"results/presets/fast: {copied}: ") and "runs the preset again" in line, line
    assert not verdicts.exists()


@pytest.mark.parametrize("target, planned", [("tradeoff_presets", True), ("tradeoff_verdicts", False)])
def test_a_missing_preset_verdicts_file_is_rebuilt_with_the_table(tiny_copy, target, planned):
    """tradeoff_verdicts.json up to date, then the fast preset's verdicts.json removed: make
    tradeoff's target (tradeoff_presets, which make tradeoff names) plans the preset's run and the
    table again.  The table's
    own rule as a target (make tradeoff's before) plans nothing: Snakemake rebuilds no missing
    intermediate file while what was made from it is up to date."""
    _, preset = _preset_config()
    res = tiny_copy / "results"
    verdicts = res / "presets/fast/results/verdicts.json"
    verdicts.parent.mkdir(parents=True)
    verdicts.write_text(json.dumps(_sound_preset_verdicts(preset)))
    for name in ("tradeoff_verdicts.json", "tradeoff_pareto.png", "bench/tradeoff_verdicts.tsv"):
        (res / name).write_text("{}")  # the job's outputs, its benchmark included
    r = snakemake(tiny_copy, tiny_copy / "tiny.yaml", "-n", target)
    assert r.returncode == 0 and "rule preset_verdicts" not in r.stdout, r.stdout[-3000:]
    verdicts.unlink()
    r = snakemake(tiny_copy, tiny_copy / "tiny.yaml", "-n", target)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert ("rule preset_verdicts" in out and "rule tradeoff_verdicts" in out) == planned, out[-3000:]
    if planned:  # and make tradeoff asks for this target
        make = subprocess.run(
            ["make", "-n", "-o", ".venv/.installed", "tradeoff", f"WORKDIR={tiny_copy}"],
            cwd=ROOT,
            capture_output=True,
            text=True,
        )
        assert any(" tradeoff tradeoff_presets " in line for line in make.stdout.splitlines()), make.stdout


@pytest.mark.workflow
def test_a_result_changed_since_its_job_is_named_and_removed(tiny_copy):
    """Results whose content no check of theirs refuses: a verdict turned from fail to pass with
    the file's time stamp kept, a figure cut short, the laws' file cut to valid JSON, and the
    tradeoff table of another config.  The preflight names each against the sha256 the run that
    made it recorded (pipeline.manifest) and removes it, so that the run makes it again.  A
    Snakemake called directly afterwards on a target that does not remake them does not take the
    edits for its own: the manifest still names them."""
    import os

    from analysis.reading.conversion import sha256_of
    from pipeline.manifest import MANIFEST, read_manifest
    from pipeline.verify import verify

    cfg = tiny_config()
    manifest = read_manifest(tiny_copy)
    assert {"results/verdicts.json", "results/limits/laws.json", "results/tradeoff.json"} <= set(manifest)
    assert not any(rel.endswith(".h5") for rel in manifest)  # the records carry their own checksums
    verdicts = tiny_copy / "results/verdicts.json"
    stamp = os.stat(verdicts)
    records = json.loads(verdicts.read_text())
    flipped = next(r for r in records if r["verdict"] == "fail")
    flipped["verdict"] = "pass"
    verdicts.write_text(json.dumps(records, indent=2) + "\n")
    os.utime(verdicts, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))
    figure = next((tiny_copy / "results/ten_particle").glob("*.png"))
    figure.write_bytes(figure.read_bytes()[:100])
    laws = tiny_copy / "results/limits/laws.json"
    laws.write_text(json.dumps(json.loads(laws.read_text())[:3]))
    tradeoff = tiny_copy / "results/tradeoff.json"
    tradeoff.write_text(json.dumps([{"case": "one", "omega_dt": 0.01, "error_max": 0.0}]))
    changed = {verdicts, figure, laws, tradeoff}

    # One job run (its run's hooks record what it made), on a target downstream of no edited file.
    r = snakemake(
        tiny_copy, tiny_copy / "tiny.yaml", "results/similarity/exact_chains.json", "--forcerun", "exact_chains"
    )
    assert r.returncode == 0 and "1 of 1 steps" in r.stdout + r.stderr, r.stderr[-2000:]
    after = read_manifest(tiny_copy)
    assert {str(p.relative_to(tiny_copy)): after[str(p.relative_to(tiny_copy))] for p in changed} == {
        str(p.relative_to(tiny_copy)): manifest[str(p.relative_to(tiny_copy))] for p in changed
    }  # the edits are not taken for the run's own
    assert after["results/similarity/exact_chains.json"] == sha256_of(
        tiny_copy / "results/similarity/exact_chains.json"
    )
    lines = verify(cfg, tiny_copy)
    named = {tiny_copy / line.split(": ", 1)[0] for line in lines if "changed since the run" in line}
    assert named == changed, lines
    assert not any(p.exists() for p in changed)
    (tiny_copy / MANIFEST).write_text("not JSON")  # a manifest that does not parse: no result is believed
    lines = verify(cfg, tiny_copy)
    assert lines and all("no run of this work directory recorded it" in line for line in lines), lines
    assert not (tiny_copy / "results/report.md").exists()


@pytest.mark.workflow
def test_a_result_changed_after_its_job_ended_is_not_recorded_as_the_runs(tmp_path):
    """The run's end records what its jobs made, each checked against the time Snakemake stamped
    as its job's end (its own metadata of the output, read as the project's hook reads it): in a
    real Snakemake run whose second job edits the first one's result, as a hand would while the
    run goes on, that result gets no entry, so that the next preflight removes it; the second's,
    left as its job wrote it, is recorded."""
    from pipeline.manifest import read_manifest, unverified_results

    (tmp_path / "Snakefile").write_text(
        "from pipeline.hooks import run_ended\n"
        "onsuccess:\n    run_ended(workflow)\n"
        "rule all:\n    input: 'results/b.json'\n"
        "rule a:\n    output: 'results/a.json'\n    shell: 'echo 1 > {output}'\n"
        "rule b:\n    input: 'results/a.json'\n    output: 'results/b.json'\n"
        "    shell: 'sleep 0.05; echo 2 >> {input}; echo 3 > {output}'\n"
    )
    r = subprocess.run(
        [str(ROOT / ".venv/bin/snakemake"), "-s", str(tmp_path / "Snakefile"), "-d", str(tmp_path), "--cores", "1"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    manifest = read_manifest(tmp_path)
    assert "results/b.json" in manifest and "results/a.json" not in manifest, manifest
    assert [rel for rel, _ in unverified_results(tmp_path)] == ["results/a.json"]


@pytest.mark.workflow
@pytest.mark.lammps
def test_a_preset_run_starts_past_a_lock_a_killed_tradeoff_left(tiny_copy, tmp_path):
    """A make tradeoff killed during a preset's run leaves that run's lock in the preset's own
    directory (results/presets/fast/.snakemake/locks), and its config.json may be anything: the
    next preset run clears the stale lock (pipeline.locks), writes its config as a file of its own
    (a link there to a file outside: the file keeps its bytes), and runs to its verdicts."""
    work = tiny_copy / "results/presets/fast"
    stale_lock(work)
    victim = tmp_path / "victim.txt"
    victim.write_text("kept")
    (work / "config.json").symlink_to(victim)
    r = snakemake(tiny_copy, tiny_copy / "tiny.yaml", "results/presets/fast/results/verdicts.json")
    log = (tiny_copy / "results/presets/logs/fast.txt").read_text()
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:] + log[-3000:]
    assert "cleared the lock left by a Snakemake that no longer runs" in log and "--unlock" not in log
    assert victim.read_text() == "kept" and json.loads((work / "config.json").read_text())["preset"] == "fast"
    assert json.loads((work / "results/verdicts.json").read_text())
