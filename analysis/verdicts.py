"""One verdict record per claim: the scenes' records, and for a law its limit.

A law's claim (Eqs. 33, 34, 38-41, Fig. 7's share: registry entries with ``limit``) is a
claim about x -> infinity.  Its record keeps the scene's fit over the paper's own range
as ``at_paper_range`` and takes its verdict from the limit (analysis.limits), measured
along the longest series the workflow has: the moving window when the config runs it,
the scene's full chains otherwise.  The tolerance is the printed rounding plus 3 sigma
of the limit; a coefficient whose limit cannot be estimated is not supported (fail).

Every record's ``note`` comes from one decision table (analysis.report.note).
"""

from __future__ import annotations

import numpy as np

from theory import registry

from . import limits
from .report import classify, law_variable, note, threshold_sentence


def _local(series, quantity: str, power: float):
    x, y, sy = (None if v is None else np.asarray(v, float) for v in series)
    if quantity == "exponent":
        return limits.local_exponents(x, y, sy)
    return limits.local_coefficients(x, y, power, sy)


def law_series(entry: dict, scene_record: dict, window: dict | None) -> dict:
    """The local series of one law at dt and 2 dt from each source: {"full": ..., "window": ...}."""
    lim = entry["limit"]
    power = registry.EXPONENTS[lim["power"]]
    out = {}
    sources = {"full": scene_record.get("series", {})}
    if window and lim["series"] in window.get("law_series", {}).get("dt", {}):
        sources["window"] = {sp: window["law_series"][sp][lim["series"]] for sp in ("dt", "2dt")}
    for name, per_spacing in sources.items():
        if per_spacing:
            out[name] = {
                sp: [
                    np.asarray(a).tolist() if a is not None else None
                    for a in _local(per_spacing[sp], lim["quantity"], power)
                ]
                for sp in per_spacing
            }
    return out


def law_record(scene_record: dict, window: dict | None) -> tuple[dict, dict]:
    """The law's verdict record and its figure data (local series, limit, crossings)."""
    entry = registry.claim(scene_record["claim"])
    local = law_series(entry, scene_record, window)
    source = "window" if "window" in local else "full"
    fine, coarse = (local[source][sp] for sp in ("dt", "2dt"))
    asym = limits.limit_with_dt(limits.extrapolate(*fine), limits.extrapolate(*coarse))
    printed, rnd = float(entry["printed"]), float(registry.rounding(entry))
    r = {k: v for k, v in scene_record.items() if k != "series"}
    r["at_paper_range"] = {
        "value": scene_record["simulation"],
        "uncertainty": 3 * scene_record["uncertainty"],
        "range": scene_record.get("fit_range", ""),
        "verdict": scene_record["verdict"],
        "tolerance": scene_record["tolerance"],
    }
    what = {"window": "the moving window", "full": "the full chains"}[source]
    if "value" in asym:
        value, sigma = asym["value"], asym["sigma"]
        r["asymptotic"] = {
            "value": value,
            "uncertainty": asym["uncertainty"],
            "sigma": sigma,
            "method": f"{asym['method']}, along {what}; one sigma of fit "
            f"{asym['sigma_fit']:.2g}, tail start {asym['sigma_range']:.2g} and dt "
            f"{asym['sigma_dt']:.2g}",
            "range": asym["range"],
            "source": source,
        }
        ok = abs(value - printed) <= rnd + limits.COVERAGE * sigma
    else:
        x_last, value = asym["last"]
        k = int(np.argmax(fine[0]))
        own = 0.0 if fine[2] is None else float(fine[2][k])
        sigma = float(np.hypot(abs(coarse[1][int(np.argmax(coarse[0]))] - value) / 3.0, own))
        trend = asym.get("trend_per_decade")
        r["asymptotic"] = {
            "not_extrapolable": asym["not_extrapolable"],
            "last": [x_last, value],
            "trend_per_decade": trend,
            "range": asym["range"],
            "source": source,
        }
        ok = False
    r["simulation"], r["uncertainty"] = float(value), float(sigma)
    r["difference"] = float(value - printed)
    r["tolerance"] = float(rnd + limits.COVERAGE * sigma)
    r["tolerance_reason"] = (
        f"printed rounding {rnd:g} plus 3 sigma of the limit (fit, tail start, dt)"
        if "value" in asym
        else f"printed rounding {rnd:g} plus 3 sigma of the last local value (dt, and its "
        f"own error); "
        f"no limit could be estimated, so the printed constant is not supported"
    )
    r["verdict"] = "pass" if ok else "fail"
    x, c = np.asarray(fine[0]), np.asarray(fine[1])
    r["printed_value_matches_at"] = limits.crossing(x, c, printed)
    if "hsj" in entry:
        r["hsj_matches_at"] = limits.crossing(x, c, entry["hsj"])
        r["hsj_inside"] = bool(abs(value - entry["hsj"]) <= r["tolerance"]) if "value" in asym else False
    figure = {
        "claim": entry["id"],
        "series": entry["limit"]["series"],
        "quantity": entry["limit"]["quantity"],
        "power": registry.EXPONENTS[entry["limit"]["power"]],
        "variable": law_variable(entry["limit"]["series"]),
        "local": local,
        "asymptotic": r["asymptotic"],
        "printed": printed,
        "hsj": entry.get("hsj"),
        "theory": r["theory"],
        "printed_value_matches_at": r["printed_value_matches_at"],
        "hsj_matches_at": r.get("hsj_matches_at"),
    }
    return r, figure


def final_records(scene_records: list[dict], window: dict | None = None) -> tuple[list[dict], list[dict]]:
    """verdicts.json (one record per claim) and the laws' figure data."""
    seen, records, figures = set(), [], []
    for sr in scene_records:
        if sr["claim"] in seen:
            raise ValueError(f"claim {sr['claim']} measured by two scenes")
        seen.add(sr["claim"])
        entry = registry.claim(sr["claim"])
        if "limit" in entry:
            r, fig = law_record(sr, window)
            figures.append(fig)
        else:
            r = {k: v for k, v in sr.items() if k != "series"}
        r["classes"] = classify(entry, r)
        r["note"] = note(entry, r)
        if "thresholds" in r:
            r["note"] += " " + threshold_sentence(r["thresholds"])
        records.append(r)
    return records, figures
