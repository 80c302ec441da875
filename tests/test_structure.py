"""The shape the design promises: data flows one way, every registry name resolves."""

import ast
import importlib
import inspect
import re
from pathlib import Path

import pytest

from analysis.observables import OBSERVABLES
from theory import registry

ROOT = Path(__file__).resolve().parent.parent


def _imports(package: str) -> set[str]:
    names = set()
    for path in (ROOT / package).glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
    return names


def test_the_simulation_side_never_imports_analysis():
    assert not {"analysis", "pipeline"} & _imports("lammps_inputs")
    assert not {"analysis", "lammps_inputs", "pipeline"} & _imports("theory")


def test_the_workflow_glue_sits_above_the_rest():
    """pipeline/ (the config's checks and runs) imports the others; none of them imports it."""
    assert "pipeline" not in _imports("analysis")
    assert {"theory", "analysis"} <= _imports("pipeline")


def test_every_observable_and_theory_function_of_the_registry_exists():
    for c in registry.claims():
        assert c["theory"] in registry.THEORY, c["id"]
        if "observable" in c:
            assert c["observable"] in OBSERVABLES, c["id"]
            assert "scene" in c, c["id"]
        if "limit" in c:
            assert c["limit"]["power"] in registry.EXPONENTS and c["limit"]["quantity"] in ("coefficient", "exponent")


def test_every_rule_is_written_out_by_name_and_keeps_a_log():
    """grep -n '^rule ' rules/*.smk finds every rule (none is generated in a loop); each keeps a log."""
    from pipeline.scenes import SCENE_KINDS

    text = (ROOT / "Snakefile").read_text() + "".join(p.read_text() for p in (ROOT / "rules").glob("*.smk"))
    rules = re.findall(r"^(?:rule|use rule) .*?(?=^(?:rule|use rule|\S)|\Z)", text, re.S | re.M)
    named = re.findall(r"^rule (\w+):", text, re.M)
    assert named and len(named) == len(set(named))
    assert not re.search(r"^\s+rule:", text, re.M), "a rule generated in a loop"
    assert not re.search(r"^use rule", text, re.M), "a rule derived from another: grep cannot find its body"
    assert {"simulate", "compare", "plot"} <= set(named)
    for scene in SCENE_KINDS:  # one rule per stage, none per scene
        assert not [r for r in named if scene in r], scene
    for block in rules:
        name = block.split(":")[0]
        if name.strip() != "rule all":
            assert "log:" in block, f"{name} has no log"


def test_the_layout_table_names_every_part_of_the_tree():
    """Every top-level file or folder git tracks, every rule file and every module of the
    packages appears in the layout table of docs/layout.md (a newcomer's map of the tree),
    which the README links."""
    import subprocess

    assert "(docs/layout.md)" in (ROOT / "README.md").read_text()
    table = (ROOT / "docs/layout.md").read_text().split("## Layout", 1)[1].split("\n## ", 1)[0]
    git = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    # A copy of the tree that is no checkout (tests/test_workflow.py's new kind): its files are the tree.
    skip = {".venv", "__pycache__", ".pytest_cache"}
    tracked = (
        git.stdout.split()
        if git.returncode == 0
        else [
            str(p.relative_to(ROOT))
            for p in ROOT.rglob("*")
            if p.is_file() and not skip & set(p.relative_to(ROOT).parts)
        ]
    )
    top = {p.split("/")[0] for p in tracked} - {".gitignore", "README.md"}
    for name in sorted(top):
        assert f"`{name}" in table, name
    for smk in (ROOT / "rules").glob("*.smk"):
        assert smk.name in table, smk.name
    for package in ("pipeline", "lammps_inputs", "bench", "analysis", "theory", "docs"):
        for path in (*(ROOT / package).rglob("*.py"), *(ROOT / package).glob("*.md")):
            if path.stem not in ("__init__", "__main__"):
                assert path.name in table, f"{package}/{path.name}"


