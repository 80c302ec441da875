"""Before Snakemake builds its DAG (``make run``): the config checked as the workflow does, then
every stored file of the work directory verified, and each one that fails removed and named, so
that one Snakemake run rebuilds all of it.

Snakemake rebuilds a missing file but believes one that is present and up to date.  A stored file
is believed here only when it is what its place says it is:

- a records file or window record: readable, every dataset and attribute matching its sha256, and
  holding exactly the runs the current config gives for its place (their inputs' sha256,
  pipeline.runs.inputs_hash): a file copied from another place, spacing or config fails;
- a JSON output (verdicts, scene verdicts, the window's series, the energy, the laws, the tradeoff):
  it parses, and the verdicts and the window's series carry the identity of the runs the config
  gives (analysis.records.identity: each record its scene's), the energy the config's exact chain.

The dumps are no file of Snakemake's: the simulate job that writes them stores them in its
records file and checks each one whole as it does.

``python -m pipeline.verify CONFIG WORKDIR [--preset P] [--preset-runs] [--then COMMAND...
[--and-then COMMAND...]...]``: exit 0 after naming what it removed, 2 on a config the workflow
refuses or a stored path it cannot remove (nothing more is removed then), 3 when another run holds
WORKDIR (its pid named; nothing touched), 1 when a stale Snakemake lock cannot be cleared or a
COMMAND cannot start; else the exit status of the first COMMAND that fails, or of the last.
``--then``: once all is checked, the stale Snakemake lock a killed run left is cleared and the
COMMANDs (make's Snakemake calls) run one after the other while WORKDIR's run lock (``RUN_LOCK``)
is held, each after the last has succeeded (as ``&&``), the last replacing this process: two make
targets started in the same instant cannot both pass, and none starts between a target's calls.
"""

from __future__ import annotations

import argparse
import errno
import json
import os
import sys
from pathlib import Path

from analysis.paths import (
    ASYMPTOTICS_JSON,
    ENERGY_JSON,
    EXACT_CHAINS_JSON,
    LAWS_JSON,
    PRESETS_DIR,
    RESULTS,
    SCENE_THEORY_JSON,
    THEORY_VERDICTS_JSON,
    TRADEOFF_JSON,
    TRADEOFF_VERDICTS_JSON,
    VERDICTS_JSON,
    log_path,
    records_path,
    scene_verdicts_path,
    tradeoff_records_path,
    window_path,
)
from analysis.records.files import (
    StoredFileError,
    not_a_regular_file,
    remove_stored,
    stored_path_problem,
    stray_links,
)
from analysis.records.identity import identity_problem

from .config import THEORY_PASSES, ConfigError, check_config, load_config_file, theory_code_sha256
from .manifest import MANIFEST, unverified_results
from .runs import (
    energy_chain,
    exact_chains,
    expected_records,
    expected_tradeoff,
    preset_runs,
    preset_workdir,
    result_identities,
    scene_theory_inputs,
    window_cases,
    window_run,
)
from .scenes import SPACINGS, complete_scenes
from .under_locks import lock_or_holder

#: The JSON outputs that later jobs and the report read.
JSON_OUTPUTS = (
    VERDICTS_JSON,
    THEORY_VERDICTS_JSON,
    SCENE_THEORY_JSON,
    LAWS_JSON,
    ASYMPTOTICS_JSON,
    ENERGY_JSON,
    EXACT_CHAINS_JSON,
    TRADEOFF_JSON,
    TRADEOFF_VERDICTS_JSON,
)


def stored_records(config: dict) -> list[tuple[str, str, dict]]:
    """(path relative to the work directory, "records" or "window", {group: inputs_sha256}) of every
    HDF5 file the config's runs store."""
    out = [
        (records_path(scene, sp), "records", expected_records(config, scene, sp))
        for scene in sorted(config["scenes"])
        for sp in SPACINGS
    ]
    out += [
        (tradeoff_records_path(case), "records", expected_tradeoff(config, case))
        for case in sorted(config.get("tradeoff", {}).get("cases", {}))
    ]
    out += [
        (window_path(case, sp), "window", {"": window_run(config, case, sp)["inputs_sha256"]})
        for case in window_cases(config)
        for sp in SPACINGS
    ]
    return out


