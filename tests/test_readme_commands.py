"""Every command in the README's code blocks runs: for real on a tiny config where a run is
needed, as a dry run where one shows enough (the long preset, the SLURM profiles, the test
targets that CI runs for real).  A README command no rule here knows fails the test: this
is the guard for every future README change."""

import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT, copy_of_workflow, shipped_config, tiny_config

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]


def readme_commands() -> list[str]:
    """Each line of the README's sh blocks, comments stripped, optional [...] parts both ways."""
    out = []
    for block in re.findall(r"```sh\n(.*?)```", (ROOT / "README.md").read_text(), re.S):
        for line in block.splitlines():
            cmd = line.split("  #")[0].split(" # ")[0].strip()
            if not cmd:
                continue
            out.append(re.sub(r"\s*\[([^]]*)\]", r" \1", cmd).strip())
            if "[" in cmd:
                out.append(re.sub(r"\s*\[[^]]*\]", "", cmd).strip())
    return out


@pytest.fixture
def work(request, tmp_path):
    """The directory a README command runs in.  main/ is a private copy of the session's tiny
    workflow (its make run done once for the session), made only for a command that reads or
    reruns it, as a user's would on their results; the others do not wait for it."""
    (tmp_path / "tiny.yaml").write_text(yaml.safe_dump(tiny_config()))
    args, _ = how_to_run(request.node.callspec.params["cmd"], tmp_path)
    if any(str(tmp_path / "main") in a for a in args):
        copy_of_workflow(request.getfixturevalue("tiny_workflow"), tmp_path / "main")
    return tmp_path


def how_to_run(cmd: str, work: Path) -> tuple[list[str], str]:
    """The command as the test runs it, and how (real, dry)."""
    cfg = str(work / "tiny.yaml")
    args = shlex.split(cmd.replace("my.yaml", cfg))
    if args[:1] == ["make"]:
        target = args[1]
        if target == "lint":
            return ["make", "lint"], "real"
        if target in ("test", "test-fast", "test-browser", "test-slurm"):
            return ["make", "-n", target], "dry (CI runs it for real)"
        if target == "run-long":
            return ["make", "run-long", f"WORKDIR={work}", "SNAKEFLAGS=-n"], "dry, on config.yaml"
        if target == "clean":
            scratch = work / "scratch"
            (scratch / "results").mkdir(parents=True, exist_ok=True)
            return ["make", "clean", f"WORKDIR={scratch}"], "real, on a scratch directory"
        if target in ("run", "report", "tradeoff"):
            return ["make", target, f"CONFIG={cfg}", f"WORKDIR={work / 'main'}"], "real"
    if args[0].endswith("/snakemake"):
        extra = ["-d", str(work / ("profile" if "--profile" in args else "main"))]
        if "--profile" in args and "-n" not in args:
            extra.append("-n")  # a dry run of the SLURM profiles (make test-slurm runs them)
        return [args[0], *extra, *args[1:]], "real" if "-n" not in extra + args else "dry"
    if args[0].endswith("/python"):
        if "bench/horizon.py" in args:  # two verdicts.json: the tiny run's, twice
            v = str(work / "main/results/verdicts.json")
            args = [args[0], "bench/horizon.py", v, v]
        return args, "real"
    raise AssertionError(f"README command {cmd!r} has no rule in tests/test_readme_commands.py: add one")


COMMANDS = readme_commands()


def test_the_readme_shows_the_two_commands():
    assert "make run" in COMMANDS and "make test" in COMMANDS


