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
