"""The independent pieces of one job on the cores Snakemake gave it (``threads``): each piece in a
fork of the job's process, which has loaded its libraries and read its inputs once.

The verdicts' figures end the workflow's graph, with no other job left to run beside them: on two
cores, forks halve their time.  A fork's result comes back
pickled, in the order of the pieces, whatever the order they finish in; a piece that raises raises
in the job, and a fork that dies (a signal, the OOM killer) fails the job (BrokenProcessPool), so
no piece is ever left out silently.  One worker (``--cores 1``) runs every piece here, in order.
"""

from __future__ import annotations

from collections.abc import Callable

#: The pieces' function, set before the forks are made so that they inherit it (a closure over
#: the job's inputs cannot be pickled; an index can).
_PIECE: Callable[[int], object] | None = None


def _run_piece(i: int) -> tuple[object, dict]:
    """Piece i in a fork, and what the fork spent in theory.exact's solver on it (the job's log
    reports the job's whole time in the solver: bench/jobs.py counts it as physics)."""
    from theory import exact

    before = dict(exact.SPENT)
    result = _PIECE(i)
    return result, {k: exact.SPENT[k] - before[k] for k in before}


def each(piece: Callable[[int], object], count: int, workers: int) -> list:
    """[piece(0), ..., piece(count - 1)], on up to ``workers`` forks of this process."""
    global _PIECE
    workers = max(1, min(int(workers), count - 1))
    if workers == 1:
        return [piece(i) for i in range(count)]
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    from theory import exact

    # The first piece here: what it loads on first use (a lazy import, a cached solution, fonts)
    # the forks inherit instead of each loading it again.
    first = piece(0)
    _PIECE = piece
    try:
        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")) as pool:
            done = list(pool.map(_run_piece, range(1, count)))
    finally:
        _PIECE = None
    for _, spent in done:
        for k, v in spent.items():
            exact.SPENT[k] += v
    return [first] + [result for result, _ in done]


__all__ = ["each"]
