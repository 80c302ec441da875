"""The registries of the project's functions by name, and the decorators that fill them where each
function is defined: THEORY (every claim's theory function, from any module of theory/, which
theory.registry loads: registry.py, pulse.py, statements.py, hertz.py), and the registrar that the
observables and the scene figures use too (analysis.observables.measured)."""

from __future__ import annotations

#: Every claim's theory function by name (a claim's ``theory`` key), each registered where it is
#: defined: ``@exact_solution`` for the functions whose value is the exact solution of the lattice
#: chain (theory.exact's solve, or theory.modes' exact linear algebra: where one of them
#: contradicts a printed number, the contradiction rests on the exact solver), ``@model`` for those
#: that recompute the paper's model (its profile, pulse and wave equation, set beside the exact
#: chain where its figures do, Figs. 11 and 12).
THEORY: dict = {}
EXACT_SOLUTION: set = set()


def registrar(table: dict):
    """A decorator that files a function in ``table`` under its name, where it is defined: the one
    way the project's registries (theory functions, observables, figures) are filled."""

    def register(f):
        if f.__name__ in table:
            raise ValueError(f"{f.__name__} registered twice")
        table[f.__name__] = f
        return f

    return register


model = registrar(THEORY)


def exact_solution(f):
    """Register a theory function whose value is the chain's exact solution (EXACT_SOLUTION)."""
    EXACT_SOLUTION.add(f.__name__)
    return model(f)
