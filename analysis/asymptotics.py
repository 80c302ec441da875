"""Long-time laws from moving-window runs (analysis.window): Eqs. 33, 34, 39, 40, 41.

Inputs are window records (analysis.store.read_window) at omega*dt and 2*omega*dt: one
for the pulse to omega t = T and one per fly-off chain length N.  Each law is fitted

* with a free exponent over the whole range (omega t from 10, n from 10, all N): the
  exponent and coefficient with one-sigma errors that include the drift between the two
  halves of the range (observables.power_fit);
* with the theory's exponent over the last decade only, for the coefficient the paper
  prints (the laws are asymptotic);
* as a local exponent, a free fit over one decade sliding along the range, which shows
  whether and how fast the law approaches its exponent.

The coefficient fits become verdict records (analysis.compare.verdict) whose
uncertainty combines the fit error and the dt^2 error from the 2 dt run.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from theory import pulse, registry

from .compare import COVERAGE, verdict
from .observables import flyoff_velocities, power_fit, theory_profile

#: The fits start at omega t = 10 (the issue's range) and at particle 10.
FIRST_TIME = 10.0
FIRST_PARTICLE = 10


def pulse_series(samples: dict) -> dict:
    """Time series of the pulse laws from window samples (units of Eqs. 33, 34, 39)."""
    p = theory_profile()
    t = samples["time"]
    return {
        "time": t,
        "amplitude": samples["peak"] / p.crest[1],
        "width": (samples["front"] - samples["rear"]) / (p.front - p.rear),
        "front_offset": samples["front"] - p.crest[0] - t,
        "rear_offset": samples["rear"] - p.crest[0] - t,
        "wavelength": samples["front"] - samples["rear"],
        "momentum": samples["forward_momentum"],
        "equipartition": samples["energy_ratio"],
    }


#: name -> (series key, claim of the coefficient, claim of the exponent or None, theory exponent)
PULSE_LAWS = {
    "amplitude a(t)": ("amplitude", "pulse.amplitude_coefficient", "pulse.amplitude_exponent",
                       pulse.AMPLITUDE_EXPONENT),
    "width lambda(t)": ("width", "pulse.width_coefficient", "pulse.width_exponent", pulse.WIDTH_EXPONENT),
    "forward momentum K_f(t)": ("momentum", "pulse.momentum_coefficient", "pulse.momentum_exponent",
                                pulse.MOMENTUM_EXPONENT),
    # Eq. 34: the edges stand at x_max + omega t + c (omega t)^(1/3).
    "front n_f - x_max - omega t": ("front_offset", "pulse.front_coefficient", None, pulse.WIDTH_EXPONENT),
    "rear n_b - x_max - omega t": ("rear_offset", "pulse.rear_coefficient", None, pulse.WIDTH_EXPONENT),
    "wavelength n_f - n_b": ("wavelength", "pulse.wavelength_coefficient", None, pulse.WIDTH_EXPONENT),
}
def _decades(x, decade: float):
    """(geometric centre, selection) of windows one ``decade`` wide sliding by a quarter of it."""
    lx = np.log10(x)
    for s in np.arange(lx.min(), lx.max() - decade + 1e-9, decade / 4):
        sel = (lx >= s - 1e-9) & (lx <= s + decade + 1e-9)
        if sel.sum() >= 3:
            yield float(10 ** (s + decade / 2)), sel


def local_exponents(x, y, decade: float = 1.0) -> list[tuple[float, float, float]]:
    """(geometric centre, exponent, one-sigma) of free fits over ``decade`` sliding along x."""
    x, y = np.asarray(x, float), np.log10(np.abs(np.asarray(y, float)))
    out = []
    for centre, sel in _decades(x, decade):
        lx = np.log10(x[sel])
        if sel.sum() > 3:
            (p, _), cov = np.polyfit(lx, y[sel], 1, cov=True)
            sigma = float(np.sqrt(max(cov[0, 0], 0.0)))
        else:
            p, sigma = np.polyfit(lx, y[sel], 1)[0], 0.0
        out.append((centre, float(p), sigma))
    return out


def local_coefficients(x, y, exponent: float, decade: float = 1.0) -> list[tuple[float, float]]:
    """(geometric centre, coefficient) of fits with the theory's exponent over sliding decades."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    return [(centre, float(np.sign(y[sel][0]) * np.exp(np.mean(np.log(np.abs(y[sel])) - exponent * np.log(x[sel])))))
            for centre, sel in _decades(x, decade)]


