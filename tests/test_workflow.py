"""End to end: the Snakemake workflow on a tiny config in a temporary directory."""

import json
import os
import re
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pytest
import yaml

from tests.conftest import lmp, long_dry_run_group, make, shipped_config, snakemake, tiny_config
from theory import registry

ROOT = Path(__file__).resolve().parent.parent
FIELDS = {
    "claim",
    "scene",
    "paper",
    "theory",
    "simulation",
    "difference",
    "tolerance",
    "tolerance_reason",
    "verdict",
    "note",
    "cost",
}

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]


@pytest.fixture
def tiny_run(tiny_workflow):
    """The session's tiny workflow (tests.conftest.tiny_workflow: `make run` from an awkward path),
    read only; the tests that rerun or damage it take their own copy (tests.conftest.tiny_copy)."""
    return tiny_workflow


def test_no_verdict_file_can_be_read_as_another_verdict_of_a_claim(tiny_run):
    """Every JSON file of the run whose records carry a ``verdict`` (each scene's verdicts.json,
    theory_verdicts.json) gives the claim's verdict of results/verdicts.json wherever it is the same
    scene's (or theory's alone) record; a law's scene record names its judgement of the paper's range
    (``paper_range_verdict``) and carries none; another scene's record (a variant) names its scene."""
    from theory import registry

    res = tiny_run / "results"
    final = {r["claim"]: r for r in json.loads((res / "verdicts.json").read_text())}
    files = [p for p in sorted(res.rglob("*.json")) if p.name != "verdicts.json" or p.parent != res]
    checked = 0
    for path in files:
        content = json.loads(path.read_text())
        for r in content if isinstance(content, list) else []:
            if not isinstance(r, dict) or "claim" not in r:
                continue
            where = path.relative_to(res)
            if "limit" in registry.claim(r["claim"]) and r.get("scene") is not None:
                assert "verdict" not in r and "paper_range_verdict" in r, (where, r["claim"])
            elif "verdict" in r:
                own = final[r["claim"]]
                assert own["preset"] == tiny_config()["preset"]  # the run's file names its preset too
                if r.get("preset", own["preset"]) != own["preset"]:
                    continue  # another preset's record (make tradeoff) names it
                assert r.get("scene") != own.get("scene") or r["verdict"] == own["verdict"], (where, r["claim"])
                checked += 1
    assert checked >= len(final) // 2, checked


def test_every_simulated_claim_has_a_verdict(tiny_run):
    from theory import registry

    records = json.loads((tiny_run / "results/verdicts.json").read_text())
    expected = {c["id"] for c in registry.claims()}  # measured, derived from two laws, or theory alone
    assert {r["claim"] for r in records} == expected and len(records) == len(expected)
    from analysis.judging.verdicts import VerdictRecord

    for r in records:  # every field is one VerdictRecord documents
        assert set(r) <= set(VerdictRecord.__annotations__) and r["verdict"] in ("pass", "fail")
        if r["judged_by"] == "theory":  # no scene measures it: no run, no cost
            assert r["scene"] is None and r["simulation"] is None and "note" in r
            continue
        assert FIELDS <= set(r)
        assert r["cost"]["atom_steps"] > 0 and r["cost"]["loop_s"] > 0
    fits = [r for r in records if "fit_range" in r]
    assert fits and all(np.min(r["uncertainty"]) > 0 for r in fits)  # a list claim's, each element
    laws = [r for r in records if "limit" in registry.claim(r["claim"])]
    assert laws and all({"at_paper_range", "asymptotic", "printed_value_matches_at"} <= set(r) for r in laws)
    for r in laws:  # the verdict is the limit's: a law without one never passes
        assert "value" in r["asymptotic"] or r["verdict"] == "fail"
    hsj = {r["claim"]: r["hsj_inside"] for r in records if "hsj" in r}
    assert set(hsj) == {
        "rebound.coefficient",
        "flyoff.count_coefficient",
        "flyoff.end_velocity_coefficient",
        "flyoff.end_velocity_crest",
    }


def test_verdicts_of_the_ten_particle_scene(tiny_run):
    from lammps_inputs.chain import run_lengths
    from pipeline.scenes import SPACINGS

    cfg = yaml.safe_load((tiny_run / "tiny.yaml").read_text())["scenes"]["ten_particle"]
    records = [r for r in json.loads((tiny_run / "results/verdicts.json").read_text()) if r["scene"] == "ten_particle"]
    by_id = {r["claim"]: r for r in records}
    assert {"n10.t_star", "n10.v1_rebound", "n10.final_velocities", "n10.energy_share_last3"} <= set(by_id)
    for r in records:
        assert FIELDS <= set(r)
        assert r["scene"] == "ten_particle"
        steps = [run_lengths(dict(cfg, omega_dt=cfg["omega_dt"] * f))["steps"] for f in SPACINGS.values()]
        assert r["cost"]["atom_steps"] == 10 * sum(steps) and r["cost"]["loop_s"] > 0  # both runs, every step
    # The printed t* = 2.5681 is contradicted by theory and simulation alike (a finding).
    t = by_id["n10.t_star"]
    assert t["verdict"] == "fail" and abs(t["theory"] - 2.567811) < 1e-6
    assert abs(t["simulation"] - t["theory"]) < 3e-4 < abs(t["simulation"] - 2.5681)
    assert t["note"].startswith("Contradiction by both")
    for cid in ("n10.v1_rebound", "n10.final_velocities", "n10.energy_share_last3"):
        assert by_id[cid]["verdict"] == "pass", by_id[cid]
    # Eq. 10: particle 2 leaves at 3.9858, not the printed 3.8912.
    assert by_id["n10.t_second_detachment"]["verdict"] == "fail"
    assert abs(by_id["n10.t_second_detachment"]["simulation"] - 3.98584) < 3e-4
    assert len(by_id["n10.final_velocities"]["simulation"]) == 10


def test_omega_scales_out_of_the_ten_particle_chain_and_its_stiff_variant_says_so(tiny_run):
    """Sec. III's two omega claims, judged from ten_stiff (k = 4, the one key it changes): the final
    velocities in v0 and omega t* equal ten_particle's to round-off, each record naming its variant."""
    by_id = {r["claim"]: r for r in json.loads((tiny_run / "results/verdicts.json").read_text())}
    for cid in ("n10.omega_free_velocities", "n10.omega_scaled_time"):
        r = by_id[cid]
        assert r["across"] == {"of": registry.claim(cid)["across"]["of"], "differs": "k", "variant": "ten_stiff"}
        assert r["verdict"] == "pass" and r["simulation"] < 1e-9, r


