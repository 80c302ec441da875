"""The report: a verdict table first, then one section per scene with its figures and cost."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .compare import write_json


def _short(x, digits=5):
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return f"{float(a):.{digits}g}"
    return "[" + ", ".join(f"{y:.{digits - 1}g}" for y in a) + "]"


def _maxabs(x):
    return float(np.max(np.abs(np.asarray(x, dtype=float))))


def theory_table() -> list[str]:
    """Every registry claim: the printed value against the value theory recomputes."""
    from theory import registry

    lines = ["", "## Theory against the paper (every claim of the registry)", "",
             "Recomputed from first principles by `theory/` (exact solver, modes, profile, laws); "
             "`differs` means beyond the printed precision.", "",
             "| claim | where | printed | theory | HSJ | agrees |", "|---|---|---|---|---|---|"]
    for entry in registry.claims():
        value = registry.compute(entry)
        lines.append(f"| {entry['id']} | {entry['where']} | {_short(entry['printed'])} | {_short(value, 7)} | "
                     f"{entry.get('hsj', '')} | {'yes' if registry.agrees(entry, value) else '**differs**'} |")
    return lines


def build_report(verdict_files: list[Path], scene_dirs: dict[str, dict], out_json: Path,
                 out_md: Path, extra: list[str] = ()) -> list[dict]:
    """Merge per-scene verdicts into verdicts.json and write report.md."""
    records = []
    for f in verdict_files:
        records += json.loads(Path(f).read_text())
    lines = ["# Granular-chain pulse validation: report", "",
             "One verdict per claim: `pass` when the LAMMPS simulation supports the paper's printed "
             "value within the tolerance: the printed rounding plus 3 x the uncertainty (the dt^2 error "
             "measured from runs at dt and 2 dt and, for fitted laws, the fit's error and its drift over "
             "the fit range; each record in verdicts.json names its fit range).", "",
             "| claim | scene | paper | theory | simulation | max abs diff | tolerance | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    for r in records:
        lines.append(f"| {r['claim']} | {r['scene']} | {_short(r['paper'])} | {_short(r['theory'], 7)} | "
                     f"{_short(r['simulation'], 7)} | {_maxabs(r['difference']):.2g} | "
                     f"{_maxabs(r['tolerance']):.2g} | **{r['verdict']}** |")
    lines += ["", "## Findings", ""]
    for r in records:
        lines.append(f"- `{r['claim']}` ({r['verdict']}): {r['note']}")
    lines += list(extra)
    lines += theory_table()
    for scene, info in scene_dirs.items():
        lines += ["", f"## Scene `{scene}`", "", info.get("why", "").strip(), ""]
        cost = next((r["cost"] for r in records if r["scene"] == scene), None)
        if cost:
            lines.append(f"Cost: {cost['wall_s']:.3g} s wall in LAMMPS, {cost['atom_steps']:.3g} atom-steps "
                         f"(runs at omega*dt and 2*omega*dt).")
            lines.append("")
        for fig in info.get("figures", []):
            lines.append(f"![{Path(fig).stem}]({fig})")
            lines.append("")
    write_json(out_json, records)
    Path(out_md).write_text("\n".join(lines) + "\n")
    return records
