"""The observables: every claim's observable (named in theory/claims.toml) by name, in
OBSERVABLES, once the modules that define them have loaded: analysis.short_chain (Secs. III-IV)
and analysis.pulse_reading (the travelling pulse and the fly-off, Secs. VI-VII), each function
registered with ``@observable`` (analysis.measured).  The window's sampler is
analysis.window_sampler and the laws' series analysis.series.

Each observable takes ``runs`` (chain length n -> record of analysis.store.read_runs, in units of
v0 and 1/omega) and ``scene``, the scene's config, and returns a float, a list, or a
:class:`Measured` when the value comes from a fit and has a fit uncertainty.
"""

from . import pulse_reading, short_chain  # noqa: F401 (their @observable functions register)
from .measured import OBSERVABLES, Measured, ObservableError, value_of

__all__ = ["OBSERVABLES", "Measured", "ObservableError", "value_of"]