def _records_problem(path: Path, kind: str, expect: dict) -> str:
    from analysis.records.store import CorruptRecordError, read_runs, read_window

    try:
        read_window(path, expect) if kind == "window" else read_runs(path, expect)
    except CorruptRecordError as e:
        return str(e).removeprefix(f"{path}: ")
    return ""


def _json_problem(path: Path, identity=None) -> str:
    """Why a JSON output is not to be believed: it does not parse, or it was made from other runs
    than the config gives (``identity``: a function of the parsed file giving its problem)."""
    try:
        content = json.loads(path.read_text(encoding="utf-8"))
    except (ValueError, UnicodeDecodeError) as e:
        return f"not valid JSON ({e}): a file cut short or damaged"
    except RecursionError:  # the parser recurses once per level of nesting
        return "not valid JSON (nested too deep to be read): a damaged file"
    return identity(content) if identity else ""


def _identity_check(expected: str | dict):
    """A check of a JSON output's identity (analysis.records.identity.identity_problem)."""
    return lambda content: identity_problem(content, expected)


def _theory_check(content) -> str:
    """theory_verdicts.json: one record per claim no scene measures, each judged by theory alone."""
    from theory.registry import claims, judged_by_theory_alone

    entries = [e for e in claims() if judged_by_theory_alone(e)]
    items = content if isinstance(content, list) else []
    got = [(r.get("claim"), r.get("paper"), r.get("relation")) if isinstance(r, dict) else None for r in items]
    want = [(e["id"], e["printed"], e.get("relation")) for e in entries]
    if got != want or any(r.get("judged_by") != "theory" for r in items):
        return "not the theory-alone records of the registry's claims (another version of theory/claims.toml)"
    return ""


def _scene_theory_check(inputs: list[dict]):
    """scene_theory.json: theory values for every scene of the config, each computed for the
    arguments the config gives it (analysis.judging.compare.scene_theory_problem), and those of the
    claims judged from other records (analysis.judging.verdicts.record_theory_problem)."""

    def check(content) -> str:
        from analysis.judging.compare import scene_theory_problem
        from analysis.judging.verdicts import record_theory_problem

        if why := record_theory_problem(content):
            return why
        if content.get("code_sha256") != theory_code_sha256():
            return "made by another version of theory/ (its code or claims)"
        return next(
            (why for s in inputs if (why := scene_theory_problem(content, s["scene"], s["kind"], s["given"]))), ""
        )

    return check


def _scene_verdicts_check(expected: str, kind: str | None = None, variant: bool = False):
    """A scene's verdicts.json: its identity (``_identity_check``), the claims the registry gives
    its kind (an edited theory/claims.toml rebuilds it), and no law's record (one that carries its
    series) holding a ``verdict``: a law's scene record judges the paper's range and names it
    ``paper_range_verdict`` (analysis.judging.verdicts.paper_range_judgement), so that it cannot be read as
    the claim's verdict, which is on its limit; a file written before that is rebuilt."""
    from theory.registry import claims

    identity = _identity_check(expected)
    want = sorted(e["id"] for e in claims() if e.get("scene") == kind and "observable" in e)

    def check(content) -> str:
        if why := identity(content):
            return why
        got = sorted(str(r.get("claim")) for r in content if isinstance(r, dict))
        if kind is not None and got != want:
            return f"the claims {sorted(set(got) ^ set(want))} differ from theory/claims.toml's for kind {kind}"
        old = [r.get("claim") for r in content if isinstance(r, dict) and "series" in r and "verdict" in r]
        if old:
            return (
                f"law records ({', '.join(map(str, old))}) whose paper-range verdict is named as the claim's: "
                "written by an older version"
            )
        # a variant's record of a claim that is no law names its verdict as the variant's, and a
        # kind's own scene's holds the claim's (a scene that became, or ceased to be, a variant)
        plain = [r for r in content if isinstance(r, dict) and "series" not in r]
        wrong = [r.get("claim") for r in plain if ("verdict" in r) == variant]
        if wrong:
            was = "the claim's verdict, and this scene is a variant" if variant else "a variant's, and it is none"
            return f"records ({', '.join(map(str, wrong))}) that hold {was}"
        return ""

    return check


def _energy_check(chain: int):
    def check(content) -> str:
        got = content.get("chain") if isinstance(content, dict) else None
        return "" if got == chain else f"the energy of the exact {got}-chain, where the config asks for {chain}"

    return check


