"""The wave equation of the continuum chain (Sec. V, Eqs. 17-19)."""

from __future__ import annotations

from math import factorial

import numpy as np

from .modes import eigenfrequencies


def wave_coefficients(n: int = 7) -> np.ndarray:
    """P_1..P_{n-1} of Eq. 17 from Eq. 18 with the n-particle eigenvalues (Table II).

    Eq. 18: sum_k (-1)^(k+1) (j pi/n)^(2k) P_k = lambda_j^2, j = 1..n-1, solved exactly.
    """
    q = np.arange(1, n) * np.pi / n
    k = np.arange(1, n)
    a = (-1.0) ** (k + 1) * q[:, None] ** (2 * k[None, :])
    return np.linalg.solve(a, eigenfrequencies(n)[1:] ** 2)


def laplacian_taylor(terms: int) -> np.ndarray:
    """Taylor coefficients of the discrete Laplacian's symbol 4 sin^2(q/2) = sum (-1)^(k+1) c_k q^(2k).

    c_k = 2 / (2k)!: 1, 1/12, 1/360, 1/20160, ... (the HSJ expansion behind Eq. 19).
    """
    return np.array([2.0 / factorial(2 * k) for k in range(1, terms + 1)])


def dispersion_eq19(q):
    """omega(q)^2 of the truncated wave equation Eq. 19: q^2 - q^4/12."""
    q = np.asarray(q, float)
    return q**2 - q**4 * laplacian_taylor(2)[1]


def verlet_dispersion(q, omega_dt: float):
    """Frequency Omega(q) that velocity Verlet gives the harmonic chain (omega = 1).

    Each mode of omega(q) = 2 sin(q/2) is a Verlet oscillator, whose discrete frequency
    obeys sin(Omega dt/2) = (dt/2) omega(q).
    """
    q = np.asarray(q, float)
    return 2.0 / omega_dt * np.arcsin(omega_dt * np.sin(q / 2.0))


def verlet_cubic_ratio(omega_dt: float) -> float:
    """beta(dt)/beta(0) in Omega = q - beta q^3 + O(q^5): 1 - (omega dt)^2.

    Series of verlet_dispersion: h sin(q/2) = h q/2 - h q^3/48 + ..., arcsin y = y + y^3/6,
    so Omega = q - q^3/24 + h^2 q^3/24 + O(q^5): beta(0) = 1/24, beta(h) = (1 - h^2)/24.
    """
    return 1.0 - omega_dt**2
