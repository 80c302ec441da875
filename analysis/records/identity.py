"""The identity of what a stored file was made from: the sha256 of its inputs in canonical JSON.

A run's identity is that of its own resolved inputs (pipeline.runs); a file made from several
runs (a scene's verdicts, the window's series) carries the identity of the provenance it was
checked against, {path: {group: inputs_sha256}}.  pipeline.verify recomputes each from the config.
"""

from __future__ import annotations

import hashlib
import json

#: The key under which a run or a result carries its identity.
KEY = "inputs_sha256"


def inputs_hash(inputs: dict) -> str:
    """sha256 of ``inputs`` in canonical JSON, leaving out a stored identity (KEY) itself."""
    body = {k: v for k, v in inputs.items() if k != KEY}
    return hashlib.sha256(json.dumps(body, sort_keys=True).encode()).hexdigest()


def identity_problem(content, expected: str | dict) -> str:
    """Why a stored JSON result was not made from the runs the config gives, "" when it was: a
    records list whose every record carries ``expected`` (a scene's identity; for verdicts.json,
    {scene: identity}), or a mapping that carries it itself."""

    def want(record: dict) -> str | None:
        if record.get("judged_by") == "theory" and record.get("scene") is None:
            return None  # judged by theory alone: made from no run (theory_verdicts.json has its own check)
        return expected if isinstance(expected, str) else expected.get(record.get("scene"), "")

    for item in content if isinstance(content, list) else [content]:
        if not isinstance(item, dict) or item.get(KEY) != want(item):
            got = item.get(KEY) if isinstance(item, dict) else None
            return (
                f"made from other runs (inputs sha256 {str(got)[:12]}...) than the current config gives "
                f"({want(item)[:12] if isinstance(item, dict) else '?'}...): a file of another config or place"
            )
    return ""


def read_identified(path, expected: str | dict | None):
    """A stored JSON result, refused (analysis.records.files.StoredFileError, which the job turns into its
    removal) unless it carries ``expected`` (identity_problem); ``expected`` None checks nothing."""
    from analysis.records.files import StoredFileError, read_json

    content = read_json(path)
    if expected is not None and (why := identity_problem(content, expected)):
        raise StoredFileError(path, why)
    return content