def extrapolate(local: list) -> dict | None:
    """c(x) = c_inf + b x^-gamma fitted to the local coefficients of the last three decades:
    the coefficient the law tends to, with its one-sigma error (None when it does not fit)."""
    from scipy.optimize import curve_fit

    xs, cs = (np.array(a) for a in zip(*local)) if local else (np.array([]), np.array([]))
    sel = xs >= xs.max() / 1000 if xs.size else xs
    if sel.sum() < 5:
        return None
    x, c = xs[sel], cs[sel]
    try:
        p, cov = curve_fit(lambda x, ci, b, g: ci + b * (x / x[0]) ** -g, x, c, p0=[c[-1], c[0] - c[-1], 0.5],
                           maxfev=20000)
    except (RuntimeError, ValueError):
        return None
    err = np.sqrt(np.diag(cov))
    if not np.all(np.isfinite(err)) or p[2] <= 0:
        return None
    return {"c_inf": float(p[0]), "sigma": float(err[0]), "gamma": float(p[2]), "range": f"{x[0]:.3g}..{x[-1]:.3g}"}


def approach(local: list, exponent: float) -> dict:
    """How the local exponent approaches the theory's: its deviation at the first and last
    windows and the rate gamma of |deviation| ~ x^-gamma over the last two decades (only
    when the deviation keeps one sign there; otherwise it is noise around the exponent)."""
    xs = np.array([c for c, _, _ in local])
    dev = np.array([p - exponent for _, p, _ in local])
    res = {"first": [float(xs[0]), float(dev[0])], "last": [float(xs[-1]), float(dev[-1])]}
    sel = xs >= xs[-1] / 100
    if sel.sum() >= 3 and (np.all(dev[sel] > 0) or np.all(dev[sel] < 0)):
        res["rate"] = float(-np.polyfit(np.log(xs[sel]), np.log(np.abs(dev[sel])), 1)[0])
    return res


def _last_decade(x, y, exponent):
    x, y = np.asarray(x, float), np.asarray(y, float)
    sel = x >= x.max() / 10 * (1 - 1e-9)
    c, _ = power_fit(x[sel], y[sel], exponent)
    return c


def _law(name, x, y, y2, x2, claim_c, claim_p, exponent, cost, what):
    """Fits of one power law at dt (x, y) and 2 dt (x2, y2) and their verdict records."""
    c_free, p_free = power_fit(x, y)
    p_free2 = power_fit(x2, y2)[1]
    coef, coef2 = _last_decade(x, y, exponent), _last_decade(x2, y2, exponent)
    loc = local_exponents(x, y)
    loc_c = local_coefficients(x, y, exponent)
    law = {"law": name, "variable": what, "range": p_free.fit_range, "theory_exponent": exponent,
           "exponent": [p_free.value, p_free.sigma], "coefficient_free": [c_free.value, c_free.sigma],
           "coefficient": [coef.value, coef.sigma], "coefficient_range": coef.fit_range,
           "local_exponents": loc, "approach": approach(loc, exponent) if loc else {},
           "local_coefficients": loc_c, "extrapolated": extrapolate(loc_c)}
    records = []
    if claim_c:
        records.append(_record(claim_c, coef, coef2, cost, law["extrapolated"]))
    if claim_p:
        records.append(_record(claim_p, p_free, p_free2, cost))
    return law, records