def test_the_hertz_impact_is_the_chain_solved_by_scipy(tiny_run):
    """The striker's wave at alpha = 3/2 and 2 (the crest, the energy it carries, the particles left
    behind): LAMMPS's values within their 3 sigma of theory.hertz.impact's, the same chain solved by
    scipy, in each Hertz scene's own verdicts."""
    for scene in ("hertz", "hertz_quadratic"):
        (r,) = [
            x
            for x in json.loads((tiny_run / f"results/{scene}/verdicts.json").read_text())
            if x["claim"] == "hertz.solitary_wave"
        ]
        impact = [b for b in r["beside"] if b["quantity"].startswith("impact")]
        assert len(impact) == 3 and all(b["theory_inside"] and "continuum" not in b for b in impact), impact
        assert 0.98 < impact[1]["simulation"] < 1.0


def test_report_opens_with_findings_then_the_verdict_table_and_links_figures(tiny_run):
    md = (tiny_run / "results/report.md").read_text()
    from analysis.reporting.report import SAYS, says

    first_table = md.split("\n|")[1]
    assert first_table.startswith(f" claim | {SAYS} | scene | paper")
    assert md.index("## Findings") < md.index("## Verdicts") < md.index(f"| claim | {SAYS} | scene")
    assert f"- `n10.t_star`, {says('n10.t_star')} (fail; evidence: both)" in md.split("## Verdicts")[0]
    check_every_claim_table_says_what_the_paper_says(md)
    from analysis.paths import limit_figure
    from pipeline.scenes import SCENE_KINDS
    from theory.registry import law_claims

    for scene, kind in SCENE_KINDS.items():
        for fig in kind.figures:
            assert f"({scene}/{fig})" in md and (tiny_run / "results" / scene / fig).stat().st_size > 10_000
    for claim in law_claims(SCENE_KINDS):
        assert f"(limits/{limit_figure(claim)})" in md
        assert (tiny_run / "results/limits" / limit_figure(claim)).stat().st_size > 10_000


def check_every_claim_table_says_what_the_paper_says(md: str, at_least: int = 4) -> int:
    """Every table of report.md whose rows are claims has the claim's statement and where beside
    its id, as the registry gives them; returns how many such tables there are."""
    from analysis.reporting.report import SAYS
    from theory import registry

    tables = 0
    for table in re.findall(r"(?:^\|.*\|\n)+", md, re.M):
        rows = [[c.strip() for c in line.strip().strip("|").split("|")] for line in table.splitlines()]
        if rows[0][0] != "claim":
            continue
        tables += 1
        assert rows[0][1] == SAYS, rows[0]
        for row in rows[2:]:
            entry = registry.claim(row[0].strip("`"))
            assert row[1] == f"{entry['statement']} ({entry['where']})".replace("|", "/"), row
    assert tables >= at_least
    return tables


def test_rerun_does_nothing_and_keeps_results(tiny_copy):
    """Nothing reruns; and the theory checks' key that make run's preflight left is the one
    Snakemake's main process computes, so that it solved nothing again: one key, the config's."""
    from pipeline.config import THEORY_PASSES, load_config_file, theory_check_key
    from pipeline.scenes import complete_scenes

    before = (tiny_copy / "results/verdicts.json").read_text()
    r = snakemake(tiny_copy, tiny_copy / "tiny.yaml")
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr
    assert (tiny_copy / "results/verdicts.json").read_text() == before
    key = theory_check_key(complete_scenes(load_config_file(tiny_copy / "tiny.yaml")))
    assert [p.name for p in (tiny_copy / THEORY_PASSES).iterdir()] == [key]
    # Snakemake's main process keeps the same key itself, where no preflight left one.
    (tiny_copy / THEORY_PASSES / key).unlink()
    assert snakemake(tiny_copy, tiny_copy / "tiny.yaml", "-n").returncode == 0
    assert [p.name for p in (tiny_copy / THEORY_PASSES).iterdir()] == [key]


def test_tradeoff_table_and_report_section(tiny_run):
    records = json.loads((tiny_run / "results/tradeoff.json").read_text())
    assert {(r["method"], r["omega_dt"]) for r in records} == {
        ("verlet", 0.01),
        ("verlet", 0.02),
        ("verlet", 0.04),
        ("richardson", 0.02),
        ("richardson", 0.04),
    }
    err = {r["omega_dt"]: r["error_max"] for r in records if r["method"] == "verlet"}
    assert 2.5 < err[0.02] / err[0.01] < 6.5  # dt^2
    md = (tiny_run / "results/report.md").read_text()
    assert "## Speed against accuracy" in md and "| standard | 0.01 |" in md
    assert (tiny_run / "results/tradeoff.png").stat().st_size > 10_000


def test_the_long_time_section(tiny_run):
    """Window runs at dt and 2 dt become fits with verdicts, local exponents and figures."""
    res = json.loads((tiny_run / "results/window/asymptotics.json").read_text())
    assert {"amplitude", "rebound", "flyoff_count", "forward_energy"} <= set(res["law_series"]["dt"])
    records = {r["claim"]: r for r in json.loads((tiny_run / "results/verdicts.json").read_text())}
    assert records["rebound.coefficient"]["asymptotic"]["source"] == "window"
    laws = {law["law"]: law for law in res["laws"]}
    assert abs(laws["rebound velocity v(n)"]["exponent"][0] + 5 / 6) < 0.05
    assert laws["amplitude a(t)"]["local_exponents"]
    report = (tiny_run / "results/report.md").read_text()
    assert "## Long times: the moving window" in report and "window/window_local_exponents.png" in report
    for f in ("window_laws.png", "window_local_exponents.png"):
        assert (tiny_run / "results/window" / f).stat().st_size > 10000
    with h5py.File(tiny_run / "results/window/pulse/dt/window.h5") as f:
        assert f["rebound/velocity"].attrs["units"] == "v0" and f.attrs["inputs_sha256"]
        assert json.loads(f.attrs["cost"])["atom_steps"] > 0


def numbers(work) -> dict:
    """Each claim's verdict and numbers (the wall-clock cost left out: it is measured anew)."""
    return {
        r["claim"]: {k: v for k, v in r.items() if k != "cost"}
        for r in json.loads((work / "results/verdicts.json").read_text())
    }


