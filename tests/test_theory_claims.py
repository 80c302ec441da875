"""theory: the claims registry, the profile, the wave equation and the pulse laws (Secs. III-VII)."""

import ast
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import exact_chains
from theory import pulse, registry, wave
from theory.exact import solve_chain
from theory.profile import initial_pulse

ROOT = Path(__file__).resolve().parent.parent

# Claims where the recomputed value differs from the printed one, beyond its printed
# precision: (printed, recomputed, how close the recomputed value is pinned).  Each is
# a finding of the report; a change of either number fails this test.
FINDINGS = {
    "n10.t_star": (2.5681, 2.567811, 1e-6),
    "n7.t_star": (2.5681, 2.567811, 1e-6),
    "n6.t_star_shortening": (0.0003, 1.1e-11, 1e-11),
    "n10.zeta1_intercept": (1.3737, 1.373618, 1e-6),
    "n10.t_second_detachment": (3.8912, 3.985837, 1e-6),
    "n10.zeta2_intercept": (0.2643, 1.449785, 1e-6),
    "profile.x_front": (6.0622, 6.061505, 1e-6),
    "profile.x_rear": (1.2928, 1.292719, 1e-6),
    "profile.x_max": (2.6835, 2.683227, 1e-6),
    # The front's and the rear's offset in Sec. VI's laws is x_max: the same last digit.
    "pulse.front_offset": (2.6835, 2.683227, 1e-6),
    "pulse.rear_offset": (2.6835, 2.683227, 1e-6),
    "profile.g_max": (0.5818, 0.581851, 1e-6),
    "profile.shift": (5.2515, 5.251038, 1e-6),
    "pulse.width_coefficient": (0.7302, 0.730262, 1e-6),
    "pulse.front_coefficient": (0.5920, 0.591854, 1e-6),
    "pulse.wavelength_coefficient": (3.4826, 3.482466, 1e-6),
    "rebound.first_particle_error": (0.18, 0.171092, 1e-6),
    "flyoff.count_coefficient": (1.7413, 1.741233, 1e-6),
    "flyoff.end_velocity_coefficient": (1.386, 0.048712, 1e-6),
    "flyoff.end_velocity_crest": (1.386, 1.361766, 1e-6),
    # The exact chains' fly-off against Eq. 41: its end velocity 0.0487 N^(-1/6) misses the last
    # particle's 1.40 N^(-1/6) (Fig. 12).
    "flyoff.eq41_velocities": (0.0, 1.351293, 1e-6),
    "n10.eq10_drift_velocity": (0.8878, 0.125809, 1e-6),
    "pulse.crest_coefficient": (0.6808, 0.680883, 1e-6),
    # Relations that do not hold (theory/claims.toml, relation): the number each is judged by.
    "fig4.half_wavelength": (0.0, -1.127191, 1e-6),
    "wave.higher_terms": (0.0, 0.245239, 1e-6),
    "profile.eq22_lattice_sum": (0.0, 0.003992, 1e-6),
    "wave.eq27_residual": (0.0, 0.765129, 1e-6),
    # Eq. 16 in Eq. 19: its short modes obey the lattice's dispersion, not Eq. 19's (mode 6 of 7 by 25 %).
    "wave.eq16_solves_eq19": (0.0, 0.062125, 1e-5),
    # The a' terms Eq. 31 drops are 9.5 % of the term kept at Fig. 8's first frame, omega t = 10.
    "wave.eq31_dropped_terms": (0.0, 0.094572, 1e-5),
    # g^(4)/g changes sign across the core of g: Eq. 32 separates into a(t) and g(y) nowhere.
    "wave.eq32_compatibility": (0.0, 1.905671, 1e-5),
    "wave.eq32_second_term": (1.0, 2.482992, 1e-6),
    "pulse.fig8_collapse": (0.0, 0.068497, 1e-6),
    # The algebra of Eq. 30 (its last term carries g, where the substitution gives g') and of
    # Sec. VII's dg_n/dt (its bracket drops the frame's -omega t).
    "wave.eq30_from_eq29": (0.0, 1.446773, 1e-5),
    "wave.dg_dt_chain_rule": (0.0, 0.347567, 1e-5),
    # Particle 100 leaves 7.94/omega after n/omega: the rear's lag behind the crest.
    "rebound.ejection_time": (0.0, 7.940622, 1e-6),
    # P_6 of the 7-chain is 3.7747e-9 where longer chains give 4.175e-9: it changes by 10.6 %.
    "wave.P_stability": (0.0, 0.106150, 1e-6),
    # Eq. 41's printed argument drops x_max/lambda(N) of Eq. 21's: its two forms differ.
    "flyoff.eq41_argument": (0.0, 0.832302, 1e-6),
    # Sec. VII's Hertz chain: U > K as printed, but the virial identity gives K/U = (alpha+1)/2 = 5/4.
    "hertz.energy_partition": (1.0, 1.25, 1e-12),
}
# List claims with some elements off: the indices that differ.
LIST_FINDINGS = {
    "n7.b_coefficients": [0, 2, 4, 6, 9, 12, 25, 33, 40],
    "profile.amplitudes": [1],
    "profile.s_coefficients": [1, 2, 3, 4],
    "wave.P_coefficients": [3, 4, 5],
    "n10.eq10_frequencies": [0, 1, 2, 3, 4, 5, 6, 7, 8],  # the 10-chain's, not the 9 particles left
    "n10.eq10_amplitudes": [0, 1, 2, 3, 4, 5, 6, 7, 8],  # the 9-cluster's modes; it has no ninth
}