def _record(claim_id, m, m2, cost, extrapolated=None):
    entry = registry.claim(claim_id)
    r = verdict(dict(entry, scene="window"), registry.compute(entry), m, m2, cost)
    r["statement"] = statement(entry, r, entry.get("hsj"))
    if extrapolated:
        r["extrapolated"] = extrapolated
        e = extrapolated
        near = []
        for who, val in (("the paper's", entry["printed"]), ("Hinch and Saint-Jean's", entry.get("hsj"))):
            if val is not None:
                inside = abs(val - e["c_inf"]) <= COVERAGE * e["sigma"] + float(registry.rounding(entry))
                near.append(f"{who} {val:g} {'inside' if inside else 'outside'}")
        r["statement"] += (f" The coefficient per decade drifts as c_inf + b x^-{e['gamma']:.2f} over "
                           f"{e['range']}; extrapolated, c_inf = {e['c_inf']:.5g} +- {COVERAGE * e['sigma']:.2g} "
                           f"(3 sigma, fit error only): {', '.join(near)}.")
    return r


def statement(entry, r, hsj) -> str:
    """Plain words: is the paper's (and Hinch and Saint-Jean's) value supported or contradicted?"""
    sim, unc, tol, th, diff = (float(np.ravel(r[k])[0]) for k in
                               ("simulation", "uncertainty", "tolerance", "theory", "difference"))
    words = [f"long runs give {sim:.5g} +- {COVERAGE * unc:.2g} ({COVERAGE:g} sigma; fit range {r.get('fit_range', '')})",
             f"the paper's {entry['printed']:g} is {'supported' if r['verdict'] == 'pass' else 'contradicted'}"
             f" (difference {diff:.3g}, tolerance {tol:.2g})",
             f"the theory's {th:.5g} is {'supported' if abs(sim - th) <= COVERAGE * unc else 'contradicted'}"]
    if hsj is not None:
        words.append(f"Hinch and Saint-Jean's {hsj:g} is {'supported' if r['hsj_inside'] else 'contradicted'}")
    return "; ".join(words) + "."


def _cost(*recs) -> dict:
    return {"wall_s": float(sum(r["attrs"]["cost"]["wall_s"] for r in recs)),
            "atom_steps": int(sum(r["attrs"]["cost"]["atom_steps"] for r in recs))}