@long_dry_run_group
def test_the_scheduler_starts_the_longest_window_job_first(long_dry_run):
    """The dry run of the long preset gives every window job its priority: the pulse at dt first,
    then its 2 dt twin; the fly-off chains, one job per spacing, fill the other core."""
    import re

    from pipeline.runs import window_cases

    out = long_dry_run
    assert out.returncode == 0, out.stderr
    blocks = re.findall(
        r"rule (window_\w+):\n\s+output: (\S+(?:, \S+)*)\n(?:.*\n)*?\s+priority: (\S+)", out.stdout + out.stderr
    )
    ranked = sorted(blocks, key=lambda b: -float(b[2]))
    outputs = sorted(p for _, paths, _ in blocks for p in paths.split(", "))
    config = yaml.safe_load((ROOT / "config.yaml").read_text()) | {"preset": "long"}
    cases = window_cases(config)
    assert outputs == sorted(f"results/window/{c}/{s}/window.h5" for c in cases for s in ("dt", "2dt"))
    assert [(rule, paths) for rule, paths, _ in ranked[:2]] == [
        ("window_horizon", "results/window/pulse/dt/window.h5"),
        ("window_horizon", "results/window/pulse/2dt/window.h5"),
    ]
    assert len(blocks) == 4, "one pulse job and one fly-off job per spacing"


def test_a_presets_run_starts_from_what_its_runs_leave_the_same(tmp_path, default_config):
    """make tradeoff's preset runs (rules/presets.smk, shared_results) on config.yaml: each starts
    from this run's exact chains and theory values (no preset hands a scene other arguments), the
    records of the scenes at their own step (ten_particle, the Hertz chains) and every window
    record (no preset of make tradeoff changes the window); the energy and the window's series only
    where the preset keeps the energy's chain (fast, not precise's 2000-chain); never a scene's
    records at the preset's step."""
    import re

    from pipeline.runs import expected_windows
    from pipeline.scenes import complete_scenes

    targets = [f"results/presets/{p}/results/verdicts.json" for p in ("fast", "precise")]
    r = snakemake(tmp_path, ROOT / "config.yaml", "-n", *targets)
    assert r.returncode == 0, r.stderr[-2000:]
    jobs = re.findall(r"rule preset_verdicts:\n\s+input: ([^\n]*)\n\s+output: (\S+)", r.stdout + r.stderr)
    shared = {out.split("/")[2]: set(inputs.split(", ")) for inputs, out in jobs}
    # the scenes at their own step: ten_particle, hertz, hertz_quadratic
    own_step = [s for s, sc in complete_scenes(default_config)["scenes"].items() if "omega_dt" in sc]
    assert "ten_particle" in own_step
    common = {"results/similarity/exact_chains.json", *expected_windows(default_config)}
    common |= {"results/theory_verdicts.json", "results/scene_theory.json"}
    common |= {f"results/{s}/records_{sp}.h5" for s in own_step for sp in ("dt", "2dt")}
    assert shared["precise"] == common, shared["precise"] ^ common
    theory = {"results/similarity/energy.json", "results/window/asymptotics.json"}
    assert shared["fast"] == common | theory, shared["fast"] ^ (common | theory)


def _laws(work) -> list[dict]:
    from theory import registry

    records = json.loads((work / "results/verdicts.json").read_text())
    return [r for r in records if "limit" in registry.claim(r["claim"])]


def test_every_law_carries_the_similarity_pulse_judged_by_lammps(tiny_run):
    """Each law's similarity value is theory.similarity's at the exact solver's energy; ``agrees``
    is the LAMMPS limit within the combined 3 sigma, and the note says so in words.  Where the
    printed coefficient fails on a determined limit, the similarity pulse holds (so this fails if
    its value were the paper's).  The fly-off count and its exponent carry the chord law instead
    (test_the_counts_are_the_chord_laws)."""
    from analysis.observables.pulse_reading import FRONT_FRACTION
    from theory import registry, similarity

    energy = json.loads((tiny_run / "results/similarity/energy.json").read_text())
    laws = _laws(tiny_run)
    assert len(laws) == 18
    for r in laws:
        sim, a = r["similarity"], r["asymptotic"]
        assert {"value", "three_sigma", "energy", "energy_source", "agrees", "note"} <= set(sim)
        assert sim["energy_source"] == "theory.exact" and sim["energy"] == energy["value"]
        assert sim["note"] in r["detail"]
        law = registry.claim(r["claim"])["similarity"]
        if law.startswith("chord_"):
            continue
        assert sim["value"] == similarity.law(law, energy["value"], energy["sigma"], FRONT_FRACTION)[0]
        if "value" in a:
            assert sim["agrees"] == (abs(a["value"] - sim["value"]) <= 3 * np.hypot(a["sigma"], sim["sigma"]))
            assert sim["note"].split(" At N = ")[0].endswith(" agrees.") == sim["agrees"]
        else:
            assert not sim["agrees"] and "no limit" in sim["note"]
    held = {r["claim"] for r in laws if r["verdict"] == "fail" and r["similarity"]["agrees"]}
    assert {
        "pulse.width_coefficient",
        "pulse.front_coefficient",
        "pulse.wavelength_coefficient",
        "pulse.energy_share_limit",
    } <= held


def _measured_counts(work) -> dict[int, int]:
    """N -> the number of particles that fly off, read from the run's own outputs: the fly-off
    scene's records at dt and the window's series (asymptotics.json)."""
    from analysis.observables.pulse_reading import flyoff_velocities
    from analysis.records.store import records_of

    counts = {
        int(rec["attrs"]["scene"]["n"]): flyoff_velocities(rec).size
        for rec in records_of([work / "results/flyoff/records_dt.h5"])
    }
    window = json.loads((work / "results/window/asymptotics.json").read_text())
    ns, c, _ = window["law_series"]["dt"]["flyoff_count"]
    return counts | {int(n): int(k) for n, k in zip(ns, c)}


def test_the_counts_are_the_chord_laws(tiny_run):
    """Every count the run measures (full chains and window) is within one particle of the chord
    law's (theory.flyoff, recomputed here), and the count record says so; the same check fails for
    the paper's 1.7413 N^(1/3), so it can fail."""
    from theory import flyoff

    measured = _measured_counts(tiny_run)
    assert max(measured) >= 1000
    assert all(abs(m - flyoff.flyoff_count(n)) <= 1 for n, m in measured.items()), measured
    assert not all(abs(m - round(1.7413 * n ** (1 / 3))) <= 1 for n, m in measured.items())
    rec = next(
        r
        for r in json.loads((tiny_run / "results/verdicts.json").read_text())
        if r["claim"] == "flyoff.count_coefficient"
    )
    rows = [row for rows in rec["similarity"]["counts"].values() for row in rows]
    assert {n for n, _, _ in rows} == set(measured)
    assert all(m == measured[n] and law == flyoff.flyoff_count(n) for n, m, law in rows)
    assert rec["similarity"]["agrees"] and "within one particle" in rec["detail"]
    assert rec["similarity"]["exact"] == [[n, flyoff.exact_flyoff(n).size] for n in (50, 100, 150)]


