"""Command line of the analysis stages, one sub-command per Snakemake rule.

python -m analysis store OUT.h5... --runs DIR...   dumps + logs -> the OUT.h5 above each DIR, a group per run
                                                    (--runs once per OUT: each group into its OUT)
python -m analysis compare SCENES_JSON [--expect JSON] [--exact CHAINS.json] [--theory T.json]   every scene's verdicts
python -m analysis plot FIG.png... --runs RECORDS.h5... [--energy E.json] [--expect JSON] [--window A.json]
python -m analysis theory OUT_VERDICTS OUT_SCENES SCENES_JSON [--exact CHAINS.json] [--code SHA]   theory's numbers:
    the records of the claims no scene measures, and each scene's theory values
python -m analysis verdicts OUT_JSON OUT_LAWS --scene-verdicts V.json... [--theory-verdicts T.json]
    [--scene-theory S.json] [--window A.json] [--energy E.json] [--variant-verdicts V.json... --variants JSON]
python -m analysis verdict-figures LAWS_JSON OUTDIR VERDICTS_JSON GLANCE.png
python -m analysis report VERDICTS_JSON OUT_MD OUT_RST --captions DIR --scenes SCENE...
python -m analysis tradeoff OUT_JSON OUT_PNG --cases CASE=PARTICLES... --runs RECORDS.h5...
python -m analysis tradeoff-verdicts OUT_JSON OUT_PNG --runs PRESET=WORKDIR... --presets JSON --default P
python -m analysis window RUNS_JSON OUT.h5...    moving-window runs (pipeline.runs.window_run), one file each
python -m analysis asymptotics OUT_JSON WINDOW.h5... [--energy E.json] [--expect JSON]

``window`` runs the simulator (lammps_inputs.window) but lives here: it hands the simulator
analysis's pulse reading (analysis.observables.window_sampler) and writes analysis's HDF5 record, and the
simulation side imports nothing of analysis.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from analysis.paths import RESULTS
from analysis.records.files import StoredFileError, read_json, remove_stored
from analysis.records.identity import read_identified

#: The identity a job checks each JSON result it reads against (analysis.records.identity.read_identified).
IDENTITIES_HELP = "JSON {path: inputs_sha256, or {scene: inputs_sha256}}: what each JSON input carries (pipeline.runs)"
#: The provenance a job checks its inputs against (analysis.records.store.check_provenance).
EXPECT_HELP = "JSON {path: {group: inputs_sha256}}: the runs each input must hold (pipeline.runs)"


def parser() -> argparse.ArgumentParser:
    """The sub-commands, one per Snakemake rule."""
    p = argparse.ArgumentParser(prog="python -m analysis")
    sub = p.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("store", help="the run directories' dumps into records files")
    s.add_argument(
        "out", type=Path, nargs="+", help="records files (analysis.records.store), each run's in a parent of it"
    )
    s.add_argument(
        "--runs",
        type=Path,
        nargs="+",
        action="append",
        required=True,
        dest="rundirs",
        help="the run directories: once (each run into the OUT above it), or once per OUT, in OUT's order",
    )
    c = sub.add_parser("compare", help="the verdicts of every scene, one file each")
    c.add_argument(
        "scenes",
        type=json.loads,
        help='JSON [{"scene": NAME, "kind": KIND, "out": VERDICTS_JSON, "runs": [RECORDS.h5 at both spacings], '
        '"exact": whether it reads the exact chains}, ...]',
    )
    c.add_argument("--expect", type=json.loads, help=EXPECT_HELP)
    c.add_argument("--exact", type=Path, help="the exact chains' final velocities (python -m theory chains)")
    c.add_argument("--theory", type=Path, help="the theory job's scene_theory.json (else theory is computed here)")
    f = sub.add_parser("plot", help="scene figures, each drawn by the function named after its file, and the window's")
    f.add_argument(
        "figures", type=Path, nargs="*", help="the figure files to draw (analysis.figures.plot.FIGURE_FUNCTIONS)"
    )
    f.add_argument("--runs", type=Path, nargs="*", default=[], help="the scenes' records files at dt")
    f.add_argument(
        "--energy",
        type=Path,
        help="the similarity pulse's energy file (theory energy --json), for the figures that draw it",
    )
    f.add_argument("--expect", type=json.loads, help=EXPECT_HELP)
    f.add_argument("--window", type=Path, help="asymptotics.json of the moving window: its figures, beside it")
    f.add_argument("--kinds", type=json.loads, default={}, help="JSON {scene: kind}, for the joint figures")
    tv = sub.add_parser("theory", help="the claims no scene measures (theory alone), and each scene's theory values")
    tv.add_argument("out_json", type=Path, help="the records of the claims no scene measures")
    tv.add_argument("out_scenes", type=Path, help="scene_theory.json: each scene's theory values")
    tv.add_argument(
        "scenes",
        type=json.loads,
        help='JSON [{"scene": NAME, "kind": KIND, "given": {chain_lengths, contact_exponent, frame_times}, '
        '"exact": whether it reads the exact chains}, ...]',
    )
    tv.add_argument("--exact", type=Path, help="the exact chains' final velocities (python -m theory chains)")
    tv.add_argument("--code", default=None, help="the stamp of theory's code (pipeline.config.theory_code_sha256)")
    v = sub.add_parser("verdicts", help="verdicts.json (one record per claim) and the laws' figure data")
    v.add_argument("out_json", type=Path)
    v.add_argument("out_laws", type=Path)
    v.add_argument("--scene-verdicts", type=Path, nargs="+", required=True)
    v.add_argument("--theory-verdicts", type=Path, help="the theory job's records of the claims no scene measures")
    v.add_argument(
        "--scene-theory",
        type=Path,
        help="the theory job's scene_theory.json: the theory of the claims judged from other records",
    )
    v.add_argument("--variant-verdicts", type=Path, nargs="*", default=[], help="the variant scenes' verdicts.json")
    v.add_argument(
        "--variants",
        type=json.loads,
        default={},
        help="JSON {scene: {kind, primary, differs}} of the variant scenes (pipeline.scenes.variant_differences)",
    )
    v.add_argument("--window", type=Path, help="asymptotics.json of the moving window")
    v.add_argument("--energy", type=Path, help="the similarity pulse's energy file (python -m theory energy --json)")
    v.add_argument("--identities", type=json.loads, default={}, help=IDENTITIES_HELP)
    v.add_argument("--preset", help="the preset the run was made at, named in every record")
    vf = sub.add_parser("verdict-figures", help="the compensated figure of every law and the verdicts at a glance")
    vf.add_argument("laws", type=Path)
    vf.add_argument("outdir", type=Path, help="where the compensated figures go")
    vf.add_argument("verdicts", type=Path)
    vf.add_argument("glance", type=Path, help="the verdicts at a glance, one row per claim")
    r = sub.add_parser("report", help="report.md, the HTML report's front page and figure captions")
    r.add_argument("verdicts", type=Path)
    r.add_argument("out_md", type=Path)
    r.add_argument("out_rst", type=Path)
    r.add_argument("--captions", type=Path, required=True, help="directory of the figures' captions")
    r.add_argument("--scenes", nargs="+", required=True, help="the config's scenes, by name")
    r.add_argument("--figures", nargs="*", default=[], help="figure paths relative to the report")
    r.add_argument("--limit-figures", nargs="*", default=[], help="compensated figures relative to the report")
    r.add_argument("--tradeoff", type=Path, help="tradeoff.json, for the speed-against-accuracy section")
    r.add_argument("--presets", type=json.loads, default={}, help="the config's presets, as JSON")
    r.add_argument("--window", type=Path, help="asymptotics.json, for the long-time section")
    r.add_argument("--presets-table", type=Path, help="tradeoff_verdicts.json, for the verdicts at every preset")
    r.add_argument("--variants", type=Path, nargs="+", default=[], help="the verdicts.json of each variant scene")
    r.add_argument(
        "--variant-keys", type=json.loads, default={}, help="JSON {scene: {key: value}}: what sets each variant apart"
    )
    r.add_argument("--identities", type=json.loads, default={}, help=IDENTITIES_HELP)
    t = sub.add_parser("tradeoff", help="tradeoff.json and tradeoff.png")
    t.add_argument("out_json", type=Path)
    t.add_argument("out_png", type=Path)
    t.add_argument("--cases", nargs="+", required=True, type=_case, help="CASE=PARTICLES (a whole number >= 1)")
    t.add_argument("--runs", type=Path, nargs="+", required=True)
    t.add_argument("--expect", type=json.loads, help=EXPECT_HELP)
    pv = sub.add_parser("tradeoff-verdicts", help="the verdict table at every preset and its Pareto figure")
    pv.add_argument("out_json", type=Path)
    pv.add_argument("out_png", type=Path)
    pv.add_argument("--runs", nargs="+", required=True, help="PRESET=WORKDIR")
    pv.add_argument("--presets", type=json.loads, required=True, help="the config's presets, as JSON")
    pv.add_argument("--default", required=True, help="the config's preset")
    w = sub.add_parser("window", help="moving-window runs, each into its HDF5 record")
    w.add_argument("runs", type=json.loads, help="JSON list of pipeline.runs.window_run, one per output file")
    w.add_argument("out", type=Path, nargs="+")
    y = sub.add_parser("asymptotics", help="long-time series and fits from window runs")
    y.add_argument("out_json", type=Path)
    y.add_argument("runs", type=Path, nargs="+")
    y.add_argument(
        "--energy",
        type=Path,
        help="the similarity pulse's energy file (theory energy --json), for the profile's convergence",
    )
    y.add_argument("--expect", type=json.loads, help=EXPECT_HELP)
    return p


def _records_files_of(groups: list[list[Path]], outs: list[Path]) -> list[tuple[Path, Path]]:
    """(run directory, its records file) for each run: one group of run directories, each into the
    one records file whose directory holds it; or one group per records file, in order (a scene's
    two spacings, whose files share a directory), each run lying under its file's directory."""
    if len(groups) == 1:
        pairs = []
        for d in groups[0]:
            found = [o for o in outs if d.resolve().is_relative_to(o.parent.resolve())]
            if len(found) != 1:
                raise SystemExit(f"python -m analysis store: run directory {d} lies under {len(found)} of {outs}")
            pairs.append((d, found[0]))
        return pairs
    if len(groups) != len(outs):
        raise SystemExit(f"python -m analysis store: {len(groups)} --runs groups for {len(outs)} records files")
    pairs = [(d, out) for out, group in zip(outs, groups) for d in group]
    if stray := [str(d) for d, out in pairs if not d.resolve().is_relative_to(out.parent.resolve())]:
        raise SystemExit(
            f"python -m analysis store: run directories {', '.join(stray)} lie outside their records file's directory"
        )
    return pairs