def _chains_check(ns: list[int]):
    def check(content) -> str:
        from analysis.judging.chord import exact_chains_of

        try:
            got = sorted(exact_chains_of(content))
        except ValueError as e:
            return str(e)
        return "" if got == ns else f"the exact chains N = {got}, where the config asks for {ns}"

    return check


def results_problem(workdir: Path) -> str:
    """Why ``workdir``'s results/ cannot hold this run's results (a symbolic link out of the work
    directory, a file or a pipe where the directory belongs), "" when it can or is not there yet:
    the workflow never writes through it, and it is not removed for the user (it may hold what
    someone keeps)."""
    offender, why = stored_path_problem(workdir, RESULTS, directory=True)
    return (
        f"{offender}: {why}; refused: the results stay inside the work directory (remove or move it)"
        if offender
        else ""
    )


def verify(config: dict, workdir: Path, remove: bool = True) -> list[str]:
    """Remove every stored file of ``workdir`` that fails its check; one line per file removed
    (``remove=False``: one line per file that fails, none removed).
    A stored path that is no regular file of the work directory (a directory, a pipe, a socket, a
    link leaving it) is looked at by stat alone, never opened, and removed like a damaged file;
    one that cannot be removed, or a results/ that is no directory of the work directory, raises
    StoredFileError naming it."""
    workdir = Path(workdir)
    if why := results_problem(workdir):
        raise StoredFileError(workdir / RESULTS, why.split(": ", 1)[1])
    removed, named = [], set()

    def drop(paths: list[Path], why: str, then: str = "so that this run rebuilds it") -> None:
        for p in paths:
            named.add(Path(p))
            if remove:
                remove_stored(p)
        names = " and ".join(os.path.relpath(p, workdir) for p in paths)
        removed.append(f"{names}: {why}" + (f"; removed, {then}" if remove else ""))

    def regular(rel: str) -> Path | None:
        """The stored file at ``rel`` when it is a regular file of the work directory, to be
        checked; None when it is missing, or was no regular file and has been removed."""
        offender, why = stored_path_problem(workdir, rel)
        if offender is not None:
            drop([offender], why)
            return None
        path = workdir / rel
        return path if path.exists() else None

    for link, leads in stray_links(workdir, RESULTS):  # a folder a job writes into, or a file, anywhere under results/
        if leads == "outside":
            drop([link], f"a symbolic link to {os.readlink(link)}, outside the work directory {workdir.resolve()}")
        elif leads == "results":
            where = f"another place of {RESULTS}/, where two outputs would share files"
            drop([link], f"a symbolic link to {os.readlink(link)}, {where}")
        else:
            where = "elsewhere in the work directory, which jobs would write into; the workflow makes none there"
            drop([link], f"a symbolic link to {os.readlink(link)}, {where}")
    for rel, kind, expect in stored_records(config):
        path = regular(rel)
        if path is not None and (why := _records_problem(path, kind, expect)):
            drop([path], why)
    checks = {rel: None for rel in JSON_OUTPUTS}
    checks[THEORY_VERDICTS_JSON] = _theory_check
    checks[SCENE_THEORY_JSON] = _scene_theory_check(scene_theory_inputs(config))
    checks[ENERGY_JSON] = _energy_check(energy_chain(config))
    checks[EXACT_CHAINS_JSON] = _chains_check(exact_chains(config))
    from .scenes import kind_of, variant_differences

    kinds = {scene_verdicts_path(scene): kind_of(scene, sc) for scene, sc in config["scenes"].items()}
    variants = {scene_verdicts_path(scene) for scene in variant_differences(config["scenes"])}
    checks.update(
        {
            rel: _scene_verdicts_check(identity, kinds[rel], rel in variants)
            if rel in kinds
            else _identity_check(identity)
            for rel, identity in result_identities(config).items()
        }
    )
    for rel, identity in checks.items():
        path = regular(rel)
        if path is not None and (why := _json_problem(path, identity)):
            drop([path], why)
    for path, why in orphan_figures(config, workdir):
        drop([path], why, then="since no run makes it again")
    offender, why = stored_path_problem(workdir, MANIFEST)
    if offender is not None:  # a pipe, a directory or a link out of the work dir where the manifest belongs
        drop([offender], why, then="and every result is made again")
    for rel, why in unverified_results(workdir):  # what no check of its content names: no run recorded it so
        if workdir / rel in named:  # named already (remove=False leaves it in place)
            continue
        path = regular(rel)
        if path is not None:
            drop([path], why)
    return removed