@pytest.mark.parametrize("cmd", COMMANDS)
def test_every_readme_command_runs(cmd, work):
    """Each command on its own copy of the tiny workflow, so that the commands run in parallel; what a
    command makes is checked where it is new (the copy starts from a finished make run)."""
    report = work / "main/results/report.html"
    assert not report.exists()  # the shared build makes no report.html: make report must
    verdicts = work / "main/results/verdicts.json"
    if cmd == "make report":  # and on a verdicts.json cut short it rebuilds it first, not a stale report
        clean = verdicts.read_text()
        verdicts.write_text(clean[:500])
        # A why edited after the run reaches the HTML report, which no job made stale.
        cfg = yaml.safe_load((work / "tiny.yaml").read_text())
        cfg["scenes"]["pulse"]["why"] = "An edited reason, with `code` and a t* to escape."
        (work / "tiny.yaml").write_text(yaml.safe_dump(cfg))
    nested = work / "main/results/presets/fast/results/similarity"
    garbage = work / "main/results/presets/fast/results/flyoff/records_dt.h5"
    if cmd == "make tradeoff":  # a stale energy where the preset's run looks: the shared one replaces it
        nested.mkdir(parents=True)
        (nested / "energy.json").write_text('{"chain": 7, "value": 0.5}')
        garbage.parent.mkdir(parents=True)  # and a records file the preset's preflight must refuse
        garbage.write_bytes(b"not HDF5")
    args, how = how_to_run(cmd, work)
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, f"{cmd} ({how}: {' '.join(args)}):\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
    if cmd == "make report":
        assert report.stat().st_size > 100_000 and "results/verdicts.json: not valid JSON" in r.stderr
        assert "An edited reason, with" in report.read_text(errors="replace")
        strip = lambda text: [{k: v for k, v in x.items() if k != "cost"} for x in json.loads(text)]  # noqa: E731
        assert strip(verdicts.read_text()) == strip(clean)
    if cmd.endswith("-m theory claims --json"):  # every claim recomputed, as JSON
        rows = json.loads(r.stdout)
        assert len(rows) >= 30 and {"id", "printed", "computed", "agrees"} <= set(rows[0])
        assert {row["id"]: row["agrees"] for row in rows}["n10.t_star"] is False
    if cmd.endswith("--scenes"):  # every scene completed from its kind's row
        scenes = yaml.safe_load(r.stdout.rsplit("\n", 2)[0])["scenes"]
        assert scenes["pulse"] == {k: v for k, v in tiny_config()["scenes"]["pulse"].items() if k != "why"}
    if cmd == "make run":  # on a finished run: the preflight keeps every result, no job runs
        assert "Nothing to be done" in r.stdout + r.stderr and "removed" not in r.stderr, r.stderr[-3000:]
    if cmd == "make tradeoff":
        assert (work / "main/results/tradeoff_verdicts.json").exists()
        # The preset's run read this run's theory results (rules/presets.smk, shared_theory) and
        # solved no exact chain itself.
        log = (work / "main/results/presets/logs/fast.txt").read_text()
        assert "results/flyoff/records_dt.h5: " in log and "removed, so that this run rebuilds it" in log, log[:3000]
        assert garbage.stat().st_size > 1000  # made again by the same run
        ran = log.split("Job stats:")[1].split("total")[0]
        assert "simulate" in ran and "exact_chains" not in ran and "similarity_energy" not in ran, ran
        for name in ("energy.json", "exact_chains.json"):
            assert (nested / name).read_bytes() == (work / "main/results/similarity" / name).read_bytes(), name
    if cmd == "make clean":
        assert not (work / "scratch/results").exists()


def test_make_run_recovers_after_a_kill(tiny_workflow, tmp_path):
    """SIGKILL the whole make run mid-run, while LAMMPS runs and records are written; the next make
    run, without flags, gives the same verdicts.  It starts from the tiny workflow with the fly-off
    scene and everything after it gone, so that only those are run again."""
    main = tiny_workflow / "results/verdicts.json"
    killed = copy_of_workflow(tiny_workflow, tmp_path / "killed")
    shutil.rmtree(killed / "results/flyoff")
    (killed / "results/verdicts.json").unlink()
    args = ["make", "run", f"CONFIG={killed / 'tiny.yaml'}", f"WORKDIR={killed}"]
    proc = subprocess.Popen(
        args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    deadline = time.time() + 120
    while time.time() < deadline and not (killed / "results/flyoff/records_dt.h5").exists():
        time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (killed / "results/verdicts.json").exists(), "the run finished before the kill"
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]

    def numbers(path):
        import json

        return {x["claim"]: {k: v for k, v in x.items() if k != "cost"} for x in json.loads(path.read_text())}

    assert numbers(killed / "results/verdicts.json") == numbers(main)