@pytest.fixture(scope="module")
def computed():
    return {c["id"]: (c, registry.compute(c)) for c in registry.claims()}


@exact_chains
def test_registry_has_at_least_30_computed_claims(computed):
    assert len(computed) >= 30
    for cid, (entry, value) in computed.items():
        assert np.all(np.isfinite(value)), cid
        assert np.shape(value) == np.shape(entry["printed"]), cid
        assert entry["theory"] in registry.THEORY


@exact_chains
def test_every_claim_agrees_or_is_a_pinned_finding(computed):
    for cid, (entry, value) in computed.items():
        if cid in FINDINGS:
            printed, recomputed, pin = FINDINGS[cid]
            assert entry["printed"] == printed
            assert abs(value - recomputed) <= pin, (cid, value)
            assert not registry.agrees(entry, value), cid
        elif cid in LIST_FINDINGS:
            diff = np.abs(np.asarray(value) - np.asarray(entry["printed"]))
            bad = np.flatnonzero(diff > np.asarray(registry.rounding(entry)) * (1 + 1e-9))
            assert bad.tolist() == LIST_FINDINGS[cid], cid
        else:
            assert registry.agrees(entry, value), (cid, value, entry["printed"])


@exact_chains
def test_the_readme_findings_theory_and_similarity_columns_are_theorys(computed):
    """Each row of the README's "What it finds": the theory column is theory's value and the
    similarity column the similarity pulse's at the default energy, recomputed here to the digits
    shown (after the registry's claims, whose exact chains this process has solved).  Fails when a
    number of the README goes stale (the LAMMPS column: tests/test_readme_commands.py)."""
    from analysis.observables.pulse_reading import FRONT_FRACTION
    from tests.conftest import shipped_config
    from tests.test_readme_commands import _chord_cell, _findings_rows, _number
    from theory import similarity

    rows = _findings_rows()
    assert len(rows) >= 10
    energy = similarity.pulse_energy(shipped_config()["similarity"]["exact_chain"])
    for row in rows:
        entry = registry.claim(row["claim"])
        value, half = _number(row["theory"])  # a list claim's row gives every element
        assert np.all(np.abs(np.subtract(computed[row["claim"]][1], value)) <= half), row
        if entry.get("similarity", "").startswith("chord_"):
            value, half, sim = _chord_cell(entry["similarity"], row["similarity"], energy["value"])
            assert abs(sim - value) <= half, (row, sim)
        elif row["similarity"].strip():
            value, half = _number(row["similarity"])
            sim = similarity.law(entry["similarity"], energy["value"], energy["sigma"], FRONT_FRACTION)[0]
            assert abs(sim - value) <= half, (row, sim)


@exact_chains
def test_the_readme_counts_the_printed_values_theory_reproduces(computed):
    """The README's count of the registry's claims whose recomputed value differs from the printed
    one (as `theory claims` marks them), recomputed, and the claims it names among them."""
    from tests.test_readme_commands import readme_counts

    counts = readme_counts()
    differs = [cid for cid, (entry, value) in computed.items() if not registry.agrees(entry, value)]
    assert (counts["differs"], counts["registry"]) == (len(differs), len(computed))
    assert {"n10.t_star", "n7.t_star"} <= set(differs)