def orphan_figures(config: dict, workdir: Path) -> list[tuple[Path, str]]:
    """(path, why) of each figure in a scene's directory or results/limits/ that no rule of the
    config makes any more (a scene whose kind changed keeps its old kind's figures otherwise, and
    the HTML report and a reader would take them for current ones)."""
    from analysis.paths import CAPTIONS_DIR, GLANCE_FIGURE, LIMITS_DIR, caption_name, limit_figure, scene_dir
    from theory.registry import law_claims

    from .scenes import kind_of, scene_figures

    out = []
    kinds = {scene: kind_of(scene, sc) for scene, sc in config["scenes"].items()}
    wanted = {scene_dir(scene): set() for scene in kinds}
    for fig in scene_figures(kinds):  # a variant draws no joint figure: its kind's primary scene does
        scene, name = fig.split("/", 1)
        wanted[scene_dir(scene)].add(name)
    wanted[LIMITS_DIR] = {limit_figure(c) for c in law_claims(set(kinds.values()))}
    for rel, names in wanted.items():
        for png in _files(workdir, rel, "*.png"):
            if png.name not in names:
                scene = rel.removeprefix(f"{RESULTS}/")
                where = f"the scene {scene} (kind {kinds[scene]})" if scene in kinds else rel
                out.append((png, f"a figure that no rule of this config makes for {where} any more"))
    # Each figure's caption (the report job writes one per figure it shows): one of a figure no
    # rule makes any more would caption nothing current.
    limit_figures = [f"{LIMITS_DIR.removeprefix(RESULTS + '/')}/{name}" for name in wanted[LIMITS_DIR]]
    captions = {caption_name(f) for f in [*scene_figures(kinds), *limit_figures, GLANCE_FIGURE]}
    for rst in _files(workdir, CAPTIONS_DIR, "*.rst"):
        if rst.name not in captions:
            out.append((rst, "the caption of a figure that no rule of this config makes any more"))
    return out


def _files(workdir: Path, rel: str, pattern: str) -> list[Path]:
    """The files ``pattern`` of the folder ``rel`` of the work directory, sorted; none where the folder
    is missing or a link (a link out of the work directory is verify's to name)."""
    folder = Path(workdir) / rel
    if folder.is_symlink() or not folder.is_dir():
        return []
    return sorted(folder.glob(pattern))


def verify_presets(config: dict, workdir: Path) -> list[str]:
    """make tradeoff's check of every preset run it keeps (pipeline.runs.preset_runs, each in its
    own work directory under results/presets/): a preset whose stored files fail verify (a
    verdicts.json or a records file copied from another run, a damaged one) has its verdicts.json
    removed, so that make tradeoff runs that preset again, whose own preflight names and removes
    each failing file in its log and whose run rebuilds them.  One line per preset so treated."""
    workdir = Path(workdir)
    out = []
    for preset in preset_runs(config):
        rel = preset_workdir(config, preset)
        if rel == ".":
            continue
        offender, why = stored_path_problem(workdir, rel, directory=True)
        if offender is not None:
            remove_stored(offender)
            out.append(f"{os.path.relpath(offender, workdir)}: {why}; removed, so that this run rebuilds it")
            continue
        verdicts = workdir / rel / VERDICTS_JSON
        if not os.path.lexists(verdicts):
            continue  # the preset's run starts anyway, and its preflight names what fails
        failing = verify({**config, "preset": preset}, workdir / rel, remove=False)
        if failing:
            remove_stored(verdicts)
            more = f" (and {len(failing) - 1} more)" if len(failing) > 1 else ""
            out.append(
                f"{rel}: {failing[0]}{more}; its {VERDICTS_JSON} removed, so that this run runs the preset "
                f"again (its log, {log_path(preset, PRESETS_DIR)}, names each file it removes)"
            )
    return out


