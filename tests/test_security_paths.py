"""Stored paths that are no regular file of the work directory: a directory, a pipe, a socket or a
symbolic link leaving it where a stored file belongs is named and removed (under results/) or
refused in one line; no read waits on a pipe; the HDF5 records reader follows no link (soft or
external) and opens no file outside the work directory; results/ as a link out of it is refused."""

import json
import os
import socket
import subprocess
import threading
from pathlib import Path

import h5py
import pytest
import yaml

from analysis.records.files import StoredFileError, read_json
from analysis.records.store import CorruptRecordError, read_runs, read_window, write_run_records
from pipeline.verify import main as verify_main
from pipeline.verify import verify
from tests.conftest import BIN, ROOT, tiny_config

#: How long a read may take before the test calls it blocked (every read here takes milliseconds).
BLOCKED_AFTER_S = 20


def _without_blocking(fn, unblock):
    """fn() in a thread; if it has not returned after BLOCKED_AFTER_S, ``unblock()`` (open the pipe
    it waits on) so that the test ends, and fail."""
    out = []
    worker = threading.Thread(target=lambda: out.append(_call(fn)), daemon=True)
    worker.start()
    worker.join(BLOCKED_AFTER_S)
    if not out:
        unblock()
        worker.join(5)
        pytest.fail(f"blocked for {BLOCKED_AFTER_S} s on a pipe")
    kind, value = out[0]
    if kind == "raise":
        raise value
    return value


def _call(fn):
    try:
        return ("return", fn())
    except Exception as e:  # handed back to the test's thread
        return ("raise", e)


def _open_for_writing(fifo):
    def unblock():  # a writer lets the blocked open return; closing it ends the read
        os.close(os.open(fifo, os.O_RDWR))

    return unblock


def _record(path, value: float = 1.0) -> None:
    """A valid one-run records file (analysis.records.store's layout)."""
    data = {"time": [0.0, 1.0], "displacement": [[0.0], [value]], "velocity": [[1.0], [value]]}
    write_run_records(path, {"n1_dt": (data, {"inputs_sha256": "x"})})


# ------------------------------------------------------------------ the preflight (make run)


@pytest.mark.parametrize("rel", ["results/ten_particle/verdicts.json", "results/ten_particle/records_dt.h5"])
def test_a_directory_where_a_stored_file_belongs_is_named_and_removed(tmp_path, config, rel):
    (tmp_path / rel).mkdir(parents=True)
    (tmp_path / rel / "inside").write_text("x")
    (line,) = verify(config, tmp_path)
    assert rel in line and "a directory where a file belongs" in line and "removed" in line, line
    assert not (tmp_path / rel).exists()


def test_a_pipe_where_a_stored_file_belongs_is_removed_without_reading_it(tmp_path, config):
    fifo = tmp_path / "results/limits/laws.json"
    fifo.parent.mkdir(parents=True)
    os.mkfifo(fifo)
    lines = _without_blocking(lambda: verify(config, tmp_path), _open_for_writing(fifo))
    assert len(lines) == 1 and "results/limits/laws.json: a pipe (FIFO)" in lines[0], lines
    assert not os.path.lexists(fifo)


def test_a_socket_where_a_stored_file_belongs_is_named_and_removed(tmp_path, config):
    path = tmp_path / "results/verdicts.json"
    path.parent.mkdir(parents=True)
    with socket.socket(socket.AF_UNIX) as s:
        s.bind(str(path))
        (line,) = verify(config, tmp_path)
    assert "results/verdicts.json: a socket" in line and not os.path.lexists(path), line


@pytest.mark.parametrize(
    "rel",
    [
        "results/tradeoff.json",
        "results/ten_particle",
        # folders and files a job writes into or through: its logs, benchmarks, captions, a run
        # directory (LAMMPS's dump), a preset's config
        "results/logs",
        "results/ten_particle/logs",
        "results/bench",
        "results/captions",
        "results/ten_particle/n10",
        "results/presets/fast/config.json",
    ],
)
def test_a_link_leaving_the_work_dir_is_removed_and_its_target_kept(tmp_path, config, rel):
    """A link out of the work directory, at a stored file, at a directory that holds some, or at
    one a job writes into: the link is named and removed, the file outside it is never read nor
    touched."""
    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "verdicts.json").write_text("[]")
    (outside / "tradeoff.json").write_text("{}")
    work = tmp_path / "work"
    (work / rel).parent.mkdir(parents=True)
    target = outside / "tradeoff.json" if rel.endswith(".json") else outside
    (work / rel).symlink_to(target)
    (line,) = verify(config, work)
    assert rel in line and "a symbolic link to" in line and "outside the work directory" in line, line
    assert not os.path.lexists(work / rel)
    assert (outside / "verdicts.json").read_text() == "[]" and (outside / "tradeoff.json").read_text() == "{}"