def test_findings_md_quotes_the_drift_velocity_and_t_star_as_theory_gives_them():
    """docs/findings.md: the 9-particle cluster's drift (1 + rebound)/9 with the rebound and the
    result theory gives, and t* of the 10-chain, to the digits it shows."""
    import re

    text = " ".join((ROOT / "docs/findings.md").read_text().split())
    m = re.search(r"\(1 \+ (0\.\d+)\)/9 = (0\.\d+) v0", text)
    assert m, "docs/findings.md gives no drift velocity (1 + rebound)/9"
    rebound, drift = (float(g) for g in m.groups())
    assert abs(-rebound - registry.compute(registry.claim("n10.v1_rebound"))) <= 0.5e-4
    assert abs((1 + rebound) / 9 - drift) <= 0.5e-5
    assert abs(registry.compute(registry.claim("n10.eq10_drift_velocity")) - drift) <= 0.5e-5
    t10 = re.search(r"\((\d\.\d+) for N = 10,", text)
    assert t10 and abs(float(t10[1]) - registry.compute(registry.claim("n10.t_star"))) <= 0.5e-5
    # The chord law's count beyond the default run's chains, and the lattice pulse's KE/PE at 500.
    from theory import flyoff

    count = re.search(r"the chord law's (\d\.\d+) at 10\^5", text)
    assert count and abs(float(count[1]) - flyoff.flyoff_count(10**5) / 1e5 ** (1 / 3)) <= 0.5e-2
    ratio = re.search(r"KE/PE = (\d\.\d+) at omega t = (\d+)", text)
    assert ratio and abs(float(ratio[1]) - pulse.equipartition_ratio(float(ratio[2]))) <= 0.5e-4


def _decimal_wave_coefficients(n: int, digits: int = 50) -> list:
    """Eq. 18 solved in decimal arithmetic of ``digits`` digits: q_j = j pi/n, lambda_j = 2 sin(q_j/2)
    (the free chain's eigenvalues, Table II), Gaussian elimination with partial pivoting."""
    from decimal import Decimal, getcontext

    getcontext().prec = digits + 10

    def series(x, first, step):  # sum of (-1)^k x^(first+2k)/(first+2k)!
        term, total, k = x**first / Decimal(math.factorial(first)), Decimal(0), 0
        while abs(term) > Decimal(10) ** -(digits + 5):
            total += term
            k += 1
            term = -term * x * x / ((first + 2 * k - 1) * (first + 2 * k))
        return total

    pi, last = Decimal(3), Decimal(0)
    while pi != last:  # Newton on sin: pi = pi + sin(pi)
        last, pi = pi, pi + series(pi, 1, 2)
    q = [Decimal(j) * pi / n for j in range(1, n)]
    a = [[(-1) ** (k + 1) * qj ** (2 * k) for k in range(1, n)] + [4 * series(qj / 2, 1, 2) ** 2] for qj in q]
    m = n - 1
    for c in range(m):
        r = max(range(c, m), key=lambda i: abs(a[i][c]))
        a[c], a[r] = a[r], a[c]
        for i in range(c + 1, m):
            f = a[i][c] / a[c][c]
            a[i] = [x - f * y for x, y in zip(a[i], a[c])]
    p = [Decimal(0)] * m
    for i in reversed(range(m)):
        p[i] = (a[i][m] - sum(a[i][k] * p[k] for k in range(i + 1, m))) / a[i][i]
    return p


def test_findings_md_quotes_the_p_coefficients_and_eq41s_two_forms():
    """docs/findings.md on Eq. 18 and Eq. 41, and wave.P_stability's reading: P_6 of the 7-chain is
    no round-off (decimal arithmetic gives numpy's value), it tends to 2/12!, P_1..P_5 change by
    0.48 % and P_6 by 10.6 %; Eq. 41's printed form drops x_max/lambda(N) and differs from 2 V."""
    import re

    from theory import statements

    text = " ".join((ROOT / "docs/findings.md").read_text().split())
    exact = _decimal_wave_coefficients(7)
    floats = wave.wave_coefficients(7)
    assert abs(float(exact[5]) / floats[5] - 1) < 1e-8, (exact[5], floats[5])
    m = re.search(
        r"arithmetic gives the same (\d\.\d+e-9), and it tends to the Taylor coefficient 2/12! = (\d\.\d+e-9)", text
    )
    assert m and float(m[1]) == float(f"{floats[5]:.4e}") and float(m[2]) == float(f"{2 / 479001600:.4e}")
    assert abs(wave.wave_coefficients(12)[5] - 2 / 479001600) < 1e-3 * floats[5]
    m = re.search(r"P_1..P_5 \(([\d.]+) % from N = 8, 10, 12\) and not for P_6, which changes by ([\d.]+) %", text)
    change = [statements.wave_coefficient_change(7, [8, 10, 12], t) for t in (5, 6)]
    assert m and [float(m[1]), float(m[2])] == [round(100 * c, 2 - (c > 0.01)) for c in change], (m, change)
    x_max = initial_pulse(7).crest[0]
    two_forms = r"x_max/lambda\(N\), which is ([\d.]+) at N = 200 and ([\d.]+) at N = 1000\. The two differ by up to "
    two_forms += r"([\d.]+) v0"
    m = re.search(two_forms, text)
    assert m and [float(g) for g in m.groups()] == [
        round(x_max / pulse.width(200.0), 2),
        round(x_max / pulse.width(1000.0), 2),
        round(statements.eq41_second_equality([200, 400, 600, 800, 1000]), 2),
    ]


