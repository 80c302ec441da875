"""Every command in the code blocks of the README and docs/layout.md runs: for real on a tiny config where a run is
needed, as a dry run where one shows enough (the long preset, the SLURM profiles, the test
targets that CI runs for real).  A README command no rule here knows fails the test: this
is the guard for every future README change."""

import json
import re
import shlex
import subprocess
from collections import Counter
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT, copy_of_workflow, make_run_killed_when, shipped_config, tiny_config

pytestmark = [pytest.mark.workflow, pytest.mark.lammps]


#: The files whose sh blocks are run: the README, and docs/layout.md, which shows the tools' commands.
SHOWN_IN = ("README.md", "docs/layout.md")


def readme_commands() -> list[str]:
    """Each line of the sh blocks of SHOWN_IN, comments stripped, optional [...] parts both ways."""
    out = []
    text = "".join((ROOT / name).read_text() for name in SHOWN_IN)
    for block in re.findall(r"```sh\n(.*?)```", text, re.S):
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
        if "-d" in args:  # the README's own work directory: the test's copy stands in for it
            k = args.index("-d")
            args = args[:k] + args[k + 2 :]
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
    if cmd == "make report":  # after a killed make run, on damaged results: see make_report_after_a_kill
        clean, killed_output = make_report_after_a_kill(work)
    nested = work / "main/results/presets/fast/results/similarity"
    # flyoff runs at the preset's step (the other scenes of the tiny config set their own).
    garbage = work / "main/results/presets/fast/results/flyoff/records_dt.h5"
    if cmd == "make tradeoff":  # a stale energy where the preset's run looks: the shared one replaces it
        nested.mkdir(parents=True)
        (nested / "energy.json").write_text('{"chain": 7, "value": 0.5}')
        garbage.parent.mkdir(parents=True)  # and a records file the preset's preflight must refuse
        garbage.write_bytes(b"not HDF5")
        # and the lock a killed run leaves on this run's outputs, which make tradeoff clears
        locks = work / "main/.snakemake/locks"
        locks.mkdir(parents=True, exist_ok=True)
        (locks / "0.output.lock").write_text("results/tradeoff_verdicts.json\nresults/report.md\n")
    args, how = how_to_run(cmd, work)
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, f"{cmd} ({how}: {' '.join(args)}):\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
    if cmd == "make report":
        from tests.test_provenance import check_every_damage_rebuilt

        assert report.stat().st_size > 100_000 and "results/verdicts.json: not valid JSON" in r.stderr
        assert "An edited reason, with" in report.read_text(errors="replace")
        strip = lambda text: [{k: v for k, v in x.items() if k != "cost"} for x in json.loads(text)]  # noqa: E731
        assert strip(verdicts.read_text()) == strip(clean)
        check_every_damage_rebuilt(work / "main", killed_output + r.stdout + r.stderr)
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
        # The preset's run read this run's theory results and every record whose runs the preset
        # leaves as they are (rules/presets.smk, shared_results): it solved no exact chain, computed
        # no theory, ran no window and simulated only the scene at the preset's step.
        log = (work / "main/results/presets/logs/fast.txt").read_text()
        assert "results/flyoff/records_dt.h5: " in log and "removed, so that this run rebuilds it" in log, log
        assert garbage.stat().st_size > 1000  # made again by the same run
        ran = log.split("Job stats:")[1].split("total")[0]
        rules = set(re.findall(r"^(\w+)\s+\d+$", ran, re.M))
        assert "simulate" in rules and not rules & {"exact_chains", "similarity_energy", "theory"}, ran
        assert "window" not in ran and "asymptotics" not in ran, ran
        assert re.findall(r"wildcards: scene=(\w+)", log) == ["flyoff"], log
        for name in ("energy.json", "exact_chains.json"):
            assert (nested / name).read_bytes() == (work / "main/results/similarity" / name).read_bytes(), name
        shared = ("ten_particle/records_2dt.h5", "window/pulse/dt/window.h5", "window/asymptotics.json")
        for rel in (*shared, "theory_verdicts.json", "scene_theory.json"):
            assert (nested.parent / rel).read_bytes() == (work / "main/results" / rel).read_bytes(), rel
        # Each verdicts.json names the preset of its every record: the fast preset's verdicts (which
        # may differ from the run's) cannot be read as the run's.
        for where, preset in (("main/results", tiny_config()["preset"]), ("main/results/presets/fast/results", "fast")):
            records = json.loads((work / where / "verdicts.json").read_text())
            assert records and {r["preset"] for r in records} == {preset}, where
    if cmd == "make clean":
        assert not (work / "scratch/results").exists()


def make_report_after_a_kill(work: Path) -> tuple[str, str]:
    """The state the README's make report is tested on, as a user may leave a work directory: every
    damage of tests/test_provenance.py (EVERY_DAMAGE), then a make run SIGKILLed mid-run (while
    LAMMPS runs and records are written; its preflight has named each damage), then verdicts.json
    cut short and a scene's why edited.  make report then clears the kill's lock, names the cut
    verdicts.json, rebuilds every damage and what the kill cut short, and reports the clean run's
    verdicts with the edited why (which reaches the HTML report, though no job made it stale).
    Returns the clean verdicts.json and the killed run's output."""
    from tests.test_provenance import damage_everything

    main = work / "main"
    verdicts = main / "results/verdicts.json"
    clean, written = verdicts.read_text(), verdicts.stat().st_mtime_ns
    damage_everything(main)
    cfg = work / "tiny.yaml"
    output = work / "killed.txt"
    rebuilt = main / "results/ten_particle/records_2dt.h5"  # removed by damage_everything
    make_run_killed_when(main, cfg, rebuilt.exists, output, timeout=120)
    assert verdicts.stat().st_mtime_ns == written, "the run finished before the kill"
    assert (main / ".snakemake/locks").is_dir() and any((main / ".snakemake/locks").iterdir()), "no lock was left"
    verdicts.write_text(clean[:500])
    edited = yaml.safe_load(cfg.read_text())
    edited["scenes"]["pulse"]["why"] = "An edited reason, with `code` and a t* to escape."
    cfg.write_text(yaml.safe_dump(edited))
    return clean, output.read_text()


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
                    "lammps_words": cells[3],
                    "similarity": cells[4],
                }
            )
    return rows


def _number(text: str) -> tuple:
    """A printed number and half a unit of its last digit ("1/3" is exact); a list "a, b" (a list
    claim's) gives the arrays of both."""
    if "," in text:
        import numpy as np

        pairs = [_number(part) for part in text.split(",")]
        return np.array([v for v, _ in pairs]), np.array([h for _, h in pairs])
    text = text.strip()
    if "/" in text:
        a, b = text.split("/")
        return float(a) / float(b), 1e-15
    mantissa, _, exponent = text.lower().partition("e")  # "7e-5": its last digit is the 7's
    decimals = (len(mantissa.split(".")[1]) if "." in mantissa else 0) - int(exponent or 0)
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

    import numpy as np

    from analysis.fitting import COVERAGE
    from analysis.judging.decisions import max_abs
    from theory import registry

    rows = _findings_rows()
    assert len(rows) >= 10
    records = {r["claim"]: r for r in json.loads((tiny_workflow / "results/verdicts.json").read_text())}
    config = shipped_config()
    tiny = tiny_config()
    for row in rows:
        entry = registry.claim(row["claim"])
        assert row["printed"].strip() == "1/3" or all(np.atleast_1d(_number(row["printed"])[0] == entry["printed"])), (
            row
        )
        rec = records[row["claim"]]
        plain = {"value": rec["simulation"], "three_sigma": COVERAGE * max_abs(rec["uncertainty"])}
        limit = rec.get("asymptotic", plain)
        scene = entry["scene"]
        same_chains = tiny["scenes"][scene]["n"] == config["scenes"][scene]["n"]
        if "asymptotic" not in rec and not same_chains:
            continue  # a value of the paper's chains, which the tiny run does not simulate
        if "value" in limit:  # the tiny run's horizon may not determine a law's limit
            readme, sigma3 = _number(row["lammps"])[0], _number(row["sigma3"])[0]
            assert np.all(np.abs(readme - np.asarray(limit["value"])) <= sigma3 + limit["three_sigma"] + 1e-12), (
                row,
                limit["value"],
            )


def readme_counts() -> dict:
    """The counts of the README's "What it finds": claims failing and passing on the default config,
    of how many, and the registry's claims whose recomputed value differs from the printed one."""
    text = " ".join((ROOT / "README.md").read_text().split("## What it finds")[1].split("\n## ")[0].split())
    run = re.search(
        r"On the default config (\d+) of the (\d+) claims fail and (\d+) pass; "
        r"LAMMPS judges (\d+) of the \2, theory alone (\d+);",
        text,
    )
    theory = re.search(r"differs from (\d+) of the registry's (\d+) printed values", text)
    assert run and theory, "the README's findings give no counts"
    fail, total, passed, lammps, alone = map(int, run.groups())
    return {
        "fail": fail,
        "total": total,
        "pass": passed,
        "lammps": lammps,
        "theory": alone,
        "differs": int(theory[1]),
        "registry": int(theory[2]),
    }


