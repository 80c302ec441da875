"""Speed against accuracy: records, the fitted order, Richardson, and costs at accuracy."""

import numpy as np

from analysis.cost import tradeoff as tr
from theory.exact import solve_chain


def fake_run(odt, error_scale=1.0):
    """A run whose final velocities miss the exact ones by error_scale * dt^2 (a Verlet model)."""
    exact = solve_chain(10).final_velocities
    v = exact + error_scale * odt**2 * np.linspace(-1, 1, 10)
    steps = int(round(13 / odt))
    return {
        "velocity": v[None, :],
        "attrs": {"scene": {"omega_dt": odt, "n": 10}, "cost": {"loop_s": 0.1, "atom_steps": 10 * steps}},
    }


def test_records_order_and_richardson():
    runs = [fake_run(d) for d in (0.005, 0.01, 0.02, 0.04)]
    recs = tr.tradeoff_records("ten_particle", runs, 10)
    verlet = [r for r in recs if r["method"] == "verlet"]
    rich = [r for r in recs if r["method"] == "richardson"]
    assert len(verlet) == 4 and len(rich) == 3
    assert abs(verlet[1]["error_max"] - 1e-4) < 1e-12
    assert abs(verlet[1]["error_rms"] - 1e-4 * np.sqrt(np.mean(np.linspace(-1, 1, 10) ** 2))) < 1e-12
    # A pure dt^2 error is removed exactly by combining dt and dt/2.
    assert all(r["error_max"] < 1e-12 for r in rich)
    assert rich[0]["atom_steps"] == verlet[0]["atom_steps"] + verlet[1]["atom_steps"]
    assert abs(tr.fitted_order(recs, "ten_particle") - 2.0) < 1e-9
    assert set(recs[0]) == {
        "scene",
        "omega_dt",
        "method",
        "error_max",
        "error_rms",
        "reference",
        "loop_s",
        "atom_steps",
    }


def test_cost_at_accuracy_interpolates_in_log_log():
    recs = [
        {"scene": "c", "method": "verlet", "atom_steps": s, "error_max": e}
        for s, e in ((100, 1e-2), (1000, 1e-4), (10000, 1e-6))
    ]
    assert abs(tr.cost_at_accuracy(recs, "c", "verlet", 1e-5) - 10**3.5) < 1e-6
    assert tr.cost_at_accuracy(recs, "c", "verlet", 1e-8) is None