def cmd_store(a) -> None:
    """The run directories' dumps and logs into records files, each run into the one whose
    directory holds it, a group per run named after its directory below that one (the store step
    of rules simulate and tradeoff_simulate).  A dump or log that is cut or damaged fails the job,
    naming it, and no file is written: the next run repeats the job."""
    from analysis.reading.binary_dump import BinaryDumpError
    from analysis.reading.conversion import IncompleteRunError, run_record
    from analysis.records.store import RejectedRunError, write_run_records
    from lammps_inputs.chain import DUMP_FILES, RUN_INPUT, RUN_LOG, RUN_META

    files, rejected = {out: {} for out in a.out}, []
    for d, out in _records_files_of(a.rundirs, a.out):
        meta = read_json(d / RUN_META)
        dump = next((d / f for f in DUMP_FILES.values() if (d / f).exists()), None)
        if dump is None:  # a LAMMPS that exited 0 and wrote no dump: the job fails, naming it
            raise RejectedRunError(
                f"{d}: LAMMPS wrote no dump ({' or '.join(DUMP_FILES.values())}) although it exited 0"
            )
        try:
            files[out]["_".join(d.resolve().relative_to(out.parent.resolve()).parts)] = run_record(
                dump,
                d / RUN_LOG,
                d / RUN_INPUT,
                meta["name"],
                meta["scene"],
                meta["inputs_sha256"],
                spacing=meta["spacing"],
            )
        except (IncompleteRunError, BinaryDumpError) as e:
            if not _under_results(d):
                rejected.append(f"{e} (not under results/: left as it is)")
                continue
            for f in (dump, d / RUN_LOG):
                f.unlink(missing_ok=True)
            rejected.append(f"{e}; removed {dump} and its log, so that the next run simulates it again")
    if rejected:
        raise RejectedRunError("\n".join(rejected))
    if empty := [str(out) for out, runs in files.items() if not runs]:
        raise SystemExit(f"python -m analysis store: no run directory lies under {', '.join(empty)}")
    for out, runs in files.items():
        write_run_records(out, runs)