PACKAGES = ("theory", "lammps_inputs", "analysis", "pipeline")


def import_graph() -> dict[str, set[str]]:
    """Every project module -> the project modules it imports (at the top or inside a function)."""
    graph = {}
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):  # analysis/'s stage sub-packages too
            parts = path.relative_to(ROOT).with_suffix("").parts
            mod = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            deps = set()
            for node in ast.walk(ast.parse(path.read_text())):
                if isinstance(node, ast.ImportFrom):
                    base = node.module or ""
                    if node.level:  # relative: from .x import y, or from . import x
                        here = mod if path.stem == "__init__" else mod.rpartition(".")[0]
                        base = f"{here}.{base}" if base else here
                    names = [base] if node.module else [f"{base}.{a.name}" for a in node.names]
                    deps |= {n for n in names if n.split(".")[0] in PACKAGES}
                elif isinstance(node, ast.Import):
                    deps |= {a.name for a in node.names if a.name.split(".")[0] in PACKAGES}
            graph[mod] = {d for d in deps if d != mod}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every import cycle, as the modules along it (depth-first search)."""
    found, state = [], {}

    def visit(mod, path):
        state[mod] = "open"
        for dep in sorted(graph.get(mod, ())):
            if state.get(dep) == "open":
                found.append(path[path.index(dep) :] + [dep] if dep in path else [mod, dep])
            elif dep not in state:
                visit(dep, path + [dep])
        state[mod] = "done"

    for mod in sorted(graph):
        if mod not in state:
            visit(mod, [mod])
    return found


def test_no_module_imports_one_that_imports_it_back():
    graph = import_graph()
    assert {
        "analysis.reporting.report",
        "analysis.judging.decisions",
        "analysis.records.files",
        "analysis.cost.tradeoff",
    } <= set(graph)
    assert cycles(graph) == []
    # The check finds a cycle where there is one.
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == [["a", "b", "c", "a"]]


def test_the_snakefile_does_not_load_the_report():
    text = (ROOT / "Snakefile").read_text() + "".join(p.read_text() for p in (ROOT / "rules").glob("*.smk"))
    assert "analysis.reporting.report" not in text.replace("python -m analysis report", "")


def test_the_analysis_command_line_docstring_lists_every_sub_command():
    import analysis.__main__ as cli

    for name in cli.COMMANDS:
        assert f"python -m analysis {name} " in cli.__doc__, name


def test_the_figure_table_names_every_figure_a_make_target_draws():
    """docs/layout.md's figure table lists every figure that is no scene's: the window's, the
    glance figure, the laws' compensated figures and every .png analysis.paths names (tradeoff,
    Pareto), each with the function that draws it; a scene's figures are its row's, described by
    their functions (test_every_scene_figure_says_what_of_the_paper_it_redraws), not copied here."""
    import analysis.paths
    from analysis.paths import GLANCE_FIGURE, WINDOW_FIGURES
    from pipeline.scenes import SCENE_KINDS

    table = (ROOT / "docs/layout.md").read_text().split("## Figures", 1)[1].split("\n## ", 1)[0]
    names = {f"window/{f}" for f in WINDOW_FIGURES} | {GLANCE_FIGURE, "limits/<claim>.png"}
    # Every figure a rule writes is named in analysis.paths (the rules spell no path themselves).
    names |= {v.removeprefix("results/") for v in vars(analysis.paths).values() if str(v).endswith(".png")}
    assert {"tradeoff.png", "tradeoff_pareto.png"} <= names
    # Both ways: every row is a figure some target draws, and every function a row names exists.
    rows = re.findall(r"^\| `([^`]+)` \| `(\w+)` \| `([\w.]+)` \|", table, re.M)
    assert {figure for figure, _, _ in rows} == names
    for figure, _, function in rows:
        module, _, attr = function.rpartition(".")
        assert callable(getattr(importlib.import_module(module), attr, None)), (figure, function)
        assert figure.partition("/")[0] not in SCENE_KINDS, figure  # a scene's: its function says it


def test_every_scene_figure_says_what_of_the_paper_it_redraws():
    """python -m pipeline.scenes lists each figure of each row with its function's first sentence,
    which cites the paper (a figure, an equation, a section or the Introduction): the one
    description of a scene figure, read from the source as the config check reads it."""
    import subprocess
    import sys

    from analysis.figures.plot import FIGURE_FUNCTIONS
    from pipeline.scenes import SCENE_KINDS, figure_descriptions

    words = figure_descriptions()
    assert set(words) == set(FIGURE_FUNCTIONS)
    out = subprocess.run(
        [sys.executable, "-m", "pipeline.scenes"], capture_output=True, text=True, check=True, cwd=ROOT
    ).stdout
    for name, kind in SCENE_KINDS.items():
        for f in kind.figures:
            stem = Path(f).stem
            assert re.search(r"Figs?\. \d|Eqs?\. \d|Sec\. [IV]|Introduction", words[stem]), (f, words[stem])
            assert f"| `{name}/{f}` | `{stem}` | {words[stem]} |" in out, f


def test_the_scene_table_is_the_one_home_of_a_kind():
    """Each scene kind the config may name is one row of pipeline.scenes.SCENE_KINDS, and the row
    is complete: every figure it names has its drawing function, it feeds claims of the registry,
    and every claim's scene is a row."""
    from analysis.figures.plot import FIGURE_FUNCTIONS
    from pipeline.config import load_schema, schema_name, schema_problems
    from pipeline.scenes import SCENE_KINDS, scene_claims
    from theory.registry import claims

    definitions = load_schema()["definitions"]
    for name, kind in SCENE_KINDS.items():
        assert kind.figures and all(Path(f).stem in FIGURE_FUNCTIONS for f in kind.figures), name
        assert kind.requirements and scene_claims(name) and schema_name(name) in definitions, name
        assert schema_problems(name) == [], name
        for f in kind.figures:  # the figures whose jobs get the similarity pulse's energy take it
            takes = inspect.signature(FIGURE_FUNCTIONS[Path(f).stem]).parameters
            assert ("energy" in takes) == (f in kind.similarity_figures), (name, f)
            assert ("scenes" in takes) == (f in kind.joint_figures), (name, f)  # and every scene's runs
    assert {c["scene"] for c in claims() if "scene" in c} <= set(SCENE_KINDS)