def analyse(pulse_runs: dict, flyoff_runs: dict) -> dict:
    """pulse_runs: spacing -> window record; flyoff_runs: spacing -> {N: record}."""
    laws, records = [], []
    fine, coarse = pulse_runs["dt"], pulse_runs["2dt"]
    cost = _cost(fine, coarse)
    s, s2 = pulse_series(fine["samples"]), pulse_series(coarse["samples"])
    k, k2 = s["time"] >= FIRST_TIME, s2["time"] >= FIRST_TIME
    for name, (key, cc, cp, e) in PULSE_LAWS.items():
        law, recs = _law(name, s["time"][k], s[key][k], s2[key][k2], s2["time"][k2], cc, cp, e, cost, "omega t")
        laws.append(law)
        records += recs
    eq = s["equipartition"][s["time"] >= s["time"].max() / 10]
    laws.append({"law": "equipartition KE/PE", "variable": "omega t",
                 "coefficient": [float(eq.mean()), float(eq.std())], "theory": pulse.equipartition_ratio(1e3)})
    # v(n), Eq. 40: the retired particles' final velocities.
    v, v2 = fine["rebound"]["velocity"], coarse["rebound"]["velocity"]
    m = min(v.size, v2.size)
    n = np.arange(1, m + 1)
    sel = n >= FIRST_PARTICLE
    law, recs = _law("rebound velocity v(n)", n[sel], v[:m][sel], v2[:m][sel], n[sel], "rebound.coefficient",
                     "rebound.exponent", pulse.REBOUND_EXPONENT, cost, "n")
    laws.append(law)
    records += recs
    # Fly-off, Eq. 41 and Sec. VII.
    flyoff = {}
    if flyoff_runs.get("dt"):
        fcost = _cost(*flyoff_runs["dt"].values(), *flyoff_runs["2dt"].values())
        ns = sorted(flyoff_runs["dt"])
        series = {}
        for sp in ("dt", "2dt"):
            counts, ends = [], []
            for N in ns:
                fin = flyoff_runs[sp][N]["final"]
                run = {"velocity": fin["velocity"][None, :], "displacement": fin["displacement"][None, :],
                       "time": np.array([flyoff_runs[sp][N]["attrs"]["omega_t"]])}
                fly = flyoff_velocities(run)
                counts.append(fly.size)
                ends.append(fly[-1])
            series[sp] = (np.array(counts, float), np.array(ends))
        for name, idx, cc, e in (("fly-off count", 0, "flyoff.count_coefficient", pulse.FLYOFF_EXPONENT),
                                 ("end velocity v(N)", 1, "flyoff.end_velocity_coefficient",
                                  pulse.AMPLITUDE_EXPONENT)):
            y, y2 = series["dt"][idx], series["2dt"][idx]
            c, p = power_fit(ns, y)
            cf, cf2 = power_fit(ns, y, e)[0], power_fit(ns, y2, e)[0]
            law = {"law": name, "variable": "N", "range": p.fit_range, "theory_exponent": e,
                   "exponent": [p.value, p.sigma], "coefficient_free": [c.value, c.sigma],
                   "coefficient": [cf.value, cf.sigma], "coefficient_range": cf.fit_range,
                   "series": [ns, y.tolist()]}
            laws.append(law)
            rec = _record(cc, cf, cf2, fcost)
            inside = abs(p.value - e) <= COVERAGE * p.sigma
            rec["statement"] += (f" The free fit over N = {ns[0]}..{ns[-1]} gives the exponent {p.value:.4f} +- "
                                 f"{COVERAGE * p.sigma:.2g} (3 sigma): the theory's {e:.4f} is "
                                 f"{'supported' if inside else 'contradicted'}.")
            records.append(rec)
        flyoff = {"cost": fcost}
    return {"laws": laws, "records": records, "cost": cost, "flyoff": flyoff,
            "series": {key: s[key].tolist() for key in s}, "rebound": v.tolist(),
            "verlet_bias": verlet_bias(records, fine["attrs"]["args"]["omega_dt"]),
            "window": {key: fine["attrs"].get(key) for key in ("atoms_max", "max_swap_ratio", "approaching_retired",
                                                               "swap_tolerance", "recontacts_neglected")}
            | {"tolerance": fine["attrs"]["args"]["tolerance"], "omega_dt": fine["attrs"]["args"]["omega_dt"],
               "omega_t": fine["attrs"]["omega_t"], "retired": int(v.size)}}


#: Claims whose coefficient scales as beta^power through the dispersion (theory.pulse).
BETA_POWERS = {"pulse.amplitude_coefficient": pulse.AMPLITUDE_EXPONENT, "pulse.width_coefficient": pulse.WIDTH_EXPONENT,
               "pulse.momentum_coefficient": pulse.MOMENTUM_EXPONENT, "rebound.coefficient": pulse.MOMENTUM_EXPONENT}


def verlet_bias(records: list, omega_dt: float) -> list[dict]:
    """Each coefficient's change from omega*dt to 2*omega*dt against the dispersion estimate
    (1 - (2h)^2)^p / (1 - h^2)^p - 1 of theory.pulse.verlet_dispersion_bias."""
    out = []
    for r in records:
        if r["claim"] in BETA_POWERS:
            p = BETA_POWERS[r["claim"]]
            est = (1 + pulse.verlet_dispersion_bias(2 * omega_dt, p)) / (1 + pulse.verlet_dispersion_bias(omega_dt, p)) - 1
            out.append({"claim": r["claim"], "measured": r["simulation_2dt"] / r["simulation"] - 1, "dispersion": est})
    return out


