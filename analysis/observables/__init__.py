"""Stage 3, the observables.

Enters: a scene's runs (chain length n -> record of analysis.records.store.read_runs, in units of
v0 and 1/omega) and the scene's config.
Leaves: every claim's observable (named in theory/claims.toml) by name, in OBSERVABLES: a float, a
list, or a Measured value when it comes from a fit (its one-sigma fit error); and every scene
figure's function in FIGURE_FUNCTIONS where it sits beside them.  Each module of this package
registers its own with ``@observable`` and ``@scene_figure`` (measured.py) as it loads, and every
module here is loaded: short_chain.py (Secs. III-IV), pulse_reading.py (the travelling pulse and
the fly-off, Secs. VI-VII), hertz.py (contacts of any power, theory.hertz); a new kind's module
needs no line here.  window_sampler.py reads the pulse inside the moving window.  Imports stages
1-2 only.
"""

import importlib
import pkgutil

from analysis.observables.measured import FIGURE_FUNCTIONS, OBSERVABLES, Measured, ObservableError, value_of

_LOADED = tuple(importlib.import_module(f"{__name__}.{m.name}") for m in pkgutil.iter_modules(__path__))


def registering(modules) -> tuple:
    """Those of ``modules`` whose ``@observable`` or ``@scene_figure`` functions registered as they
    loaded (a module of figures alone included)."""
    mine = {f.__module__ for f in (*OBSERVABLES.values(), *FIGURE_FUNCTIONS.values())}
    return tuple(m for m in modules if m.__name__ in mine)


#: Where a kind's observables live, and its figures too when they sit beside them.
KIND_MODULES = registering(_LOADED)

__all__ = ["KIND_MODULES", "OBSERVABLES", "Measured", "ObservableError", "value_of"]