def test_the_count_exponent_is_not_called_converged_where_the_chord_law_still_drifts(tiny_run):
    """The count exponent's record claims no convergence where the chord law's local exponent moves
    by more than the record's 3 sigma over the next decade, or still lies farther than that from
    1/3; its note says the approach is logarithmic and where the chord law puts it."""
    from theory import flyoff

    rec = next(r for r in _laws(tiny_run) if r["claim"] == "flyoff.count_exponent")
    a = rec["asymptotic"]
    x_end = a["last"][0] if "last" in a else float(a["range"].split("..")[1])
    band = 3 * rec["uncertainty"]
    moves = abs(flyoff.count_local_exponent(10 * x_end) - flyoff.count_local_exponent(x_end)) > band
    away = flyoff.count_local_exponent(x_end) - 1 / 3 > band
    if moves or away:
        assert "converged" not in a.get("method", "") and "value" not in a, a
    assert "only logarithmically" in rec["note"] + rec["detail"] and "1/ln N" in rec["detail"]


def test_the_energy_from_the_exact_solver_agrees_with_lammps(tiny_run):
    """The pulse's energy as LAMMPS measures it, the limit of pulse.energy_share_limit (the forward
    kinetic energy over E0, which equipartition makes the pulse's energy in m v0^2), agrees with
    the exact solver's within the combined 3 sigma."""
    from analysis.fitting import COVERAGE

    exact = json.loads((tiny_run / "results/similarity/energy.json").read_text())
    records = json.loads((tiny_run / "results/verdicts.json").read_text())
    md = next(r for r in records if r["claim"] == "pulse.energy_share_limit")["asymptotic"]
    assert "value" in md, md
    assert exact["source"] == "theory.exact"
    assert abs(md["value"] - exact["value"]) <= COVERAGE * np.hypot(md["sigma"], exact["sigma"])


def test_the_report_names_the_laws_that_hold_and_opens_with_the_verdicts_at_a_glance(tiny_run):
    from PIL import Image

    from analysis.paths import GLANCE_FIGURE

    records = json.loads((tiny_run / "results/verdicts.json").read_text())
    png = tiny_run / "results" / GLANCE_FIGURE
    rows = Image.open(png).text["Description"].removeprefix("rows: ").split(",")
    assert rows == [r["claim"] for r in records]
    md = (tiny_run / "results/report.md").read_text()
    assert md.index(f"({GLANCE_FIGURE})") < md.index("## Findings") < md.index("## Verdicts")
    assert md.index("| claim | the paper says (where) | scene") < md.index("## The laws that hold")
    table = md.split("## The laws that hold")[1].split("\n## ")[0]
    compared = [r for r in records if "similarity" in r]
    assert len(compared) == 20  # the 18 laws, Fig. 12's velocities and Fig. 8's collapse
    assert sum(line.startswith("| ") and not line.startswith("| claim") for line in table.splitlines()) == 20
    held = sum(r["similarity"]["agrees"] for r in compared)
    assert f"The similarity pulse predicts {held} of the 20 claims it is compared on" in table
    assert "The right law: the similarity pulse predicts" in md.split("## The laws that hold")[0]
    rst = (tiny_run / "results/report_front.rst").read_text()
    assert rst.index("What was found") < rst.index('alt="verdicts_glance"') < rst.index("\nFindings\n")
    assert rst.index("\nFindings\n") < rst.index("One verdict per claim")
    # The opening's counts are the records': the failures, and the claims the pulse is compared on.
    opening = md.split("## What was found\n")[1].split("\n## ")[0]
    counts = sorted(((sum(r["verdict"] == v for r in records), v) for v in ("fail", "pass")), key=lambda c: -c[0])
    (most, first), (rest, second) = counts  # the larger count first, "fail" first on a tie
    expected = f"{most} of {len(records)} claims {first}; {rest} {second}"
    assert expected in opening.strip().split("\n\n")[0], opening
    assert f"predicts {held} of the 20 claims" in opening
    assert rst.index("One verdict per claim") < rst.index("The laws that hold")


def test_the_window_keeps_each_samples_profile_and_it_converges(tiny_run):
    from analysis.records.store import read_window, sample_profiles

    rec = read_window(tiny_run / "results/window/pulse/dt/window.h5")
    profiles = sample_profiles(rec)
    assert len(profiles) == len(rec["samples"]["time"]) > 10
    for t, n, v in profiles:
        assert n.size == v.size and n[0] < np.interp(t, rec["samples"]["time"], rec["samples"]["rear"])
    conv = json.loads((tiny_run / "results/window/asymptotics.json").read_text())["profile_convergence"]
    t, dev = conv["dt"][0], conv["dt"][1]
    assert t[0] == 10.0 and t[-1] == 1000.0 and dev[-1] < dev[0] / 3
    assert (tiny_run / "results/window/similarity_convergence.png").stat().st_size > 10_000


def _flip(path: Path, dataset: str, index: tuple, byte: int, bit: int) -> float:
    """Flip one bit of one stored float64 in place (``byte`` 0 is the lowest of its little-endian
    bytes; byte 6, bit 4 is the exponent's lowest bit: the value doubles or halves).  Returns it."""
    with h5py.File(path, "r") as f:
        ds = f[dataset]
        offset = ds.id.get_offset() + 8 * int(np.ravel_multi_index(index, ds.shape))
        before = float(ds[index])
    data = bytearray(path.read_bytes())
    data[offset + byte] ^= 1 << bit
    path.write_bytes(bytes(data))
    with h5py.File(path, "r") as f:
        assert float(f[dataset][index]) != before  # the flip reached the number, not the metadata
    return before