def workdir_problem(workdir: Path) -> str:
    """Why ``workdir`` cannot be a work directory, in one line, or "": a path that is, or runs
    through, something other than a directory (a file, a device); or one inside the results/ of
    another work directory, whose every run removes what it did not make itself (the two would
    remove each other's results at every run)."""
    workdir = Path(workdir)
    if workdir.is_symlink() and not workdir.exists():
        return (
            f"WORKDIR {workdir}: a link to {os.readlink(workdir)}, which does not exist; give a directory "
            "(it is made if missing)"
        )
    for p in (workdir, *workdir.parents):
        if os.path.lexists(p) and not p.is_dir():
            what = not_a_regular_file(p) or "a file"
            return f"WORKDIR {workdir}: {p} is {what}, not a directory; give a directory (it is made if missing)"
    own = workdir / ".snakemake"
    for d in (own, own / "gcv"):  # the work directory's own records: never a file, never another place's
        if d.is_symlink():
            return f"WORKDIR {workdir}: {d} is a link; remove it (the work directory keeps its own records there)"
        if os.path.lexists(d) and not d.is_dir():
            return f"WORKDIR {workdir}: {d} is no directory (Snakemake and the checks keep records there); remove it"
    real = workdir.resolve()
    for p in (real, *real.parents):
        if real.is_relative_to(p.parent / PRESETS_DIR):
            break  # a preset's own work directory, which make tradeoff keeps there (and its preflight skips)
        if p.name == RESULTS and (p.parent / ".snakemake").is_dir():
            return (
                f"WORKDIR {workdir}: it lies inside {p}, the results of the work directory {p.parent}, whose every "
                "run removes the files it did not make; give a directory outside it"
            )
    return ""


#: The lock a make target holds on its work directory from its preflight to its Snakemake's end
#: (``--then``): the file holds the pid of the process that holds it, which is that Snakemake's.
RUN_LOCK = ".snakemake/gcv/run.lock"


def hold_run_lock(workdir: Path) -> tuple[int | None, str]:
    """(a descriptor of WORKDIR's RUN_LOCK, held, with this process's pid written in it; "") or
    (None, the line that names the run holding it).  The kernel drops the lock with the last
    process that holds the descriptor: a killed run leaves none behind."""

    path = Path(workdir) / RUN_LOCK
    for d in (Path(workdir) / ".snakemake", path.parent):  # never a folder of another place
        if d.is_symlink():
            return None, f"{d} is a link; remove it (the work directory keeps its own records there)"
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        return None, f"{path.parent}: {e.strerror}; the work directory must be writable (the run keeps its lock there)"
    if os.path.lexists(path) and not path.is_symlink() and (what := not_a_regular_file(path)):
        return None, f"{path} is {what}; remove it (the run lock is a file of its own)"
    try:  # never through a link: the pid it writes would replace another file's contents
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o644)
    except OSError as e:
        if e.errno in (errno.EROFS, errno.EACCES):
            return None, f"{path}: {e.strerror}; the work directory must be writable (the run keeps its lock there)"
        return None, f"{path}: {e.strerror}; remove it (the run lock is a file of the work directory's own)"
    pid = lock_or_holder(fd)
    if pid is not None:
        os.close(fd)
        return None, (
            f"another run holds {workdir}: Snakemake pid {pid} is running there; wait for it to end, or stop it "
            f"(kill {pid}), then run again"
        )
    _name_in_lock(fd, os.getpid())
    return fd, ""


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m pipeline.verify", description=__doc__.split("\n\n")[0])
    p.add_argument("config", type=Path, help="the config file the run will use")
    p.add_argument("workdir", type=Path, help="the work directory (where results/ is)")
    p.add_argument("--preset", help="the preset the run selects (as --config preset=P)")
    p.add_argument("--preset-runs", action="store_true", help="also every preset run of make tradeoff")
    p.add_argument(
        "--then",
        nargs=argparse.REMAINDER,
        help="the commands to run holding the run lock, separated by --and-then (each after the last succeeded)",
    )
    a = p.parse_args(argv)
    commands = then_commands(a.then or [])
    if a.then and not all(commands):
        p.error(f"--then {' '.join(a.then)}: an empty command before or after {AND_THEN}")
    if why := workdir_problem(a.workdir):
        print(f"python -m pipeline.verify: {why}", file=sys.stderr)
        return 2
    try:
        config = complete_scenes(load_config_file(a.config))
        if a.preset is not None:
            config = {**config, "preset": a.preset}
        check_config(config, passes=a.workdir / THEORY_PASSES)  # then Snakemake's own check solves nothing
    except ConfigError as e:
        print(f"python -m pipeline.verify: {e}", file=sys.stderr)
        return 2
    if a.preset_runs and "tradeoff" not in config:
        print(
            "python -m pipeline.verify: tradeoff: missing; make tradeoff needs the config's tradeoff section "
            "(its cases and omega_dts, as config.yaml's) and its presets",
            file=sys.stderr,
        )
        return 2
    lock = None
    if a.then:  # a config refused leaves nothing in the work directory, not even this lock
        lock, why = hold_run_lock(a.workdir)
        if lock is None:
            print(f"python -m pipeline.verify: {why}", file=sys.stderr)
            return 3 if why.startswith("another run holds") else 2
    from .locks import running_pid

    pid = running_pid(a.workdir.resolve()) if a.workdir.is_dir() else None
    if pid is not None:  # its files and its lock are left alone: Snakemake's advice, --unlock, would break it
        print(
            f"python -m pipeline.verify: another run holds {a.workdir}: Snakemake pid {pid} is running there; "
            f"wait for it to end, or stop it (kill {pid}), then run again",
            file=sys.stderr,
        )
        return 3
    if a.workdir.is_dir():
        try:
            lines = verify(config, a.workdir) + (verify_presets(config, a.workdir) if a.preset_runs else [])
            for line in lines:
                print(f"python -m pipeline.verify: {line}", file=sys.stderr)
        except StoredFileError as e:
            print(f"python -m pipeline.verify: {e}", file=sys.stderr)
            return 2
    if lock is not None:
        from .locks import LockError, clear_stale_lock

        try:
            if done := clear_stale_lock(a.workdir.resolve()):
                print(done, file=sys.stderr)
        except (LockError, OSError) as e:
            print(f"python -m pipeline.verify: {e}", file=sys.stderr)
            return 1
        os.set_inheritable(lock, True)  # each command holds it too, until it ends
        for command in commands[:-1]:
            if status := run_holding(lock, command):
                return status
        sys.stdout.flush()
        sys.stderr.flush()
        _name_in_lock(lock, os.getpid())
        try:
            os.execvp(commands[-1][0], commands[-1])
        except OSError as e:
            print(f"python -m pipeline.verify: cannot run {commands[-1][0]}: {e.strerror}", file=sys.stderr)
            return 1
    return 0


