"""The contact laws F = k delta^alpha a scene may ask for (Sec. II): the one home of the exponents'
range, read by the config's schema (pipeline.scenes), the input generator's check
(lammps_inputs.__main__) and theory.hertz.  No import: the generator reads it without numpy."""

from __future__ import annotations

#: The paper's exponent: cylinders, the one-sided linear contact (harmonic/cut or a harmonic bond).
LINEAR = 1.0
#: The other exponents a contact may have, where theory.hertz computes the solitary wave: below 1.1
#: the wave is wider than 20 particles and its grid grows as 1/(alpha-1); above 4 the crest holds
#: nearly all of it.  3/2 is Hertz's spheres, 2 conical asperities.
ALPHA_RANGE = (1.1, 4.0)


def exponent_allowed(alpha) -> bool:
    """Whether a scene's contact exponent is the paper's 1 or inside ALPHA_RANGE (a number; NaN is not)."""
    lo, hi = ALPHA_RANGE
    return isinstance(alpha, int | float) and not isinstance(alpha, bool) and (alpha == LINEAR or lo <= alpha <= hi)


def exponent_range_words() -> str:
    """The allowed exponents in words, for a refusal: "1 or [1.1, 4]"."""
    lo, hi = ALPHA_RANGE
    return f"{LINEAR:g} or [{lo:g}, {hi:g}]"