def test_results_as_a_link_outside_is_refused_in_one_line(tmp_path, capsys):
    outside = tmp_path / "outside"
    outside.mkdir()
    work = tmp_path / "work"
    work.mkdir()
    (work / "results").symlink_to(outside)
    cfg = work / "c.yaml"
    cfg.write_text(yaml.safe_dump(tiny_config()))
    assert verify_main([str(cfg), str(work)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "results: a symbolic link to" in err and "refused" in err, err


@pytest.mark.workflow
@pytest.mark.parametrize("preset", [None, "fast"])
def test_make_run_refuses_results_as_a_link_outside_before_any_job(tmp_path, preset):
    """`make run CONFIG=... WORKDIR=...` with results/ a link out of the work dir, on a small config
    at its own preset and at another: the preflight's one line, no traceback, nothing written
    outside, and Snakemake never starts.  Before, a small
    config wrote every result outside (rc 0), and the default one ended in a ValueError traceback."""
    from tests.conftest import make

    outside = tmp_path / "outside"
    outside.mkdir()
    work = tmp_path / "work"
    work.mkdir()
    (work / "results").symlink_to(outside)
    cfg = tiny_config()
    if preset is not None:
        cfg["preset"] = preset
    (work / "c.yaml").write_text(yaml.safe_dump(cfg))
    r = make(ROOT, "run", f"CONFIG={work / 'c.yaml'}", f"WORKDIR={work}")
    err = r.stderr.strip().splitlines()
    assert r.returncode == 2 and "Traceback" not in r.stdout + r.stderr, r.stdout[-2000:] + r.stderr[-2000:]
    assert [line for line in err if "results: a symbolic link to" in line and "refused" in line], err
    assert list(outside.iterdir()) == [] and not (work / ".snakemake/log").exists()  # Snakemake never ran


@pytest.mark.workflow
def test_snakemake_called_directly_refuses_results_as_a_link_outside(tmp_path):
    outside = tmp_path / "outside"
    outside.mkdir()
    work = tmp_path / "work"
    work.mkdir()
    (work / "results").symlink_to(outside)
    (work / "c.yaml").write_text(yaml.safe_dump(tiny_config()))
    args = [str(BIN / "snakemake"), "--cores", "1", "-s", str(ROOT / "Snakefile"), "-d", str(work)]
    r = subprocess.run([*args, "--configfile", str(work / "c.yaml")], capture_output=True, text=True)
    err = r.stdout + r.stderr
    assert r.returncode != 0 and "a symbolic link to" in err and "Traceback" not in err, err[-2000:]
    assert list(outside.iterdir()) == []


def test_a_stored_file_that_cannot_be_removed_is_one_line(tmp_path, monkeypatch, capsys):
    """A damaged file in a results/ that refuses its removal (read-only): one line naming the file
    and the OS's reason (root ignores a read-only mode, so the refusal is the OS's error itself)."""
    import pathlib

    work = tmp_path / "work"
    (work / "results").mkdir(parents=True)
    (work / "results/verdicts.json").write_text("{cut")
    cfg = work / "c.yaml"
    cfg.write_text(yaml.safe_dump(tiny_config()))

    def refuse(self, missing_ok=False):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(pathlib.Path, "unlink", refuse)
    assert verify_main([str(cfg), str(work)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "verdicts.json: cannot be removed (Permission denied)" in err, err
    assert "Traceback" not in err


# ------------------------------------------------------------------ the jobs' reads


def test_a_jobs_json_read_names_a_pipe_without_waiting_on_it(tmp_path):
    fifo = tmp_path / "verdicts.json"
    os.mkfifo(fifo)
    with pytest.raises(StoredFileError, match="a pipe"):
        _without_blocking(lambda: read_json(fifo), _open_for_writing(fifo))


def test_the_analysis_job_names_and_removes_a_directory_in_place_of_its_input(tmp_path, monkeypatch):
    """The verdicts job given a directory as a scene's verdicts: one line, removed, rc 1."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "results/ten_particle/verdicts.json").mkdir(parents=True)
    r = subprocess.run(
        [str(BIN / "python"), "-m", "analysis", "verdicts", "results/verdicts.json", "results/limits/laws.json"]
        + ["--scene-verdicts", "results/ten_particle/verdicts.json"],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )
    assert r.returncode == 1 and "a directory" in r.stderr and "Traceback" not in r.stderr, r.stderr[-2000:]
    assert not (tmp_path / "results/ten_particle/verdicts.json").exists()


# ------------------------------------------------------------------ the HDF5 records reader


def test_a_records_file_that_is_a_link_is_refused(tmp_path):
    _record(tmp_path / "real.h5")
    (tmp_path / "records_dt.h5").symlink_to(tmp_path / "real.h5")
    with pytest.raises(CorruptRecordError, match="a symbolic link where a records file belongs"):
        read_runs(tmp_path / "records_dt.h5")


def test_a_group_linked_to_a_valid_record_outside_is_refused(tmp_path):
    """Before: the outside record's data was read and believed."""
    _record(tmp_path / "outside.h5", value=7.0)
    path = tmp_path / "records_dt.h5"
    with h5py.File(path, "w") as f:
        f["n1_dt"] = h5py.ExternalLink(str(tmp_path / "outside.h5"), "/n1_dt")
    assert read_runs(tmp_path / "outside.h5")["n1_dt"]["velocity"][1, 0] == 7.0  # the outside one is valid
    with pytest.raises(CorruptRecordError, match="/n1_dt is an external link to"):
        read_runs(path)


def test_an_external_link_is_never_followed(tmp_path):
    """A dataset linked to a pipe outside: following the link would open the pipe and wait for ever;
    the reader refuses it at once."""
    _record(tmp_path / "records_dt.h5")
    fifo = tmp_path / "outside.h5"
    os.mkfifo(fifo)
    with h5py.File(tmp_path / "records_dt.h5", "a") as f:
        del f["n1_dt/velocity"]
        f["n1_dt/velocity"] = h5py.ExternalLink(str(fifo), "/velocity")
    with pytest.raises(CorruptRecordError, match="/n1_dt/velocity is an external link"):
        _without_blocking(lambda: read_runs(tmp_path / "records_dt.h5"), _open_for_writing(fifo))


@pytest.mark.parametrize(
    "change, fragment",
    [
        (lambda f: f.__setitem__("n2_dt", h5py.SoftLink("/n1_dt")), "/n2_dt is a soft link to /n1_dt"),
        (lambda f: f.create_dataset("n2_dt", data=[1.0]), "/n2_dt is a Dataset where a group belongs"),
        (lambda f: f["n1_dt"].move("time", "t0") or f["n1_dt"].create_group("time"), "/n1_dt/time is a Group where a"),
    ],
)
def test_an_object_that_is_not_the_expected_one_is_refused(tmp_path, change, fragment):
    path = tmp_path / "records_dt.h5"
    _record(path)
    with h5py.File(path, "a") as f:
        change(f)
    with pytest.raises(CorruptRecordError, match=fragment):
        read_runs(path)


def test_a_dataset_stored_in_another_file_is_refused(tmp_path):
    """HDF5's external storage: a dataset whose values are the raw bytes of another file."""
    path = tmp_path / "records_dt.h5"
    _record(path)
    raw = tmp_path / "raw.bin"
    raw.write_bytes(b"\0" * 16)
    with h5py.File(path, "a") as f:
        del f["n1_dt/time"]
        f["n1_dt"].create_dataset("time", shape=(2,), dtype="f8", external=[(str(raw), 0, 16)])
    with pytest.raises(CorruptRecordError, match="reads its values from another file"):
        read_runs(path)


def test_a_window_record_with_a_linked_group_is_refused(tmp_path):
    path = tmp_path / "window.h5"
    with h5py.File(path, "w") as f:
        f["rebound"] = h5py.ExternalLink("/etc/hostname", "/")
    with pytest.raises(CorruptRecordError, match="/rebound is an external link to /etc/hostname"):
        read_window(path)


def test_the_shipped_records_are_read_as_before(tmp_path):
    """The checks refuse nothing the store writes: a record with thermo datasets reads back whole."""
    data = {"time": [0.0], "displacement": [[0.0]], "velocity": [[1.0]], "thermo": {"time": [0.0, 1.0]}}
    write_run_records(tmp_path / "r.h5", {"n1_dt": (data, {"scene": json.dumps({"k": 1.0})})})
    run = read_runs(tmp_path / "r.h5")["n1_dt"]
    assert list(run["thermo"]["time"]) == [0.0, 1.0] and run["attrs"]["scene"] == {"k": 1.0}


def test_a_command_removes_a_bad_file_only_under_results(tmp_path):
    """python -m analysis names a file that fails its check wherever it lies, and removes it only
    under the work directory's results/ (where a run rebuilds it): a file a user hands a command
    from elsewhere is his, and a path that never existed is not said to be removed."""
    (tmp_path / "results/window").mkdir(parents=True)
    mine, stored = tmp_path / "mydata.h5", tmp_path / "results/window/window.h5"
    for p in (mine, stored):
        p.write_text("not HDF5\n")

    def asymptotics(*runs):
        args = [str(BIN / "python"), "-m", "analysis", "asymptotics", "out.json", *map(str, runs)]
        return subprocess.run(args, cwd=tmp_path, capture_output=True, text=True)

    r = asymptotics(mine)
    assert r.returncode == 1 and str(mine) in r.stderr and "left as it is" in r.stderr and "Traceback" not in r.stderr
    assert mine.read_text() == "not HDF5\n"
    r = asymptotics("results/../mydata.h5")  # under results/ by its letters, outside it once resolved
    assert r.returncode == 1 and mine.exists(), r.stderr
    outside = tmp_path.parent / f"{tmp_path.name}_outside"
    outside.mkdir()
    (outside / "theirs.h5").write_text("not HDF5\n")
    (tmp_path / "results/linked").symlink_to(outside)  # a folder under results/ that leads out of it
    r = asymptotics("results/linked/theirs.h5")
    assert r.returncode == 1 and "left as it is" in r.stderr and (outside / "theirs.h5").exists(), r.stderr
    r = asymptotics("results/window/window.h5")
    assert r.returncode == 1 and "removed it, so that the next run rebuilds it" in r.stderr and not stored.exists()
    r = asymptotics("results/window/never.h5")
    assert r.returncode == 1 and "never.h5" in r.stderr and "removed" not in r.stderr, r.stderr


def test_a_json_input_that_does_not_parse_is_one_line(tmp_path):
    """A JSON file a command reads that does not parse (or is no UTF-8) is named in one line, not
    json's traceback; removed only under results/."""
    mine = tmp_path / "mine.json"
    mine.write_text('{"a":\n')
    args = [str(BIN / "python"), "-m", "analysis", "verdicts", "--scene-verdicts", str(mine), "--", "v.json", "l.json"]
    r = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 1 and "Traceback" not in r.stderr, r.stderr
    assert f"{mine}: not valid JSON" in r.stderr and len(r.stderr.strip().splitlines()) == 1 and mine.exists()


def test_make_takes_any_characters_in_its_paths(tmp_path):
    """CONFIG= and WORKDIR= with a double quote, a $ and a backtick reach make's recipes as the
    paths they are (through the environment, never as shell text; make expands no $ of them): a
    stale lock there is cleared, make clean removes that directory's results, and a bad config of
    such a name is read and refused by its content (a quote had been a shell syntax error, and
    $HOME had become OME, another directory)."""
    from tests.conftest import make

    work = tmp_path / 'w"q$HOME`x'
    (work / ".snakemake/locks").mkdir(parents=True)
    (work / ".snakemake/locks/0.input.lock").write_text("results/verdicts.json\n")
    (work / "results").mkdir()
    decoy = tmp_path / 'w"qOME`x'  # where make's own expansion of $H would have pointed
    r = make(ROOT, "unlock-stale", f"WORKDIR={work}")
    assert r.returncode == 0 and not any((work / ".snakemake/locks").iterdir()), r.stdout + r.stderr
    assert make(ROOT, "clean", f"WORKDIR={work}").returncode == 0
    assert work.is_dir() and not (work / "results").exists() and not decoy.exists()
    cfg = tmp_path / 'c"$HOME`x.yaml'
    cfg.write_text("scenes: 5\n")
    r = make(ROOT, "run", f"CONFIG={cfg}", f"WORKDIR={work}")
    assert r.returncode != 0 and "has the wrong type" in r.stderr and "Syntax error" not in r.stderr, r.stderr


def test_the_html_report_runs_inside_the_work_directory_on_its_path_as_it_stands(tmp_path):
    """make report's and make tradeoff's HTML report call (the Makefile's HTML_REPORT scripts, with
    a stand-in Snakemake as $0): it runs inside WORKDIR and hands Snakemake results/report.html,
    so that a $VAR or a ~ in WORKDIR, which Snakemake expands in a report's path, reaches nothing
    else; make tradeoff's runs only where a report.html is."""
    work = tmp_path / 'w d"q$HOME`id`~x'
    (work / "results").mkdir(parents=True)
    fake = tmp_path / "snakemake"
    fake.write_text('#!/bin/sh\nprintf "%s\\n" "$PWD" "$@"\n')
    fake.chmod(0o755)

    def script(name):
        show = f'show: ; @printf "%s" "$${name}"'
        return subprocess.run(["make", "-s", "--eval", show, "show"], cwd=ROOT, capture_output=True, text=True).stdout

    env = {**os.environ, "WORKDIR": str(work), "CONFIG": "config.yaml"}
    out = subprocess.run(["sh", "-c", script("HTML_REPORT"), str(fake)], env=env, capture_output=True, text=True)
    lines = out.stdout.splitlines()
    assert out.returncode == 0 and lines[0] == str(work), out.stdout + out.stderr
    assert lines[lines.index("--report") + 1] == "results/report.html" and lines[lines.index("-d") + 1] == "."
    assert lines[lines.index("--configfile") + 1] == str(ROOT / "config.yaml")
    if_made = ["sh", "-c", script("HTML_REPORT_IF_MADE"), str(fake)]
    out = subprocess.run(if_made, env=env, capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout == ""  # no report.html: none made
    (work / "results/report.html").write_text("<html/>")
    out = subprocess.run(if_made, env=env, capture_output=True, text=True)
    assert out.stdout.splitlines()[0] == str(work)


def _recorded_workdir(tmp_path, config):
    """A work directory with one figure and one JSON result, recorded by a run (its manifest)."""
    from tests.conftest import made_by_a_run

    work = tmp_path / "work"
    (work / "results/ten_particle").mkdir(parents=True)
    (work / "results/ten_particle/fig2_displacements.png").write_bytes(b"png")
    (work / "results/limits").mkdir()
    (work / "results/limits/laws.json").write_text("[]")
    made_by_a_run(work, "results/ten_particle/fig2_displacements.png", "results/limits/laws.json")
    assert verify(config, work) == []
    return work


def test_a_manifest_entry_outside_results_removes_nothing(tmp_path, config):
    """Entries a manifest may be given by hand (results/.. up and out of the work directory, an
    absolute path): never taken for results, so the preflight removes nothing they name."""
    from pipeline.manifest import MANIFEST

    work = _recorded_workdir(tmp_path, config)
    victim = tmp_path / "victim.txt"
    victim.write_text("keep\n")
    (work / "Snakefile").write_text("keep\n")
    manifest = json.loads((work / MANIFEST).read_text())
    manifest.update({"results/../../victim.txt": "0" * 64, "results/../Snakefile": "0" * 64, str(victim): "0" * 64})
    (work / MANIFEST).write_text(json.dumps(manifest))
    assert verify(config, work) == []
    assert victim.read_text() == "keep\n" and (work / "Snakefile").exists()


@pytest.mark.parametrize("what", ["missing", "not JSON", "a directory", "a pipe", "a link outside"])
def test_no_result_is_believed_without_a_manifest_that_reads(tmp_path, config, what):
    """The manifest missing, unreadable, or no regular file of the work directory (looked at by
    lstat, never opened: a pipe would block): named where it is no file (and removed), and every
    result is removed as recorded by no run, for the run to make it again."""
    from pipeline.manifest import MANIFEST

    work = _recorded_workdir(tmp_path, config)
    manifest = work / MANIFEST
    manifest.unlink()
    if what == "not JSON":
        manifest.write_text("{")
    elif what == "a directory":
        manifest.mkdir()
    elif what == "a pipe":
        os.mkfifo(manifest)
    elif what == "a link outside":
        (tmp_path / "elsewhere.json").write_text("{}")
        manifest.symlink_to(tmp_path / "elsewhere.json")
    lines = _without_blocking(lambda: verify(config, work), _open_for_writing(manifest))
    removed = [line for line in lines if "no run of this work directory recorded it" in line]
    assert len(removed) == 2 and not (work / "results/limits/laws.json").exists(), lines
    if what in ("a directory", "a pipe", "a link outside"):
        assert lines[0].startswith(f"{MANIFEST}: ") and not os.path.lexists(manifest), lines
        assert (tmp_path / "elsewhere.json").exists() or what != "a link outside"


def test_a_link_at_a_results_path_is_named_and_removed(tmp_path, config):
    """A figure replaced by a link to another work directory's: named and removed (the link, not its
    target), as every stored path that leaves the work directory; so is a pipe at the report."""
    work = _recorded_workdir(tmp_path, config)
    other = tmp_path / "other.png"
    other.write_bytes(b"another config's figure")
    fig = work / "results/ten_particle/fig2_displacements.png"
    fig.unlink()
    fig.symlink_to(other)
    os.mkfifo(work / "results/report.md")
    lines = _without_blocking(lambda: verify(config, work), _open_for_writing(work / "results/report.md"))
    assert any(line.startswith("results/ten_particle/fig2_displacements.png: a symbolic link") for line in lines), lines
    assert any(line.startswith("results/report.md: a pipe") for line in lines), lines
    assert not os.path.lexists(fig) and other.exists() and not os.path.lexists(work / "results/report.md")


def test_a_snakemake_started_as_a_python_module_holds_its_lock(tmp_path):
    """`python -m snakemake` running in the work directory is seen as a running Snakemake: its lock
    stays (it had been cleared, and a second run started beside it)."""
    import sys

    from pipeline.locks import main as locks_main
    from pipeline.locks import running_pid

    work = tmp_path / "work"
    (work / ".snakemake/locks").mkdir(parents=True)
    (work / ".snakemake/locks/0.input.lock").write_text("x\n")
    fake = tmp_path / "mod"
    fake.mkdir()
    (fake / "snakemake.py").write_text("import time\ntime.sleep(120)\n")
    env = {**os.environ, "PYTHONPATH": str(fake)}
    other = subprocess.Popen([sys.executable, "-m", "snakemake", "--cores", "1"], cwd=work, env=env)
    try:
        import time

        deadline = time.time() + 20
        while running_pid(work.resolve()) != other.pid and time.time() < deadline:
            time.sleep(0.01)
        assert running_pid(work.resolve()) == other.pid
        assert locks_main(["locks", str(work)]) == 0 and any((work / ".snakemake/locks").iterdir())
    finally:
        other.kill()
        other.wait()


def test_an_empty_workdir_or_config_is_refused_by_make():
    """make clean WORKDIR= (or WORKDIR=/) would remove /results: make stops first, naming the
    variable (asked with -n, so that a make that failed to stop would still remove nothing)."""
    from tests.conftest import make

    for var, value, words in (("WORKDIR", "", "is empty"), ("CONFIG", "", "is empty"), ("WORKDIR", "//", "is /")):
        r = make(ROOT, "-n", "clean", f"{var}={value}")
        assert r.returncode != 0 and f"{var} {words}" in r.stderr and "rm -rf" not in r.stdout, r.stderr


def test_a_path_that_begins_with_a_dash_is_no_option():
    """WORKDIR=-w reaches each command as ./-w, not as an option (rm had read it as one)."""
    from tests.conftest import make

    r = make(ROOT, "clean", "WORKDIR=-gcv-test-no-such-dir")
    assert r.returncode == 0 and "invalid option" not in r.stderr, r.stderr


@pytest.mark.parametrize("what", ["link", "pipe", "directory"])
def test_a_presets_config_is_written_as_a_file_of_its_own(tmp_path, what):
    """make tradeoff writes each preset's config.json: through no link (the file outside keeps
    its bytes), waiting on no pipe, in place of a directory; and refuses text that is no JSON."""
    from pipeline.manifest import write_preset_config

    outside = tmp_path / "victim.txt"
    outside.write_text("kept")
    work = tmp_path / "presets/fast"
    work.mkdir(parents=True)
    path = work / "config.json"
    {"link": lambda: path.symlink_to(outside), "pipe": lambda: os.mkfifo(path), "directory": path.mkdir}[what]()
    assert _without_blocking(lambda: write_preset_config(work, '{"preset": "fast"}'), _open_for_writing(path)) == path
    assert not path.is_symlink() and json.loads(path.read_text()) == {"preset": "fast"}
    assert outside.read_text() == "kept"
    with pytest.raises(ValueError):
        write_preset_config(work, "preset: fast")


def test_a_workdir_that_is_no_directory_or_inside_anothers_results_is_refused(tmp_path, capsys):
    """A WORKDIR that is (or runs through) a file or a device, or whose .snakemake is a file, is
    refused in one line; so is one inside another work directory's results/, whose every run would
    remove the files it did not make (a preset's own directory there, make tradeoff's, is not)."""
    cfg = str(ROOT / "config.yaml")
    (tmp_path / "f").write_text("")
    odd = tmp_path / "odd"
    (odd).mkdir()
    (odd / ".snakemake").write_text("")
    outer = tmp_path / "outer"
    (outer / ".snakemake").mkdir(parents=True)
    (outer / "results").mkdir()
    cases = {
        tmp_path / "f": "is a file, not a directory",
        tmp_path / "f/sub": "is a file, not a directory",
        odd: ".snakemake is no directory",
        outer / "results": "lies inside",
        outer / "results/mine": "lies inside",
    }
    for workdir, fragment in cases.items():
        assert verify_main([cfg, str(workdir)]) == 2, workdir
        err = capsys.readouterr().err
        assert fragment in err and err.count("\n") == 1 and "Traceback" not in err, err
    from pipeline.verify import workdir_problem

    assert workdir_problem(outer / "results/presets/fast") == ""  # make tradeoff's own preset directory
    assert "a character device" in workdir_problem(Path("/dev/null"))


def test_the_run_lock_is_never_taken_through_a_link(tmp_path):
    """make's run lock (pipeline.verify.RUN_LOCK) where a link stands, at the lock file or at
    .snakemake: refused in one line, and the file the link names keeps its bytes."""
    from pipeline.verify import RUN_LOCK, hold_run_lock

    victim = tmp_path / "victim.txt"
    victim.write_text("kept")
    work = tmp_path / "work"
    (work / RUN_LOCK).parent.mkdir(parents=True)
    (work / RUN_LOCK).symlink_to(victim)
    fd, why = hold_run_lock(work)
    assert fd is None and "run.lock" in why and victim.read_text() == "kept", why
    other = tmp_path / "other"
    (other / "elsewhere").mkdir(parents=True)
    (other / ".snakemake").symlink_to(other / "elsewhere")
    fd, why = hold_run_lock(other)
    assert fd is None and ".snakemake is a link" in why and not any((other / "elsewhere").iterdir()), why


def test_a_loop_of_links_under_results_is_named_and_removed(tmp_path, config):
    """results/a -> b -> a leads nowhere: the preflight names and removes both links in one line
    each (resolving them had raised)."""
    work = tmp_path / "work"
    (work / "results").mkdir(parents=True)
    (work / "results/a").symlink_to("b")
    (work / "results/b").symlink_to("a")
    lines = verify(config, work)
    assert sorted(line.split(":", 1)[0] for line in lines if "symbolic link" in line) == ["results/a", "results/b"]
    assert not os.path.lexists(work / "results/a") and not os.path.lexists(work / "results/b")


def test_make_hands_the_run_lock_to_its_snakemake(tmp_path):
    """pipeline.verify --then COMMAND: the command replaces the check, holding the run lock with
    its own pid (the one the refusal of a second target names) until it ends."""
    import sys
    import time

    from pipeline.verify import RUN_LOCK, hold_run_lock

    work = tmp_path / "work"
    args = [sys.executable, "-m", "pipeline.verify", str(ROOT / "config.yaml"), str(work), "--then", "sleep", "30"]
    held = subprocess.Popen(args, cwd=ROOT, stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + 120
        while time.time() < deadline and held.poll() is None:
            if (work / RUN_LOCK).exists() and (work / RUN_LOCK).read_text().strip() == str(held.pid):
                with open(f"/proc/{held.pid}/cmdline", "rb") as f:
                    if f.read().split(b"\0")[0] == b"sleep":  # the exec is done
                        break
            time.sleep(0.05)
        fd, why = hold_run_lock(work)
        assert fd is None and f"Snakemake pid {held.pid} is running there" in why, (why, held.poll())
    finally:
        held.kill()
        held.wait()
    fd, _ = hold_run_lock(work)  # the kernel dropped it with the killed command
    assert fd is not None
    os.close(fd)


def test_every_call_of_a_target_runs_holding_the_run_lock(tmp_path):
    """pipeline.verify --then A --and-then B: A runs as a child holding the run lock, its pid in it
    (a second target is refused naming A, and A keeps the lock when the preflight is killed); B
    runs only after A succeeded, in the check's place; a failing A ends the target with its status
    (128 + N for a signal N)."""
    import contextlib
    import signal
    import sys
    import time

    from pipeline.verify import RUN_LOCK, hold_run_lock

    def args(work, *then):
        return [sys.executable, "-m", "pipeline.verify", str(ROOT / "config.yaml"), str(work), "--then", *then]

    work = tmp_path / "work"
    marker = tmp_path / "b_ran"
    held = subprocess.Popen(args(work, "sleep", "30", "--and-then", "touch", str(marker)), cwd=ROOT)
    child = None
    try:
        deadline = time.time() + 120
        while time.time() < deadline and child is None and held.poll() is None:
            text = (work / RUN_LOCK).read_text().strip() if (work / RUN_LOCK).exists() else ""
            if text not in ("", str(held.pid)):
                child = int(text)
            time.sleep(0.05)
        assert child is not None, f"no child named in the lock (preflight exit {held.poll()})"
        fd, why = hold_run_lock(work)
        assert fd is None and f"Snakemake pid {child} is running there" in why
        os.kill(held.pid, signal.SIGKILL)  # the preflight killed: its child works on, and keeps the lock
        held.wait()
        fd, why = hold_run_lock(work)
        assert fd is None and f"pid {child}" in why
    finally:
        held.kill()
        held.wait()
        if child:
            with contextlib.suppress(ProcessLookupError):
                os.kill(child, signal.SIGKILL)
    assert not marker.exists()  # B never ran: A did not succeed
    done = subprocess.run(args(work, "true", "--and-then", "touch", str(marker)), cwd=ROOT, capture_output=True)
    assert done.returncode == 0 and marker.exists()
    never = tmp_path / "never"
    failed = subprocess.run(args(tmp_path / "w2", "sh", "-c", "exit 7", "--and-then", "touch", str(never)), cwd=ROOT)
    assert failed.returncode == 7 and not never.exists()
    killed = subprocess.run(args(tmp_path / "w4", "sh", "-c", "kill -TERM $$", "--and-then", "true"), cwd=ROOT)
    assert killed.returncode == 128 + 15  # as a shell says of a command that SIGTERM ended
    empty = subprocess.run(args(tmp_path / "w3", "true", "--and-then"), cwd=ROOT, capture_output=True, text=True)
    assert empty.returncode == 2 and "an empty command" in empty.stderr


def test_the_run_lock_and_the_checks_records_are_files_of_the_work_directory_or_refused(tmp_path):
    """A run lock that is a pipe (the preflight had died on 'Illegal seek'), a .snakemake/gcv that is
    a file or a link to another place (the theory checks' record had been written there before the
    refusal), a WORKDIR that is a dangling link, and a work directory that cannot be written: each
    refused in one line naming the path, before the config check writes anything."""
    import errno
    import sys

    from pipeline.verify import RUN_LOCK, hold_run_lock, workdir_problem

    work = tmp_path / "pipe"
    (work / RUN_LOCK).parent.mkdir(parents=True)
    os.mkfifo(work / RUN_LOCK)
    fd, why = hold_run_lock(work)
    assert fd is None and "run.lock is a pipe (FIFO)" in why
    r = subprocess.run(
        [sys.executable, "-m", "pipeline.verify", str(ROOT / "config.yaml"), str(work), "--then", "true"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 2 and "a pipe (FIFO)" in r.stderr and "Traceback" not in r.stderr, r.stderr
    outside = tmp_path / "outside"
    outside.mkdir()
    linked = tmp_path / "linked"
    (linked / ".snakemake").mkdir(parents=True)
    (linked / ".snakemake/gcv").symlink_to(outside)
    assert ".snakemake/gcv is a link" in workdir_problem(linked)
    r = subprocess.run(
        [sys.executable, "-m", "pipeline.verify", str(ROOT / "config.yaml"), str(linked)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 2 and "is a link" in r.stderr and not any(outside.iterdir()), r.stderr
    filed = tmp_path / "filed"
    (filed / ".snakemake").mkdir(parents=True)
    (filed / ".snakemake/gcv").write_text("")
    assert ".snakemake/gcv is no directory" in workdir_problem(filed)
    dangling = tmp_path / "dangling"
    dangling.symlink_to(tmp_path / "nowhere")
    assert f"a link to {tmp_path / 'nowhere'}, which does not exist" in workdir_problem(dangling)

    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(Path, "mkdir", read_only)
        fd, why = hold_run_lock(tmp_path / "ro")
    assert fd is None and "Read-only file system; the work directory must be writable" in why


def test_make_tradeoff_without_a_tradeoff_section_is_refused_before_any_run(tmp_path):
    """The preset runs need the config's tradeoff section: without it, refused in one line before
    the three preset runs (the job had failed after them, on an empty --cases)."""
    import sys

    import yaml

    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg.pop("tradeoff")
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    args = [sys.executable, "-m", "pipeline.verify", str(tmp_path / "c.yaml"), str(tmp_path / "w"), "--preset-runs"]
    r = subprocess.run([*args, "--then", "true"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "tradeoff: missing; make tradeoff needs" in r.stderr, r.stderr


def test_a_job_never_imports_the_work_directorys_code(tiny_workflow):
    """The jobs run in the work directory: a package there of the project's name (another checkout
    as WORKDIR) is never imported in place of the project's own.  The tiny workflow's work directory
    holds such packages, each refusing to load, and its build ran every rule to the report, by make
    in the C locale (tests/conftest.py, C_LOCALE), whose PYTHONUTF8 the jobs inherit."""
    from tests.conftest import SHADOW_WORDS, SHADOWED

    for name in SHADOWED:
        assert SHADOW_WORDS in (tiny_workflow / name / "__init__.py").read_text()
    assert "≈" in (tiny_workflow / "results/report.md").read_text(encoding="utf-8")
    logs = " ".join(p.read_text(errors="replace") for p in (tiny_workflow / "results/logs").rglob("*.txt"))
    assert SHADOW_WORDS not in logs


def test_a_link_from_one_result_to_another_is_removed_and_its_target_kept(tmp_path, config):
    """A scene's folder that is a link to another scene's (two scenes would share one folder: each
    run overwrote the other's inputs, each preflight removed the other's results, for ever), or to
    another folder of the work directory: the link is named and removed, the folder it led to kept."""
    work = tmp_path / "work"
    (work / "results/ten_particle").mkdir(parents=True)
    (work / "results/ten_particle/keep.txt").write_text("mine")
    (work / "results/ten_stiff").symlink_to("ten_particle")
    lines = verify(config, work)
    (line,) = [x for x in lines if "ten_stiff" in x]
    assert "a symbolic link to ten_particle, another place of results/" in line and "removed" in line, line
    assert not os.path.lexists(work / "results/ten_stiff")
    assert (work / "results/ten_particle/keep.txt").read_text() == "mine"
    # elsewhere in the work directory (with WORKDIR the checkout: its docs/), the same
    (work / "docs").mkdir()
    (work / "results/pulse").symlink_to("../docs")
    (line,) = [x for x in verify(config, work) if "results/pulse" in x]
    assert "a symbolic link to ../docs, elsewhere in the work directory" in line and "removed" in line, line
    assert not os.path.lexists(work / "results/pulse") and (work / "docs").is_dir()


def test_snakemake_called_directly_in_the_c_locale_writes_the_report(tiny_copy):
    """Snakemake started without make (whose PYTHONUTF8 the tiny build has) in the C locale, Python's
    UTF-8 modes off: its jobs still read and write UTF-8 (the Snakefile's PYTHONUTF8, the stored
    files' own encoding), and the report, whose words hold a "≈", is written."""
    from tests.conftest import BIN, C_LOCALE, ROOT

    r = subprocess.run(
        [
            str(BIN / "snakemake"),
            "--cores",
            "2",
            "-s",
            str(ROOT / "Snakefile"),
            "-d",
            str(tiny_copy),
            "--forcerun",
            "report",
            "--configfile",
            str(tiny_copy / "tiny.yaml"),
        ],
        capture_output=True,
        text=True,
        env={**os.environ, **C_LOCALE},
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert "≈" in (tiny_copy / "results/report.md").read_text(encoding="utf-8")