def _case(text: str) -> tuple[str, int]:
    """A tradeoff case as the rule hands it, CASE=PARTICLES (argparse's type: a bad one is one line)."""
    name, _, n = text.partition("=")
    if not name or not n.isdigit() or int(n) < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: allowed CASE=PARTICLES, PARTICLES a whole number >= 1")
    return name, int(n)


#: What each scene of the compare command's JSON must hold (rules/analyse.smk, rule compare, writes
#: them, and "primary", a variant's kind's scene, which may be left out).
COMPARE_SCENE_KEYS = ("scene", "kind", "out", "runs", "exact")


def cmd_compare(a) -> None:
    """Every scene's verdict records at the paper's range, one file per scene (rule compare: one
    job, its imports paid once).  The damaged records of all the scenes are refused together."""
    from analysis.judging.chord import ExactChainsError, read_exact_chains
    from analysis.judging.compare import TheoryValuesError, compare_scene
    from analysis.observables.measured import ObservableError
    from analysis.records.files import write_json
    from analysis.records.store import CorruptRecordError, CorruptRecordsError

    results, damaged = [], []
    exact = None
    theory = read_json(a.theory) if a.theory else None
    bad = (
        [s for s in a.scenes if not isinstance(s, dict) or set(COMPARE_SCENE_KEYS) - set(s)]
        if isinstance(a.scenes, list)
        else [a.scenes]
    )
    if bad:
        sys.exit(
            f"python -m analysis compare: scene {bad[0]!r}: allowed a JSON list of objects with {COMPARE_SCENE_KEYS}"
        )
    for s in a.scenes:
        try:
            if s["exact"] and exact is None:
                exact = read_exact_chains(a.exact)
            runs = [Path(p) for p in s["runs"]]
            chains = exact if s["exact"] else None
            # Each scene's own runs: their provenance is the identity its verdicts.json carries.
            expect = None if a.expect is None else {p: a.expect[p] for p in s["runs"]}
            records = compare_scene(
                s["kind"],
                runs,
                expect=expect,
                exact=chains,
                scene_name=s["scene"],
                theory=theory,
                primary=s.get("primary"),
            )
            results.append((Path(s["out"]), records))
        except (CorruptRecordError, CorruptRecordsError) as e:
            damaged += e.errors
        except TheoryValuesError as e:
            raise StoredFileError(a.theory, str(e)) from None
        except ExactChainsError as e:
            sys.exit(f"python -m analysis compare: {e}{_removed(a.exact)}")
        except ObservableError as e:  # the runs hold too little for a claim: the scene's config, no file, is at fault
            sys.exit(
                f"python -m analysis compare: scene {s['scene']}: {e}; its runs are what the config asks for, "
                "which holds too little for this measurement: change the scene there (no stored file was removed)"
            )
    if damaged:
        raise CorruptRecordsError(damaged)
    for out, records in results:
        write_json(out, records)