def test_findings_are_explained_by_the_printed_t_star():
    """Several 4th-digit findings disappear when g is built with the printed t* = 2.5681."""
    from dataclasses import replace

    p = replace(initial_pulse(7), t_star=2.5681)
    assert round(p.crest[0], 4) == 2.6836 and round(p.crest[1], 4) == 0.5818
    assert round(p.rear, 4) == 1.2929
    assert round(2.5681 ** (-1 / 3), 4) == 0.7302
    # x_f does not move with t*: 6.0615, not the printed 6.0622.
    assert round(p.front, 4) == 6.0615


def test_registry_covers_sections_iii_to_vii():
    where = " ".join(c["where"] for c in registry.claims())
    for ref in (
        "Table I",
        "Table II",
        "Table III",
        "Eq. 9",
        "Eq. 10",
        "Eqs. 15a",
        "Eq. 20",
        "Eq. 21",
        "Eq. 23",
        "Eq. 25",
        "Eq. 33",
        "Eq. 34",
        "Eq. 38",
        "Eq. 39",
        "Eq. 40",
        "Eq. 41",
        "Sec. IV",
        "Sec. V",
        "Fig. 7",
        "Fig. 9",
        "Fig. 10",
        "Fig. 11",
        "Fig. 12",
    ):
        assert ref in where, ref
    hsj = {c["id"]: c["hsj"] for c in registry.claims() if "hsj" in c}
    assert hsj["rebound.coefficient"] == -0.158 and hsj["flyoff.count_coefficient"] == 1.5
    assert hsj["flyoff.end_velocity_coefficient"] == 1.397


def test_theory_imports_only_numpy_and_scipy():
    allowed = {
        "numpy",
        "scipy",
        "__future__",
        "dataclasses",
        "functools",
        "importlib",
        "tomllib",
        "math",
        "argparse",
        "json",
        "pathlib",
        "pkgutil",
        "re",
        "sys",
        "time",
        "typing",
    }
    for path in (ROOT / "theory").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name.split(".")[0] for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                names = [node.module.split(".")[0]]
            else:
                continue
            assert set(names) <= allowed, (path.name, names)


def test_theory_code_never_holds_a_printed_value():
    printed = set()
    for c in registry.claims():
        for x in np.atleast_1d(c["printed"]):
            if abs(x) > 0 and x not in (1.0, 0.5, -1.0):
                printed.add(repr(float(x)).rstrip("0"))
    for path in (ROOT / "theory").glob("*.py"):
        text = path.read_text()
        for p in printed:
            if len(p.replace("-", "").replace(".", "")) >= 4:
                assert p not in text, (path.name, p)


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "theory", *args], capture_output=True, text=True)


def test_cli_exact_json():
    r = _cli("exact", "--n", "10", "--json")
    out = json.loads(r.stdout)
    assert out["n"] == 10 and len(out["final_velocities"]) == 10 and len(out["detach_times"]) == 10
    assert out["final_velocities"] == solve_chain(10).final_velocities.tolist()
    assert abs(out["t_star"] - 2.567811) < 1e-6


def test_cli_chains_gives_the_exact_chains_a_job_reads():
    """python -m theory chains: every chain once, in order, each with the exact solver's final
    velocities bit for bit (JSON keeps a float64 whole); the compare job reads them back."""
    r = _cli("chains", "--n", "13", "10", "13")
    out = json.loads(r.stdout)
    assert out["source"] == "theory.exact" and [c["n"] for c in out["chains"]] == [10, 13]
    assert out["chains"][1]["final_velocities"] == solve_chain(13).final_velocities.tolist()
    assert _cli("chains", "--n", "0").returncode == 2


