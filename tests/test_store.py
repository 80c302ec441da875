"""HDF5 records: float64 round trip, units, provenance, atomic writes, divergence."""

import h5py
import numpy as np
import pytest

from analysis.reading.conversion import DivergedRunError, run_record
from analysis.records.store import read_runs, write_run_records

from .conftest import dump_of, run_chain


def test_round_trip_is_float64_with_units(tmp_path):
    rng = np.random.default_rng(0)
    data = {
        "time": np.linspace(0, 1, 5),
        "displacement": rng.normal(size=(5, 3)) * 1e-3 + 1e3,
        "velocity": rng.normal(size=(5, 3)),
    }
    write_run_records(tmp_path / "r.h5", {"n3_dt": (data, {"scene": {"n": 3}, "note": "x"})})
    (name, back), *others = read_runs(tmp_path / "r.h5").items()
    assert name == "n3_dt" and not others
    for key in data:
        assert back[key].dtype == np.float64
        assert np.array_equal(back[key], data[key])
    assert back["units"] == {"time": "1/omega", "displacement": "v0/omega", "velocity": "v0"}
    assert back["attrs"]["scene"] == {"n": 3}


def test_failed_write_keeps_the_existing_record(tmp_path):
    good = {"time": np.zeros(2), "displacement": np.zeros((2, 2)), "velocity": np.ones((2, 2))}
    write_run_records(tmp_path / "r.h5", {"a": (good, {})})
    with pytest.raises(KeyError):
        write_run_records(tmp_path / "r.h5", {"a": (good, {}), "b": ({"time": np.zeros(2)}, {})})
    assert np.array_equal(read_runs(tmp_path / "r.h5")["a"]["velocity"], good["velocity"])


def test_the_runs_read_back_in_the_order_written(tmp_path):
    """A records file lists its chains as the store wrote them (ascending n), not alphabetically."""
    run = {"time": np.zeros(1), "displacement": np.zeros((1, 1)), "velocity": np.zeros((1, 1))}
    names = ["n6_dt", "n7_dt", "n10_dt", "n20_dt"]
    write_run_records(tmp_path / "r.h5", {name: (run, {}) for name in names})
    assert list(read_runs(tmp_path / "r.h5")) == names


@pytest.mark.lammps
def test_store_records_provenance_and_scaled_units(tmp_path, ten_scene):
    scene = dict(ten_scene, k=4.0, m=1.0, v0=0.02)  # omega = 2: times scale by 2
    run = run_chain(tmp_path, scene)
    data, attrs = run_record(dump_of(run), run / "lammps.log", run / "chain.in", "ten_particle", scene, "cfg")
    write_run_records(run / "records.h5", {"n10_dt": (data, attrs)})
    rec = read_runs(run / "records.h5")["n10_dt"]
    assert rec["attrs"]["lammps_version"].startswith("22 Jul 2025")
    assert len(rec["attrs"]["input_sha256"]) == 64 and rec["attrs"]["inputs_sha256"] == "cfg"
    assert rec["attrs"]["physical"]["omega"] == 2.0 and rec["attrs"]["physical"]["v0"] == 0.02
    assert rec["attrs"]["cost"]["atom_steps"] == 10 * round(scene["omega_t_end"] / scene["omega_dt"])
    assert attrs["energy_drift"] < 1e-4
    assert abs(rec["time"][-1] - scene["omega_t_end"]) < 1e-12
    assert abs(rec["velocity"][0, 0] - 1.0) < 1e-15  # v0 is the unit
    with h5py.File(run / "records.h5") as f:
        assert f["n10_dt/velocity"].dtype == np.float64


@pytest.mark.lammps
def test_a_diverging_run_is_refused(tmp_path, ten_scene):
    scene = dict(ten_scene, omega_dt=1.02, frame_interval=1.02, omega_t_end=60.0)  # beyond the limit
    run = run_chain(tmp_path, scene)
    with pytest.raises(DivergedRunError, match="diverged"):
        run_record(dump_of(run), run / "lammps.log", run / "chain.in", "ten_particle", scene, "cfg")