#: How far inside or outside its tolerance (|difference| / tolerance) a verdict of the tiny run may lie
#: and still differ on the default config, whose horizon is longer and whose steps are finer: the
#: tolerance's 3 sigma shrinks and the value moves by as much (measured: 1.44 at most).
MARGIN = (0.25, 4.0)


def test_the_readme_counts_are_the_runs(tiny_workflow):
    """The README's counts against a run: every claim LAMMPS judges is a record of it (the total,
    exactly), the failures add up, and the failing count is the run's within the verdicts that lie
    near their tolerance (MARGIN), the only ones a longer horizon and a finer step can move."""
    import numpy as np

    counts = readme_counts()
    records = json.loads((tiny_workflow / "results/verdicts.json").read_text())
    assert counts["total"] == len(records) and counts["fail"] + counts["pass"] == counts["total"]
    # The tiny config has every scene of config.yaml, so who judges each claim is the same (exactly).
    judged = Counter(r.get("judged_by", "lammps") for r in records)
    assert (counts["lammps"], counts["theory"]) == (judged["lammps"], judged["theory"]), judged
    # A record judged by theory alone is the same at every config: its verdict cannot move.
    margin = {
        r["claim"]: float(np.max(np.abs(r["difference"]) / np.asarray(r["tolerance"], float)))
        if r.get("judged_by") != "theory"
        else 0.0
        for r in records
    }
    failed = [r for r in records if r["verdict"] == "fail"]
    could_pass = sum(MARGIN[0] < margin[r["claim"]] < MARGIN[1] for r in failed)
    could_fail = sum(MARGIN[0] < margin[r["claim"]] < MARGIN[1] for r in records if r["verdict"] == "pass")
    assert len(failed) - could_pass <= counts["fail"] <= len(failed) + could_fail, (counts, len(failed))


def test_findings_md_quotes_the_runs_t_star(tiny_workflow):
    """docs/findings.md's LAMMPS t* of the 7-chain at the short chains' own step: the run's, to its
    digits (the tiny config runs the short chains as the default does), and the 10-chain's within
    the run's 3 sigma."""
    from analysis.fitting import COVERAGE
    from analysis.judging.decisions import max_abs

    text = " ".join((ROOT / "docs/findings.md").read_text().split())
    records = {r["claim"]: r for r in json.loads((tiny_workflow / "results/verdicts.json").read_text())}
    tiny, shipped = tiny_config(), shipped_config()
    assert tiny["scenes"]["short_chains"].get("omega_dt") == shipped["scenes"]["short_chains"].get("omega_dt")
    assert tiny["presets"][tiny["preset"]] == shipped["presets"][shipped["preset"]]
    n7 = re.search(r"(\d\.\d+) for N = 7, each at its scene's", text)
    assert n7 and abs(float(n7[1]) - records["n7.t_star"]["simulation"]) <= _number(n7[1])[1], n7[1]
    n10 = re.search(r"\((\d\.\d+) for N = 10,", text)
    rec = records["n10.t_star"]
    assert n10 and abs(float(n10[1]) - rec["simulation"]) <= COVERAGE * max_abs(rec["uncertainty"]) + 0.5e-5


def test_findings_md_says_which_laws_fail_over_the_papers_range(default_run):
    """docs/findings.md's sentence on the exponents: the four exponents fail over the paper's range
    and pass on their limits; KE/PE passes on both (the default run's paper-range verdicts)."""
    text = " ".join((ROOT / "docs/findings.md").read_text().split())
    assert (
        "each of the four fails over the paper's own range" in text
        and "KE/PE tends to 1 (Eq. 38), and passes there too" in text
    )
    four = ("pulse.amplitude_exponent", "pulse.width_exponent", "pulse.momentum_exponent", "rebound.exponent")
    for claim in (*four, "pulse.equipartition"):
        r = default_run[claim]
        there = "fail" if claim in four else "pass"
        assert (r["verdict"], r["at_paper_range"]["paper_range_verdict"]) == ("pass", there), claim


@pytest.fixture(scope="module")
def default_run() -> dict:
    """The default config's run, where this project holds one: results/verdicts.json by claim, if
    every record carries the identity config.yaml gives its scene (pipeline.runs.result_identities,
    computed from the config alone) and the window's series that of config.yaml's window.  Made by
    `make run`, never by the suite: it takes about a minute, and the numbers the docs quote from it
    cannot be had from the tiny run.  Skipped, saying why, where there is no such run (a fresh
    clone); the main writer's clone, which keeps a current `make run`, runs it."""
    return _identified_run(ROOT, shipped_config(), "make run")


@pytest.fixture(scope="module")
def long_run() -> dict:
    """The long preset's run (`make run-long`, in long/results/), by claim, checked as default_run's
    is against config.yaml at `preset: long`; skipped, saying why, where there is none (it takes
    minutes: no suite makes it)."""
    raw = yaml.safe_load((ROOT / "config.yaml").read_text())
    from pipeline.scenes import complete_scenes

    return _identified_run(ROOT / "long", complete_scenes({**raw, "preset": "long"}), "make run-long")


def _identified_run(workdir: Path, config: dict, target: str) -> dict:
    """workdir's results/verdicts.json by claim, if every record carries the identity ``config``
    gives its scene (pipeline.runs.result_identities, computed from the config alone) and the
    window's series that of its window; else the test skips, naming ``target``, which makes it."""
    from analysis.records.identity import identity_problem
    from pipeline.runs import result_identities

    path = workdir / "results/verdicts.json"
    if not path.exists():
        pytest.skip(f"no {path.relative_to(ROOT)}: `{target}` on config.yaml makes it")
    identities = result_identities(config)
    records = json.loads(path.read_text())
    window = workdir / "results/window/asymptotics.json"
    why = identity_problem(records, identities["results/verdicts.json"])
    if not why and window.exists():
        why = identity_problem(json.loads(window.read_text()), identities["results/window/asymptotics.json"])
    if why:
        pytest.skip(f"{path.parent.relative_to(ROOT)}/ holds another config's run ({why}): `{target}` on config.yaml")
    return {r["claim"]: r for r in records}


def _quoted(doc: str, pattern: str) -> tuple[str, ...]:
    """The numbers ``pattern`` (a regex with groups) captures in ``doc`` (whitespace made single
    spaces, as a reader sees it); fails naming the pattern when the doc no longer says it."""
    text = " ".join((ROOT / doc).read_text(encoding="utf-8").split())
    m = re.search(pattern, text)
    assert m, f"{doc} no longer says {pattern!r}: change the quote and this check together"
    return m.groups()


def _shows(text: str, value: float, what: str) -> None:
    """``text`` is ``value`` to the digits it shows (a relative size "+3.2 %" as a percentage; a
    value after "≈" to its two significant digits)."""
    text = text.replace("−", "-").replace(" ", "")
    if text.endswith("%"):
        text, value = text[:-1], 100.0 * value
    if text.startswith("≈"):
        text = text[1:]
        assert float(text) == float(f"{value:.2g}"), (what, text, value)
        return
    import numpy as np

    shown, half = _number(text)
    value = np.asarray(value, float)
    assert np.all(np.abs(shown - value) <= half), f"{what}: the doc shows {text}, the default run gives {value}"


def _sigma3(r: dict) -> float:
    from analysis.fitting import COVERAGE
    from analysis.judging.decisions import max_abs

    return COVERAGE * max_abs(r["uncertainty"])


def test_the_readme_quotes_the_default_run_exactly(default_run):
    """Every number the README quotes from a run, against the default config's run: the counts
    of "What it finds" exactly, each LAMMPS cell of its table (value and 3 sigma) to the digits it
    shows, the laws LAMMPS agrees with the similarity pulse on, and Eq. 41's miss.  The tiny run
    checks what it can on every `make test` (the tests above); this one, where the run is."""
    records = list(default_run.values())
    counts = readme_counts()
    judged = Counter(r.get("judged_by", "lammps") for r in records)
    run = {
        "fail": sum(r["verdict"] == "fail" for r in records),
        "pass": sum(r["verdict"] == "pass" for r in records),
        "total": len(records),
        "lammps": judged["lammps"],
        "theory": judged["theory"],
    }
    assert {k: counts[k] for k in run} == run, ({k: counts[k] for k in run}, run)
    for row in _findings_rows():
        r = default_run[row["claim"]]
        a = r.get("asymptotic", {})
        value, sigma3 = (a["value"], a["three_sigma"]) if "value" in a else (r["simulation"], _sigma3(r))
        _shows(row["lammps"], value, f"{row['claim']}'s LAMMPS value")
        _shows(row["sigma3"], sigma3, f"{row['claim']}'s 3 sigma")
        at = re.search(r" at N = ([\d^]+)", row["lammps_words"])
        if at:  # where a law without a limit was last measured
            n = str(10 ** int(at[1][3:])) if at[1].startswith("10^") else at[1]
            _shows(n, a["last"][0], f"{row['claim']}'s last N")
    laws, velocities = _quoted("README.md", r"LAMMPS agrees with it for all (\d+) laws and (Fig\. 12's velocities)")
    compared = [r for r in records if "similarity" in r]
    assert all(r["similarity"]["agrees"] for r in compared)
    # The laws: every comparison but Fig. 12's velocities and Fig. 8's collapse (not a law).
    assert int(laws) == sum(r["similarity"]["law"] not in ("chord_velocities", "profile_collapse") for r in compared)
    (miss,) = _quoted("README.md", r"Eq\. 41 as printed misses the fly-off by ([\d.]+) v0 N\^\(-1/6\)")
    _shows(miss, default_run["flyoff.eq41_velocities"]["simulation"], "Eq. 41's miss")
    hertz = default_run["hertz.energy_partition"]  # "5/4 for Hertz, which LAMMPS measures"
    assert abs(hertz["simulation"] - 1.25) <= _sigma3(hertz) and hertz["verdict"] == "fail"