def test_a_failing_run_keeps_earlier_results(tiny_copy, tmp_path):
    """A LAMMPS failure fails its rule; the verdicts already computed stay as they were."""
    before = (tiny_copy / "results/verdicts.json").read_text()
    cfg = yaml.safe_load((tiny_copy / "tiny.yaml").read_text())
    # a LAMMPS (its help passes the config check) whose every run fails
    fake = tmp_path / "failing_lmp"
    fake.write_text(f'#!/bin/sh\n[ "$1" = -h ] && exec "{lmp()}" -h\nexit 1\n')
    fake.chmod(0o755)
    cfg["lammps"]["command"] = str(fake)
    cfg["scenes"]["ten_particle"]["omega_t_end"] = 12.6  # params change: reruns everything
    (tmp_path / "broken.yaml").write_text(yaml.safe_dump(cfg))
    r = snakemake(tiny_copy, tmp_path / "broken.yaml")
    assert r.returncode != 0
    assert "simulate" in r.stdout + r.stderr
    assert (tiny_copy / "results/verdicts.json").read_text() == before


#: The new kind's figure, beside its observable: it draws with the kit the figures stage hands it
#: (analysis.figures.plot.figure_kit), so that its module imports no later stage and the compare
#: job, which loads the observables, never loads matplotlib.
DUMMY_FIGURE = (
    "\n\n@scene_figure\ndef dummy_velocity(runs, path, kit) -> None:\n"
    '    """Sec. III, Eq. 9: particle 1\'s velocity against time."""\n'
    "    fig, ax = kit.subplots()\n"
    '    ax.plot(runs[10]["time"], runs[10]["velocity"][:, 0])\n    kit.save(fig, path, "dummy")\n'
)


def _readme_with_one_claim_more(readme: str) -> str:
    """The README's count of the registry's claims, one more: the new claim, whose theory agrees."""
    return re.sub(
        r"(\d+) of the registry's (\d+) printed values",
        lambda m: f"{m[1]} of the registry's {int(m[2]) + 1} printed values",
        readme,
    )


#: A new scene kind, as a contributor adds it, each file with the text it gains (after the line
#: named, else at its end; a file the tree lacks is new; or the file's text made anew by a function):
#: its row with the schema of its own keys, its claim, its observable and its figure function beside
#: it in a module of its own, and its scene in config.yaml (its theory is an existing function,
#: theory.registry.first_rebound_velocity; the figure's words are its docstring); the claim's two
#: docs: the paper's statement it judges names it in docs/claims.md, and the README counts it among
#: the registry's claims; and the kind's own module's line in docs/layout.md's map of the tree.
NEW_KIND = {
    "pipeline/scenes.py": (
        "\n\nif __name__ == ",
        '\nSCENE_KINDS["dummy"] = SceneKind(run_length=fixed_length, figures=("dummy_velocity.png",),'
        " requirements=(runs_past_the_last_detachment,),"
        ' schema={"n": {"const": 10}, "omega_t_end": {"type": "number", "exclusiveMinimum": 0, "maximum": 100},'
        ' "frame_interval": {"type": "number", "exclusiveMinimum": 0, "maximum": 1}},'
        ' defaults={"n": 10, "contact_model": "pair", "omega_t_end": 12.5, "frame_interval": 0.05,'
        ' "omega_dt": 0.01})\n',
    ),
    "theory/claims.toml": (
        None,
        '\n[[claim]]\nid = "dummy.v1_rebound"\nwhere = "Sec. III, Eq. 9 (a new kind\'s test)"\n'
        'statement = "particle 1 rebounds with -0.1323 v0"\nprinted = -0.1323\ndecimals = 4\nunits = "v0"\n'
        'theory = "first_rebound_velocity"\nargs = { n = 10 }\nobservable = "dummy_rebound"\nscene = "dummy"\n',
    ),
    "analysis/observables/dummy.py": (
        None,
        '"""The dummy kind\'s observable and figure (a module of its own: the package loads every module)."""\n\n'
        "from analysis.observables.measured import observable, scene_figure\n"
        "from analysis.observables.short_chain import settled_velocities\n"
        "\n\n@observable\ndef dummy_rebound(runs, scene) -> float:\n"
        '    """Particle 1\'s final velocity, read again."""\n    return float(settled_velocities(runs[10])[0])\n'
        + DUMMY_FIGURE,
    ),
    "config.yaml": ("scenes:\n", "  dummy:\n    why: a new kind, its row gives every value it runs with\n\n"),
    "docs/claims.md": (
        None,
        lambda old: old.replace(
            '-0.1323" | `n10.v1_rebound` |', '-0.1323" | `n10.v1_rebound`, `dummy.v1_rebound` |', 1
        ),
    ),
    "README.md": (None, _readme_with_one_claim_more),
    # the map of the tree names every module: the kind's own module joins stage 3's list
    "docs/layout.md": (
        None,
        lambda old: old.replace("and `hertz.py` (contacts", "`dummy.py` (the dummy kind) and `hertz.py` (contacts", 1),
    ),
}


def _with_new_kind(tmp_path, leave_out=()):
    """A copy of the project with the new kind's pieces but ``leave_out``, and a config of it alone
    (config.yaml's scenes, which the copy also runs, cost a minute)."""
    from tests.conftest import awkward_copy

    project = awkward_copy(tmp_path)
    for rel, (after, text) in NEW_KIND.items():
        if "theory/registry.py" in leave_out and rel == "theory/claims.toml":  # a new theory function, not written
            text = text.replace('theory = "first_rebound_velocity"', 'theory = "dummy_rebound_theory"')
        if "config.schema.yaml" in leave_out and rel == "pipeline/scenes.py":  # a row without a schema
            text = re.sub(r" schema=\{.*?\}\},", "", text)
        if "figure" in leave_out and rel == "analysis/observables/dummy.py":  # the observable without its figure
            text = text.replace(DUMMY_FIGURE, "")
        if rel in leave_out:
            continue
        old = (project / rel).read_text() if (project / rel).exists() else ""
        if callable(text):
            new = text(old)
            assert new != old, rel
        elif after is None:
            new = old + text
        else:  # after the line that holds ``after``
            start = old.index(after)
            end = old.index("\n", start) + 1
            new = old[:end] + text + old[end:]
        (project / rel).write_text(new)
    cfg = tiny_config()
    cfg["scenes"] = {"dummy": {"why": "a new kind: its row gives every value it runs with"}}
    for key in ("tradeoff", "window"):
        cfg.pop(key)
    (tmp_path / "dummy.yaml").write_text(yaml.safe_dump(cfg))
    return project


def _run_copy(project, tmp_path, *extra):
    """Snakemake of the copy; its jobs import the copy's packages (the shared .venv's editable
    install points at this tree, so PYTHONPATH puts the copy first)."""
    return subprocess.run(
        [
            str(project / ".venv/bin/snakemake"),
            "--cores",
            "2",
            "-s",
            str(project / "Snakefile"),
            "-d",
            str(tmp_path / "work"),
            *extra,
            "--configfile",
            str(tmp_path / "dummy.yaml"),
        ],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(project)},
    )