def cmd_plot(a) -> None:
    """The scenes' figures, every one in one job, and the window's figures from its series (rule
    plot: matplotlib loaded once, and the window's figures drawn before the verdicts are made, so
    that the verdicts' figures, which end the run, draw less)."""
    from analysis.figures.plot import FIGURE_FUNCTIONS, draw_figures, window_figures

    unknown = [str(f) for f in a.figures if f.stem not in FIGURE_FUNCTIONS]
    if unknown:
        known = ", ".join(FIGURE_FUNCTIONS)
        sys.exit(f"python -m analysis plot: no figure function for {', '.join(unknown)}; known: {known}")
    if a.figures and not a.runs:
        sys.exit("python -m analysis plot: scene figures need their records (--runs RECORDS.h5...)")
    if a.figures:
        draw_figures(a.figures, a.runs, read_json(a.energy) if a.energy else None, a.expect, a.kinds)
    if a.window is not None:
        window_figures(read_json(a.window), a.window.parent)


def cmd_verdicts(a) -> None:
    """verdicts.json, one record per claim, and the laws' figure data (rule verdicts)."""
    from analysis.judging.verdicts import final_records, record_theory_problem
    from analysis.records.files import write_json

    ids = a.identities
    scene_records = [r for f in a.scene_verdicts for r in read_identified(f, ids.get(str(f)))]
    window = read_identified(a.window, ids.get(str(a.window))) if a.window else None
    energy = read_json(a.energy) if a.energy else None
    theory = read_json(a.theory_verdicts) if a.theory_verdicts else []
    values = None
    if a.scene_theory:
        content = read_json(a.scene_theory)
        if why := record_theory_problem(content):
            raise StoredFileError(a.scene_theory, why)
        values = content["records"]
    variants = {}
    for f in a.variant_verdicts:
        recs = {r["claim"]: r for r in read_identified(f, ids.get(str(f)))}
        scenes = {r["scene"] for r in recs.values()}
        if len(scenes) != 1 or not scenes <= set(a.variants):
            raise SystemExit(f"{f}: the records of scenes {sorted(scenes)}, not of one variant of {sorted(a.variants)}")
        (scene,) = scenes
        variants[scene] = (a.variants[scene], recs)
    records, laws = final_records(scene_records, window, energy, theory, variants, values)
    if a.preset is not None:
        records = [{**r, "preset": a.preset} for r in records]
    write_json(a.out_laws, laws)
    write_json(a.out_json, records)