def test_a_cut_exact_chains_file_is_named(tmp_path):
    from analysis.judging.chord import read_exact_chains

    path = tmp_path / "exact_chains.json"
    path.write_text(_cli("chains", "--n", "10").stdout[:40])
    with pytest.raises(ValueError, match="exact_chains.json: not the exact chains"):
        read_exact_chains(path)


@pytest.mark.parametrize("bad", ["0", "-4", "2.5", "ten"])
def test_cli_refuses_bad_n(bad):
    r = _cli("exact", "--n", bad, "--json")
    assert r.returncode == 2 and r.stdout == ""
    assert len(r.stderr.strip().splitlines()) == 1 and "allowed range [1, 20000]" in r.stderr


@pytest.mark.parametrize("k,m,v0", [(3.7, 0.2, 5.0), (1e4, 2.5, 1e-3)])
def test_the_equations_of_motion_in_physical_units_scale_with_omega(k, m, v0):
    """Sec. III: omega does not change the final speeds; times scale as 1/omega (Eqs. 1-2 integrated
    in physical units, theory.statements.chain_in_physical_units, against the scaled exact solver)."""
    from theory.statements import chain_in_physical_units

    final, t_star = chain_in_physical_units(10, k, m, v0)
    sol = solve_chain(10)
    assert np.abs(final - sol.final_velocities).max() < 1e-8
    assert abs(t_star - sol.t_star) < 1e-8


def test_wave_coefficients_approach_the_taylor_series():
    """Eqs. 17-19: the first three P_k equal 1, 1/12, 1/360; later ones converge with n."""
    taylor = wave.laplacian_taylor(6)
    p7 = wave.wave_coefficients(7)
    assert np.allclose(p7[:3], taylor[:3], rtol=1e-5)
    p12 = wave.wave_coefficients(12)
    assert abs(p12[3] / taylor[3] - 1) < abs(p7[3] / taylor[3] - 1)
    q = np.linspace(0.05, 0.5, 10)
    assert np.abs(wave.dispersion_eq19(q) - 4 * np.sin(q / 2) ** 2).max() < 0.5**6 / 360 * 1.01


def test_profile_reproduces_the_seven_chain_before_t_star():
    """Fig. 6: du/dt of Eq. 16 at the particles against the exact 7-chain at 0.8, 2 and t*."""
    p = initial_pulse(7)
    times = [0.8, 2.0, p.t_star]
    exact = solve_chain(7, times=times)
    cont = np.array([p.u_dot(np.arange(1, 8), t) for t in times])
    err = np.abs(cont - exact.velocities).max(axis=1)
    assert err.max() < 0.01, err  # the least-squares fit misses by under 1 % of v0
    assert abs(p.g(p.rear)) < 1e-12 and abs(p.g(p.front)) < 1e-12


def test_pulse_law_consistency():
    t = np.array([3.0, 10.0, 1e3, 1e6])
    assert np.allclose(pulse.amplitude(t) ** 2 * pulse.width(t), 1.0)  # Eq. 26
    p = initial_pulse(7)
    assert abs(pulse.amplitude(p.t_star) - 1) < 1e-14 and abs(pulse.width(p.t_star) - 1) < 1e-14
    x = np.linspace(p.rear + 0.01, p.front - 0.01, 50)
    assert np.allclose(pulse.pulse_velocity(x, p.t_star), p.g(x))  # V(x, t*) = g(x)
    # K_f from summing V over the lattice at a late time follows Eq. 39.
    for tt in (1e3, 1e5):
        sites = np.arange(int(tt - 10 * tt ** (1 / 3)), int(tt + 10 * tt ** (1 / 3)))
        kf = pulse.pulse_velocity(sites, tt).sum()
        assert abs(kf / (pulse.momentum_coefficient() * tt ** (1 / 6)) - 1) < 5e-3
    assert abs(pulse.rebound_coefficient() + pulse.momentum_coefficient() / 6) < 1e-15


def test_equipartition_tends_to_one():
    r = [pulse.equipartition_ratio(t) for t in (10.0, 100.0, 1000.0)]
    assert r[0] > r[1] > r[2] > 1.0 and r[2] - 1 < 2e-3


