"""analysis.forked: a job's pieces on forks give what one process gives, in order, and a failure in
a fork fails the job rather than leaving a piece out."""

import json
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
def test_figures_drawn_on_forks_are_those_of_one_process(tiny_workflow, tmp_path):
    """The tiny workflow drew its verdicts' figures on two forks (threads 2, --cores 2); one process
    draws the same files, byte for byte (two laws and the glance: the fork path, cheaply)."""
    from analysis.figures import GLANCE_FIGURE, limit_figure

    res = tiny_workflow / "results"
    (log,) = (tiny_workflow / ".snakemake/log").glob("*.snakemake.log")
    job = log.read_text().split("localrule verdict_figures:\n")[1].split("\n[")[0]
    assert "threads: 2" in job, job
    laws = json.loads((res / "limits/laws.json").read_text())[:2]
    (tmp_path / "laws.json").write_text(json.dumps(laws))
    glance = tmp_path / "glance.png"
    args = [sys.executable, "-m", "analysis", "verdict-figures", str(tmp_path / "laws.json"), str(tmp_path)]
    r = subprocess.run(
        [*args, str(res / "verdicts.json"), str(glance), "--jobs", "1"], cwd=ROOT, capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert glance.read_bytes() == (res / GLANCE_FIGURE).read_bytes()
    for law in laws:
        name = limit_figure(law["claim"])
        assert (tmp_path / name).read_bytes() == (res / "limits" / name).read_bytes(), name