def test_a_figure_without_a_function_is_refused_by_name(tmp_path):
    """The plot command names a figure file no function of analysis.figures.plot draws, before reading anything."""
    import subprocess
    import sys

    r = subprocess.run(
        [sys.executable, "-m", "analysis", "plot", str(tmp_path / "fig99.png"), "--runs", str(tmp_path / "none.h5")],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert r.returncode == 1 and "no figure function for" in r.stderr and "fig99.png" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


#: The libraries a job loads only when it needs them.
HEAVY = ("scipy", "scipy.optimize", "scipy.interpolate", "scipy.integrate")
HEAVY += ("matplotlib", "MDAnalysis", "h5py", "lammps")
#: What parsing the Snakefile may load of them (each job's parse on a cluster node too): none.
#: theory loads scipy's transforms and special functions at their first use, scipy.optimize
#: where a root is solved; the main process's theory checks load them (pipeline.config).
PARSE_IMPORTS = set()
#: What each job's module may load, by the job's command module.
JOB_IMPORTS = {
    "lammps_inputs.simulate": set(),
    "lammps_inputs": set(),
    "lammps_inputs.window": set(),
    "analysis.observables.window_sampler": set(),
    "analysis.figures.plot": {"matplotlib"},
    "analysis.reporting.report": set(),
    "analysis.judging.verdicts": set(),
    "pipeline.verify": set(),
}


def _loaded(code: str) -> set[str]:
    import subprocess
    import sys

    probe = code + f"\nimport sys; print(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    r = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return set(r.stdout.split())


def test_parsing_the_snakefile_loads_only_its_list_of_libraries():
    """The Snakefile's imports and what its parse computes (the config check as a job runs it,
    without the theory checks; the exact chains' list; what the theory job hands each scene's
    theory) load no library beyond PARSE_IMPORTS: no matplotlib, MDAnalysis, h5py or LAMMPS."""
    text = (ROOT / "Snakefile").read_text()
    imports = "\n".join(
        block
        for block in re.findall(r"^(?:from \S+ import \([^)]*\)|from \S+ import [^\n(]+|import [^\n]+)$", text, re.M)
    )
    code = (
        imports
        + "\nfrom pipeline.config import load_config_file\nconfig = complete_scenes(load_config_file('config.yaml'))\n"
        + "check_config(config, with_theory=False)\nexact_chains(config)\nscene_theory_inputs(config)\n"
    )
    assert "from pipeline.config import" in imports and "from pipeline.runs import (" in imports
    assert _loaded(code) <= PARSE_IMPORTS


@pytest.mark.parametrize("module", sorted(JOB_IMPORTS))
def test_a_job_loads_only_the_libraries_it_needs(module):
    assert _loaded(f"import {module}") <= JOB_IMPORTS[module]


def test_an_analysis_command_loads_a_library_only_where_it_needs_it():
    """``python -m analysis CMD`` loads no library before CMD's own code asks for one: its
    handling of the store's errors (analysis.__main__.run) loads no h5py, so that the verdicts,
    their figures and the report, which read no record, do without it."""
    code = (
        "import contextlib, io\nfrom analysis.__main__ import COMMANDS, run\n"
        "for cmd in COMMANDS:\n"
        "    with contextlib.redirect_stdout(io.StringIO()):\n"
        "        try:\n            run([cmd, '--help'])\n        except SystemExit:\n            pass\n"
    )
    assert _loaded(code) == set()


def test_only_a_cluster_venv_holds_the_slurm_executor():
    """Snakemake imports every installed executor plugin at each start, and the SLURM one imports
    pandas: the set-up of make run and make test installs no executor plugin (pyproject's
    dependencies and test extra); the slurm extra pins it, and make venv-slurm and make
    test-slurm install it (docs/cluster.md)."""
    import subprocess
    import tomllib

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    default = project["dependencies"] + project["optional-dependencies"]["test"]
    assert not [d for d in default if d.startswith("snakemake-executor-plugin")], default
    assert project["optional-dependencies"]["slurm"] == ["snakemake-executor-plugin-slurm==2.8.0"]
    dry = lambda target: (
        subprocess.run(  # noqa: E731
            ["make", "-n", "-W", "pyproject.toml", target],
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    )
    installs = lambda target: re.findall(r'pip install .* -e "\.\[([a-z,]+)\]"', dry(target))  # noqa: E731
    assert installs("venv") == ["test"]
    assert installs("venv-slurm") == installs("test-slurm") == ["test", "test,slurm"]
    assert installs("run") == installs("test") == ["test"]


def test_a_run_ends_without_waiting_for_the_schedulers_timer():
    """Snakemake's scheduler leaves a non-daemon timer behind that the interpreter waits for: the
    Snakefile's onsuccess and onerror cancel it (pipeline.hooks.run_ended), the scheduler's own timer as
    Snakemake makes it, before it fires, and no other thread."""
    import threading
    from types import SimpleNamespace

    from snakemake.scheduling.job_scheduler import JobScheduler

    from pipeline.hooks import stop_reevaluation_timers

    text = (ROOT / "Snakefile").read_text()
    for hook in ("onsuccess", "onerror"):
        assert re.search(rf"^{hook}:\n    run_ended\(workflow\)$", text, re.M), hook
    scheduler = SimpleNamespace(_open_jobs=threading.Semaphore(0))
    JobScheduler._schedule_reevalutation(scheduler, 60)  # the scheduler's timer, as Snakemake starts it
    other = threading.Timer(60, lambda: None)
    other.start()
    try:
        (timer,) = [t for t in threading.enumerate() if isinstance(t, threading.Timer) and t is not other]
        assert stop_reevaluation_timers() == 1
        timer.join(timeout=10)
        assert not timer.is_alive() and other.is_alive()
        assert not scheduler._open_jobs.acquire(blocking=False)  # cancelled, not fired
        assert stop_reevaluation_timers() == 0
    finally:
        other.cancel()


#: The longest each doc may grow (lines), and the longest a cell of docs/layout.md's tables may be
#: (characters): the README is the way in, reference material lives in docs/ (issue 43).
DOC_LINES = {"README.md": 160, "docs/speed.md": 300}
LAYOUT_CELL = 300


def doc_problems(name: str, text: str) -> list[str]:
    """What is wrong with one doc by the limits above: too many lines, a table cell of
    docs/layout.md over LAYOUT_CELL characters, a dated section (docs describe the present)."""
    out = []
    lines = text.splitlines()
    if name in DOC_LINES and len(lines) > DOC_LINES[name]:
        out.append(f"{name}: {len(lines)} lines, at most {DOC_LINES[name]}")
    for number, line in enumerate(lines, 1):
        if name == "docs/layout.md" and line.startswith("|"):
            out += [
                f"{name}:{number}: a table cell of {len(cell.strip())} characters, at most {LAYOUT_CELL}"
                for cell in line.strip().strip("|").split("|")
                if len(cell.strip()) > LAYOUT_CELL
            ]
        if re.match(r"#+ .*\b(19|20)\d\d-\d\d-\d\d\b", line) or re.match(r"#+ .*\bsession \d+", line):
            out.append(f"{name}:{number}: a dated section: {line}")
    return out


def test_the_docs_keep_their_limits():
    """The README within 160 lines and docs/speed.md within 300, no cell of docs/layout.md over
    300 characters, no doc with a dated section; the README links what it moved out."""
    docs = ["README.md", *(str(p.relative_to(ROOT)) for p in sorted((ROOT / "docs").glob("*.md")))]
    assert "docs/speed.md" in docs and "docs/layout.md" in docs
    problems = [p for name in docs for p in doc_problems(name, (ROOT / name).read_text())]
    assert problems == []
    readme = (ROOT / "README.md").read_text()
    for moved in ("docs/config.md", "docs/recovery.md", "docs/layout.md"):
        assert f"]({moved})" in readme, moved
    # The check finds each kind of problem where there is one.
    assert doc_problems("README.md", "x\n" * 161) == ["README.md: 161 lines, at most 160"]
    assert doc_problems("docs/layout.md", f"| a | {'b' * 301} |")[0].endswith("301 characters, at most 300")
    assert doc_problems("docs/speed.md", "### 2026-12-18: faster")[0].startswith("docs/speed.md:1: a dated")


def _code_strings(path: Path) -> list[tuple[int, str]]:
    """(line, text) of every string literal of a module's code, its docstrings left out."""
    tree = ast.parse(path.read_text())
    docs = {
        id(node.body[0].value)
        for node in ast.walk(tree)
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef))
        and node.body
        and isinstance(node.body[0], ast.Expr)
        and isinstance(node.body[0].value, ast.Constant)
    }
    return [
        (node.lineno, node.value)
        for node in ast.walk(tree)
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docs
    ]


