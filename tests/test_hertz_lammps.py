"""Contacts of any power in LAMMPS (pair_style lepton, k delta^alpha): the generated input, its
trajectory against an independent integration, and the config's refusals."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from analysis.reading.dump import read_dump
from lammps_inputs.__main__ import check_meta
from lammps_inputs.chain import chain_input, unit_scene
from tests.conftest import dump_of, refused, run_chain
from theory.hertz import power_chain_rhs


def _scene(alpha: float, omega_dt: float) -> dict:
    return unit_scene(30, 40.0, omega_dt=omega_dt, frame_interval=2.0, contact_exponent=alpha)


def test_the_input_names_the_power_law():
    text = chain_input("hertz", _scene(1.5, 0.05), "abc")
    assert "pair_style      lepton 1.0" in text
    assert 'pair_coeff      * * "1.0/2.5*(1.0-r)^2.5"' in text
    assert "alpha = 1.5" in text
    # the paper's alpha = 1 keeps harmonic/cut
    assert "harmonic/cut" in chain_input("pulse", unit_scene(30, 40.0), "abc")


@pytest.mark.lammps
@pytest.mark.parametrize("alpha", [1.5, 2.0])
def test_lammps_follows_an_independent_integration_within_its_dt2_error(tmp_path, alpha):
    """The impact on a 30-chain of contacts delta^alpha, LAMMPS (velocity Verlet) at two steps against
    scipy's DOP853 at rtol 1e-12: the error falls as dt^2 and stays within three Richardson bounds,
    the workflow's tolerance (analysis.judging.compare)."""
    n, v0 = 30, 0.01
    frames = {}
    for odt in (0.05, 0.1):
        data = read_dump(dump_of(run_chain(tmp_path / str(odt), _scene(alpha, odt), name="hertz")))
        frames[odt] = data["vx"]
    times = np.arange(0.0, 40.0 + 1e-9, 2.0)
    y0 = np.zeros(2 * n)
    y0[n] = v0
    ref = solve_ivp(power_chain_rhs(alpha, n), (0, 40.0), y0, t_eval=times, method="DOP853", rtol=1e-12, atol=1e-16)
    exact = ref.y[n:].T
    err = {odt: np.abs(v - exact).max() for odt, v in frames.items()}
    assert 2.5 < err[0.1] / err[0.05] < 6.5, err
    assert err[0.05] <= 3 * np.abs(frames[0.1] - frames[0.05]).max() / 3
    # and the comparison can tell the law: the chain of the neighbouring exponent is far off
    other = solve_ivp(
        power_chain_rhs(alpha + 0.1, n), (0, 40.0), y0, t_eval=times, method="DOP853", rtol=1e-10, atol=1e-16
    )
    assert np.abs(frames[0.05] - other.y[n:].T).max() > 100 * err[0.05]


def test_a_contact_exponent_outside_its_range_is_refused(config):
    hertz = config["scenes"]["hertz"]
    hertz["contact_exponent"] = 5.0
    refused(config, "scenes.hertz.contact_exponent", "5.0", key="scenes.hertz.contact_exponent")
    with pytest.raises(ValueError, match=r"scene.contact_exponent = nan: allowed 1 or \[1.1, 4\]"):
        check_meta({"name": "x", "spacing": "dt", "inputs_sha256": "x", "scene": _scene(math.nan, 0.05)})
    with pytest.raises(ValueError, match="needs contact_model 'pair'"):
        bond = {**_scene(1.5, 0.05), "contact_model": "bond"}
        check_meta({"name": "x", "spacing": "dt", "inputs_sha256": "x", "scene": bond})


@pytest.mark.parametrize("alpha", [1.05, 1.1, 2.5, 4.0, 4.01])
def test_the_config_the_generator_and_theory_allow_the_same_exponents(config, alpha):
    """One range (theory.contact_law.ALPHA_RANGE): the hertz kind's schema, the input generator's
    check and theory.hertz's solitary wave each accept an exponent exactly when the others do,
    at its two ends and just outside them; the generator alone also takes the paper's 1."""
    from pipeline.config import ConfigError, check_config
    from theory import hertz

    def accepts(check, key=None) -> bool:
        try:
            check()
        except ConfigError as e:  # refused for the exponent, not for what it does to another key
            return key not in e.keys
        except ValueError:
            return False
        return True

    config["scenes"]["hertz"]["contact_exponent"] = alpha
    meta = {"name": "x", "spacing": "dt", "inputs_sha256": "x", "scene": _scene(alpha, 0.05)}
    schema = accepts(lambda: check_config(config, with_theory=False), "scenes.hertz.contact_exponent")
    generator = accepts(lambda: check_meta(meta))
    theory = accepts(lambda: hertz.check_alpha(alpha))
    assert schema == generator == theory == (hertz.ALPHA_RANGE[0] <= alpha <= hertz.ALPHA_RANGE[1])
    check_meta({**meta, "scene": _scene(1.0, 0.05)})  # the paper's linear contact


def test_the_compression_bound_holds_in_the_laws_units(config):
    """Energy bounds a contact's compression by ((alpha+1) m v0^2/(2k))^(1/(alpha+1)): at alpha = 3/2
    v0 = 0.06 gives 0.115 d, above 0.1 d, where v0/omega = 0.06 d would have let it through."""
    config["scenes"]["hertz"]["v0"] = 0.06
    text = refused(
        config, "((alpha+1) m v0^2/(2k))^(1/(alpha+1)) at contact_exponent alpha = 1.5 = 0.115", key="scenes.hertz.v0"
    )
    assert "allowed: ((alpha+1) m v0^2/(2k))^(1/(alpha+1))/d in (0, 0.1]" in text