def cmd_theory(a) -> None:
    """Theory's numbers, which depend on the config alone (rule theory: beside the runs, so that
    the comparison after them costs only the measurements): the records of the claims no scene
    measures, and each scene's theory values (analysis.judging.compare.scene_theory) with the
    arguments they were computed for."""
    from analysis.judging.chord import read_exact_chains
    from analysis.judging.compare import scene_theory
    from analysis.judging.verdicts import record_theory, theory_records
    from analysis.records.files import write_json

    exact = read_exact_chains(a.exact) if any(s["exact"] for s in a.scenes) else None
    scenes = {
        s["scene"]: {
            "kind": s["kind"],
            "given": s["given"],
            "claims": scene_theory(s["kind"], {**s["given"], "exact_chains": exact if s["exact"] else None}),
        }
        for s in a.scenes
    }
    write_json(a.out_json, theory_records())
    write_json(a.out_scenes, {"scenes": scenes, "records": record_theory(), "code_sha256": a.code})


def cmd_verdict_figures(a) -> None:
    """The compensated figure of every law and the verdicts at a glance, the figure that opens the
    report (rule verdict_figures: one job, matplotlib loaded once)."""
    from analysis.figures.glance import verdicts_at_a_glance
    from analysis.figures.plot import limit_figures

    limit_figures(read_json(a.laws), a.outdir)
    verdicts_at_a_glance(read_json(a.verdicts), a.glance)