def test_each_stored_path_has_one_home_in_the_workflow():
    """Every path the workflow writes is spelt once, in analysis.paths: no rule file, the Snakefile,
    a module of pipeline/ or another module of analysis/ writes out a path under results/ (a
    string that names results/ or one of the files analysis.paths names)."""
    import analysis.paths

    homes = {name: value for name, value in vars(analysis.paths).items() if name.endswith("_JSON")}
    assert {"VERDICTS_JSON", "ENERGY_JSON", "ASYMPTOTICS_JSON"} <= set(homes)
    spelt = ["results/", "records_{", "/records.h5", "/window.h5", "/verdicts.json", *homes.values()]
    found = []
    for path in [ROOT / "Snakefile", *(ROOT / "rules").glob("*.smk")]:
        for number, line in enumerate(path.read_text().splitlines(), 1):
            code = line.split("#")[0]
            if code.strip().startswith('"""'):
                continue  # a helper's docstring: words, not a path
            found += [f"{path.name}:{number}: {s}" for s in spelt if re.search(rf"[\"'][^\"']*{re.escape(s)}", code)]
    for path in [*(ROOT / "pipeline").glob("*.py"), *(ROOT / "analysis").glob("*.py")]:
        if path.name == "paths.py":
            continue
        # A sentence that names a file (a report's words, a --help) is no path; a command line is.
        literal = [(n, t) for n, t in _code_strings(path) if " " not in t or t.startswith("python -m")]
        found += [f"{path.name}:{n}: {s}" for n, text in literal for s in spelt if s in text]
    assert found == []