#: The word between two commands of ``--then``.
AND_THEN = "--and-then"


def then_commands(words: list[str]) -> list[list[str]]:
    """``--then``'s words as its commands, split at AND_THEN (an empty one stays, to be refused)."""
    out = [[]]
    for w in words:
        if w == AND_THEN:
            out.append([])
        else:
            out[-1].append(w)
    return out if words else []


def _name_in_lock(lock: int, pid: int) -> None:
    """Write ``pid`` in the run lock: the process a second run names (hold_run_lock) and may stop.
    One write of a fixed width, so that a second run never reads it half written (empty)."""
    os.pwrite(lock, f"{pid:<20d}\n".encode(), 0)
    os.ftruncate(lock, 21)


def run_holding(lock: int, command: list[str]) -> int:
    """Run one of ``--then``'s commands but the last as a child that inherits the run lock, its pid
    written in it while it runs (a killed preflight leaves the lock with the child that still works):
    its exit status (128 + N when signal N ended it), or 1 when it cannot start."""
    import subprocess

    sys.stdout.flush()
    sys.stderr.flush()
    try:
        child = subprocess.Popen(command, close_fds=False)
    except OSError as e:
        print(f"python -m pipeline.verify: cannot run {command[0]}: {e.strerror}", file=sys.stderr)
        return 1
    _name_in_lock(lock, child.pid)
    while True:
        try:
            status = child.wait()
            break
        except KeyboardInterrupt:  # the terminal's Ctrl-C reached the child as well: wait for its end
            continue
    _name_in_lock(lock, os.getpid())
    return 128 - status if status < 0 else status  # killed by signal N: 128 + N, as a shell says


if __name__ == "__main__":
    try:
        raise SystemExit(main())
    except KeyboardInterrupt:  # Ctrl-C before the target's Snakemake started: one line, as a shell's status
        print("python -m pipeline.verify: interrupted; nothing ran (start the target again)", file=sys.stderr)
        raise SystemExit(130) from None
