"""The Hertz chain's reading and judging without LAMMPS: the observables of analysis.observables.hertz
on a chain that carries theory.hertz's exact wave recover its energy partition, speed and constant
crest and width; a bound (a claim with a relation) is judged by its 3 sigma."""

from __future__ import annotations

import json

import numpy as np
import pytest

from analysis.judging import scene_given
from analysis.judging.compare import scene_record
from analysis.judging.decisions import classify, detail, note
from analysis.observables import hertz as reading
from pipeline.scenes import kind_defaults
from theory import hertz, registry


def exact_wave_run(alpha: float, scene: dict, v_max: float = 0.68) -> dict:
    """A record (units v0 and 1/omega) of the n-chain carrying the discrete solitary wave whose crest
    moves at v_max v0, the crest at particle 12 at t = 0, sampled every frame_interval."""
    wave = hertz.scaled(alpha, v_max * scene["v0"])
    t = np.arange(0.0, scene["omega_t_end"] + 1e-9, scene["frame_interval"])
    n = np.arange(scene["n"])
    crest = 12.0 + wave.c * t[:, None]
    v = wave.velocity_at((n[None, :] - crest).ravel()).reshape(t.size, n.size)
    r = wave.strain_at((n[None, :-1] + 0.5 - crest).ravel()).reshape(t.size, n.size - 1)
    u = np.concatenate([np.cumsum(r[:, ::-1], axis=1)[:, ::-1], np.zeros((t.size, 1))], axis=1)
    return {"time": t, "velocity": v / scene["v0"], "displacement": u / scene["v0"]}, wave


@pytest.mark.parametrize("alpha", [1.5, 2.0])
def test_the_observables_recover_the_exact_wave(alpha):
    scene = {**kind_defaults("hertz"), "contact_exponent": alpha, "omega_t_end": 300.0 if alpha == 1.5 else 600.0}
    scene["fit_range"] = [60.0, scene["omega_t_end"]]
    run, wave = exact_wave_run(alpha, scene)
    runs = {scene["n"]: run}
    ratio = reading.wave_energy_partition(runs, scene)
    # whole passages average the lattice phase's +-5 % out to 1e-5 (a partial period would leave 1e-3)
    assert abs(ratio.value - hertz.virial_ratio(alpha)) < 1e-4
    assert abs(ratio.value - hertz.virial_ratio(alpha)) <= 3 * ratio.sigma
    speed = reading.solitary_speed(runs, scene)
    assert speed.value == pytest.approx(hertz.speed_coefficient(alpha), rel=1e-5)
    crests = reading.wave_crests(run, scene)
    assert crests.speed.value == pytest.approx(wave.c, rel=1e-6)
    assert np.mean(crests.width) == pytest.approx(hertz.solitary_width(alpha, reading.WAVE_WIDTH_FRACTION), rel=1e-3)
    p, q = reading.wave_spreading_exponents(runs, scene).value
    assert abs(p) < 1e-5 and abs(q) < 1e-4
    fractions = registry.claim("hertz.solitary_wave")["beside"][1]["args"]["fractions"]
    widths = reading.solitary_widths(runs, scene, fractions)
    # the crossings on cubics through four frames 0.25 apart: within 5e-5 of a particle (a crossing
    # on a straight line between two frames misses by 2e-3 at 0.9 of the crest)
    assert np.max(np.abs(np.subtract(widths.value, hertz.solitary_widths(alpha, fractions)))) < 5e-5


def test_a_spreading_wave_is_seen_to_spread():
    """The same reading on a wave whose amplitude decays as t^(-1/6) (the linear chain's law)
    measures that exponent: the exponents can fail."""
    scene = kind_defaults("hertz")
    run, _ = exact_wave_run(1.5, scene)
    t = np.maximum(run["time"], 1.0)[:, None]
    run = {**run, "velocity": run["velocity"] * (t / 60.0) ** (-1 / 6)}
    p, _ = reading.wave_spreading_exponents({scene["n"]: run}, scene).value
    assert p == pytest.approx(-1 / 6, abs=0.01)


def _judged(claim: str, value, sigma: float) -> dict:
    entry = registry.claim(claim)
    theory = registry.compute(entry)
    r = scene_record(entry, theory, np.asarray(value), np.asarray(value), {}, error_bound=sigma)
    r["classes"] = classify(entry, r)
    r["note"] = note(entry, r)
    r["detail"] = detail(entry, r)
    return r