#: The stages of analysis/, in the order the data flows (docs/layout.md, "The data flow, by
#: stage"); the cost comes before the report, which reads the tradeoff tables.
STAGES = ("reading", "records", "observables", "fitting", "judging", "figures", "cost", "reporting")


def test_analysis_is_in_stage_sub_packages_without_a_cycle_or_an_import_of_a_later_stage():
    """Every module of analysis/ but its command line and its paths sits in the sub-package of its
    stage, whose __init__ docstring says what enters it and what leaves it; no module imports a
    module of a later stage (at the top or inside a function), and the imports have no cycle."""
    analysis = ROOT / "analysis"
    assert {p.name for p in analysis.glob("*.py")} == {"__init__.py", "__main__.py", "paths.py"}
    assert {p.name for p in analysis.iterdir() if p.is_dir() and p.name != "__pycache__"} == set(STAGES)
    for stage in STAGES:
        words = ast.get_docstring(ast.parse((analysis / stage / "__init__.py").read_text())) or ""
        assert "Enters:" in words and "Leaves:" in words, stage
    graph = import_graph()

    def stage_of(mod: str) -> int | None:
        parts = mod.split(".")
        return STAGES.index(parts[1]) if parts[0] == "analysis" and len(parts) > 1 and parts[1] in STAGES else None

    # A scene figure beside its kind's observables draws with the kit the figures stage hands it
    # (analysis.figures.plot.figure_kit): its module imports no later stage either.
    later = [
        f"{mod} imports {dep}"
        for mod, deps in graph.items()
        if stage_of(mod) is not None
        for dep in deps
        if stage_of(dep) is not None and stage_of(dep) > stage_of(mod)
    ]
    assert later == []
    assert cycles({m: d for m, d in graph.items() if m.startswith("analysis")}) == []