def test_the_readme_counts_the_statements_that_hold_on_the_default_run(default_run):
    """The README's and docs/findings.md's "N of the M hold": the rows of docs/claims.md judged by
    claims (M) whose every claim passes on the default run (N), computed from the table and
    results/verdicts.json."""
    from tests.test_claims_audit import AUDIT, ID, audit_rows, kind

    judged = [ids for _, _, ids in audit_rows(AUDIT.read_text(encoding="utf-8")) if kind(ids) == "judged"]
    hold = [ids for ids in judged if all(default_run[i]["verdict"] == "pass" for i in ID.findall(ids))]
    for doc in ("README.md", "docs/findings.md"):
        held, of = _quoted(doc, r"(\d+) of the (\d+) statements hold (?:on the default run )?\(every claim that judges")
        assert (int(held), int(of)) == (len(hold), len(judged)), doc


def test_the_readmes_words_on_what_holds_are_the_default_runs(default_run):
    """The README's "The pulse's scaling exponents and the short-chain solution's form hold": every
    exponent claim of the pulse's laws (pulse.*_exponent, rebound.exponent) and Eqs. 8's form
    (n10.eq8_form) pass on the default run."""
    _quoted("README.md", r"(The pulse's scaling exponents and the short-chain solution's form hold)")
    named = [c for c in default_run if c.startswith("pulse.") and c.endswith("_exponent")]
    named += ["rebound.exponent", "n10.eq8_form"]
    assert len(named) >= 5 and all(default_run[c]["verdict"] == "pass" for c in named), named


#: docs/findings.md's quotes of the default run: (what the doc says, its numbers captured, and for
#: each the run's value it quotes, from the records by claim).
FINDINGS_QUOTES = [
    (r"\((\d\.\d+) for N = 10,", lambda r: [r["n10.t_star"]["simulation"]]),
    (r"(\d\.\d+) for N = 7, each at its scene's", lambda r: [r["n7.t_star"]["simulation"]]),
    (r"Particle 2 leaves at (\d\.\d+) \(not", lambda r: [r["n10.t_second_detachment"]["simulation"]]),
    (r"and then moves as (\d\.\d+) − 0\.0754 t", lambda r: [r["n10.zeta2_intercept"]["simulation"]]),
    (
        r"drifts at \(1 \+ (0\.\d+)\)/9 = (0\.\d+) v0",
        lambda r: [-r["n10.v1_rebound"]["simulation"], r["n10.eq10_drift_velocity"]["simulation"]],
    ),
    (
        r"a ~ t\^(−0\.\d+) over omega t = (\d+) \.\.\. (\d+)",
        lambda r: [
            r["pulse.amplitude_exponent"]["at_paper_range"]["value"],
            *map(float, r["pulse.amplitude_exponent"]["at_paper_range"]["range"].split()[0].split("..")),
        ],
    ),
    *(
        (
            rf"{words} (−?\d\.\d+) ± (\d\.\d+)(?: E0)? \((?:printed )?(−?\d\.\d+), ([+−][\d.]+ %)\)",
            lambda r, c=claim: _limit_quote(r[c]),
        )
        for words, claim in (
            (r"other limits\*\*: a", "pulse.amplitude_coefficient"),
            ("lambda", "pulse.width_coefficient"),
            ("forward energy", "pulse.energy_share_limit"),
        )
    ),
    (r"the crest a g_max (\d\.\d+) \(", lambda r: [r["pulse.crest_coefficient"]["asymptotic"]["value"]]),
    (
        r"K_f (\d\.\d+) ± (\d\.\d+) \(",
        lambda r: _limit_quote(r["pulse.momentum_coefficient"])[:2],
    ),
    (
        r"v\(n\) (−0\.\d+) ± (0\.\d+) \(−0\.1596; .* is the local value at n (≈ \d+),",
        lambda r: [*_limit_quote(r["rebound.coefficient"])[:2], r["rebound.coefficient"]["hsj_matches_at"]],
    ),
    (
        r"front at 1 % of the crest tends to (\d\.\d+) t\^\(1/3\), its rear to (−\d\.\d+) t",
        lambda r: [
            r["pulse.front_coefficient"]["asymptotic"]["value"],
            r["pulse.rear_coefficient"]["asymptotic"]["value"],
        ],
    ),
    (
        r"their offsets are (\d\.\d+) and (\d\.\d+) \(3 sigma (\d\.\d+) and (\d\.\d+), the fit.s and the range.s\)",
        lambda r: [
            *(r[f"pulse.{edge}_offset"]["simulation"] for edge in ("front", "rear")),
            *(3 * r[f"pulse.{edge}_offset"]["uncertainty"] for edge in ("front", "rear")),
        ],
    ),
    (
        r"rises through 1\.386 at N (≈ \d+) and 1\.397 \(HSJ\) at N (≈ \d+) and tends to (\d\.\d+) ± (\d\.\d+):",
        lambda r: [
            r["flyoff.end_velocity_coefficient"]["printed_value_matches_at"],
            r["flyoff.end_velocity_coefficient"]["hsj_matches_at"],
            *_limit_quote(r["flyoff.end_velocity_coefficient"])[:2],
        ],
    ),
    (
        r"over N\^\(1/3\), is (\d\.\d+) at N = 100 and (\d\.\d+) at 10\^4",
        lambda r: [_window_local(r["flyoff.count_coefficient"], n) for n in (100, 1e4)],
    ),
    (r"it holds near N (≈ \d+),", lambda r: [r["flyoff.count_coefficient"]["printed_value_matches_at"]]),
    (
        r"misses the fly-off velocities of Fig\. 12 by (\d\.\d+) v0",
        lambda r: [r["flyoff.eq41_velocities"]["simulation"]],
    ),
    (
        r"lattice's own (0\.\d+) at N = (\d+)",
        lambda r: [
            r["flyoff.eq41_velocities"]["similarity"]["per_n"][0][2],
            r["flyoff.eq41_velocities"]["similarity"]["per_n"][0][0],
        ],
    ),
    (
        r"its local exponent, (0\.\d+) ± (0\.\d+) at N = (\d+) \(the tail's mean (0\.\d+) ± (0\.\d+) over "
        r"N = (\d+) \.\.\. (\d+)\), is the chord law's (0\.\d+)",
        lambda r: _tail_quote(r["flyoff.count_exponent"]),
    ),
    (
        r"error against Eq\. 40 is ([\d.]+ %) \(simulation",
        lambda r: [r["rebound.first_particle_error"]["simulation"]],
    ),
    (r"LAMMPS's limits give (\d\.\d+)", lambda r: [r["pulse.a2_lambda"]["simulation"]]),
]


def _limit_quote(r: dict) -> list[float]:
    """A law's limit, its 3 sigma, the printed value and the limit's relative difference from it."""
    a = r["asymptotic"]
    return [a["value"], a["three_sigma"], r["paper"], (a["value"] - r["paper"]) / abs(r["paper"])]


def _window_local(r: dict, n: float, workdir: Path = ROOT) -> float:
    """The local value of a law (the fly-off count over N^(1/3), say) the moving window measured at
    chain length n, in workdir's run."""
    laws = json.loads((workdir / "results/limits/laws.json").read_text())
    law = next(x for x in laws if x["claim"] == r["claim"])
    ns, values = law["local"]["window"]["dt"][:2]
    return values[ns.index(n)]


def _tail_quote(r: dict) -> list[float]:
    """The count exponent's last local value (the verdict's), its 3 sigma and N; the tail's mean, its 3
    sigma and range; the chord law's value over it."""
    m, last = r["similarity"]["measured"], r["asymptotic"]["last"][0]
    lo, hi = (float(x) for x in m["range"].split(".."))
    assert hi == float(f"{last:.3g}"), (m["range"], last)  # the tail ends at the last N measured
    return [
        r["simulation"],
        _sigma3(r),
        last,
        m["value"],
        _sigma3({"uncertainty": m["sigma"]}),
        lo,
        last,
        r["similarity"]["value"],
    ]


