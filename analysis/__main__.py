"""Command line of the analysis stages, one sub-command per Snakemake rule.

    python -m analysis store DIR...              dump + log -> DIR/run.h5, each
    python -m analysis compare SCENE OUT RUN.h5...
    python -m analysis plot SCENE OUTDIR RUN.h5...
    python -m analysis report OUT_JSON OUT_MD SCENE_JSON... -- VERDICTS...
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def _wall_seconds(bench: Path) -> float | None:
    """The 's' column of a Snakemake benchmark file, when there is one."""
    if not bench.exists():
        return None
    head, row = bench.read_text().splitlines()[:2]
    return float(row.split("\t")[head.split("\t").index("s")])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m analysis")
    sub = p.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("store", help="read each run directory's dump into its run.h5")
    s.add_argument("rundirs", type=Path, nargs="+")
    c = sub.add_parser("compare", help="verdicts of one scene")
    c.add_argument("scene")
    c.add_argument("out", type=Path)
    c.add_argument("runs", type=Path, nargs="+", help="run.h5 of every chain length and spacing")
    f = sub.add_parser("plot", help="the figures of one scene")
    f.add_argument("scene")
    f.add_argument("outdir", type=Path)
    f.add_argument("runs", type=Path, nargs="+", help="run.h5 of every chain length (spacing dt)")
    r = sub.add_parser("report", help="verdicts.json and report.md")
    r.add_argument("out_json", type=Path)
    r.add_argument("out_md", type=Path)
    r.add_argument("--scenes", type=Path, nargs="+", required=True, help="scene.json of each scene")
    r.add_argument("--verdicts", type=Path, nargs="+", required=True)
    r.add_argument("--figures", nargs="*", default=[], help="figure paths relative to the report")
    r.add_argument("--tradeoff", type=Path, help="tradeoff.json, for the speed-against-accuracy section")
    r.add_argument("--presets", type=json.loads, default={}, help="the config's presets, as JSON")
    t = sub.add_parser("tradeoff", help="tradeoff.json and tradeoff.png")
    t.add_argument("out_json", type=Path)
    t.add_argument("out_png", type=Path)
    t.add_argument("--cases", nargs="+", required=True, help="CASE=PARTICLES")
    t.add_argument("--runs", type=Path, nargs="+", required=True)
    a = p.parse_args(argv)

    if a.cmd == "store":
        from .store import store_run

        for d in a.rundirs:
            meta = json.loads((d / "scene.json").read_text())
            dump = next(p for p in (d / "chain.bin", d / "chain.dump") if p.exists())
            store_run(dump, d / "lammps.log", d / "chain.in", meta["name"], meta["scene"],
                      meta["config_sha256"], d / "run.h5", wall_s=_wall_seconds(d / "benchmark.tsv"),
                      spacing=meta["spacing"])
    elif a.cmd == "compare":
        from .compare import compare_scene, write_json

        write_json(a.out, compare_scene(a.scene, a.runs))
    elif a.cmd == "plot":
        from .plot import PLOTS

        PLOTS[a.scene](a.runs, a.outdir)
    elif a.cmd == "report":
        from .report import build_report

        scenes = {}
        for sj in a.scenes:
            meta = json.loads(sj.read_text())
            figs = [x for x in a.figures if x.startswith(meta["name"] + "/")]
            scenes[meta["name"]] = {"why": meta["scene"].get("why", ""), "figures": figs}
        extra = []
        if a.tradeoff:
            from .tradeoff import tradeoff_summary

            extra = tradeoff_summary(json.loads(a.tradeoff.read_text()), a.presets)
        build_report(a.verdicts, scenes, a.out_json, a.out_md, extra=extra)
    elif a.cmd == "tradeoff":
        from .tradeoff import build_tradeoff

        cases = {c.split("=")[0]: int(c.split("=")[1]) for c in a.cases}
        build_tradeoff(cases, a.runs, a.out_json, a.out_png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