def test_the_scene_table_counts_each_kinds_claims_from_the_registry():
    """docs/layout.md's scene table gives each kind's number of claims: the registry's count of the
    claims whose ``scene`` is that kind, not a number typed once and left to go stale."""
    from collections import Counter

    from theory import registry

    counts = Counter(c.get("scene") for c in registry.claims())
    rows = re.findall(r"^\| `(\w+)` [^\n]*\| (\d+) \|$", (ROOT / "docs/layout.md").read_text(), re.M)
    # The shipped kinds (a new kind's row is not among the four files it takes).
    assert {kind for kind, _ in rows} == {"ten_particle", "short_chains", "pulse", "flyoff", "hertz"}, rows
    for kind, n in rows:
        assert int(n) == counts[kind], (kind, n, counts[kind])


def _named_functions(entry) -> set[tuple[str, str]]:
    """(role, name) of every observable and theory function a claim names, its ``beside`` rows' included."""
    out = set()
    if isinstance(entry, dict):
        for key, value in entry.items():
            if key in ("observable", "theory", "continuum") and isinstance(value, str):
                out.add(("observable" if key == "observable" else "theory", value))
            else:
                out |= _named_functions(value)
    elif isinstance(entry, list):
        for item in entry:
            out |= _named_functions(item)
    return out


