"""Verdicts: each claim's printed value against theory and against the simulation.

The simulation's error is estimated from the scene's two runs, at omega*dt and at
2*omega*dt: velocity Verlet's global error is C dt^2, so the fine run's error is
about (x_2dt - x_dt)/3 (Richardson).  At a contact event, though, C depends on where
the event falls between two steps, so the estimate of a single number can vanish by
accident (seen: 2e-7 for a velocity whose error is 2e-6).  The scene's largest
estimate over all its numbers (all O(1) in units of v0 and 1/omega) is therefore the
dt^2 error bound of each of them.  The tolerance of a verdict is the printed rounding
of the paper's number plus three times that bound.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from analysis.fitting import COVERAGE
from analysis.fitting.series import law_series
from analysis.judging import chord, scene_given
from analysis.judging.verdicts import paper_range_judgement, variant_judgement, verdict_record
from analysis.observables import OBSERVABLES, Measured, value_of
from analysis.observables.pulse_reading import EDGE_FRACTIONS, edge_coefficients
from analysis.records.identity import KEY, inputs_hash
from analysis.records.steps import COARSE, FINE, richardson, richardson_error
from analysis.records.store import records_of
from theory import pulse, registry


def _num(x):
    return np.asarray(x, dtype=float)


def every_other_frame(run: dict) -> dict:
    """The run as if its frames came twice as far apart (the last frame kept)."""
    keep = np.unique(np.r_[np.arange(0, run["time"].size, 2), run["time"].size - 1])
    return {**run, **{k: run[k][keep] for k in ("time", "displacement", "velocity")}}


def sampling_error(value, value_sparse) -> np.ndarray:
    """Error of a frame-read value from its frame interval: |x(h) - x(2h)|, the difference when
    every other frame is dropped (a bound for any interpolation order)."""
    return np.abs(_num(value_sparse) - _num(value))


def tolerance_words(entry: dict) -> str:
    """What a tolerance starts from: the printed rounding, or the bound a relation's words are read
    as (an inequality has none: the value must clear the threshold by its 3 sigma)."""
    rel = entry.get("relation")
    if rel is None:
        return "printed rounding"
    if rel["kind"] == "within":
        return f"the bound {rel['bound']:g} the words are read as"
    return f"{registry.relation_words(entry)} with a margin of 0"


def arguments_off_the_claim(entry: dict, given: dict) -> dict:
    """{argument: [the scene's value, the claim's]} of each argument the scene hands theory
    (``scene_args``) that is not the one the claim is about (``args``: the paper's Hertz exponent
    3/2; Fig. 12's chains, of which a list is covered by any list that holds them all): a record of
    such a scene judges the statement elsewhere than the paper makes it, and says so (its ``at``,
    and its note's first words)."""

    def covers(ours, its) -> bool:
        if isinstance(ours, list) and isinstance(its, list):
            return {float(x) for x in its} <= {float(x) for x in ours}
        return ours == its

    return {
        arg: [given[what], entry["args"][arg]]
        for arg, what in entry.get("scene_args", {}).items()
        if arg in entry.get("args", {}) and not covers(given.get(what), entry["args"][arg])
    }


def scene_record(
    entry: dict,
    theory,
    sim,
    sim_coarse,
    cost: dict,
    error_bound: float | None = None,
    sampling=0.0,
    scene=None,
    continuum=None,
    **fields,
) -> dict:
    """One verdict record of a scene (the fields of verdicts.json, README), built by
    analysis.judging.verdicts.verdict_record from the numbers computed here: the value at dt, its one sigma.

    ``sim`` and ``sim_coarse`` are values or Measured fits.  ``error_bound``: the scene's
    dt^2 error bound for unfitted numbers; a fitted value uses its own Richardson
    estimate combined in quadrature with the fit's one-sigma error.  ``scene``: the scene that
    measured it (default: the claim's kind, the config's scene of that name).  ``continuum``: the
    continuum's value where the claim names one (``continuum``), set beside like ``hsj``.
    ``fields``: more of the record, as they are (``at``: arguments_off_the_claim).
    """
    fit = sim if isinstance(sim, Measured) else None
    s, sc = _num(value_of(sim)), _num(value_of(sim_coarse))
    own = richardson_error(s, sc)
    if fit is not None or error_bound is None:
        dt_err = float(own.max())
    else:
        dt_err = error_bound
    sigma = fit.sigma if fit is not None else 0.0
    sampling = float(np.max(sampling))
    uncertainty = np.full(own.shape, float(np.sqrt(dt_err**2 + sigma**2 + sampling**2)))
    reason = (
        tolerance_words(entry) + f" plus {COVERAGE:g} x the uncertainty: the dt^2 error "
        f"(Richardson, |x(2dt) - x(dt)|/3"
        + (", the scene's largest" if fit is None and error_bound is not None else "")
        + ")"
        + (f" with the fit's one-sigma error {sigma:.2g} in quadrature" if fit else "")
        + (f" and the frame sampling error {sampling:.2g} (every other frame dropped)" if sampling else "")
    )
    if fit is None:
        more = {"simulation_extrapolated": _num(richardson(s, sc)).tolist()}
    else:
        more = {"fit_range": fit.fit_range}
    return verdict_record(
        entry,
        s,
        uncertainty,
        theory=theory,
        scene=scene or entry["scene"],
        judged_by="lammps",
        reason=reason,
        simulation_2dt=_num(sc).tolist(),
        cost=cost,
        continuum=continuum,
        **more,
        **fields,
    )


def measured_claims(kind: str) -> list[dict]:
    """The registry claims a scene of this ``kind`` measures, in registry order."""
    return [e for e in registry.claims() if e.get("scene") == kind and "observable" in e]


def claim_theory(entry: dict, given: dict) -> dict:
    """Theory's numbers for one claim a scene measures, as JSON values: its value (registry.compute
    at the arguments its ``scene_args`` take from ``given``), the continuum's where it names one, and
    for each quantity of its ``beside``, theory's and the continuum's values where the spec names them."""
    args = {arg: given[what] for arg, what in entry.get("scene_args", {}).items()}
    out = {"theory": _num(registry.compute(entry, **args)).tolist()}
    if "continuum" in entry:
        out["continuum"] = _num(registry.compute(entry, "continuum", **args)).tolist()
    if "beside" in entry:
        out["beside"] = [
            {
                k: _num(registry.THEORY[spec[k]](**{**entry.get("args", {}), **args, **spec.get("args", {})})).tolist()
                for k in ("theory", "continuum")
                if k in spec
            }
            for spec in entry["beside"]
        ]
    return out


def scene_theory(kind: str, given: dict) -> dict:
    """{claim id: claim_theory} of every claim a scene of this ``kind`` measures: the numbers that
    depend on the config alone, which the theory job computes beside the runs (scene_theory.json),
    so that the comparison after them costs only the measurements."""
    return {e["id"]: claim_theory(e, given) for e in measured_claims(kind)}


class TheoryValuesError(RuntimeError):
    """scene_theory.json holds no theory values for a scene as its runs give it (scene_theory_problem)."""


def scene_theory_problem(content, scene: str, kind: str, given: dict) -> str:
    """Why scene_theory.json holds no theory values for ``scene`` (of ``kind``, handed ``given``,
    scene_given's), "" when it does: the scene missing, another kind or other arguments, or claims
    other than the registry's for the kind (an edited theory/claims.toml)."""
    entry = (content.get("scenes") or {}).get(scene) if isinstance(content, dict) else None
    if not isinstance(entry, dict):
        return f"no theory values for scene {scene}"
    if entry.get("kind") != kind or entry.get("given") != given:
        return f"the theory values of scene {scene} were computed for another kind or arguments than the config gives"
    got, want = sorted(entry.get("claims") or {}), sorted(e["id"] for e in measured_claims(kind))
    if got != want:
        odd = sorted(set(got) ^ set(want))
        return f"the theory values of scene {scene} differ in the claims {odd} from theory/claims.toml's"
    return ""


def compare_scene(
    kind: str,
    run_paths: list[Path],
    cost: dict | None = None,
    expect: dict | None = None,
    exact: dict | None = None,
    scene_name: str | None = None,
    theory: dict | None = None,
    primary: str | None = None,
) -> list[dict]:
    """Verdict records for every registry claim measured by a scene of this ``kind``, each naming
    the scene (``scene_name``, default the kind: the config's scene of that name).  ``primary``:
    for a variant scene, its kind's scene whose records verdicts.json holds; a variant's record of a
    claim that is no law then names its judgement as the variant's (``variant_judgement``).

    ``run_paths``: the scene's records files at both spacings (dt and 2dt), every chain length;
    ``expect``: their provenance ({path: {group: inputs_sha256}}, analysis.records.store.check_provenance).
    The claims the chord law judges at finite N (analysis.judging.chord) carry what it needs: the count's
    record the exact solver's counts (``exact_counts``), Fig. 12's the fly-off velocities of LAMMPS
    and of the exact solver at every N (``flyoff``; analysis.judging.chord.flyoff_record).  ``exact``: the
    exact chains' final velocities, {N: v} (the exact_chains job's; analysis.judging.chord.exact_chain_lengths
    says which), else the chains are solved here.  ``theory``: the theory job's scene_theory.json,
    whose values for this scene are used when they were computed for its runs' arguments
    (TheoryValuesError otherwise); without it they are computed here.
    """
    runs = {FINE: {}, COARSE: {}}
    cost = cost or {"loop_s": 0.0, "atom_steps": 0}
    scene = None  # the scene's config, as its records carry it
    for rec in records_of(run_paths, expect):
        meta = rec["attrs"]
        runs[meta["spacing"]][int(meta["scene"]["n"])] = rec
        cost["loop_s"] += meta["cost"]["loop_s"]
        cost["atom_steps"] += meta["cost"]["atom_steps"]
        if meta["spacing"] == FINE:
            scene = meta["scene"]
    entries = measured_claims(kind)
    if exact is not None:
        missing = sorted(set(chord.exact_chain_lengths(entries, runs[FINE])) - set(exact))
        if missing:
            raise chord.ExactChainsError(f"the exact chains handed to scene {kind} lack N = {missing}")
    measured = []
    for e in entries:
        measure = OBSERVABLES[e["observable"]]
        args = e.get("obs_args", {})
        measured.append((measure(runs[FINE], scene, **args), measure(runs[COARSE], scene, **args)))
    plain = [richardson_error(value_of(a), value_of(b)).max() for a, b in measured if not isinstance(a, Measured)]
    bound = float(max(plain)) if plain else None
    sparse = {n: every_other_frame(rec) for n, rec in runs[FINE].items()}
    name = scene_name or kind
    given = scene_given(runs[FINE], scene)
    if theory is None:
        theory = scene_theory(kind, {**given, "exact_chains": exact})
    elif why := scene_theory_problem(theory, name, kind, given):
        raise TheoryValuesError(why)
    else:
        theory = theory["scenes"][name]["claims"]
    records = []
    for e, (a, b) in zip(entries, measured):
        samp = 0.0
        if not isinstance(a, Measured) and "frame_interval" in scene:
            samp = sampling_error(value_of(a), OBSERVABLES[e["observable"]](sparse, scene, **e.get("obs_args", {})))
        th = theory[e["id"]]
        r = scene_record(
            e,
            th["theory"],
            a,
            b,
            dict(cost),
            error_bound=bound,
            sampling=samp,
            scene=name,
            continuum=th.get("continuum"),
            **({"at": off} if (off := arguments_off_the_claim(e, given)) else {}),
        )
        if "limit" in e:
            r["series"] = {
                sp: [
                    np.asarray(v).tolist() if v is not None else None
                    for v in law_series(e["limit"]["series"], runs[sp], scene)
                ]
                for sp in runs
            }
        if e["observable"] in ("front_coefficient", "rear_coefficient"):
            r["thresholds"] = edge_thresholds(e, runs, scene)
        if "beside" in e:
            r["beside"] = [
                beside_record(spec, models, runs, sparse, scene) for spec, models in zip(e["beside"], th["beside"])
            ]
            if "continuum" not in r and "continuum" in r["beside"][0]:  # the first quantity's, and its judgement
                r["continuum"] = r["beside"][0]["continuum"]
                r["continuum_inside"] = r["beside"][0]["continuum_inside"]
        if e.get("similarity") == "chord_counts":
            r["exact_counts"] = chord.exact_counts(runs[FINE], exact)
        if e.get("similarity") == "chord_velocities":
            r["flyoff"] = chord.flyoff_record(runs[FINE], exact)
        if expect is not None:
            r[KEY] = inputs_hash(expect)
        if "limit" in e:
            r = paper_range_judgement(r)
        elif primary is not None:
            r = variant_judgement(r, primary)
        records.append(r)
    return records


def beside_record(spec: dict, models: dict, runs: dict, sparse: dict, scene: dict) -> dict:
    """One of the further quantities a claim's ``beside`` names (the solitary wave's speed
    coefficient, its profile's widths, the striker's impact): the simulation at dt with its one sigma
    (fit, Richardson and the frame sampling, the change when every other frame is dropped, in
    quadrature), theory's value and, where the spec names one, the continuum's (Nesterenko's
    long-wave wave), ``models`` (claim_theory's for the spec), and whether each lies within the
    simulation's 3 sigma (every element of a list)."""
    own = spec.get("args", {})
    fine, coarse, thin = (OBSERVABLES[spec["observable"]](r, scene, **own) for r in (runs[FINE], runs[COARSE], sparse))
    value = np.asarray(fine.value, float)
    sigma = np.sqrt(
        np.asarray(fine.sigma, float) ** 2
        + richardson_error(value, coarse.value) ** 2
        + sampling_error(value, thin.value) ** 2
    )
    out = {
        "quantity": spec["quantity"],
        "simulation": _num(value).tolist(),
        "simulation_2dt": _num(coarse.value).tolist(),
        "uncertainty": _num(sigma).tolist(),
        "range": fine.fit_range,
    }
    # theory: the discrete model's value; continuum (where there is one): the long-wave value beside it
    for k, model in models.items():
        out[k] = model
        out[f"{k}_inside"] = bool(np.all(np.abs(value - np.asarray(model, float)) <= COVERAGE * sigma))
    return out


def edge_thresholds(entry: dict, runs: dict, scene: dict) -> list[dict]:
    """The edge coefficient of Eq. 34 read at each crest fraction, in the simulation (dt, with
    the 2 dt run's Richardson error) and in theory (the same definition applied to g)."""
    side = "front" if entry["observable"] == "front_coefficient" else "rear"
    fine, coarse = (edge_coefficients(runs[sp], scene, side) for sp in (FINE, COARSE))
    out = []
    for f, a, b in zip(EDGE_FRACTIONS, fine, coarse):
        sigma = float(np.hypot(a.sigma, richardson_error(a.value, b.value)))
        th = pulse.edge_coefficient(f, side)
        out.append(
            {
                "fraction": f,
                "simulation": a.value,
                "uncertainty": sigma,
                "theory": th,
                "differs": bool(abs(a.value - th) > COVERAGE * sigma),
            }
        )
    return out
