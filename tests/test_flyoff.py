"""The fly-off law (theory.flyoff, the chord law): against the exact solver, its count, its
asymptotics and its command, and how the analysis layer reads a logarithmic approach."""

import json
import subprocess
import sys

import numpy as np
import pytest

from analysis.fitting import COVERAGE, limits
from analysis.judging import chord
from tests.conftest import exact_chains
from theory import flyoff
from theory import similarity as sim

#: The chains of the check against the exact solver (the 2000-chain is the longest solve of the tests).
CHECKED = (13, 100, 600, 2000)


@pytest.fixture(scope="module")
def energy():
    """The pulse's energy from the exact 2000-chain, the same solve the check reads (theory.exact)."""
    return sim.pulse_energy(2000)["value"]


def chord_against_exact(energy: float, offset: float = flyoff.CONTACT_OFFSET) -> list[tuple[int, float, int, int]]:
    """(N, largest |v - v_law| N^(1/6) over the particles that fly off, the law's count, the exact count)."""
    rows = []
    for n in CHECKED:
        exact = flyoff.exact_flyoff(n)
        rows.append(
            (
                n,
                flyoff.law_deviation(exact, n, energy, offset),
                flyoff.flyoff_count(n, energy, offset),
                exact.size,
            )
        )
    return rows


def law_holds(rows) -> bool:
    """The check of the issue: the deviation falls with N and is below 0.005 at N = 2000, and the
    counts are equal at every N."""
    dev = [d for _, d, _, _ in rows]
    return all(b < a for a, b in zip(dev, dev[1:])) and dev[-1] < 0.005 and all(c == e for _, _, c, e in rows)


@exact_chains
def test_the_chord_law_gives_every_flyoff_velocity_and_the_count_of_the_exact_chain(energy):
    """The check passes, and step 4's half is what makes it pass: with the depth counted at the
    particle the same check fails (the counts are one too many), so the check can fail.  (One test,
    so that one process solves the exact chains.)"""
    rows = chord_against_exact(energy)
    assert law_holds(rows), rows
    # The deviation falls about as N^(-2/3), the lattice's next order (step 4).
    (n0, d0, _, _), (n1, d1, _, _) = rows[1], rows[-1]
    assert -0.85 < np.log(d1 / d0) / np.log(n1 / n0) < -0.5
    without_offset = chord_against_exact(energy, offset=0.0)
    assert not law_holds(without_offset)
    assert [c - e for _, _, c, e in without_offset if c != e]


@pytest.mark.parametrize("energy", [0.3, 0.48])
def test_the_end_velocity_tends_to_twice_the_crest(energy):
    """v(N) N^(1/6) at depth 0 approaches 2 x the crest A Ai(a_1')^2 (step 3), monotonically, at
    any energy of the pulse."""
    limit = sim.flyoff_end_velocity_coefficient(energy)
    gaps = [limit - flyoff.end_velocity_coefficient(n, energy) for n in (1e2, 1e4, 1e6, 1e9)]
    assert all(g > 0 for g in gaps) and all(b < a for a, b in zip(gaps, gaps[1:]))
    assert gaps[-1] < 1e-5 * limit


def test_the_count_is_the_continuous_count_rounded_up_and_independent_of_the_energy():
    for n in (13, 100, 1000, 10**5, 10**7):
        s_star = flyoff.continuous_count(n) - flyoff.CONTACT_OFFSET  # the depth where v = 0
        assert flyoff.flyoff_count(n, 0.48) == flyoff.flyoff_count(n, 0.3) == int(np.ceil(s_star))
        v = flyoff.flyoff_velocities(n, 0.48)
        assert v[-1] <= 0 < v[-2] and np.all(np.diff(v) < 0)


def test_the_count_exponent_reaches_one_third_only_logarithmically():
    """Step 6: the mirror point goes as ((ln N)/2)^(2/3), the local exponent falls to 1/3 as 1/ln N
    (0.38 at 400, 0.37 at 10^4, still 0.35 at 10^9) and count / N^(1/3) grows without a limit."""
    p = {n: flyoff.count_local_exponent(n) for n in (4e2, 1e4, 1e9, 1e15)}
    assert round(p[4e2], 2) == 0.38 and round(p[1e4], 2) == 0.37 and round(p[1e9], 2) == 0.35
    assert all(b < a for a, b in zip(p.values(), list(p.values())[1:])) and p[1e15] > 1 / 3
    # (p - 1/3) ln N grows towards 2/3 (count ~ N^(1/3) (ln N)^(2/3)): the correction is 1/ln N.
    scaled = [(p[n] - 1 / 3) * np.log(n) for n in p]
    assert all(b > a for a, b in zip(scaled, scaled[1:])) and scaled[-1] < 2 / 3
    ratio = [flyoff.zero_velocity_chord(n)[1] / flyoff.mirror_point_leading(n) for n in (1e3, 1e9, 1e15)]
    assert abs(ratio[-1] - 1) < abs(ratio[0] - 1) < 0.1
    coef = [flyoff.count_coefficient(n) for n in (1e2, 1e4, 1e9)]
    assert coef[0] < coef[1] < coef[2]