def cmd_report(a) -> None:
    """report.md, the HTML report's front page and the figures' captions (rule report)."""
    from analysis.reporting.report import (
        build_report,
        presets_section,
        tradeoff_section,
        variants_section,
        window_figures_lines,
        window_section,
        write_captions,
    )

    ids = a.identities
    records = read_identified(a.verdicts, ids.get(str(a.verdicts)))
    scenes = {}
    for name in a.scenes:
        figs = [x for x in a.figures if x.startswith(name + "/")]
        scenes[name] = {"figures": figs}
    extra = []
    if a.tradeoff:
        extra += tradeoff_section(read_json(a.tradeoff), a.presets)
    if a.presets_table:
        extra += presets_section(read_json(a.presets_table))
    if a.window:
        extra += window_section(read_identified(a.window, ids.get(str(a.window)))) + window_figures_lines()
    if a.variants:
        variants = [r for f in a.variants for r in read_identified(f, ids.get(str(f)))]
        extra += variants_section(records, variants, a.variant_keys)
    build_report(records, scenes, a.out_md, a.out_rst, a.limit_figures, extra)
    write_captions(records, scenes, a.limit_figures, a.captions)


def cmd_tradeoff(a) -> None:
    """tradeoff.json and tradeoff.png from the sweep (rule tradeoff)."""
    from analysis.cost.tradeoff import build_tradeoff

    cases = dict(a.cases)
    build_tradeoff(cases, a.runs, a.out_json, a.out_png, a.expect)


def cmd_tradeoff_verdicts(a) -> None:
    """The verdict table at every preset and its Pareto figure (rule tradeoff_verdicts)."""
    from analysis.cost.presets import plot_pareto, tradeoff_verdicts
    from analysis.records.files import write_json

    runs = {r.split("=")[0]: Path(r.split("=", 1)[1]) for r in a.runs}
    result = tradeoff_verdicts(runs, a.presets, a.default)
    plot_pareto(result, a.out_png)
    write_json(a.out_json, result)


def cmd_window(a) -> None:
    """Moving-window runs, each into its HDF5 record (rules window_horizon and window_ends): the
    i-th run of RUNS into the i-th file."""
    from analysis.observables.window_sampler import window_sample
    from analysis.records.store import write_window
    from lammps_inputs.window import run_window

    if len(a.runs) != len(a.out):
        sys.exit(f"python -m analysis window: {len(a.runs)} runs for {len(a.out)} output files")
    for run, out in zip(a.runs, a.out):
        r = run_window(**run["args"], sampler=window_sample, progress=lambda line: print(line, flush=True))
        attrs = {
            "case": run["case"],
            "spacing": run["spacing"],
            "inputs_sha256": run["inputs_sha256"],
            "args": run["args"],
            "omega_t": r.omega_t,
            "n_max": run["args"].get("n_max", 0),
            "lammps_version": r.lammps_version,
            "atoms_max": r.atoms_max,
            "recontacts_neglected": r.recontacts_neglected,
            "max_swap_ratio": r.max_swap_ratio,
            "approaching_retired": r.approaching_retired,
            "swap_tolerance": r.swap_tolerance,
            "physical": {"k": 1.0, "m": 1.0, "d": 1.0, "v0": run["args"]["v0"], "omega": 1.0, "units": "lj"},
            "cost": {"wall_s": r.wall_s, "atom_steps": r.atom_steps, "procs": 1, "lammps_s": r.lammps_s},
        }
        write_window(out, r, attrs)
        print(
            f"{run['case']} {run['spacing']}: {r.wall_s:.1f} s ({r.lammps_s:.1f} s in LAMMPS's runs, the rest "
            f"bookkeeping over {r.chunks} chunks), {r.atom_steps:.3g} atom-steps, at most {r.atoms_max} atoms, "
            f"{len(r.rebound_velocities)} retired"
        )


def cmd_asymptotics(a) -> None:
    """The laws' series and free fits from the window runs (rule asymptotics; its figures are
    drawn from them by the verdict_figures job)."""
    from analysis.fitting.asymptotics import analyse, read_window_runs
    from analysis.records.files import write_json
    from analysis.records.identity import KEY, inputs_hash

    energy = read_json(a.energy) if a.energy else None
    result = analyse(*read_window_runs(a.runs, a.expect), energy)
    if a.expect is not None:
        result[KEY] = inputs_hash(a.expect)
    write_json(a.out_json, result)