def test_findings_md_quotes_the_default_run_exactly(default_run):
    """Every LAMMPS number of docs/findings.md (FINDINGS_QUOTES) against the default config's run,
    to the digits it shows; its theory numbers: tests/test_theory_claims.py, tests/test_statements.py."""
    for pattern, values in FINDINGS_QUOTES:
        got = values(default_run)
        shown = _quoted("docs/findings.md", pattern)
        assert len(shown) == len(got), pattern
        for text, value in zip(shown, got):
            _shows(text, value, pattern)
    for claim in (
        "n6.t_star",
        "n6.v_last_at_t_star",
        "n10.v1_rebound",
        "n10.final_velocities",
        "n10.energy_share_last3",
    ):
        assert default_run[claim]["verdict"] == "pass", f"docs/findings.md calls {claim} confirmed"


#: docs/similarity.md's table: each row's law and the claim whose limit its default-run column gives.
SIMILARITY_ROWS = {
    "crest a g_max": "pulse.crest_coefficient",
    "a(t)": "pulse.amplitude_coefficient",
    "lambda(t)": "pulse.width_coefficient",
    "front (1 % of the crest)": "pulse.front_coefficient",
    "rear": "pulse.rear_coefficient",
    "wavelength": "pulse.wavelength_coefficient",
    "K_f": "pulse.momentum_coefficient",
    "v(n)": "rebound.coefficient",
    "v(N)": "flyoff.end_velocity_coefficient",
    "forward energy / E0": "pulse.energy_share_limit",
    "equipartition KE/PE": "pulse.equipartition",
}


def test_similarity_md_quotes_the_default_run_exactly(default_run):
    """docs/similarity.md's numbers of the default run, to the digits shown: its table's columns
    "similarity pulse, default" and "LAMMPS limit, default" (each limit and its 3 sigma) and the
    fly-off rows; the laws and limits it counts and how far the printed coefficients miss; LAMMPS's
    energy limit and the default exact chain's energy with its 3 sigma (results/similarity/energy.json);
    the profile's convergence; the fly-off counts, Fig. 12's deviations, v(N) and the count
    exponent's tail; and the sigmas the tail model's form widens."""
    import numpy as np

    from analysis.fitting import COVERAGE
    from analysis.judging.chord import _within
    from theory import flyoff

    doc = "docs/similarity.md"
    rows = _table(doc, "| law | printed | similarity pulse, default | LAMMPS limit, default")
    assert set(SIMILARITY_ROWS) <= set(rows), sorted(rows)
    for law, claim in SIMILARITY_ROWS.items():
        r = default_run[claim]
        _shows(rows[law][1], r["similarity"]["value"], f"{doc}, {law}'s similarity pulse")
        value, sigma3 = (part.split(":")[0].strip() for part in rows[law][2].split("+-"))
        _shows(value, r["asymptotic"]["value"], f"{doc}, {law}")
        _shows(sigma3, r["asymptotic"]["three_sigma"], f"{doc}, {law}'s 3 sigma")
    count, exponent, fig12 = (
        default_run[f"flyoff.{c}"] for c in ("count_coefficient", "count_exponent", "eq41_velocities")
    )
    chord = re.fullmatch(
        r"chord law: no limit, (\S+) at N = 10\^4 \((\S+) at 10\^5\); every count equal",
        rows["fly-off count / N^(1/3)"][1],
    )
    assert count["asymptotic"]["last"][0] == 1e4
    _shows(chord[1], count["similarity"]["value"], "the chord law's count at 10^4")
    _shows(chord[2], flyoff.flyoff_count(10**5, count["similarity"]["energy"]) / 1e5 ** (1 / 3), "the law at 10^5")
    row = rows["fly-off count exponent"]
    law, lo, hi = re.match(r"chord law: (\S+) over N = (\d+)\.\.(\d+) ", row[1]).groups()
    _shows(law, exponent["similarity"]["value"], "the chord law's count exponent")
    assert exponent["similarity"]["range"] == f"{float(lo):.3g}..{float(hi):.3g}", exponent["similarity"]["range"]
    mean, sigma3 = re.match(r"the tail's mean (\S+) \+- (\S+) over the same N", row[2]).groups()
    tail = exponent["asymptotic"]["tail_mean"]
    _shows(mean, tail["value"], "the count exponent's tail mean")
    _shows(sigma3, COVERAGE * tail["sigma"], "its 3 sigma")
    row = rows["Fig. 12: largest \\|v - law\\| N^(1/6)"]
    own, n = re.match(r"chord law: (\S+) at N = (\d+), its own lattice error", row[1]).groups()
    first = fig12["similarity"]["per_n"][0]
    assert int(n) == first[0]
    _shows(own, first[2], "the chord law's own lattice error")
    miss, chord = re.match(r"Eq\. 41 misses by (\S+); the chord law by (\S+): agrees", row[2]).groups()
    _shows(miss, fig12["simulation"], "Eq. 41's miss")
    _shows(chord, fig12["similarity"]["value"], "the chord law's")
    compared = [r for r in default_run.values() if "similarity" in r]
    laws = [r for r in compared if r["similarity"]["law"] not in ("chord_velocities", "profile_collapse")]
    assert all(r["similarity"]["agrees"] for r in compared)
    n_laws, n_limits = _quoted(
        doc, r"predicts all (\d+) laws and Fig\. 12's velocities, with the energy as its only input: (\d+) limits"
    )
    assert (int(n_laws), int(n_limits)) == (len(laws), sum("value" in r["asymptotic"] for r in laws))
    missed = [
        abs(r["asymptotic"]["value"] - r["paper"]) / abs(r["paper"])
        for r in (default_run[c] for c in SIMILARITY_ROWS.values())
        if r["verdict"] == "fail"
    ]
    least, most = _quoted(doc, r"printed coefficients miss by ([\d.]+)-([\d.]+) %")
    _shows(f"{least} %", min(missed), "the smallest miss")
    _shows(f"{most} %", max(missed), "the largest miss")
    limit, sigma3 = _quoted(doc, r"LAMMPS's own energy limit is (\d\.\d+) \+- (\d\.\d+)")
    _shows(limit, default_run["pulse.energy_share_limit"]["asymptotic"]["value"], "the energy limit")
    _shows(sigma3, default_run["pulse.energy_share_limit"]["asymptotic"]["three_sigma"], "its 3 sigma")
    energy = json.loads((ROOT / "results/similarity/energy.json").read_text())
    eps, sigma3 = _quoted(doc, r"eps = (\d\.\d+) \+-\s?(\S+) \(3 sigma\)")
    _shows(eps, energy["value"], "the default energy")
    _shows(sigma3, COVERAGE * energy["sigma"], "its 3 sigma")
    (chain,) = _quoted(doc, r"\(`similarity.exact_chain`: (\d+) in config.yaml")
    assert int(chain) == energy["chain"] == shipped_config()["similarity"]["exact_chain"]
    # The profile's convergence to Ai^2 along the window (results/window/asymptotics.json).
    conv = json.loads((ROOT / "results/window/asymptotics.json").read_text())["profile_convergence"]
    (t, dev, *_), (t2, dev2, *_) = conv["dt"], conv["2dt"]
    start, t0, end = _quoted(doc, r"it falls from (\S+ %) at omega t = (\d+) to (\S+ %) at 10\^4")
    assert (float(t0), t[-1], t2[-1]) == (t[0], 1e4, 1e4)
    _shows(start, dev[0], "the deviation at the first sample")
    _shows(end, dev[-1], "the deviation at 10^4")
    (level,) = _quoted(doc, r"At 2 dt \(0\.1\) it levels off \((\S+ %) at 10\^4\)")
    _shows(level, dev2[-1], "the deviation at 2 dt")
    # The fly-off counts (flyoff.count_coefficient's similarity: [N, LAMMPS's, the law's]).
    counts = count["similarity"]["counts"]
    at_100, at_1e4 = _quoted(doc, r"LAMMPS's count/N\^\(1/3\) is (\S+) at N = 100, (\S+) at 10\^4")
    _shows(at_100, _window_local(count, 100.0), "the count at N = 100")
    _shows(at_1e4, _window_local(count, 1e4), "the count at N = 10^4")
    full, window, shown, at = _quoted(
        doc,
        r"at N = (\d+ \.\.\. \d+) \(full chains\) and N = (\d+ \.\.\. 10\^4) \(window\): ([\d, ]+) at N = "
        r"([^,]+(?:, [^,]+)*?), where",
    )
    ns = [int(float(x.replace("·10^", "e").replace("10^", "1e"))) for x in at.split(", ")]
    assert ns == [n for n, *_ in counts["window"]] and [int(x) for x in shown.split(", ")] == [
        c for _, c, _ in counts["window"]
    ]
    assert all(c == law for _, c, law in counts["full"] + counts["window"])
    assert full == f"{counts['full'][0][0]} ... {counts['full'][-1][0]}" and window == f"{ns[0]} ... 10^4"
    assert [c for _, c in count["similarity"]["exact"]] == [c for _, c, _ in counts["full"]]  # theory.exact's
    small, large = _quoted(doc, r"where 1\.7413 N\^\(1/3\) gives (\S+) \.\.\. (\S+)\.")
    _shows(small, 1.7413 * ns[0] ** (1 / 3), "the printed count at the first N")
    _shows(large, 1.7413 * ns[-1] ** (1 / 3), "the printed count at the last N")
    # Fig. 12: LAMMPS's deviation from the chord law against the law's own, per N; Eq. 41's.
    per_n = fig12["similarity"]["per_n"]
    at_200, at_1000, gap, away, eq41 = _quoted(
        doc,
        r"chord law is (\S+) at N = 200 and (\S+) at 1000, at most (\S+) from the law's own .* the same "
        r"particles lie (\S+) away \(it gives (\S+) N\^\(-1/6\) at the end\)",
    )
    assert (per_n[0][0], per_n[-1][0]) == (200, 1000)
    _shows(at_200, per_n[0][1], "the deviation at N = 200")
    _shows(at_1000, per_n[-1][1], "the deviation at N = 1000")
    _shows(gap, max(abs(m - own) for _, m, own, _ in per_n), "the largest gap to the law's own")
    _shows(away, fig12["simulation"], "Eq. 41's miss")
    _shows(eq41, default_run["flyoff.end_velocity_coefficient"]["theory"], "Eq. 41 at the end")
    end = default_run["flyoff.end_velocity_coefficient"]
    law, local, pulse, limit, sigma3 = _quoted(
        doc,
        r"the chord law gives (\S+) at N = 10\^4 against LAMMPS's local (\S+), on its way to the similarity "
        r"pulse's (\S+) \(LAMMPS's limit (\S+) \+- (\S+)\)",
    )
    assert end["similarity"]["at_largest_n"]["n"] == 1e4
    _shows(law, end["similarity"]["at_largest_n"]["value"], "the chord law's v(N) at 10^4")
    _shows(local, _window_local(end, 1e4), "LAMMPS's local v(N) at 10^4")
    _shows(pulse, end["similarity"]["value"], "the similarity pulse's v(N)")
    _shows(limit, end["asymptotic"]["value"], "LAMMPS's limit of v(N)")
    _shows(sigma3, end["asymptotic"]["three_sigma"], "its 3 sigma")
    # The count exponent's tail, and where the chord law comes within its 3 sigma of 1/3.
    mean, sigma3, rel, n_last, above, again, law, mean2, reach = _quoted(
        doc,
        r"over N = 387\.\.7071 the tail's mean is (\S+) \+- (\S+) with no trend beyond its scatter, (\S+ %) from "
        r"the printed 1/3\. .* at N = (\d+) the law still lies (\S+) above 1/3, more than the (\S+)\. .* "
        r"over the same tail: (\S+) against LAMMPS's (\S+) \+- \S+, agrees\. The chord law comes within that "
        r"3 sigma of 1/3 only from N = (\S+)\.",
    )
    band = COVERAGE * tail["sigma"]
    assert float(n_last) == float(f"{exponent['asymptotic']['last'][0]:.4g}")
    for text, value in ((mean, tail["value"]), (mean2, tail["value"]), (sigma3, band), (again, band)):
        _shows(text, value, "the count exponent's tail mean and its 3 sigma")
    _shows(rel, tail["value"] / exponent["paper"] - 1, "its distance from 1/3")
    _shows(above, flyoff.count_local_exponent(exponent["asymptotic"]["last"][0]) - 1 / 3, "the chord law above 1/3")
    _shows(law, exponent["similarity"]["value"], "the chord law's tail mean")
    _shows(reach.replace("·10^", "e"), _within(1 / 3, band), "where the chord law reaches 1/3")
    # The sigmas the tail model's form widens most (each limit's method names its one-sigma terms).
    terms = {}
    for claim in ("rebound.coefficient", "pulse.front_coefficient"):
        a = default_run[claim]["asymptotic"]
        terms[claim] = (
            a,
            {k: float(v) for k, v in re.findall(r"(fit|tail start|tail model|dt) ([\d.e+-]+\d)", a["method"])},
        )
    without, with_, model, fit, dt, front_without, front_with = _quoted(
        doc,
        r"v\(n\) \((\S+) to (\S+): the two readings differ by (\S+), against a one-sigma fit error of (\S+) and a "
        r"dt error of (\S+)\) and the front \((\S+) to (\S+)\)",
    )

    def both_readings(claim: str, shown_without: str, shown_with: str) -> dict:
        """A limit's 3 sigma without its tail model's term and with it, as the doc shows them."""
        a, part = terms[claim]
        without_model = COVERAGE * np.sqrt(sum(v**2 for k, v in part.items() if k != "tail model"))
        _shows(shown_without, without_model, f"{claim}'s 3 sigma without the tail model")
        _shows(shown_with, a["three_sigma"], f"{claim}'s 3 sigma")
        return part

    part = both_readings("rebound.coefficient", without, with_)
    for text, key in ((model, "tail model"), (fit, "fit"), (dt, "dt")):
        _shows(text, part[key], f"v(n)'s {key} sigma")
    both_readings("pulse.front_coefficient", front_without, front_with)


