"""analysis.forked: a job's pieces on forks give what one process gives, in order, and a failure in
a fork fails the job rather than leaving a piece out."""

import os
import subprocess
import sys
from concurrent.futures.process import BrokenProcessPool

import pytest

from analysis.forked import each
from tests.conftest import ROOT


def _square_and_pid(i):
    return i * i, os.getpid()


def test_the_pieces_come_back_in_order_from_other_processes():
    serial = each(_square_and_pid, 7, 1)
    forked = each(_square_and_pid, 7, 2)
    assert [v for v, _ in forked] == [v for v, _ in serial] == [i * i for i in range(7)]
    assert {pid for _, pid in serial} == {os.getpid()}
    # The first piece runs here (it loads what the others use); the rest on forks.
    assert forked[0][1] == os.getpid() and os.getpid() not in {pid for _, pid in forked[1:]}
    assert each(_square_and_pid, 0, 2) == [] and each(_square_and_pid, 1, 2)[0][1] == os.getpid()


def test_a_piece_that_raises_raises_in_the_job():
    def piece(i):
        if i == 3:
            raise ValueError("piece 3 refused its input")
        return i

    with pytest.raises(ValueError, match="piece 3 refused its input"):
        each(piece, 5, 2)


def test_a_fork_that_dies_fails_the_job():
    def piece(i):
        if i == 2:
            os._exit(9)  # as a signal or the OOM killer would end it: no exception, no result
        return i

    with pytest.raises(BrokenProcessPool):
        each(piece, 4, 2)


def test_the_exact_solver_time_of_the_forks_is_the_jobs():
    from theory import exact

    before = dict(exact.SPENT)
    each(lambda i: exact.solve_chain(3 + i), 3, 2)
    assert exact.SPENT["chains"] - before["chains"] == 3 and exact.SPENT["seconds"] > before["seconds"]


@pytest.mark.workflow
def test_the_verdicts_on_one_process_are_those_of_the_workflows_two(tiny_workflow, tmp_path):
    """The tiny workflow fitted its laws on two forks (threads 2, --cores 2); one process gives
    verdicts.json and laws.json byte for byte."""
    res = tiny_workflow / "results"
    (log,) = (tiny_workflow / ".snakemake/log").glob("*.snakemake.log")
    job = log.read_text().split("localrule verdicts:\n")[1].split("\n[")[0]
    assert "threads: 2" in job, job
    inputs = job.split("input: ")[1].split("\n")[0].split(", ")  # the rule's order: the records' order
    scenes = [str(tiny_workflow / p) for p in inputs if p.endswith("/verdicts.json")]
    out, laws = tmp_path / "verdicts.json", tmp_path / "laws.json"
    args = [sys.executable, "-m", "analysis", "verdicts", str(out), str(laws), "--scene-verdicts", *scenes]
    args += ["--window", str(res / "window/asymptotics.json"), "--energy", str(res / "similarity/energy.json")]
    r = subprocess.run([*args, "--jobs", "1"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    assert out.read_bytes() == (res / "verdicts.json").read_bytes()
    assert laws.read_bytes() == (res / "limits/laws.json").read_bytes()