def test_eq10_middle_branch_reproduces_the_exact_motion_of_particle_2():
    """The recomputed branch (drift, amplitudes and phases of the 9-particle cluster) is the exact
    zeta_2 between t* and particle 2's detachment; its drift is the cluster's momentum (1 - eta_1)/9."""
    from theory.modes import eigenfrequencies, to_modes

    sol = solve_chain(10)
    t0, t2 = sol.t_star, sol.detach_times[1]
    tau = np.linspace(0.0, t2 - t0, 40)
    exact = solve_chain(10, times=t0 + tau)
    drift, amp, lam = registry.second_particle_branch(10)
    assert abs(drift - (1.0 - sol.final_velocities[0]) / 9) < 1e-12
    assert np.allclose(lam, eigenfrequencies(9)[1:])
    start = solve_chain(10, times=[t0])
    q, p = to_modes(start.displacements[0, 1:]), to_modes(start.velocities[0, 1:])
    phase = np.arctan2(q[1:], p[1:] / lam)  # amplitude x sin(lam tau + phase), sign in phi_j(2)
    j = np.arange(9)
    phi = np.cos(j * np.pi * 0.5 / 9) * np.where(j == 0, 1 / 3, np.sqrt(2 / 9))
    branch = (
        start.displacements[0, 1:].mean()
        + drift * tau
        + (np.sign(phi[1:]) * amp * np.sin(lam * tau[:, None] + phase)).sum(axis=1)
    )
    assert np.abs(branch - exact.displacements[:, 1]).max() < 1e-9


def test_edges_at_a_fraction_of_the_crest():
    p = initial_pulse(7)
    assert pulse.edge_coefficient(0.0, "front") == pulse.front_coefficient()
    for f in (0.1, 0.01, 0.001):
        for side in ("front", "rear"):
            x = pulse.profile_edge(f, side)
            assert abs(p.g(x) - f * p.crest[1]) < 1e-10
            assert (x > p.crest[0]) == (side == "front")
    # the edge moves outwards as the fraction falls
    assert pulse.edge_coefficient(0.1, "front") < pulse.edge_coefficient(0.001, "front") < pulse.front_coefficient()


def test_verlet_dispersion_series():
    """theory.wave: the q^3 coefficient of Verlet's Omega(q) is (1 - (omega dt)^2)/24."""
    from theory.wave import verlet_cubic_ratio, verlet_dispersion

    q = np.linspace(1e-3, 0.02, 20)
    for h in (0.05, 0.2, 0.5):
        beta = np.polyfit(q, (q - verlet_dispersion(q, h)) / q**3, 1)[1]
        assert abs(24 * beta - verlet_cubic_ratio(h)) < 1e-5


@exact_chains
def test_theory_claims_names_the_entries_of_a_list_that_differ(computed):
    """`theory claims` names, for a list claim that DIFFERS, the entries that do: the pinned ones."""
    from theory.__main__ import differing_entries

    for cid, bad in LIST_FINDINGS.items():
        entry, value = computed[cid]
        assert differing_entries(entry, value) == bad, cid
    assert differing_entries(*computed["n10.t_star"]) == []


def test_theory_exact_prints_the_detach_times_and_flyoff_takes_the_workflows_energy(capsys):
    """`theory exact` without --json prints every detach time; `theory flyoff` takes its energy from
    the exact chain the default config names (one energy for the command and the report)."""
    from tests.conftest import shipped_config
    from theory.__main__ import FLYOFF_ENERGY_CHAIN, main

    main(["exact", "--n", "10"])
    out = capsys.readouterr().out
    detach = solve_chain(10).detach_times
    assert "detach times" in out and f"{round(float(detach[1]), 6)}" in out
    assert FLYOFF_ENERGY_CHAIN == shipped_config()["similarity"]["exact_chain"]


def test_a_relation_of_an_unknown_kind_is_refused_by_name():
    """A typo in a claim's relation kind would be read as "within" by holds: the registry refuses it,
    naming the claim, the kind and the kinds allowed; every registered claim's kinds are known."""
    registry.check_relations(registry.claims())
    with pytest.raises(ValueError, match=r"claim x\.y: relation kind 'lesser': allowed within, less, greater"):
        registry.check_relations([{"id": "x.y", "relation": {"kind": "lesser"}}])
    with pytest.raises(ValueError, match="relation kind None"):
        registry.check_relations([{"id": "x.y", "relation": {"bound": 0.1}}])
    with pytest.raises(ValueError, match="'within '"):
        registry.check_relations([{"id": "x.y", "relation": {"kind": ["less", "within "]}}])
