"""Stage 3, the observables.

Enters: a scene's runs (chain length n -> record of analysis.records.store.read_runs, in units of
v0 and 1/omega) and the scene's config.
Leaves: every claim's observable (named in theory/claims.toml) by name, in OBSERVABLES: a float, a
list, or a Measured value when it comes from a fit (its one-sigma fit error); and every scene
figure's function in FIGURE_FUNCTIONS where it sits beside them.  short_chain.py (Secs. III-IV) and
pulse_reading.py (the travelling pulse and the fly-off, Secs. VI-VII) register theirs with
``@observable`` (measured.py); window_sampler.py reads the pulse inside the moving window.  Imports
stages 1-2 only.
"""

from analysis.observables import pulse_reading, short_chain
from analysis.observables.measured import OBSERVABLES, Measured, ObservableError, value_of

#: The modules whose ``@observable`` (and ``@scene_figure``) functions register as they load: where
#: a kind's observables live, and its figures too when they sit beside them.
KIND_MODULES = (short_chain, pulse_reading)

__all__ = ["KIND_MODULES", "OBSERVABLES", "Measured", "ObservableError", "value_of"]
