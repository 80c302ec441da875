"""The claims registry (theory/claims.toml) and the theory function of each claim.

The printed values in the registry are references only: every ``THEORY`` function
recomputes its claim from first principles.
"""
from __future__ import annotations

import tomllib
from functools import lru_cache
from importlib import resources

import numpy as np

from .exact import solve_chain


@lru_cache(maxsize=None)
def _chain(n: int):
    return solve_chain(n)


def t_star(n: int) -> float:
    """t*: contact 1-2 opens (Sec. III, zeta_1(t*) = zeta_2(t*)), units 1/omega."""
    return _chain(n).t_star


def rebound_velocity(n: int) -> float:
    """eta_1(t*), particle 1's velocity after it detaches (Eq. 9), units v0."""
    return float(_chain(n).final_velocities[0])


def final_velocities(n: int) -> list[float]:
    """Final velocity of every particle once all contacts are lost (Sec. III), units v0."""
    return _chain(n).final_velocities.tolist()


def energy_share_last(n: int, last: int) -> float:
    """Share of the impact energy v0^2/2 carried by the last ``last`` particles (Sec. III)."""
    v = _chain(n).final_velocities
    return float(np.sum(v[-last:] ** 2))  # impact energy is 1/2 in units m = v0 = 1


THEORY = {f.__name__: f for f in (t_star, rebound_velocity, final_velocities, energy_share_last)}


@lru_cache(maxsize=1)
def _load() -> tuple:
    text = resources.files(__package__).joinpath("claims.toml").read_text()
    return tuple(tomllib.loads(text)["claim"])


def claims() -> list[dict]:
    """Every registry entry, as dicts (copies)."""
    return [dict(c) for c in _load()]


def claim(claim_id: str) -> dict:
    for c in _load():
        if c["id"] == claim_id:
            return dict(c)
    raise KeyError(f"no claim {claim_id!r} in the registry")


def rounding(entry: dict) -> float:
    """Half a unit of the printed value's last digit."""
    return 0.5 * 10.0 ** (-entry["decimals"])


def compute(entry: dict):
    """The theory value of one claim (a float or a list of floats)."""
    return THEORY[entry["theory"]](**entry.get("args", {}))


def agrees(entry: dict, value) -> bool:
    """Whether a value rounds to the printed one, element by element."""
    diff = np.abs(np.asarray(value, float) - np.asarray(entry["printed"], float))
    return bool(np.all(diff <= rounding(entry) * (1 + 1e-9)))