def test_a_failed_write_names_its_file_and_leaves_no_temporary(tmp_path):
    """A write that fails (here: its directory cannot hold the file) names the file and the OS's
    reason, and no .tmp outlives it: for the JSON outputs and for the HDF5 records alike."""
    from analysis.records.files import write_json

    blocked = tmp_path / "blocked"
    blocked.mkdir()
    (blocked / "out.json").mkdir()  # a directory in the file's place: the final rename fails
    with pytest.raises(OSError, match=r"could not write .*out\.json"):
        write_json(blocked / "out.json", {"a": 1})
    data = {"time": np.zeros(2), "displacement": np.zeros((2, 2)), "velocity": np.ones((2, 2))}
    (blocked / "r.h5").mkdir()
    with pytest.raises(OSError, match=r"could not write .*r\.h5"):
        write_run_records(blocked / "r.h5", {"n2_dt": (data, {"scene": {"n": 2}})})
    assert not list(blocked.glob("*.tmp"))


def test_a_record_of_other_runs_is_refused_naming_what_it_holds(tmp_path):
    """check_provenance: a records file whose groups or inputs differ from what its place expects."""
    from analysis.records.store import CorruptRecordError

    data = {"time": np.zeros(2), "displacement": np.zeros((2, 2)), "velocity": np.ones((2, 2))}
    path = tmp_path / "records_2dt.h5"
    write_run_records(path, {"n2_dt": (data, {"scene": {"n": 2}, "inputs_sha256": "a" * 64})})
    assert read_runs(path, {"n2_dt": "a" * 64})
    with pytest.raises(CorruptRecordError, match="holds the runs"):
        read_runs(path, {"n2_2dt": "a" * 64})
    with pytest.raises(CorruptRecordError, match="made from other inputs"):
        read_runs(path, {"n2_dt": "b" * 64})


@pytest.mark.lammps
def test_one_store_step_writes_each_run_into_the_records_file_above_it(tmp_path, ten_scene):
    """The store step of a job that runs two cases (rule tradeoff_simulate): each run directory
    goes into the one records file whose directory holds it, named after its directory below it;
    a run directory under none of them, or a records file no run goes into, is refused before
    anything is written."""
    import shutil

    from analysis.__main__ import run as analysis_cli

    first = run_chain(tmp_path / "a/dt0.01", ten_scene)
    second = tmp_path / "b/dt0.01"
    shutil.copytree(first, second)
    outs = [tmp_path / "a/records.h5", tmp_path / "b/records.h5"]
    stray = run_chain(tmp_path / "c/dt0.01", ten_scene)
    with pytest.raises(SystemExit, match="lies under 0 of"):
        analysis_cli(["store", *map(str, outs), "--runs", str(first), str(stray)])
    with pytest.raises(SystemExit, match="no run directory lies under .*b/records.h5"):
        analysis_cli(["store", *map(str, outs), "--runs", str(first)])
    assert not any(out.exists() for out in outs)
    assert analysis_cli(["store", *map(str, outs), "--runs", str(second), str(first)]) == 0
    a, b = (read_runs(out) for out in outs)
    assert list(a) == list(b) == ["dt0.01"]
    assert np.array_equal(a["dt0.01"]["velocity"], b["dt0.01"]["velocity"])


@pytest.mark.lammps
def test_a_store_step_with_a_group_per_records_file_writes_each_group_into_its_own(tmp_path, ten_scene):
    """The store step of a scene's job (rule simulate): its two records files share the scene's
    directory, so its runs come in one ``--runs`` group per file, in the files' order; a group count
    other than the files' or a run outside its file's directory is refused before anything is written."""
    import shutil

    from analysis.__main__ import run as analysis_cli

    fine = run_chain(tmp_path / "s/n10/dt", ten_scene)
    coarse = tmp_path / "s/n10/2dt"
    shutil.copytree(fine, coarse)
    outs = [tmp_path / "s/records_dt.h5", tmp_path / "s/records_2dt.h5"]
    with pytest.raises(SystemExit, match="3 --runs groups for 2 records files"):
        analysis_cli(["store", *map(str, outs), "--runs", str(fine), "--runs", str(coarse), "--runs", str(fine)])
    outside = run_chain(tmp_path / "elsewhere/n10/dt", ten_scene)
    with pytest.raises(SystemExit, match="lie outside their records file's directory"):
        analysis_cli(["store", *map(str, outs), "--runs", str(fine), "--runs", str(outside)])
    assert not any(out.exists() for out in outs)
    assert analysis_cli(["store", *map(str, outs), "--runs", str(fine), "--runs", str(coarse)]) == 0
    a, b = (read_runs(out) for out in outs)
    assert list(a) == ["n10_dt"] and list(b) == ["n10_2dt"]


