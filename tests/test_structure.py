"""The shape the design promises: data flows one way, every registry name resolves."""

import ast
import re
from pathlib import Path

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
    from analysis.figures import FIGURES

    text = (ROOT / "Snakefile").read_text() + "".join(p.read_text() for p in (ROOT / "rules").glob("*.smk"))
    rules = re.findall(r"^(?:rule|use rule) .*?(?=^(?:rule|use rule|\S)|\Z)", text, re.S | re.M)
    named = re.findall(r"^rule (\w+):", text, re.M)
    assert named and len(named) == len(set(named))
    assert not re.search(r"^\s+rule:", text, re.M), "a rule generated in a loop"
    assert not re.search(r"^use rule", text, re.M), "a rule derived from another: grep cannot find its body"
    for scene in FIGURES:
        assert {f"store_{scene}", f"plot_{scene}"} <= set(named)
    for block in rules:
        name = block.split(":")[0]
        if name.strip() != "rule all":
            assert "log:" in block, f"{name} has no log"


def test_the_readme_layout_table_names_every_part_of_the_tree():
    """Every top-level file or folder git tracks, every rule file and every module of the
    packages appears in the README's layout table (a newcomer's map of the tree)."""
    import subprocess

    table = (ROOT / "README.md").read_text().split("## Layout", 1)[1].split("\n## ", 1)[0]
    tracked = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    top = {p.split("/")[0] for p in tracked} - {".gitignore", "README.md"}
    for name in sorted(top):
        assert f"`{name}" in table, name
    for smk in (ROOT / "rules").glob("*.smk"):
        assert smk.name in table, smk.name
    for package in ("pipeline", "lammps_inputs", "bench"):
        for py in (ROOT / package).glob("*.py"):
            if py.stem not in ("__init__", "__main__"):
                assert py.name in table, f"{package}/{py.name}"