def test_the_hertz_kind_is_the_four_files_of_a_kind_and_its_theory_module():
    """Where every piece of the shipped Hertz kind is defined (docs/layout.md, "Scenes"): its row in
    pipeline/scenes.py, its claims in theory/claims.toml, its observables and figures in one module
    of analysis/observables/, its scenes in config.yaml, and its theory functions in theory/hertz.py
    (its own theory module), the four files a new kind touches and no other."""
    import yaml

    from analysis.figures.plot import FIGURE_FUNCTIONS
    from analysis.observables import OBSERVABLES
    from pipeline.scenes import SCENE_KINDS, kind_of
    from theory.registrar import THEORY
    from theory.registry import claims

    def home(f) -> str:
        return str(Path(inspect.getsourcefile(f)).resolve().relative_to(ROOT))

    row = SCENE_KINDS["hertz"]
    packages = ("analysis", "lammps_inputs", "pipeline", "theory")
    code = [p for package in packages for p in (ROOT / package).rglob("*.py")]
    rows = [p for p in code if '"hertz": SceneKind(' in p.read_text()]
    assert [str(p.relative_to(ROOT)) for p in rows] == ["pipeline/scenes.py"]
    fed = [c for c in claims() if c.get("scene") == "hertz"]
    assert fed
    named = set().union(*(_named_functions(c) for c in fed))
    observables = {home(OBSERVABLES[n]) for role, n in named if role == "observable"}
    theory = {home(THEORY[n]) for role, n in named if role == "theory"}
    figures = {home(FIGURE_FUNCTIONS[Path(f).stem]) for f in row.figures}
    requirements = {home(f) for f in (row.run_length, *row.requirements)}
    assert observables | figures == {"analysis/observables/hertz.py"}
    assert theory == {"theory/hertz.py"} and requirements == {"pipeline/scenes.py"}
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    assert [s for s, v in config["scenes"].items() if kind_of(s, v) == "hertz"], "no hertz scene in config.yaml"


def test_a_module_of_figures_alone_is_a_kind_module(monkeypatch):
    """analysis.observables loads every module of its package and counts as a kind's (KIND_MODULES,
    whose files pipeline.scenes reads for the figures' descriptions) each one that registers an
    observable or a scene figure: a module of figures alone is one, a module that registers nothing
    is not."""
    import types

    from analysis import observables
    from analysis.observables.measured import FIGURE_FUNCTIONS

    figures_only, nothing = types.ModuleType("analysis.observables.figs"), types.ModuleType("analysis.observables.x")

    def a_figure(runs, path):
        """A figure."""

    a_figure.__module__ = figures_only.__name__
    monkeypatch.setitem(FIGURE_FUNCTIONS, "a_figure", a_figure)
    assert observables.registering([figures_only, nothing]) == (figures_only,)
    monkeypatch.delitem(FIGURE_FUNCTIONS, "a_figure")
    # Every module of the package whose functions fill either registry, and the shipped kinds' among them.
    homes = {f.__module__ for f in (*OBSERVABLES.values(), *FIGURE_FUNCTIONS.values())}
    kinds = {m.__name__ for m in observables.KIND_MODULES}
    assert kinds == {h for h in homes if h.startswith("analysis.observables.")}
    shipped = ("hertz", "pulse_reading", "short_chain")
    assert kinds >= {f"analysis.observables.{m}" for m in shipped}


def _trace_files(trace: str) -> list[tuple[int, str]]:
    """The numbered files of one trace of docs/layout.md: each hop as ``N `path```."""
    return [(int(n), path) for n, path in re.findall(r"(?<![\w.])(\d+)\s+`([\w/.]+\.\w+)`", trace)]