def test_a_bound_is_judged_by_its_three_sigma():
    """K/U < 1: 1.25 +- 0.001 contradicts it, 0.9 +- 0.001 supports it, 0.999 +- 0.001 leaves it
    undecided, which does not support it; the exponents' pair is judged element by element."""
    above = _judged("hertz.energy_partition", 1.25, 0.001)
    assert above["verdict"] == "fail" and "beyond its 3 sigma" in above["note"]
    below = _judged("hertz.energy_partition", 0.9, 0.001)
    # theory, at the paper's alpha = 3/2, stands on the other side
    assert below["verdict"] == "pass" and "gives x < 1 and theory (1.25) does not" in below["note"]
    # the detail sets the simulation against theory's (alpha+1)/2: LAMMPS's 1.2496 +- 3 x 0.00054
    # agrees with 1.25, 1.245 +- 3 x 0.001 does not
    assert "agree within that (apart by 0.0004)" in _judged("hertz.energy_partition", 1.2496, 0.00054)["detail"]
    assert "differs from theory (1.25) by 0.005, beyond" in _judged("hertz.energy_partition", 1.245, 0.001)["detail"]
    close = _judged("hertz.energy_partition", 0.999, 0.001)
    assert close["verdict"] == "fail" and "undecided" in close["note"]
    both = _judged("hertz.lower_diffusion", [0.0, 0.0], 1e-4)
    assert both["verdict"] == "pass"
    linear = _judged("hertz.lower_diffusion", [-1 / 6, 1 / 3], 1e-3)
    assert linear["verdict"] == "fail"


def test_the_records_set_nesterenkos_continuum_beside_theory(monkeypatch):
    """analysis.judging.compare.compare_scene on the exact wave (the same at dt and 2 dt, scene
    alpha = 3/2): hertz.energy_partition carries the compacton's K/U (theory.hertz.compacton_energy_partition,
    at the scene's exponent) as its ``continuum``, outside the simulation's tolerance where theory's
    (alpha+1)/2 is inside, and its detail says so; hertz.solitary_wave carries its speed coefficient's
    continuum with that quantity's ``continuum_inside`` at the top level, as a linear record carries
    ``hsj`` and ``hsj_inside``."""
    from analysis.judging import compare
    from analysis.judging.verdicts import final_records
    from analysis.records.steps import COARSE, FINE

    scene = {**kind_defaults("hertz"), "omega_t_end": 300.0}
    scene["fit_range"] = [60.0, scene["omega_t_end"]]
    run, _ = exact_wave_run(1.5, scene)
    cost = {"loop_s": 0.0, "atom_steps": 0}
    fake = [{**run, "attrs": {"spacing": sp, "scene": scene, "cost": cost}} for sp in (FINE, COARSE)]
    monkeypatch.setattr(compare, "records_of", lambda paths, expect: fake)
    wanted = {"hertz.energy_partition", "hertz.solitary_wave"}
    entries = [
        {**e, "beside": e["beside"][:2]} if "beside" in e else e for e in registry.claims() if e["id"] in wanted
    ]  # the impact's quantities left out: they integrate the chain, and are no continuum's
    monkeypatch.setattr(compare.registry, "claims", lambda: entries)
    records = {r["claim"]: r for r in compare.compare_scene("hertz", [])}
    # The theory job's values (scene_theory.json) give the same records; values computed for other
    # arguments than the scene's runs give are refused.
    given = scene_given([scene["n"]], scene)
    values = {"scenes": {"hertz": {"kind": "hertz", "given": given, "claims": compare.scene_theory("hertz", given)}}}
    same = compare.compare_scene("hertz", [], theory=json.loads(json.dumps(values)))
    assert json.dumps(same, sort_keys=True) == json.dumps(list(records.values()), sort_keys=True)
    values["scenes"]["hertz"]["given"] = {**given, "contact_exponent": 2.0}
    with pytest.raises(compare.TheoryValuesError, match="scene hertz were computed for another kind or arguments"):
        compare.compare_scene("hertz", [], theory=values)
    energy = records["hertz.energy_partition"]
    assert energy["continuum"] == hertz.compacton_energy_partition(1.5)
    assert abs(energy["simulation"] - energy["theory"]) <= energy["tolerance"] and not energy["continuum_inside"]
    wave = records["hertz.solitary_wave"]
    speed = wave["beside"][0]
    assert (wave["continuum"], wave["continuum_inside"]) == (speed["continuum"], speed["continuum_inside"])
    assert wave["continuum"] == hertz.compacton_speed_coefficient(1.5) and not wave["continuum_inside"]
    monkeypatch.setattr(registry, "claims", lambda: entries)
    final, _ = final_records([energy])
    assert "The continuum (Nesterenko's long-wave wave) gives 1.15741, outside" in final[0]["detail"]