def _scene_run(scene: str) -> dict:
    """The default run's results/<scene>/verdicts.json by claim, identity-checked as default_run's
    records are (a variant's records are not in results/verdicts.json)."""
    from analysis.records.identity import identity_problem
    from pipeline.runs import result_identities

    path = f"results/{scene}/verdicts.json"
    records = json.loads((ROOT / path).read_text())
    why = identity_problem(records, result_identities(shipped_config())[path])
    assert not why, f"{path}: {why}"
    return {r["claim"]: r for r in records}


def _beside(record: dict, observable_quantity: str) -> dict:
    return next(b for b in record["beside"] if b["quantity"].startswith(observable_quantity))


def test_hertz_md_quotes_the_default_run_exactly(default_run):
    """docs/hertz.md's numbers of the default run, at alpha = 3/2 (scene hertz) and 2 (hertz_quadratic):
    its table's LAMMPS columns (K/U, the exponents, the speed coefficient, the widths, each with its
    3 sigma, to the digits shown, and each verdict), the impact's paragraph, and the pulse.equipartition
    record the identity at alpha = 1 is set beside."""
    runs = {"hertz": default_run, "hertz_quadratic": _scene_run("hertz_quadratic")}
    doc = "docs/hertz.md"
    for scene, (k, s, verdict) in zip(
        runs,
        _pairs(
            _quoted(
                doc,
                r"\| `hertz.energy_partition` \|[^|]*\|[^|]*\| ([\d.]+) ± ([\d.]+): \*\*(\w+)\*\* \| "
                r"([\d.]+) ± ([\d.]+) \(theory [\d.]+\): \*\*(\w+)\*\* \|",
            ),
            3,
        ),
    ):
        r = runs[scene]["hertz.energy_partition"]
        _shows(k, r["simulation"], f"{scene}'s K/U")
        _shows(s, _sigma3(r), f"{scene}'s K/U 3 sigma")
        # the variant's record names its own verdict so (analysis.judging.verdicts.variant_judgement)
        assert verdict == r["verdict" if scene == "hertz" else "variant_verdict"], scene
        # "LAMMPS's K/U lies far outside" Nesterenko's (the record's continuum, recomputed here)
        from theory import hertz

        continuum = hertz.compacton_energy_partition(shipped_config()["scenes"][scene]["contact_exponent"])
        assert abs(r["simulation"] - continuum) > 10 * _sigma3(r), scene
    shown = _quoted(
        doc,
        r"\| `hertz.lower_diffusion` \|[^|]*\|[^|]*\| (\S+), (\S+), ± (\S+): (\w+) \| (\S+), (\S+), ± (\S+): (\w+) \|",
    )
    for scene, (p, q, s, verdict) in zip(runs, _pairs(shown, 4)):
        r = runs[scene]["hertz.lower_diffusion"]
        _shows(f"{p},{q}", r["simulation"], f"{scene}'s exponents")
        _shows(s, _sigma3(r), f"{scene}'s exponents' 3 sigma")
        # the variant's record names its own verdict so (analysis.judging.verdicts.variant_judgement)
        assert verdict == r["verdict" if scene == "hertz" else "variant_verdict"], scene
    shown = _quoted(
        doc, r"\| its speed coefficient \(`beside`\) \|[^|]*\|[^|]*\| ([\d.]+) ± ([\d.]+) \| ([\d.]+) ± ([\d.]+) \|"
    )
    for scene, (c, s) in zip(runs, _pairs(shown, 2)):
        b = _beside(runs[scene]["hertz.solitary_wave"], "speed coefficient")
        _shows(c, b["simulation"], f"{scene}'s speed coefficient")
        _shows(s, 3 * b["uncertainty"], f"{scene}'s speed coefficient's 3 sigma")
    shown = _quoted(
        doc, r"\| its profile: [^|]*\|[^|]*\|[^|]*\| ([\d., ]+), ± (\S+) to (\S+) \| ([\d., ]+) ± (\S+) to (\S+) \("
    )
    for scene, (w, lo, hi) in zip(runs, _pairs(shown, 3)):
        b = _beside(runs[scene]["hertz.solitary_wave"], "profile")
        _shows(w, b["simulation"], f"{scene}'s widths")
        _shows(lo, 3 * min(b["uncertainty"]), f"{scene}'s widths' smallest 3 sigma")
        _shows(hi, 3 * max(b["uncertainty"]), f"{scene}'s widths' largest 3 sigma")
    impact = {
        r"its crest is ([\d.]+) v0 \(([\d.]+) v0 at α = 2\)": "the crest velocity",
        r"it carries ([\d.]+ %) of the impact energy \(([\d.]+ %) at α = 2\)": "the share of the impact energy",
    }
    for pattern, quantity in impact.items():
        for scene, (x,) in zip(runs, _pairs(_quoted(doc, pattern), 1)):
            b = _beside(runs[scene]["hertz.solitary_wave"], f"impact: {quantity}")
            _shows(x, b["simulation"], f"{scene}'s {quantity}")
    shown = _quoted(doc, r"every v0: ([\d.]+) and ([\d.]+) v0, ([\d.]+ %) and ([\d.]+ %)\)")
    for text, (scene, quantity) in zip(
        shown, [(s, q) for q in ("the crest velocity", "the share of the impact energy") for s in runs]
    ):
        _shows(
            text, _beside(runs[scene]["hertz.solitary_wave"], f"impact: {quantity}")["theory"], f"scipy's {quantity}"
        )
    for scene in runs:  # "every one lies within LAMMPS's 3 sigma"
        assert all(
            b["theory_inside"] for b in runs[scene]["hertz.solitary_wave"]["beside"] if "impact" in b["quantity"]
        )
    shown = _quoted(
        doc,
        r"rebounds at (\S+) v0 and particles 2, 3, 4 at (\S+), (\S+), (\S+) v0 \(α = 2: (\S+), (\S+), (\S+), (\S+)\)",
    )
    behind = {"hertz": shown[:4], "hertz_quadratic": shown[4:]}
    for scene, values in behind.items():
        b = _beside(runs[scene]["hertz.solitary_wave"], "impact: the final velocities")
        _shows(",".join(values), b["simulation"], f"{scene}'s particles left behind")
    # the identity at alpha = 1 beside the pulse.equipartition record (its theory: tests/test_hertz_theory.py)
    value, sigma3, where = _quoted(
        doc,
        r"measures K/U between rear and front as ([\d.]+) ± ([\d.]+) \(3 sigma; its limit along the full "
        r"chain\), the local value equal to 1 from ω t ≈ (\d+)\.",
    )
    eq = default_run["pulse.equipartition"]
    _shows(value, eq["asymptotic"]["value"], "pulse.equipartition's limit")
    _shows(sigma3, eq["asymptotic"]["three_sigma"], "its 3 sigma")
    _shows(where, eq["printed_value_matches_at"], "where its local value is 1")