#: Sub-command -> the function that does it.
COMMANDS = {
    "store": cmd_store,
    "compare": cmd_compare,
    "plot": cmd_plot,
    "verdicts": cmd_verdicts,
    "verdict-figures": cmd_verdict_figures,
    "report": cmd_report,
    "tradeoff": cmd_tradeoff,
    "tradeoff-verdicts": cmd_tradeoff_verdicts,
    "theory": cmd_theory,
    "window": cmd_window,
    "asymptotics": cmd_asymptotics,
}


def main(argv=None) -> int:
    a = parser().parse_args(argv)
    COMMANDS[a.cmd](a)
    exact = sys.modules.get("theory.exact")  # loaded only by the jobs that draw or compare theory
    if exact is not None and exact.SPENT["chains"]:
        print(exact.spent_report(), file=sys.stderr)  # the job's log: its physics (bench/jobs.py)
    return 0


def _under_results(path) -> bool:
    """Whether ``path`` lies under the work directory's results/, the only place a job removes a
    file that failed its check (one a user hands a command elsewhere is his): by its letters, its
    ``..`` folded, and by its folder with every link resolved, so that neither a ``..`` nor a
    linked folder under results/ leads a removal out of it."""
    path = Path(path)
    results = Path(RESULTS).absolute()
    if not Path(os.path.normpath(path.absolute())).is_relative_to(results) or results.is_symlink():
        return False
    return path.absolute().parent.resolve().is_relative_to(results.resolve())


def _removed(path) -> str:
    """Remove a stored file that failed its check where it lies under results/, and say so."""
    path = Path(path)
    if not _under_results(path):
        return " (not under results/: left as it is)"
    if not os.path.lexists(path):
        return ""
    remove_stored(path)  # a directory or a pipe too, never a link's target
    return "; removed it, so that the next run rebuilds it"


def run(argv=None) -> int:
    """main, with a record that cannot be read, or a dump that is refused, removed (so the next run
    rebuilds it) and named.  Those errors are analysis.records.store's, matched only where a command loaded
    the store: a job that reads no record (the verdicts, their figures, the report) loads no h5py."""
    try:
        return main(argv)
    except StoredFileError as e:  # a directory, a pipe or a link where a stored file belongs
        print(f"python -m analysis: {e}{_removed(e.path)}", file=sys.stderr)
        return 1
    except OSError as e:  # a full disk, a folder that cannot be written: the file and the OS's reason
        print(f"python -m analysis: {f'{e.filename}: ' if e.filename else ''}{e.strerror or e}", file=sys.stderr)
        return 1
    except Exception as e:
        measured = sys.modules.get("analysis.observables.measured")
        if measured is not None and isinstance(e, measured.ObservableError):  # the runs hold too little
            print(
                f"python -m analysis: {e}; the runs are what the config asks for, which holds too little for this "
                "measurement: change it there (no stored file was removed)",
                file=sys.stderr,
            )
            return 1
        window = sys.modules.get("lammps_inputs.window")
        if window is not None and isinstance(e, window.RetiredContactError):  # the config's window, not a file
            print(
                f"python -m analysis: {e}; at a coarse step (window.omega_dt, rerun at twice it, near Verlet's "
                "limit of 1) the pulse leaves an oscillation behind it that reaches the particles retired there: a "
                "smaller window.omega_dt, or a larger window.behind (no stored file was removed)",
                file=sys.stderr,
            )
            return 1
        store = sys.modules.get("analysis.records.store")
        if store is None:
            raise
        if isinstance(e, (store.CorruptRecordError, store.CorruptRecordsError)):
            for err in e.errors:
                print(f"python -m analysis: {err}{_removed(err.path)}", file=sys.stderr)
            return 1
        if isinstance(e, store.RejectedRunError):
            print(f"python -m analysis: {e}", file=sys.stderr)
            return 1
        raise


if __name__ == "__main__":
    sys.exit(run())