# ------------------------------------------------------------------ the joint figures (issue 45)


def _linear_pulse_run(n: int = 120) -> dict:
    """A record of the linear pulse scene from the exact solver (units v0 and 1/omega, k = m = v0
    = 1): the frames law_series reads, from FIRST_TIME on."""
    from theory.exact import solve_chain

    times = np.array([10.0, 20.0, 40.0, 60.0])
    sol = solve_chain(n, times=times)
    scene = {**kind_defaults("pulse"), "n": n, "fit_range": [10.0, 60.0]}
    return {"time": times, "velocity": sol.velocities, "displacement": sol.displacements, "attrs": {"scene": scene}}


def test_the_energy_ratio_figure_sets_every_power_beside_its_virial_ratio(tmp_path, monkeypatch):
    """The joint K/U figure draws, from the runs of every scene, alpha = 1 (the linear pulse, frame by
    frame), 3/2 and 2 (the exact solitary wave: its running mean ends on (alpha+1)/2), each with
    its (alpha+1)/2 line, and skips a scene of another kind."""
    # the figure draws with figure_kit's canvas, which reads canvas.save when it is made: the stand-in
    # below is the kit's, and never outlives this test in another figure of the process
    from analysis.figures import canvas
    from analysis.figures.plot import figure_kit

    drawn = {}
    monkeypatch.setattr(canvas, "save", lambda fig, path, title=None: drawn.update(fig=fig))
    scenes = {"pulse": ("pulse", {120: _linear_pulse_run()}), "ten": ("ten_particle", {10: _linear_pulse_run(10)})}
    for name, alpha in (("hertz", 1.5), ("hertz_quadratic", 2.0)):
        scene = {**kind_defaults("hertz"), "contact_exponent": alpha, "omega_t_end": 300.0 * (alpha - 0.5)}
        scene["fit_range"] = [60.0, scene["omega_t_end"]]
        run, _ = exact_wave_run(alpha, scene)
        scenes[name] = ("hertz", {scene["n"]: {**run, "attrs": {"scene": scene}}})
    reading.hertz_energy_ratio(scenes["hertz"][1], tmp_path / "x.png", scenes=scenes, kit=figure_kit())
    ax = drawn["fig"].axes[0]
    lines = {line.get_label(): line for line in ax.get_lines()}
    for alpha, name in ((1.0, "pulse"), (1.5, "hertz"), (2.0, "hertz_quadratic")):
        ratio = hertz.virial_ratio(alpha)
        assert set(lines[f"$(\\alpha+1)/2$ = {ratio:g}"].get_ydata()) == {ratio}
        drawn_name = [label for label in lines if f"({name})" in label]
        assert len(drawn_name) == 1, (name, sorted(lines))
        y = lines[drawn_name[0]].get_ydata()
        # the wave's running mean over whole passages; the pulse, still spreading, near 1 by 1e-2
        assert abs(y[-1] - ratio) < (1e-2 if alpha == 1.0 else 1e-3), (alpha, y[-1])
    assert not any("(ten)" in label for label in lines)