#: How far a timing docs/speed.md quotes from the default run may be from that run's, as a factor:
#: the machine's speed moves by 10-40 % from hour to hour (docs/speed.md), and a figure of another
#: code or another machine's load is off by more (the Hertz loops were quoted 10 to 20 times too slow).
TIMING_FACTOR = 1.5


def test_speed_md_quotes_the_hertz_scenes_cost(default_run):
    """docs/speed.md's sentence on the Hertz scenes against the default run's records' ``cost``
    (loop seconds over both spacings): their loops and pulse's within TIMING_FACTOR, their ratio to
    pulse's ("about half") and the atom-steps' ratio to the digits shown; and its per-scene table
    lists every scene of config.yaml (its atom-steps: test_speed_md_quotes_the_default_run_exactly)."""
    scenes = sorted(shipped_config()["scenes"])
    by_scene = {r["scene"]: r for r in default_run.values() if r.get("scene")}
    costs = {s: (by_scene[s] if s in by_scene else next(iter(_scene_run(s).values())))["cost"] for s in scenes}
    assert sorted(_table("docs/speed.md", "| scene | atom-steps | what bounds its loop |")) == scenes
    hertz, quadratic, pulse, share = _quoted(
        "docs/speed.md",
        r"their loops take ([\d.]+) and ([\d.]+) s, about half of pulse's ([\d.]+) s with a (\d+)th of its atom-steps",
    )
    for shown, scene in ((hertz, "hertz"), (quadratic, "hertz_quadratic"), (pulse, "pulse")):
        assert 1 / TIMING_FACTOR < float(shown) / costs[scene]["loop_s"] < TIMING_FACTOR, (scene, shown)
    for scene in ("hertz", "hertz_quadratic"):  # "about half", in the one run
        assert 0.35 < costs[scene]["loop_s"] / costs["pulse"]["loop_s"] < 0.75, scene
    assert float(share) == float(f"{costs['pulse']['atom_steps'] / costs['hertz']['atom_steps']:.2g}")


def _pairs(shown: tuple, size: int) -> list[tuple]:
    """``shown`` split into consecutive groups of ``size`` (one per scene)."""
    return [shown[i : i + size] for i in range(0, len(shown), size)]


def _table(doc: str, header: str) -> dict[str, list[str]]:
    """The rows of the table of ``doc`` whose header line starts with ``header``, by first cell:
    the other cells, stripped (fails naming the header when the doc no longer has the table)."""
    text = (ROOT / doc).read_text(encoding="utf-8")
    assert header in text, f"{doc} no longer has the table {header!r}: change it and this check together"
    rows = {}
    for line in text.split(header, 1)[1].splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]  # "\|" is a cell's own
        rows[cells[0]] = cells[1:]
    return rows