def _findings_rows() -> list[dict]:
    """The README's findings table: claim, printed, theory, LAMMPS value and 3 sigma, similarity."""
    text = (ROOT / "README.md").read_text().split("## What it finds")[1].split("\n## ")[0]
    rows = []
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("| `") and len(cells) == 5:
            lammps, sigma3 = cells[3].split("+-")
            rows.append(
                {
                    "claim": cells[0].strip("`"),
                    "printed": cells[1],
                    "theory": cells[2],
                    "lammps": lammps,
                    "sigma3": sigma3.split()[0],
                    "similarity": cells[4],
                }
            )
    return rows


def _number(text: str) -> tuple[float, float]:
    """A printed number and half a unit of its last digit ("1/3" is exact)."""
    text = text.strip()
    if "/" in text:
        a, b = text.split("/")
        return float(a) / float(b), 1e-15
    decimals = len(text.split(".")[1]) if "." in text else 0
    return float(text), 0.5 * 10.0**-decimals * (1 + 1e-9)


def _chord_cell(law: str, text: str, energy: float) -> tuple[float, float, float]:
    """A similarity cell "X at N = M" of the chord law's comparisons: (X shown, half its last digit,
    the chord law's value at M recomputed: its count over N^(1/3), its local exponent, or its own
    deviation from the exact chain)."""
    from theory import flyoff

    shown, n = (part.strip() for part in text.split(" at N = "))
    n = int(float(n.replace("10^", "1e")))
    value = {
        "chord_counts": lambda: flyoff.flyoff_count(n) / n ** (1 / 3),
        "chord_count_exponent": lambda: flyoff.count_local_exponent(n),
        "chord_velocities": lambda: flyoff.lattice_error(n, energy),
    }[law]()
    return (*_number(shown), value)


def test_the_readme_findings_are_the_workflows(tiny_workflow):
    """Each row of "What it finds": the printed column is the registry's, and the LAMMPS column
    agrees with the tiny run's record within both 3 sigma (the theory and similarity columns:
    tests/test_theory_claims.py, where the exact chains are solved once).  Fails when a number of
    the README goes stale."""
    import json

    from analysis.decisions import max_abs
    from analysis.limits import COVERAGE
    from theory import registry

    rows = _findings_rows()
    assert len(rows) >= 10
    records = {r["claim"]: r for r in json.loads((tiny_workflow / "results/verdicts.json").read_text())}
    config = shipped_config()
    tiny = tiny_config()
    for row in rows:
        entry = registry.claim(row["claim"])
        assert row["printed"].strip() == "1/3" or _number(row["printed"])[0] == entry["printed"], row
        rec = records[row["claim"]]
        plain = {"value": rec["simulation"], "uncertainty": COVERAGE * max_abs(rec["uncertainty"])}
        limit = rec.get("asymptotic", plain)
        scene = entry["scene"]
        same_chains = tiny["scenes"][scene]["n"] == config["scenes"][scene]["n"]
        if "asymptotic" not in rec and not same_chains:
            continue  # a value of the paper's chains, which the tiny run does not simulate
        if "value" in limit:  # the tiny run's horizon may not determine a law's limit
            readme, sigma3 = _number(row["lammps"])[0], _number(row["sigma3"])[0]
            assert abs(readme - limit["value"]) <= sigma3 + limit["uncertainty"] + 1e-12, (row, limit["value"])