def test_a_new_scene_kind_is_seven_files_and_runs_to_its_verdict(tmp_path):
    """Adding a scene kind touches seven files, every file of the tree counted: its four pieces, its
    row (with its schema), its claim, its observable with its figure function beside it in a module
    of its own, and its scene in config.yaml (its theory is an existing function); its claim's two
    docs, its id in the row of docs/claims.md for the paper's statement it judges and the README's
    count of the registry's claims; and its module's line in docs/layout.md's map.  In a copy of
    the project, the shipped config and the tests that hold the docs, the tree and the registry's
    counts to the rows and the claims without a run pass (the README's counts of the default run's
    verdicts need `make run`), and a config of that kind alone runs through every rule to its
    verdict, its figure and the report."""
    project = _with_new_kind(tmp_path)
    files = [Path(d, f) for d, _, names in os.walk(project) for f in names]  # .venv, a link, not entered
    changed = sorted(str(p.relative_to(project)) for p in files if _edited(p, project))
    assert changed == sorted(NEW_KIND) and len(changed) == 7, changed
    # Every test that holds the docs, the tree's shape and the registry's counts to the rows and the
    # claims, whole: the audit of the paper, the structure, the shipped config, the README's count.
    checks = subprocess.run(
        [
            str(project / ".venv/bin/python"),
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            "-m",
            "not lammps and not workflow",
            "tests/test_claims_audit.py",
            "tests/test_structure.py",
            "tests/test_config.py::test_default_config_is_valid",
            "tests/test_theory_claims.py::test_the_readme_counts_the_printed_values_theory_reproduces",
        ],
        cwd=project,
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(project)},
    )
    assert checks.returncode == 0 and " failed" not in checks.stdout, checks.stdout[-3000:] + checks.stderr[-2000:]
    whole = sum(
        (ROOT / f).read_text().count("\ndef test_") for f in ("tests/test_claims_audit.py", "tests/test_structure.py")
    )
    assert int(re.search(r"(\d+) passed", checks.stdout)[1]) >= whole + 2, checks.stdout[-500:]
    r = _run_copy(project, tmp_path)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    work = tmp_path / "work/results"
    (record,) = [x for x in json.loads((work / "verdicts.json").read_text()) if x["claim"] == "dummy.v1_rebound"]
    assert record["scene"] == "dummy" and record["verdict"] in ("pass", "fail")
    assert abs(record["simulation"] - record["theory"]) < 1e-3
    assert (work / "dummy/dummy_velocity.png").stat().st_size > 1000
    assert "dummy.v1_rebound" in (work / "report.md").read_text()


def _edited(path: Path, project: Path) -> bool:
    """Whether a file of the copy differs from the project's (a file the project lacks counts)."""
    rel = path.relative_to(project)
    if rel.parts[0] == ".venv" or "__pycache__" in rel.parts:
        return False
    mine = ROOT / rel
    return not mine.is_file() or mine.read_bytes() != path.read_bytes()


@pytest.mark.parametrize(
    "leave_out, named",
    [
        ("theory/claims.toml", "no claim of theory/claims.toml names scene = 'dummy'"),
        ("analysis/observables/dummy.py", "claim dummy.v1_rebound: no @observable function 'dummy_rebound'"),
        ("figure", "figure dummy_velocity.png: no @scene_figure function 'dummy_velocity'"),
        ("theory/registry.py", "claim dummy.v1_rebound: no theory function 'dummy_rebound_theory'"),
        ("config.schema.yaml", "no schema: config.schema.yaml has no definition 'dummy'"),
    ],
)
def test_an_incomplete_scene_kind_is_refused_by_the_dry_run(tmp_path, leave_out, named):
    """Each piece of the new kind left out in turn: snakemake -n refuses the config before any job,
    naming the scene, the kind and the missing piece."""
    project = _with_new_kind(tmp_path, leave_out=(leave_out,))
    r = _run_copy(project, tmp_path, "-n")
    out = r.stdout + r.stderr
    assert r.returncode != 0 and "scenes.dummy: the scene kind 'dummy' is incomplete" in out and named in out, out[
        -2000:
    ]
    assert "Traceback" not in out


def test_every_figure_carries_its_caption_in_the_html_report(tiny_copy, tiny_project):
    """`make report` from the awkward path, into the awkward work directory: each scene figure's
    caption (report/figure.rst including the file the report rule writes)
    and each law figure's reaches report.html, one 'Claims shown' per caption."""
    from pipeline.scenes import SCENE_KINDS

    r = make(tiny_project, "report", f"CONFIG={tiny_copy / 'tiny.yaml'}", f"WORKDIR={tiny_copy}")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    html = tiny_copy / "results/report.html"
    assert html.stat().st_size > 100_000
    captions = [p.read_text() for p in (tiny_copy / "results/captions").glob("*.rst")]
    expected = sum("Claims shown" in c for c in captions)
    scene_figures = sum(len(kind.figures) for kind in SCENE_KINDS.values())
    assert expected >= scene_figures
    assert html.read_text().count("Claims shown") == expected


