"""The verdict table at every preset (analysis.cost.presets) on synthetic runs with known answers."""

import json

import pytest

from analysis.cost import presets


def _write(dir_, records):
    (dir_ / "results").mkdir(parents=True)
    (dir_ / "results/verdicts.json").write_text(json.dumps(records))


def _rec(claim, scene, value, value_2dt, verdict, steps, theory=None):
    return {
        "claim": claim,
        "scene": scene,
        "theory": theory,
        "simulation": value,
        "simulation_2dt": value_2dt,
        "uncertainty": 1e-6,
        "tolerance": 1e-4,
        "verdict": verdict,
        "cost": {"loop_s": 1.0, "atom_steps": steps},
    }


def test_orders_differences_and_the_measured_default(tmp_path):
    """t* with error 0.3 h^2: Richardson removes it, order 2; the coarsest preset flips a verdict.
    The Pareto error of a short-chain claim is against the exact solver's value its record carries."""
    from theory import registry

    exact = registry.compute(registry.claim("n10.t_star"))
    steps = {"rough": 0.1, "fast": 0.05, "standard": 0.01, "precise": 0.0025}
    runs = {}
    for name, h in steps.items():
        value, coarse = exact + 0.3 * h**2, exact + 0.3 * (2 * h) ** 2
        verdict = "pass" if name == "rough" else "fail"
        d = tmp_path / name
        _write(d, [_rec("n10.t_star", "ten_particle", value, coarse, verdict, int(1e6 / h), theory=exact)])
        runs[name] = d
    result = presets.tradeoff_verdicts(runs, {n: {"omega_dt": h} for n, h in steps.items()}, "standard")
    order = result["orders"]["n10.t_star"]
    assert order["order"] == pytest.approx(2.0, abs=1e-6) and order["smooth"]
    assert result["differs"]["rough"] == ["n10.t_star"] and result["differs"]["fast"] == []
    assert result["measured_default"] == "fast"  # the cheapest with precise's verdicts
    rich = {n: result["presets"][n]["records"][0]["richardson"] for n in steps}
    assert all(abs(r - exact) < 1e-12 for r in rich.values())
    errs = {(e["preset"], e["method"]): e["error"] for e in result["errors"] if e["group"] == "short chains"}
    assert errs[("fast", "richardson")] < 1e-12 < errs[("fast", "verlet")]


def test_a_single_event_quantity_is_not_smooth_in_dt():
    h = [0.0025, 0.01, 0.05, 0.1]
    fine = [1.0, 1.0, 1.0, 1.0]
    coarse = [1.0 + d for d in (4.7e-6, 1e-8, 3e-4, 1e-9)]  # where an event falls between steps: no power law
    assert not presets.dt_order(h, fine, coarse)["smooth"]


def test_the_pareto_groups_split_the_simulated_claims():
    """Every claim a scene measures falls in exactly one group of the Pareto figure, and the short
    chains are the claims whose reference is the exact solver (registry.is_exact_solution)."""
    from theory import registry

    simulated = [e for e in registry.claims() if "scene" in e]
    for entry in simulated:
        groups = [g for g, member in presets.GROUPS.items() if member(entry)]
        assert len(groups) <= 1, (entry["id"], groups)
        # a claim of no named group is in its kind's own (the Hertz chain's: hertz)
        assert presets.group_of(entry) == (groups[0] if groups else entry["scene"]), entry["id"]
        short = entry["scene"] in ("ten_particle", "short_chains")
        assert (groups == ["short chains"]) == short, entry["id"]
        assert not short or registry.is_exact_solution(entry), entry["id"]  # the exact solver is its reference
    assert {g for e in simulated for g, member in presets.GROUPS.items() if member(e)} == set(presets.GROUPS)
    assert presets.group_of(registry.claim("hertz.energy_partition")) == "hertz"


def test_a_relations_error_is_in_its_units_not_relative_to_a_vanishing_value():
    """The Pareto figure's error of a relation's x (n7.fig6_profile: a deviation whose exact value is
    1e-15) is its error in the claim's unit, not relative to the round-off it is compared with; a
    printed value's error stays relative."""
    from analysis.cost.presets import _error

    assert _error(2.85e-5, 1.1e-15, scale=1.0) == pytest.approx(2.85e-5)
    assert _error(2.5682, 2.5681) == pytest.approx(1e-4 / 2.5681)
    assert _error(None, 1.0) is None