def test_the_two_traces_count_the_files_they_name():
    """docs/layout.md's traces from a verdict to its LAMMPS input and theory function: their files
    are numbered 1..N once each, each exists, the header states N, and the theory function each
    names in bold is the claim's, defined in the file the trace gives it."""
    doc = (ROOT / "docs/layout.md").read_text().split("## Two traces", 1)[1].split("\n## ", 1)[0]
    traces = re.split(r"\n(?=\*\*)", doc)
    traces = [t for t in traces if re.match(r"\*\*(`rebound\.coefficient`|Fig\. 12)", t)]
    assert len(traces) == 2
    for trace, claim_id, function in (
        (traces[0], "rebound.coefficient", "rebound_coefficient"),
        (traces[1], "flyoff.eq41_velocities", "flyoff_eq41_deviation"),
    ):
        files = _trace_files(trace)
        numbers = [n for n, _ in files]
        assert numbers == list(range(1, len(files) + 1)), numbers
        paths = [p for _, p in files]
        assert len(set(paths)) == len(paths), paths
        assert all((ROOT / p).is_file() for p in paths), [p for p in paths if not (ROOT / p).is_file()]
        header = trace.split("\n\n", 1)[0]
        assert re.search(rf"\b{len(files)} (files|with the figure)", header), (header, len(files))
        entry = next(c for c in registry.claims() if c["id"] == claim_id)
        assert entry["theory"] == function
        home = re.search(rf"\*\*the theory function\s+`{function}`\*\*\s+\(\d+\s+`([\w/.]+)`", trace)
        assert home and f"def {function}(" in (ROOT / home.group(1)).read_text(), function


#: The modules each stamped kind of job starts from (pipeline.config._JOB_SOURCES): the simulate
#: job's LAMMPS driver and its store step, the window's driver, sampler and store; the modules of
#: analysis/__main__.py's own imports come with them.
JOB_ENTRIES = {
    "lammps": (
        "lammps_inputs.simulate",
        "analysis.reading.binary_dump",
        "analysis.reading.conversion",
        "analysis.records.store",
        "lammps_inputs.chain",
    ),
    "window": ("lammps_inputs.window", "analysis.observables.window_sampler", "analysis.records.store"),
}


def _module_files(mod: str) -> set[str]:
    """The files Python runs to import ``mod``: its own and each enclosing package's __init__."""
    parts, files = mod.split("."), set()
    for i in range(1, len(parts) + 1):
        base = ROOT.joinpath(*parts[:i])
        files |= {str(p.relative_to(ROOT)) for p in (base.with_suffix(".py"), base / "__init__.py") if p.is_file()}
    return files


@pytest.mark.parametrize("jobs", sorted(JOB_ENTRIES))
def test_a_jobs_code_stamp_covers_every_module_it_imports(jobs):
    """A kind of job's stamp (pipeline.config.code_sha256) holds every file its modules import, at the
    top or inside a function, with the command line's own imports: an edit of any of them makes its
    outputs again (a sampler's edit had left the window's records as an older code made them).  A
    package that loads every module it holds (analysis.observables) is stamped whole."""
    from pipeline.config import _JOB_SOURCES

    graph = import_graph()
    seen, todo = set(), [*JOB_ENTRIES[jobs], *graph["analysis.__main__"] - {"analysis"}]
    todo = [m for m in todo if not m.startswith("analysis.") or m in JOB_ENTRIES[jobs] or m.count(".") == 1]
    while todo:
        mod = todo.pop()
        if mod in seen:
            continue
        seen.add(mod)
        todo += [d for d in graph.get(mod, ()) if d in graph]
    files = set().union(*map(_module_files, seen))
    if any(f.startswith("analysis/observables/") for f in files):
        files |= {str(p.relative_to(ROOT)) for p in (ROOT / "analysis/observables").glob("*.py")}
    stamped = {str(p.relative_to(ROOT)) for pattern in _JOB_SOURCES[jobs] for p in ROOT.glob(pattern)}
    assert files - stamped == set(), sorted(files - stamped)
    assert "lammps_inputs/window.py" in files if jobs == "window" else "lammps_inputs/simulate.py" in files