def test_bench_jobs_reads_a_runs_jobs_and_their_seconds(tiny_run):
    """bench/jobs.py on the tiny run: every job the run's log names, one simulate job per scene and
    spacing (the chains of a scene share it), one plot job, and the critical path ends at the
    default target, through the files each job reads."""
    import sys

    r = subprocess.run(
        [sys.executable, str(ROOT / "bench/jobs.py"), str(tiny_run), "--json"], capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    scenes = tiny_config()["scenes"]
    assert s["rules"]["simulate"]["jobs"] == len(scenes)  # one per scene, both spacings
    assert s["rules"]["plot"]["jobs"] == 1
    assert s["jobs"] == sum(r["jobs"] for r in s["rules"].values())
    engine, loops = s["physics"]["engine"], s["physics"]["loops"]
    assert 0 < loops["LAMMPS loops"] < engine["LAMMPS processes"]  # a process is more than its loops
    assert 0 < loops["window's LAMMPS runs"] < engine["window runs"]
    fraction = s["physics_fraction"]
    assert 0 < fraction["loops"] < fraction["engine"] < fraction["physics jobs"] < 1
    assert s["critical_path"][-1].startswith("all")
    assert 0 < s["critical_path_seconds"] <= s["job_seconds"]


def _beside_a_variant(tmp_path, kind: str, variant: str, **changes) -> tuple[dict, list[str], tuple[list, list]]:
    """The tiny config's scene ``kind`` and a variant of it (``changes``) alone, in tmp_path/v.yaml,
    run to their two verdicts.json: (the config, their paths, their records)."""
    cfg = tiny_config()
    scene = cfg["scenes"][kind]
    cfg["scenes"] = {kind: scene, variant: {**scene, "kind": kind, **changes}}
    (tmp_path / "v.yaml").write_text(yaml.safe_dump(cfg))
    targets = [f"results/{kind}/verdicts.json", f"results/{variant}/verdicts.json"]
    r = snakemake(tmp_path, tmp_path / "v.yaml", *targets)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    own, other = (json.loads((tmp_path / t).read_text()) for t in targets)
    return cfg, targets, (own, other)


@pytest.mark.workflow
@pytest.mark.lammps
def test_a_variant_whose_verdict_differs_holds_it_as_the_variants_not_the_claims(tmp_path):
    """ten_rough, the 10-particle chain at omega dt = 0.1 beside ten_particle's 0.01: its records
    judge its own runs, and some of them otherwise than the claim's verdict (a coarse step's wider
    tolerance).  So its verdicts.json holds no ``verdict``: each record names its judgement
    ``variant_verdict`` and says whose verdict the claim's is.  A variant's file that holds a bare
    verdict (written as the kind's own), or a kind's own file that holds none, is named and removed
    by the preflight."""
    from pipeline.config import complete_scenes
    from pipeline.verify import verify
    from tests.conftest import made_by_a_run

    cfg, targets, (own, rough) = _beside_a_variant(tmp_path, "ten_particle", "ten_rough", omega_dt=0.1)
    assert all("verdict" in x and "variant_verdict" not in x for x in own)
    assert all("verdict" not in x and "from scene ten_particle" in x["judges"] for x in rough)
    differ = [a["claim"] for a, b in zip(own, rough) if a["verdict"] != b["variant_verdict"]]
    assert differ, "no claim's verdict differs at the coarse step: the case this test is about is gone"
    made_by_a_run(tmp_path, *targets)
    config = complete_scenes(cfg)
    assert verify(config, tmp_path, remove=False) == []
    for target, old, new in ((targets[1], "variant_verdict", "verdict"), (targets[0], "verdict", "variant_verdict")):
        path = tmp_path / target
        kept = path.read_text()
        path.write_text(json.dumps([{new if k == old else k: v for k, v in x.items()} for x in json.loads(kept)]))
        made_by_a_run(tmp_path, target)
        (line,) = verify(config, tmp_path, remove=False)
        assert target in line and ("this scene is a variant" in line) == (target == targets[1]), line
        path.write_text(kept)
        made_by_a_run(tmp_path, target)


def _scaled_close(a, b, rel: float, scale: float = 0.0) -> bool:
    """a and b within ``rel`` of the larger of them, or of ``scale`` where that is larger."""
    a, b = np.atleast_1d(np.asarray(a, float)), np.atleast_1d(np.asarray(b, float))
    size = np.maximum(np.maximum(np.abs(a), np.abs(b)), scale)
    return a.shape == b.shape and bool(np.all(np.abs(a - b) <= rel * size + 1e-300))


def test_two_pulse_scenes_at_two_stiffnesses_give_the_same_scaled_verdicts(tmp_path):
    """The chain's units scale out: the pulse kind at k = 1 and at k = 4 (scenes pulse and
    pulse_stiff, kind: pulse), at the same omega*dt, give every claim the same verdict and the same
    simulation values in v0 and 1/omega to round-off (1e-9 relative), each scene in its own
    verdicts.json.  With k = 4 the step and the compressions halve, so every number LAMMPS adds
    differs; only the physics is the same."""
    cfg, targets, (soft, stiff) = _beside_a_variant(tmp_path, "pulse", "pulse_stiff", k=4.0)
    pulse = cfg["scenes"]["pulse"]
    assert [x["claim"] for x in soft] == [x["claim"] for x in stiff] and len(soft) >= 8
    assert {x["scene"] for x in soft} == {"pulse"} and {x["scene"] for x in stiff} == {"pulse_stiff"}
    with h5py.File(tmp_path / "results/pulse_stiff/records_dt.h5") as f:
        assert json.loads(f["n230_dt"].attrs["physical"])["omega"] == 2.0
    for a, b in zip(soft, stiff):
        # A law's scene record judges the paper's range and says so; the variant's record of any
        # other claim holds its own verdict as the variant's: no verdict of the claim in either.
        law = "limit" in registry.claim(a["claim"])
        judged, judged_stiff = ("paper_range_verdict",) * 2 if law else ("verdict", "variant_verdict")
        assert judged in a and ("verdict" in a) == (judged == "verdict"), a
        assert "verdict" not in b and "from scene pulse" in b["judges"] or law, b
        assert a[judged] == b[judged_stiff], a["claim"]
        # A difference of two quantities of order one (pulse.energy_shed: two mean energies near
        # 0.48 E0) keeps their round-off, not its own: relative to the claim's unit, 1 v0 or E0.
        scale = 1.0 if "relation" in registry.claim(a["claim"]) else 0.0
        # An offset fitted to positions (pulse.front_offset: x0 of x0 + c t + b t^(1/3)) keeps the
        # positions' round-off, relative to their size: the fit range's end, in d.
        if registry.claim(a["claim"]).get("obs_args", {}).get("term") == "offset":
            scale = pulse["fit_range"][1]
        for key in ("simulation", "simulation_2dt"):
            assert _scaled_close(a[key], b[key], 1e-9, scale), (a["claim"], key, a[key], b[key])
    # verdicts.json holds the pulse scene's records (one per claim, a law's verdict on its limit);
    # the report's Variants table sets the variant's beside them like with like: the same verdict
    # and value in every row, since the stiffness scales out.
    from analysis.judging.verdicts import final_records
    from analysis.reporting.report import VARIANT_COLUMNS, variants_section

    final, _ = final_records(soft)
    lines = variants_section(final, stiff)
    assert lines[1] == "## Variants: other scenes of a kind" and len(lines) == 7 + len(stiff)
    assert check_every_claim_table_says_what_the_paper_says("\n".join(lines), at_least=1) == 1
    for line, variant in zip(lines[7:], stiff):
        cells = dict(
            zip(
                ("claim", "says", "footing", "scene", "value", "verdict", "kind", "kind_value", "kind_verdict"),
                (c.strip() for c in line.strip("|").split("|")),
            )
        )
        assert len(VARIANT_COLUMNS) == len(cells) and cells["scene"] == "`pulse_stiff`" and cells["kind"] == "`pulse`"
        assert cells["verdict"] == cells["kind_verdict"] and cells["value"] == cells["kind_value"], line
        law = "paper_range_verdict" in variant
        assert cells["footing"] == (
            "the paper's range (full chains)" if law else "each scene's verdict on its own runs"
        )
    dry = snakemake(tmp_path, tmp_path / "v.yaml", "-n", "--forceall", "results/report.md")
    out = dry.stdout + dry.stderr
    verdicts_job = out.split("rule verdicts:")[1].split("jobid")[0]
    # The variant's verdicts reach the verdicts job only for the claims across a key it alone
    # changes (none here: pulse_stiff changes k, and no pulse claim is across k): its records never.
    assert "results/pulse/verdicts.json" in verdicts_job and "results/pulse_stiff/verdicts.json" in verdicts_job
    assert not [c for c in registry.claims() if c.get("scene") == "pulse" and "across" in c]
    assert "results/pulse_stiff/verdicts.json" in out.split("rule report:")[1].split("jobid")[0]


def test_bench_jobs_counts_the_physics_of_its_logs_run_alone(tiny_copy):
    """A rerun of the report alone in a work directory full of LAMMPS runs: bench/jobs.py reads its
    log and counts no LAMMPS and no window time (the earlier run's logs and records are not its)."""
    import sys

    r = snakemake(tiny_copy, tiny_copy / "tiny.yaml", "--forcerun", "report")
    assert r.returncode == 0, (r.stdout + r.stderr)[-2000:]
    r = subprocess.run(
        [sys.executable, str(ROOT / "bench/jobs.py"), str(tiny_copy), "--json"], capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert set(s["rules"]) == {"report", "all"}
    engine, loops = s["physics"]["engine"], s["physics"]["loops"]
    assert engine["LAMMPS processes"] == engine["window runs"] == loops["LAMMPS loops"] == 0.0


def test_bench_jobs_counts_a_job_of_two_threads_twice(tmp_path):
    """A job's seconds times the cores it holds (its log's threads): a two-core job of 3 s is 6
    job-seconds; the critical path is wall seconds."""
    import sys

    log = tmp_path / ".snakemake/log/x.snakemake.log"
    log.parent.mkdir(parents=True)
    (tmp_path / "b").mkdir()
    entries = []
    for rule, jobid, threads, seconds in (("verdict_figures", 1, 2, 3.0), ("report", 2, 1, 1.0)):
        (tmp_path / f"b/{rule}.tsv").write_text(f"s\th:m:s\n{seconds}\t0:00:0{int(seconds)}\n")
        lines = [f"localrule {rule}:", f"    output: {rule}.out", f"    jobid: {jobid}", f"    benchmark: b/{rule}.tsv"]
        lines += [f"    threads: {threads}"] if threads > 1 else []
        entries.append("\n".join(lines))
    entries[1] = entries[1].replace("    output:", "    input: verdict_figures.out\n    output:")
    log.write_text("\n[Mon Dec 21 23:35:53 2026]\n".join(entries) + "\n")
    r = subprocess.run(
        [sys.executable, str(ROOT / "bench/jobs.py"), str(tmp_path), "--json"], capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["rules"]["verdict_figures"]["seconds"] == 6.0 and s["job_seconds"] == 7.0
    assert s["critical_path_seconds"] == 4.0


def test_no_legend_covers_a_plotted_point_line_or_band(tiny_run, tmp_path, monkeypatch):
    """Every figure the report shows (each image report.md links, and the Pareto figure of make
    tradeoff's section) drawn again from the run's data, each checked as it is saved: no legend box
    holds a plotted point or the segment of a drawn line, nor overlaps a band or a bar
    (analysis.figures.canvas.legend_overlaps, from matplotlib's boxes), and no two tick labels of an
    axis run into each other (tick_label_overlaps)."""
    from analysis.cost import presets, tradeoff
    from analysis.figures import canvas, glance, plot
    from analysis.paths import GLANCE_FIGURE
    from pipeline.runs import preset_runs
    from pipeline.scenes import SCENE_KINDS, kind_of

    found = {}
    original = canvas._layout_and_save

    def checking(fig, path, metadata, measured, margins):
        original(fig, path, metadata, measured, margins)
        rel = Path(path).relative_to(tmp_path).as_posix()
        found[rel] = canvas.legend_overlaps(fig) + canvas.tick_label_overlaps(fig, drawn=True)

    monkeypatch.setattr(canvas, "_layout_and_save", checking)
    res = tiny_run / "results"
    scenes = tiny_config()["scenes"]
    figures = [tmp_path / s / f for s, c in scenes.items() for f in SCENE_KINDS[kind_of(s, c)].figures]
    energy = json.loads((res / "similarity/energy.json").read_text())
    plot.draw_figures(figures, sorted(res.glob("*/records_dt.h5")), energy)
    plot.limit_figures(json.loads((res / "limits/laws.json").read_text()), tmp_path / "limits")
    plot.window_figures(json.loads((res / "window/asymptotics.json").read_text()), tmp_path / "window")
    tradeoff.plot_tradeoff(json.loads((res / "tradeoff.json").read_text()), tmp_path / "tradeoff.png")
    glance.verdicts_at_a_glance(json.loads((res / "verdicts.json").read_text()), tmp_path / GLANCE_FIGURE)
    # make tradeoff's Pareto figure (its presets' runs are no part of the tiny run): each group's
    # error falling as dt^2 (plain Verlet) and dt^4 (Richardson) over the config's presets.
    config = shipped_config()
    steps = {name: config["presets"][name]["omega_dt"] for name in preset_runs(config)}
    errors = [
        {"group": g, "preset": name, "method": m, "error": c * h ** (2 if m == "verlet" else 4), "atom_steps": 1e6 / h}
        for g, c in zip(presets.GROUPS, (1e-2, 3e-1, 1.0, 5e-2, 2e-3))
        for name, h in steps.items()
        for m in ("verlet", "richardson")
    ]
    presets.plot_pareto({"errors": errors}, tmp_path / "tradeoff_pareto.png")
    shown = set(re.findall(r"!\[[^]]*\]\(([^)]+)\)", (res / "report.md").read_text()))
    assert shown | {"tradeoff_pareto.png"} <= set(found), sorted(shown - set(found))
    assert not any(found.values()), {k: v for k, v in found.items() if v}