def test_the_flyoff_command_is_fast_and_says_what_it_computed():
    out = subprocess.run(
        [sys.executable, "-m", "theory", "flyoff", "--n", "100000", "--energy", "0.48", "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    r = json.loads(out.stdout)
    v = [row["v"] for row in r["velocities"]]
    assert r["count"] == flyoff.flyoff_count(100000) and v[-1] <= 0 < v[-2] and len(v) == r["count"] + 1
    assert r["velocities"][0]["particle"] == 100000 and r["energy"]["source"] == "--energy"
    for bad in (
        ["--n", "12"],
        ["--n", "1e3.5"],
        ["--n", "1.25e1"],
        ["--n", "100", "--energy", "nan"],
        ["--n", "100", "--energy", "0.6"],
    ):
        res = subprocess.run([sys.executable, "-m", "theory", "flyoff", *bad], capture_output=True, text=True)
        assert res.returncode == 2 and "allowed range" in res.stderr and "Traceback" not in res.stderr, bad


def test_a_tail_that_theory_says_still_drifts_is_not_called_converged():
    """The chord law's own integer counts at the default window's N, read as LAMMPS's are: their
    local exponents show no trend beyond the rounding's scatter, so without theory the tail's mean
    is 'converged' (what main said of LAMMPS's 0.3725); with the chord law's approach it is not,
    since the law still moves by more than the mean's 3 sigma before N is infinite.  Where
    theory's remaining correction is below 3 sigma the mean stays converged."""
    ns = np.array([100, 200, 300, 500, 1000, 2000, 3000, 5000, 10000], float)
    counts = np.array([flyoff.flyoff_count(int(n)) for n in ns], float)
    sigma = np.full(ns.size, 1 / np.sqrt(12))
    local = limits.local_exponents(ns, counts, sigma)
    plain = limits.extrapolate(*local)
    assert plain["method"].startswith("converged"), plain
    entry = {"finite_n": "count_local_exponent"}
    r = limits.extrapolate(*local, approach=chord.approach(entry))
    assert "value" not in r and "logarithmically" in r["not_extrapolable"], r
    x_end = float(np.max(local[0]))
    next_decade = abs(flyoff.count_local_exponent(10 * x_end) - flyoff.count_local_exponent(x_end))
    remaining = flyoff.count_local_exponent(x_end) - 1 / 3
    assert next_decade < remaining and remaining > COVERAGE * r["tail_mean"]["sigma"]
    # A theory whose correction is spent by the end of the range leaves the mean converged.
    done = {"at": lambda n: 0.3725, "limit": 0.3725, "form": "logarithmic", "name": "a spent theory"}
    assert limits.extrapolate(*local, approach=done)["method"].startswith("converged")


@exact_chains
def test_similarity_md_quotes_the_2000_chains_energy():
    """docs/similarity.md's energy of the `precise` and `long` presets: the exact 2000-chain's eps and
    its 3 sigma, to the digits shown (the solve the chord law's check reads, once per process)."""
    from tests.test_readme_commands import _quoted, _shows

    e = sim.pulse_energy(2000)
    eps, sigma3 = _quoted(
        "docs/similarity.md", r"the `precise` and `long` presets from the 2000-chain, eps = (\S+) \+- (\S+)\."
    )
    _shows(eps, e["value"], "the 2000-chain's energy")
    _shows(sigma3, COVERAGE * e["sigma"], "its 3 sigma")


def test_a_flyoff_run_of_the_shortest_allowed_length_outlasts_the_last_contact_twice():
    """The shortest fly-off run the config allows (run_beyond, scenes and window alike) lasts twice
    as long past N as the exact chain needs for its last contact to open, (t_last - N) / N^(1/3):
    0.51 at N = 11, rising as slowly as a logarithm (by 0.01 a doubling at N = 1000), so that the
    factor two holds far beyond the chains solved here."""
    from pipeline.config import load_schema
    from theory.exact import solve_chain

    schema = load_schema()
    floors = {
        schema["properties"]["window"]["properties"]["run_beyond"]["minimum"],
        schema["definitions"]["flyoff"]["properties"]["run_beyond"]["minimum"],
    }
    assert len(floors) == 1
    need = {n: (solve_chain(n).last_detachment - n) / n ** (1 / 3) for n in (11, 100, 500, 1000)}
    assert all(0.5 < c < 0.76 for c in need.values()), need
    assert np.all(np.diff(list(need.values())) > 0)  # still rising: the margin is what covers the rest
    assert floors.pop() >= 2 * max(need.values()), need


def test_the_theory_commands_take_their_printed_bounds_and_one_energy_chain_range():
    """The range a refusal prints is the range taken: --n = 1e15 (flyoff's printed maximum, in float
    notation) is taken; the energy's chain has one range, [16, 20000], for `theory energy --n` and
    `theory flyoff --energy-chain` alike, named when refused (10 had been refused without one)."""
    from theory.similarity import MIN_ENERGY_CHAIN

    def theory(*args):
        return subprocess.run([sys.executable, "-m", "theory", *args], capture_output=True, text=True)

    from theory.__main__ import FLYOFF_N, _flyoff_n

    assert _flyoff_n("1e15") == FLYOFF_N[1] == 10**15  # parsed only: the law at 1e15 takes 20 s
    assert theory("flyoff", "--n", "1e4", "--energy", "0.48").returncode == 0
    assert "a whole number" in theory("flyoff", "--n", "1.5").stderr
    for bad in ("10", "30000", "abc"):
        for args in (("energy", "--n", bad), ("flyoff", "--n", "100", "--energy-chain", bad)):
            r = theory(*args)
            assert (
                r.returncode == 2 and f"{args[-2]} = '{bad}': allowed range [{MIN_ENERGY_CHAIN}, 20000]" in r.stderr
            ), r.stderr
    assert theory("energy", "--n", str(MIN_ENERGY_CHAIN)).returncode == 0
