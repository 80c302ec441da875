"""What the Snakefile does when a run ends: its onsuccess and onerror handlers."""

import threading

#: The method of Snakemake's scheduler (snakemake.scheduling.job_scheduler.JobScheduler) whose
#: timers stop_reevaluation_timers cancels; its callback's __qualname__ names it.
REEVALUATION = "JobScheduler._schedule_reevalutation."


def stop_reevaluation_timers() -> int:
    """Cancel the scheduler's pending re-evaluation timers; return how many were pending.

    After each round that runs jobs, Snakemake's scheduler starts a threading.Timer of its job
    rate limit's timespan (``--max-jobs-per-timespan``, 100/1s by default) that wakes it to look
    for free slots again.  A Timer is not a daemon thread, so the interpreter waits for the last
    one before it exits: every run that executed a job ended up to a second after its work was
    done (a make run, each preset run of make tradeoff, each workflow a test runs).  When
    onsuccess or onerror run, the scheduler has returned, and a timer's one action (releasing the
    finished scheduler's semaphore) has no one to wake.  Other threads are left as they are.
    """
    pending = [
        t
        for t in threading.enumerate()
        if isinstance(t, threading.Timer) and REEVALUATION in getattr(t.function, "__qualname__", "")
    ]
    for timer in pending:
        timer.cancel()
    return len(pending)


def run_ended(workflow) -> None:
    """What a run does when it ends, well or not (the Snakefile's onsuccess and onerror): its
    scheduler's timers cancelled, and the sha256 of every result its jobs made recorded in the work
    directory's manifest (pipeline.manifest), which the next preflight checks them against.  A
    manifest that cannot be written is removed: the next preflight then believes no result."""
    import sys
    from pathlib import Path

    from analysis.records.files import StoredFileError

    from .manifest import clear_manifest, finished_outputs, record_made

    stop_reevaluation_timers()
    try:
        record_made(Path.cwd(), finished_outputs(workflow))
    except (OSError, StoredFileError) as e:
        try:
            clear_manifest(Path.cwd())
        except StoredFileError:
            pass
        print(
            f"pipeline.hooks: {e}; the results' manifest is removed: the next run makes every result again",
            file=sys.stderr,
        )