def test_a_records_file_gone_while_a_job_ran_names_that_cause(tmp_path):
    """A records file that Snakemake found but that is gone when the job opens it (another job
    that read it at the same time refused it) is named as missing, not as unreadable HDF5."""
    from analysis.records.store import CorruptRecordError

    with pytest.raises(
        CorruptRecordError, match="no such file when this job opened it .*at the same time.* see the logs"
    ):
        read_runs(tmp_path / "records_dt.h5")


def _thermo_run():
    data = {"time": np.linspace(0, 1, 3), "displacement": np.zeros((3, 2)), "velocity": np.ones((3, 2))}
    data["thermo"] = {"time": np.arange(3.0), "forward_momentum": np.ones(3)}
    return data


@pytest.mark.parametrize(
    ("damage", "named"),
    [
        (lambda g: g.__delitem__("thermo/forward_momentum"), "thermo/forward_momentum missing"),
        (lambda g: g.__delitem__("thermo"), "thermo/forward_momentum, thermo/time missing"),
    ],
)
def test_a_record_with_a_dataset_gone_or_added_is_named(tmp_path, damage, named):
    """Each group lists its datasets among its checksummed attributes: a thermo series removed
    (which had passed every check, then failed every job with a KeyError) is named."""
    from analysis.records.store import CorruptRecordError

    write_run_records(tmp_path / "r.h5", {"n2_dt": (_thermo_run(), {"scene": {"n": 2}})})
    assert set(read_runs(tmp_path / "r.h5")["n2_dt"]["thermo"]) == {"time", "forward_momentum"}
    with h5py.File(tmp_path / "r.h5", "a") as f:
        damage(f["n2_dt"])
    with pytest.raises(CorruptRecordError, match=f"/n2_dt: {named} \\(an incomplete record\\)"):
        read_runs(tmp_path / "r.h5")


def test_a_dataset_added_to_a_record_with_its_checksum_is_named(tmp_path):
    """A dataset written into a record after it was made, with a valid checksum, is not the record's."""
    from analysis.records.store import CorruptRecordError, array_digest

    write_run_records(tmp_path / "r.h5", {"n2_dt": (_thermo_run(), {"scene": {"n": 2}})})
    with h5py.File(tmp_path / "r.h5", "a") as f:
        ds = f["n2_dt"].create_dataset("thermo/total_energy", data=np.ones(3))
        ds.attrs["sha256"] = array_digest(np.ones(3))
    with pytest.raises(CorruptRecordError, match="/n2_dt: thermo/total_energy not its own"):
        read_runs(tmp_path / "r.h5")


def test_a_window_record_with_a_dataset_gone_is_named(tmp_path):
    """The window's record lists its datasets too: samples/crest removed is named, not read past."""
    from types import SimpleNamespace

    from analysis.records.store import CorruptRecordError, read_window, write_window

    names = ("time", "peak", "crest", "rear", "front", "energy_ratio", "forward_momentum", "forward_kinetic_energy")
    sample = {**{k: 1.0 for k in names}, "profile": np.ones(3), "profile_first": 2}
    result = SimpleNamespace(
        samples=[sample],
        detach_brackets=[[0.0, 1.0]],
        rebound_velocities=[-0.1],
        retire_times=[1.0],
        retire_positions=[0.5],
        final_ids=[1.0],
        final_displacement=[0.0],
        final_velocity=[0.0],
        atoms_over_time=[(0.0, 3)],
    )
    write_window(tmp_path / "w.h5", result, {"inputs_sha256": "a" * 64})
    assert read_window(tmp_path / "w.h5")["samples"]["crest"].tolist() == [1.0]
    with h5py.File(tmp_path / "w.h5", "a") as f:
        del f["samples/crest"]
    with pytest.raises(CorruptRecordError, match="samples/crest missing"):
        read_window(tmp_path / "w.h5")


def test_a_dataset_added_anywhere_in_a_record_is_named(tmp_path):
    """A dataset written beside a run's own, at the run's level or in a group of its own, with a
    valid checksum, is not the record's: named."""
    from analysis.records.store import CorruptRecordError, array_digest

    for where in ("junk", "extra/junk"):
        write_run_records(tmp_path / "r.h5", {"n2_dt": (_thermo_run(), {"scene": {"n": 2}})})
        with h5py.File(tmp_path / "r.h5", "a") as f:
            ds = f["n2_dt"].create_dataset(where, data=np.ones(2))
            ds.attrs["sha256"] = array_digest(np.ones(2))
        with pytest.raises(CorruptRecordError, match=f"/n2_dt: {where} not its own"):
            read_runs(tmp_path / "r.h5")