@pytest.fixture(scope="module")
def default_plan(tmp_path_factory) -> list[dict]:
    """The jobs of the default config's plan (``snakemake -n`` on config.yaml in an empty work
    directory): each job's rule and outputs."""
    from tests.conftest import BIN

    work = tmp_path_factory.mktemp("plan")
    args = [str(BIN / "snakemake"), "-n", "--cores", "1", "-s", str(ROOT / "Snakefile"), "-d", str(work)]
    r = subprocess.run([*args, "--configfile", str(ROOT / "config.yaml")], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    parts = re.split(r"^(?:local)?rule (\w+):$", r.stdout + r.stderr, flags=re.M)
    jobs = []
    for rule, block in zip(parts[1::2], parts[2::2]):
        out = re.search(r"^\s+output: (.*)$", block, re.M)
        jobs.append({"rule": rule, "output": out[1].split(", ") if out else []})
    return jobs


def test_the_docs_count_the_default_plan(default_plan):
    """docs/speed.md's and docs/cluster.md's counts of the default plan: its jobs (and the batch jobs
    a SLURM profile submits: all but `all`), the rules it names (every one of the plan's),
    `simulate`'s jobs, the figures of `plot` and `verdict_figures`, the energy's chain and the long
    preset's fly-off chains.  From the config alone: no run needed."""
    from pipeline.runs import energy_chain

    rules = Counter(job["rule"] for job in default_plan)
    total = sum(rules.values())
    batch, planned = map(
        int, _quoted("docs/cluster.md", r"submits (\d+) batch jobs, one per job of its plan but `all` \((\d+) jobs")
    )
    assert (batch, planned) == (total - rules["all"], total), rules
    plan = " ".join((ROOT / "docs/speed.md").read_text().split("**The plan**")[1].split("\n\n")[0].split())
    shown, simulate = map(
        int,
        re.search(
            r"^\(`snakemake -n` on config.yaml\): (\d+) jobs\. `simulate` \(one per scene, (\d+)\)", plan
        ).groups(),
    )
    assert (shown, simulate) == (total, rules["simulate"]), rules
    assert set(re.findall(r"`(\w+)`", plan)) == set(rules), set(re.findall(r"`(\w+)`", plan)) ^ set(rules)
    (kept,) = _quoted("docs/speed.md", r"What keeps the plan at (\d+) jobs")
    assert int(kept) == total
    figures = {
        rule: sum(o.endswith(".png") for j in default_plan if j["rule"] == rule for o in j["output"])
        for rule in ("plot", "verdict_figures")
    }
    both, plot, verdict = map(
        int,
        _quoted(
            "docs/speed.md", r"\*\*Drawing\*\*: the (\d+) figures of `plot` and `verdict_figures` \((\d+) and (\d+)\)"
        ),
    )
    assert (both, plot, verdict) == (sum(figures.values()), figures["plot"], figures["verdict_figures"]), figures
    (laws,) = _quoted("docs/speed.md", r"`verdict_figures` \(the (\d+) law figures and the glance\)")
    assert int(laws) + 1 == figures["verdict_figures"]
    (chain,) = _quoted("docs/speed.md", r"the energy's (\d+)-chain")
    assert int(chain) == energy_chain(shipped_config())
    (chains,) = _quoted("docs/speed.md", r"and (\d+) fly-off chains to N = 10\^5")
    long_n = yaml.safe_load((ROOT / "config.yaml").read_text())["presets"]["long"]["window"]["flyoff_n"]
    assert (int(chains), max(long_n)) == (len(long_n), 1e5)


def test_speed_md_quotes_the_default_run_exactly(default_run):
    """docs/speed.md's numbers of the default run, to the digits shown: each scene's atom-steps (its
    records' cost; a variant's from its own verdicts.json), the step sweep's table
    (results/tradeoff.json, read as the report reads it), `standard`'s atom-steps in the preset
    table (this run's, analysis.cost.presets.run_cost), the horizon's limits at 10^4 and the
    energy's truncation against LAMMPS's energy-share limit."""
    from analysis.cost.presets import run_cost
    from analysis.cost.tradeoff import cost_at_accuracy, fitted_order

    doc = "docs/speed.md"
    scenes = _table(doc, "| scene | atom-steps | what bounds its loop |")
    config = shipped_config()
    for scene, (steps, _) in scenes.items():
        records = default_run if config["scenes"][scene].get("kind", scene) == scene else _scene_run(scene)
        cost = next(r["cost"] for r in records.values() if r["scene"] == scene and r.get("judged_by") != "theory")
        _shows(steps, cost["atom_steps"], f"{scene}'s atom-steps")
    hertz = {s for s, sc in config["scenes"].items() if sc.get("kind", s).startswith("hertz")}
    assert set(config["scenes"]) - hertz <= set(scenes), set(config["scenes"]) - set(scenes)
    sweep = json.loads((ROOT / "results/tradeoff.json").read_text())
    header = "| | 10-particle final velocities | rebound velocities, particles 1..150 of N = 300 |"
    table = _table(doc, header)
    assert {r["reference"] for r in sweep if r["scene"] == "rebound"} == {
        "theory.exact, N = 300: final velocities of particles 1..150"
    }
    for column, case in enumerate(("ten_particle", "rebound")):
        _shows(table["plain Verlet, error ~ (omega dt)^p"][column].split("= ")[1], fitted_order(sweep, case), case)
        errors = table["error at omega*dt = 0.05 / 0.01 / 0.0025"][column].split(" / ")
        for text, odt in zip(errors, (0.05, 0.01, 0.0025)):
            (r,) = (r for r in sweep if r["scene"] == case and r["method"] == "verlet" and r["omega_dt"] == odt)
            _shows(text, r["error_max"], f"{case}'s error at {odt}")
        verlet, richardson = (cost_at_accuracy(sweep, case, m, 1e-6) for m in ("verlet", "richardson"))
        _shows(table["cost of max error 1e-6, Verlet"][column].split()[0], verlet, f"{case}'s Verlet cost")
        cost, ratio = re.match(
            r"(\S+) \((\S+) of Verlet\)", table["same with Richardson (dt and dt/2)"][column]
        ).groups()
        _shows(cost, richardson, f"{case}'s Richardson cost")
        _shows(ratio, richardson / verlet, f"{case}'s Richardson over Verlet")
    (off,) = _quoted(doc, r"At `fast`'s 0\.05 the 10-particle velocities are off by (\S+), more than half a unit")
    assert off == table["error at omega*dt = 0.05 / 0.01 / 0.0025"][0].split(" / ")[0] and float(off) > 5e-5
    standard = _table(doc, "| preset | omega*dt | atom-steps | verdicts differing from precise |")["standard"]
    assert float(standard[0]) == config["presets"][config["preset"]]["omega_dt"] and config["preset"] == "standard"
    _shows(standard[1], run_cost(ROOT)["atom_steps"], "the default run's atom-steps")
    a, a3, v, v3 = _quoted(doc, r"\(a: (\S+) \+- (\S+) against \S+ \+- \S+; v\(n\): (\S+) \+- (\S+) against")
    for (value, sigma3), claim in (((a, a3), "pulse.amplitude_coefficient"), ((v, v3), "rebound.coefficient")):
        _shows(value, default_run[claim]["asymptotic"]["value"], f"{claim} at 10^4")
        _shows(sigma3, default_run[claim]["asymptotic"]["three_sigma"], "its 3 sigma at 10^4")
    energy = json.loads((ROOT / "results/similarity/energy.json").read_text())
    share = default_run["pulse.energy_share_limit"]["asymptotic"]
    truncation, chain, limit = _quoted(
        doc,
        r"its truncation sigma, (\S+) at N = (\d+), is ten times below the 1 sigma of LAMMPS's energy-share "
        r"limit \((\S+)\)",
    )
    assert int(chain) == energy["chain"] and share["sigma"] >= 10 * energy["sigma"]
    _shows(truncation, energy["sigma"], "the energy's truncation sigma")
    _shows(limit, share["sigma"], "the energy-share limit's sigma")


def test_speed_md_quotes_make_tradeoff_exactly(default_run):
    """docs/speed.md's numbers of `make tradeoff` (results/tradeoff_verdicts.json), where the default
    run holds one made beside it (its selected preset's records are this run's): the preset table,
    the cheapest preset with precise's verdicts and the ratios of atom-steps, and the count of
    claims whose dt error is Verlet's smooth order.  Skipped where `make tradeoff` has not run."""
    from analysis.cost.presets import REFERENCE

    path = ROOT / "results/tradeoff_verdicts.json"
    if not path.exists():
        pytest.skip("no results/tradeoff_verdicts.json: `make tradeoff` makes it")
    t = json.loads(path.read_text())
    own = {r["claim"]: r for r in t["presets"][t["default"]]["records"]}
    stale = [c for c, r in own.items() if r["verdict"] != default_run[c]["verdict"]]
    if stale:
        pytest.skip(f"results/tradeoff_verdicts.json is of another run ({stale[0]}): `make tradeoff` again")
    doc = "docs/speed.md"
    rows = _table(doc, f"| preset | omega*dt | atom-steps | verdicts differing from {REFERENCE} |")
    assert set(rows) == set(t["presets"]), set(rows) ^ set(t["presets"])
    for name, (odt, steps, differs) in rows.items():
        p = t["presets"][name]
        assert float(odt) == p["omega_dt"], name
        _shows(steps, p["cost"]["atom_steps"], f"{name}'s atom-steps")
        count, _, names = differs.partition(": ")
        assert int(count) == len(t["differs"][name]) and names == ", ".join(t["differs"][name]), (name, differs)
    cheapest, ratio, default, times = _quoted(
        doc,
        r"So `(\w+)` is the cheapest preset whose verdicts all equal `precise`'s \(`measured_default`\), at (\S+) "
        r"of its atom-steps; config.yaml's default, `(\w+)`, gives them too, at (\S+) times",
    )
    steps = {n: p["cost"]["atom_steps"] for n, p in t["presets"].items()}
    assert (cheapest, default) == (t["measured_default"], t["default"]) and not t["differs"][default]
    _shows(ratio, steps[cheapest] / steps[REFERENCE], "the cheapest preset's share")
    _shows(times, steps[default] / steps[cheapest], "the default over the cheapest")
    # "rough flips three claims of the pulse scene; the law verdicts are the same at every preset"
    flipped = [default_run[c] for differs in t["differs"].values() for c in differs]
    assert {r["scene"] for r in flipped} <= {"pulse"} and not any("asymptotic" in r for r in flipped), flipped
    smooth, rough, none = map(
        int,
        _quoted(
            doc,
            r"Verlet's 2 \(within `analysis.cost.presets.ORDER_SMOOTH`\) for (\d+) claims, .*; for (\d+) it is "
            r"not, .*; the (\d+) others",
        ),
    )
    orders = t["orders"].values()
    assert (smooth, rough, none) == (
        sum(bool(o and o["smooth"]) for o in orders),
        sum(bool(o and not o["smooth"]) for o in orders),
        sum(o is None for o in orders),
    )


def test_window_md_quotes_the_default_run_exactly(default_run):
    """docs/window.md's numbers of the default run: the cost table's row at omega t = 10^4 (the
    default window's own record: its atoms at most, its atom-steps, and the full chain's
    atom-steps over them, pipeline.scenes.full_chain_length) and the edges at 1 % of the crest
    against g's (the pulse records' thresholds)."""
    import h5py

    from pipeline.scenes import full_chain_length

    doc = "docs/window.md"
    atoms, steps, ratio, _ = _table(doc, "| omega t | atoms at most | atom-steps | full chain / window")["10^4"]
    with h5py.File(ROOT / "results/window/pulse/dt/window.h5") as f:
        args, cost, atoms_max = json.loads(f.attrs["args"]), json.loads(f.attrs["cost"]), int(f.attrs["atoms_max"])
    assert (args["omega_t"], args["omega_dt"]) == (1e4, 0.05), args
    assert int(atoms) == atoms_max
    _shows(steps, cost["atom_steps"], "the window's atom-steps at 10^4")
    _shows(ratio.split()[0], full_chain_length(1e4) * 1e4 / 0.05 / cost["atom_steps"], "the full chain over it")
    front, g_front, rear, g_rear = _quoted(
        doc, r"\(front at 1 %: (\S+) against (\S+); rear at 1 %: (\S+) against (\S+)\)"
    )
    for (lammps, g), claim in (
        ((front, g_front), "pulse.front_coefficient"),
        ((rear, g_rear), "pulse.rear_coefficient"),
    ):
        (t,) = (t for t in default_run[claim]["thresholds"] if t["fraction"] == 0.01)
        _shows(lammps, t["simulation"], f"{claim} at 1 %")
        _shows(g, t["theory"], f"g's {claim} at 1 %")
        assert t["differs"], claim


def test_the_docs_quote_the_long_run_exactly(default_run, long_run):
    """The numbers docs/similarity.md, docs/speed.md and docs/window.md quote from `make run-long`
    (long/results/), against that run where this project holds one: the similarity table's long
    column, the count exponent's tail and the chord law's over it, the long run's fly-off counts and
    count at 10^5, equipartition's limit, its readings and its local value at 10^6, the 2000-chain's
    energy, the horizon's limits at 10^6, its window's cost row, and that its verdicts and `agrees`
    values equal the default run's."""
    import h5py
    import numpy as np

    from analysis.fitting import COVERAGE
    from theory import flyoff

    long_root = ROOT / "long"
    doc = "docs/similarity.md"
    rows = _table(doc, "| law | printed | similarity pulse, default | LAMMPS limit, default")
    for law, claim in SIMILARITY_ROWS.items():
        value, sigma3 = (part.split(":")[0].strip() for part in rows[law][3].split("+-"))
        a = long_run[claim]["asymptotic"]
        _shows(value, a["value"], f"{doc}, {law} in the long run")
        _shows(sigma3, a["three_sigma"], f"{doc}, {law}'s 3 sigma in the long run")
    exponent = long_run["flyoff.count_exponent"]
    law, lo, hi = re.search(r"\((\S+) over (\d+)\.\.(\d+)\)", rows["fly-off count exponent"][1]).groups()
    _shows(law, exponent["similarity"]["value"], "the chord law's count exponent over the long tail")
    assert exponent["similarity"]["range"] == f"{float(lo):.3g}..{float(hi):.3g}", exponent["similarity"]["range"]
    mean, sigma3 = re.match(r"the tail's mean (\S+) \+- (\S+), no limit", rows["fly-off count exponent"][3]).groups()
    _shows(mean, exponent["asymptotic"]["tail_mean"]["value"], "the long tail's mean")
    _shows(sigma3, COVERAGE * exponent["asymptotic"]["tail_mean"]["sigma"], "its 3 sigma")
    compared = [c for c, r in default_run.items() if "similarity" in r]
    assert all(long_run[c]["similarity"]["agrees"] == default_run[c]["similarity"]["agrees"] for c in compared)
    assert all(long_run[c]["verdict"] == default_run[c]["verdict"] for c in default_run)  # bench/horizon.py's 0 and 0
    count = long_run["flyoff.count_coefficient"]
    (at_1e5,) = _quoted(doc, r"\(and (\S+) at 10\^5 in the long run\)")
    _shows(at_1e5, _window_local(count, 1e5, long_root), "the long run's count at 10^5")
    at, shown, law = _quoted(
        doc, r"`make run-long` adds N = (\S+ \.\.\. 10\^5): ([\d, ]+) against the law's ([\d, ]+)\."
    )
    added = [(n, c, lw) for n, c, lw in count["similarity"]["counts"]["window"] if n > 1e4]
    assert at == f"{added[0][0] / 1e4:g}·10^4 ... 10^5" and added[-1][0] == 1e5, (at, added)
    assert [int(x) for x in shown.split(", ")] == [c for _, c, _ in added]
    assert [int(x) for x in law.split(", ")] == [lw for *_, lw in added]
    assert [lw for *_, lw in added] == [flyoff.flyoff_count(n, count["similarity"]["energy"]) for n, *_ in added]
    # Equipartition at 10^6: its local value, the single power's limit, its errors, the two-power reading.
    eq = long_run["pulse.equipartition"]
    terms = {
        k: float(v) for k, v in re.findall(r"(fit|tail start|tail model|dt) ([\d.e+-]+\d)", eq["asymptotic"]["method"])
    }
    local, limit, sigma3_fit, two_power, limit2, sigma3 = _quoted(
        doc,
        r"local KE/PE is 1 - (\S+) at omega t = 10\^6 .* puts the limit at 1 - (\S+); its fit and tail-start "
        r"errors alone, \+- (\S+) \(3 sigma\), .* puts this one at 1 - (\S+), and the limit is 1 - (\S+) "
        r"\+- (\S+):",
    )
    laws = json.loads((long_root / "results/limits/laws.json").read_text())
    ts, values = next(x for x in laws if x["claim"] == "pulse.equipartition")["local"]["window"]["dt"][:2]
    assert ts[-1] == 1e6
    _shows(local, 1 - values[-1], "KE/PE's local value at 10^6")
    for text in (limit, limit2):
        _shows(text, 1 - eq["asymptotic"]["value"], "equipartition's long limit")
    _shows(sigma3, eq["asymptotic"]["three_sigma"], "its 3 sigma")
    _shows(sigma3_fit, COVERAGE * np.hypot(terms["fit"], terms["tail start"]), "its fit and tail-start 3 sigma")
    other = [1 - eq["asymptotic"]["value"] + sign * terms["tail model"] for sign in (1, -1)]
    _shows(two_power, min(other, key=lambda x: abs(x - float(two_power))), "the two powers' reading")
    # The 2000-chain's energy, beside the default's 300-chain's.
    energy = json.loads((long_root / "results/similarity/energy.json").read_text())
    default = json.loads((ROOT / "results/similarity/energy.json").read_text())
    eps, sigma3 = _quoted(doc, r"the `precise` and `long` presets from the 2000-chain, eps = (\S+) \+- (\S+)\.")
    assert energy["chain"] == 2000
    _shows(eps, energy["value"], "the 2000-chain's energy")
    _shows(sigma3, COVERAGE * energy["sigma"], "its 3 sigma")
    (relative,) = _quoted(doc, r"the long run's, from the 2000-chain's, differ from it by at most (\S+) relative")
    _shows(relative, abs(energy["value"] / default["value"] - 1), "the similarity values' largest change")
    # docs/speed.md: "every limit at 10^4 lies within 3 sigma of the one at 10^6", and two of them.
    for claim, r in default_run.items():
        if "value" in r.get("asymptotic", {}):
            assert (
                abs(r["asymptotic"]["value"] - long_run[claim]["asymptotic"]["value"]) <= r["asymptotic"]["three_sigma"]
            )
    a, a3, v, v3 = _quoted(
        "docs/speed.md", r"\(a: \S+ \+- \S+ against (\S+) \+- (\S+); v\(n\): \S+ \+- \S+ against (\S+) \+- (\S+)\)"
    )
    for (value, s3), claim in (((a, a3), "pulse.amplitude_coefficient"), ((v, v3), "rebound.coefficient")):
        _shows(value, long_run[claim]["asymptotic"]["value"], f"{claim} at 10^6")
        _shows(s3, long_run[claim]["asymptotic"]["three_sigma"], f"{claim}'s 3 sigma at 10^6")
    # docs/window.md: how far the long limits move from omega dt = 0.05 to 0.1, and its window's cost row.
    moves = _quoted(
        "docs/window.md",
        r"between the long runs at 0\.05 and 0\.1 the amplitude, width, K_f and v\(n\) coefficients move by "
        r"(\S+ %), (\S+ %), (\S+ %), (\S+ %) against",
    )
    for text, law in zip(
        moves,
        ("pulse.amplitude_coefficient", "pulse.width_coefficient", "pulse.momentum_coefficient", "rebound.coefficient"),
    ):
        _shows(text, long_run[law]["simulation_2dt"] / long_run[law]["simulation"] - 1, f"{law} at 2 dt")
    atoms, steps, *_ = _table("docs/window.md", "| omega t | atoms at most | atom-steps | full chain / window")["10^6"]
    with h5py.File(long_root / "results/window/pulse/dt/window.h5") as f:
        assert json.loads(f.attrs["args"])["omega_t"] == 1e6
        assert int(atoms) == int(f.attrs["atoms_max"])
        _shows(steps, json.loads(f.attrs["cost"])["atom_steps"], "the long window's atom-steps")