def test_a_joint_figure_is_drawn_once_in_its_kinds_primary_scene(tmp_path):
    """pipeline.scenes.scene_figures: a variant (hertz_quadratic) draws its own profile and no joint
    figure; the primary scene draws all; the preflight removes a joint figure left in a variant's
    directory (pipeline.verify.orphan_figures)."""
    from pipeline.scenes import SCENE_KINDS, scene_figures
    from pipeline.verify import orphan_figures

    kinds = {"pulse": "pulse", "hertz": "hertz", "hertz_quadratic": "hertz"}
    figures = scene_figures(kinds)
    joint = SCENE_KINDS["hertz"].joint_figures
    assert joint and {f"hertz/{f}" for f in SCENE_KINDS["hertz"].figures} <= set(figures)
    assert [f for f in figures if f.startswith("hertz_quadratic/")] == [
        f"hertz_quadratic/{f}" for f in SCENE_KINDS["hertz"].figures if f not in joint
    ]
    stale = tmp_path / "results/hertz_quadratic" / joint[0]
    stale.parent.mkdir(parents=True)
    stale.write_bytes(b"png")
    (tmp_path / "results/hertz_quadratic/hertz_profile.png").write_bytes(b"png")
    config = {"scenes": {"pulse": {}, "hertz": {}, "hertz_quadratic": {"kind": "hertz"}}}
    assert [p for p, _ in orphan_figures(config, tmp_path)] == [stale]
    # and its caption, where the report job wrote one: a scene the config no longer runs leaves both
    from analysis.paths import caption_path

    for fig in (f"hertz_quadratic/{joint[0]}", "hertz_quadratic/hertz_profile.png"):
        (tmp_path / caption_path(fig)).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / caption_path(fig)).write_text("caption")
    assert [p for p, _ in orphan_figures(config, tmp_path)] == [
        stale,
        tmp_path / caption_path(f"hertz_quadratic/{joint[0]}"),
    ]
    del config["scenes"]["hertz_quadratic"]
    orphans = [p for p, _ in orphan_figures(config, tmp_path)]
    assert tmp_path / caption_path("hertz_quadratic/hertz_profile.png") in orphans


@pytest.mark.parametrize("stretch, inside", [(1.0, True), (1.003, False)])
def test_the_profile_is_judged_against_the_discrete_wave_within_its_three_sigma(stretch, inside):
    """analysis.judging.compare.beside_record on the exact wave (the same at dt and 2 dt): its speed and its
    profile's widths lie within 3 sigma of the discrete wave's and outside the compacton's; a wave
    0.3 % wider than the discrete one (its profile stretched) is outside."""
    from analysis.judging.compare import beside_record, claim_theory, every_other_frame
    from analysis.records.steps import COARSE, FINE

    scene = {**kind_defaults("hertz"), "omega_t_end": 300.0}
    run, wave = exact_wave_run(1.5, scene)
    if stretch != 1.0:
        t = run["time"][:, None]
        x = (np.arange(scene["n"])[None, :] - 12.0 - wave.c * t) / stretch
        run = {**run, "velocity": wave.velocity_at(x.ravel()).reshape(x.shape) / scene["v0"]}
    runs = {FINE: {scene["n"]: run}, COARSE: {scene["n"]: run}}
    sparse = {scene["n"]: every_other_frame(run)}
    entry = registry.claim("hertz.solitary_wave")
    models = claim_theory(entry, {"contact_exponent": 1.5})["beside"]
    speed, profile = (
        beside_record(spec, model, runs, sparse, scene) for spec, model in zip(entry["beside"][:2], models)
    )
    assert profile["theory_inside"] is inside and not profile["continuum_inside"]
    assert speed["theory_inside"] and not speed["continuum_inside"]
    assert len(profile["simulation"]) == len(profile["theory"]) == 4


def test_a_record_judged_at_other_arguments_than_the_claims_says_so_first():
    """A hertz scene at contact_exponent 1.1 judges the paper's Hertz statement (alpha = 3/2)
    elsewhere: its record carries ``at`` and its note opens with the scene's argument and the
    claim's; a scene whose chains hold all the claim's (a superset) is on the claim's footing."""
    from analysis.judging.compare import arguments_off_the_claim
    from analysis.judging.verdicts import verdict_record, worded
    from theory import registry

    entry = registry.claim("hertz.energy_partition")
    given = {"contact_exponent": 1.1, "chain_lengths": [260], "frame_times": None}
    assert arguments_off_the_claim(entry, given) == {"alpha": [1.1, 1.5]}
    assert arguments_off_the_claim(entry, {**given, "contact_exponent": 1.5}) == {}
    fig12 = registry.claim("flyoff.eq41_velocities")
    ns = fig12["args"]["ns"]
    assert arguments_off_the_claim(fig12, {"chain_lengths": sorted({*ns, 100})}) == {}
    assert arguments_off_the_claim(fig12, {"chain_lengths": ns[:2]}) == {"ns": [ns[:2], ns]}
    numbers = verdict_record(
        entry, 1.05, 0.001, theory=1.05, scene="hertz", judged_by="lammps", reason="r", at={"alpha": [1.1, 1.5]}
    )
    rec = worded(entry, numbers)
    assert rec["at"] == {"alpha": [1.1, 1.5]}
    assert rec["note"].startswith("At the scene's alpha = 1.1 (the claim's: 1.5). "), rec["note"]
    assert not worded(entry, {k: v for k, v in numbers.items() if k != "at"})["note"].startswith("At ")