def read_runs(paths: list[Path]) -> tuple[dict, dict]:
    from .store import read_window

    pulse_runs, flyoff_runs = {}, {"dt": {}, "2dt": {}}
    for p in paths:
        rec = read_window(p)
        a = rec["attrs"]
        if a["case"] == "pulse":
            pulse_runs[a["spacing"]] = rec
        else:
            flyoff_runs[a["spacing"]][int(a["n_max"])] = rec
    return pulse_runs, flyoff_runs


def _accuracy(w: dict | None) -> list[str]:
    """What the window itself leaves out, in the report's words."""
    if not w:
        return []
    return [f"The window to omega t = {w['omega_t']:g} at omega*dt = {w['omega_dt']:g} held at most "
            f"{w['atoms_max']} particles and retired {w['retired']}; it leaves out the precursor below "
            f"{w['tolerance']:g} of the crest, and {w['approaching_retired']} retired pairs still close slowly "
            f"(at most {w['max_swap_ratio']:.2g} of their speed, allowed {w['swap_tolerance']:.2g}: Verlet's "
            f"scatter), whose meeting would exchange two neighbours' records; "
            f"{w['recontacts_neglected']} such meetings happened at the window's back.", ""]


def summary_lines(result: dict) -> list[str]:
    """The report's section on the long-time laws."""
    lines = ["", "## Long times: the moving window (Eqs. 33, 34, 39-41)", "", result.get("why", "").strip(), "",
             f"Cost: pulse {result['cost']['wall_s']:.3g} s, {result['cost']['atom_steps']:.3g} atom-steps"
             + (f"; fly-off {result['flyoff']['cost']['wall_s']:.3g} s, "
                f"{result['flyoff']['cost']['atom_steps']:.3g} atom-steps" if result["flyoff"] else "")
             + " (runs at omega*dt and 2*omega*dt).", ""] + _accuracy(result.get("window")) + [
             "| claim | paper | HSJ | theory | long runs | 3 sigma | fit range | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    for r in result["records"]:
        lines.append(f"| {r['claim']} | {r['paper']:.5g} | {r.get('hsj', '')} | {r['theory']:.5g} | "
                     f"{r['simulation']:.5g} | {COVERAGE * r['uncertainty']:.2g} | {r.get('fit_range', '')} | "
                     f"**{r['verdict']}** |")
    lines += ["", "Free power-law fits over the whole range and the approach of the local exponent "
              "(a free fit over one decade) to the theory's:", "",
              "| law | range | exponent | theory | local exponent - theory: first | last | rate |",
              "|---|---|---|---|---|---|---|"]
    for law in result["laws"]:
        if "exponent" not in law:
            continue
        ap = law.get("approach", {})
        first = f"{ap['first'][1]:+.4f} at {ap['first'][0]:.3g}" if ap else ""
        last = f"{ap['last'][1]:+.4f} at {ap['last'][0]:.3g}" if ap else ""
        rate = ("" if "rate" not in ap else f"falls as x^-{ap['rate']:.2f}" if ap["rate"] > 0.1
                else "does not fall")
        lines.append(f"| {law['law']} | {law['range']} | {law['exponent'][0]:.4f} +- {law['exponent'][1]:.2g} | "
                     f"{law['theory_exponent']:.4f} | {first} | {last} | {rate} |")
    lines += ["", f"Verlet's bias: each coefficient at 2 omega*dt against omega*dt, and the dispersion "
              "estimate (1 - (2h)^2)^p / (1 - h^2)^p - 1 for a law that depends on beta t as (beta t)^p "
              "(theory.pulse.verlet_dispersion_bias).  The exponents carry no such bias.", "",
              "| coefficient | measured | dispersion alone |", "|---|---|---|"]
    for b in result.get("verlet_bias", []):
        lines.append(f"| {b['claim']} | {b['measured']:+.3g} | {b['dispersion']:+.3g} |")
    lines += ["", "Statements:", ""]
    for r in result["records"]:
        lines.append(f"- `{r['claim']}`: {r['statement']}")
    return lines
