"""Checks of the workflow config, run before any simulation starts.

Structure, types and allowed ranges live in one place, ``config.schema.yaml``; this
module turns its violations into messages that name the key, the value and the allowed
range.  Every other check is here too, one problem per bad value with its key
(``ConfigError.problems``): those that combine keys (Verlet stability, the compression
against the spacing, round-off of absolute positions, thermo rows in a fit range), what
each scene's claims require of its chains and runs (computed from theory), the tradeoff's
cases and the cost guard.
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import os
import re
import shlex
import shutil
import sys
from functools import cache
from pathlib import Path
from typing import NamedTuple

import jsonschema
import yaml

from analysis.paths import workflow_dirs
from analysis.records.files import not_a_regular_file
from analysis.records.steps import COARSE
from lammps_inputs.chain import contact_exponent
from lammps_inputs.window import MAX_MARGIN, MAX_TOLERANCE, MIN_TOLERANCE
from theory import hertz
from theory.registry import exact_chain

from .runs import resolved_scene, resolved_window, window_cases, window_job_atom_steps
from .scenes import (
    SCENE_KINDS,
    SPACINGS,
    chain_lengths,
    complete_scenes,
    front_position,
    incomplete_kind,
    kind_of,
    rear_position,
    run_length,
)

ROOT = Path(__file__).resolve().parent.parent
SCHEMA = ROOT / "config.schema.yaml"

#: Velocity Verlet on this chain is stable for omega*dt < 1 (its highest frequency is 2 omega).
VERLET_LIMIT = 1.0
#: Largest compression, about v0/omega, allowed as a fraction of the spacing d.
MAX_COMPRESSION_RATIO = 0.1
#: Smallest ratio of v0/omega to the round-off of absolute positions, N d 2^-52.
MIN_ROUNDOFF_RATIO = 1e7


#: LAMMPS cost per atom-step on this kind of machine, for the cost estimate (measured by
#: bench/contact_models.py for the pair model; a cluster's cores are of the same order).
NS_PER_ATOM_STEP = 13.0
#: The moving window's cost per atom-step: it keeps only atoms in contact, samples their
#: contacts and re-builds its atom set at every chunk (bench/window.py; docs/speed.md: its
#: rate at omega t = 10^5; longer windows run a little faster, shorter ones have few atom-steps).
WINDOW_NS_PER_ATOM_STEP = 20.0
#: Default ceiling of a config's estimated atom-steps (raise it with the key max_atom_steps).
MAX_ATOM_STEPS = 1.0e11
#: Points a fitted law needs inside its range (thermo rows of K_f and of the forward energy).
MIN_FIT_ROWS = 20
#: The most values a config may expand to (YAML aliases can nest exponentially): a config of
#: this workflow has a few hundred, and the check's own walk stops here.
MAX_CONFIG_VALUES = 100_000
#: The largest record one run may write (frames x particles x 2 float64 arrays): the dump,
#: MDAnalysis and the HDF5 store each hold it in memory once.
MAX_RECORD_BYTES = 2.0e9


class Problem(NamedTuple):
    """One bad value of a config: the key it concerns and the sentence naming value and range."""

    key: str
    text: str


#: The entries of one list a refusal names one by one; the rest are counted (a list of 5000
#: chain lengths out of range had been 5000 lines).
ENTRIES_NAMED = 3


def _lines_of(problems: list[Problem]) -> list[str]:
    """The problems' sentences, those of the entries of one list (keys ``<list>.<index>``) after the
    first ENTRIES_NAMED counted in one line where the next would stand."""
    lines, seen, more = [], {}, {}
    for p in problems:
        parent, _, last = p.key.rpartition(".")
        if parent and last.isdigit():
            seen[parent] = seen.get(parent, 0) + 1
            if seen[parent] > ENTRIES_NAMED:
                if parent not in more:
                    more[parent] = len(lines)
                    lines.append("")
                continue
        lines.append(p.text)
    for parent, at in more.items():
        lines[at] = f"{parent}: {seen[parent] - ENTRIES_NAMED} more entries refused as these are"
    return lines


class ConfigError(ValueError):
    """A config that cannot run: every problem with the key it concerns (``keys``), and in the
    text the value and the allowed range."""

    def __init__(self, problems: list[Problem], title: str = "invalid config"):
        self.problems = list(problems)
        super().__init__(f"{title}:\n  " + "\n  ".join(_lines_of(self.problems)))

    @property
    def keys(self) -> list[str]:
        return [p.key for p in self.problems]


class _StrictLoader(yaml.SafeLoader):
    """YAML's safe loader, refusing a key given twice in one mapping (PyYAML keeps the last)."""


def _strict_mapping(loader, node, deep=False):
    seen = {}
    for key_node, _ in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":  # "<<: *anchor": merged keys may be overridden
            continue
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            text = f"key {key!r} appears twice, on lines {seen[key] + 1} and {key_node.start_mark.line + 1}; keep one"
            raise ConfigError([Problem(str(key), text)], title=node.start_mark.name)
        seen[key] = key_node.start_mark.line
    loader.flatten_mapping(node)
    return yaml.SafeLoader.construct_mapping(loader, node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _strict_mapping)


def _unique_pairs(title: str):
    """json's object_pairs_hook refusing a key given twice in one object (json keeps the last)."""

    def build(pairs: list) -> dict:
        out = {}
        for key, value in pairs:
            if key in out:
                text = f"key {key!r} appears twice in one object; keep one"
                raise ConfigError([Problem(str(key), text)], title=title)
            out[key] = value
        return out

    return build


def load_config(path) -> dict:
    """A config file read as Snakemake reads it, JSON first and YAML else (so that JSON's 1e-06 is
    a number, where YAML 1.1 reads a string), refusing duplicate keys (with both lines, in YAML)
    and YAML errors, with the file named."""
    try:
        with open(path, encoding="utf-8") as f:
            try:
                return json.load(f, object_pairs_hook=_unique_pairs(str(path)))
            except json.JSONDecodeError:
                f.seek(0)  # YAML reads the file itself, so that its errors name it
            return yaml.load(f, Loader=_StrictLoader)  # noqa: S506 (a safe loader)
    except yaml.YAMLError as e:
        raise ConfigError([Problem("(top level)", f"not valid YAML: {e}")], title=str(path)) from None
    except RecursionError:  # the parsers recurse once per level
        raise ConfigError([_too_deep()], title=str(path)) from None
    except UnicodeDecodeError as e:
        text = f"not UTF-8 text: byte {e.object[e.start : e.start + 1]!r} at offset {e.start} ({e.reason})"
        raise ConfigError([Problem("(file)", text)], title=str(path)) from None
    except ConfigError:  # a key given twice, named by the parsers' hooks
        raise
    except ValueError as e:  # Python's int() refuses an integer of more than 4300 digits
        why = str(e).split(";")[0]
        raise ConfigError([Problem("(file)", f"a value no config holds ({why[:160]})")], title=str(path)) from None


def _key_problems(config) -> list[Problem]:
    """The first mapping key of ``config`` that is no string, as a Problem naming where it is."""
    odd = _non_string_key(config)
    if not odd:
        return []
    where, key = odd
    at = ".".join(where) or "(top level)"
    text = (
        f"{at}: a key read as {key!r} ({type(key).__name__}): every key is a name, and YAML reads on, off, "
        "yes, no, null and numbers as other values: put the key in quotes"
    )
    return [Problem(at, text)]


def _non_string_key(value):
    """(where, key) of the first mapping key that is no string (YAML reads on, off, yes, no, null,
    1 and 1.5 as others), found without recursion in at most MAX_CONFIG_VALUES steps; else None."""
    stack, steps = [(value, ())], 0
    while stack and steps < MAX_CONFIG_VALUES:
        steps += 1
        v, where = stack.pop()
        if isinstance(v, dict):
            for k, x in v.items():
                if not isinstance(k, str):
                    return where, k
                stack.append((x, (*where, k)))
        elif isinstance(v, list):
            stack.extend((x, (*where, str(i))) for i, x in enumerate(v))
    return None


#: How deeply a config may nest lists and mappings: its own keys go four levels down
#: (tradeoff.cases.<case>.n), a preset's five; anything far deeper is no config of this workflow.
MAX_DEPTH = 20


def _depth(value) -> int:
    """How deeply ``value`` nests lists and mappings, found without recursion, in at most
    MAX_CONFIG_VALUES steps (an alias bomb expands beyond that: its size is refused next)."""
    deepest, stack, steps = 0, [(value, 1)], 0
    while stack and steps < MAX_CONFIG_VALUES:
        steps += 1
        v, d = stack.pop()
        if isinstance(v, dict | list):
            deepest = max(deepest, d)
            if d <= MAX_DEPTH:  # no need to go further than the refusal
                stack.extend((x, d + 1) for x in (v.values() if isinstance(v, dict) else v))
    return deepest


def _too_deep() -> Problem:
    return Problem(
        "(top level)",
        f"nests lists or mappings more than {MAX_DEPTH} deep; allowed: at most {MAX_DEPTH} (see config.yaml)",
    )


#: The key that makes Snakemake evaluate a config as a YTE template (Python) before any check.
YTE_KEY = "__use_yte__"


def load_config_file(path) -> dict:
    """A config file as the workflow takes it, whatever its name: one line naming the file for a
    missing file, a directory, bytes that are not UTF-8, invalid YAML, a key given twice, a YTE
    template (its Python would run before any check) or a file that is not a mapping."""
    path = Path(path)
    what = not_a_regular_file(path)
    if what:
        why = f"{what}, not a config file"
        if what.startswith("a pipe"):  # read once by the check, it would be empty for Snakemake
            why += ": the workflow reads its config twice, its check and then Snakemake, so give a regular file"
        raise ConfigError([Problem("(file)", why)], title=str(path))
    cfg = load_config(path)
    if not isinstance(cfg, dict):
        raise ConfigError([Problem("(top level)", "not a mapping of keys")], title=str(path))
    if _depth(cfg) > MAX_DEPTH:  # before anything walks it by recursion (completing, copying, checking)
        raise ConfigError([_too_deep()], title=str(path))
    msgs = _key_problems(cfg)
    if msgs:
        raise ConfigError(msgs, title=str(path))
    if YTE_KEY in cfg:
        text = (
            f"{YTE_KEY}: a YTE template, which Snakemake evaluates as Python before this workflow can check "
            "it; refused: write the values out (the workflow has no templated keys)"
        )
        raise ConfigError([Problem(YTE_KEY, text)], title=str(path))
    return cfg


def check_config_files(paths) -> None:
    """Refuse a config file the workflow cannot take (load_config_file), whatever its name:
    Snakemake's own loader keeps the last of two keys and evaluates YTE."""
    for path in paths:
        load_config_file(path)


def override_problems(overrides: dict, path=()) -> list[Problem]:
    """--config values that Snakemake would merge away: an empty mapping changes nothing of the
    config it is merged into, so ``scenes={}`` would run every scene; refused, with its key."""
    out = []
    for key, value in (overrides or {}).items():
        where = (*path, key)
        if isinstance(value, dict) and not value:
            out.append(
                Problem(
                    _key(where),
                    f"--config {_key(where)}={{}}: an empty mapping is merged into the config and changes "
                    "nothing; allowed: a mapping with at least one entry (to run fewer scenes, give a config "
                    "file with --configfile)",
                )
            )
        elif isinstance(value, dict):
            out += override_problems(value, where)
    return out


def _yaml_scalar(text: str):
    """A string read as Snakemake reads a top-level --config value, an int or a float first
    (``1e-320`` too, which YAML 1.1 keeps a string), else as a YAML scalar of a config file (``true``
    a bool, ``pair`` a string); a text that is no scalar (a mapping, a list, invalid YAML) stays
    the string it was."""
    for number in (int, float):
        try:
            return number(text)
        except ValueError:
            pass
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        return text
    return text if isinstance(value, (dict, list)) else value


def typed_override(value, nested: bool = False):
    """A --config value as a config file would give it.  Snakemake reads ``key=value`` as an int, a
    float, a bool, else through YAML's base loader, which leaves every scalar inside a mapping or a
    list a string (``scenes={ten_particle: {k: 4.0}}`` gives k = '4.0'): those are read here as
    YAML scalars, as in a file.  (A quoted number inside one, ``{why: "4.0"}``, reads as a number
    too: the base loader drops the quotes.)"""
    if isinstance(value, dict):
        return {key: typed_override(v, True) for key, v in value.items()}
    if isinstance(value, list):
        return [typed_override(v, True) for v in value]
    return _yaml_scalar(value) if nested and isinstance(value, str) else value


def merge_overrides(config: dict, overrides: dict) -> dict:
    """``config`` with the --config ``overrides`` merged in as Snakemake merges them (a mapping into
    a mapping, key by key; any other value replaces), each read by typed_override."""

    def merge(base: dict, over: dict) -> dict:
        out = dict(base)
        for key, value in over.items():
            out[key] = merge(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
        return out

    return merge(config, typed_override(overrides or {}))


@cache
def _schema_file() -> dict:
    """config.schema.yaml as written, read once per process (every config check and every parse of
    the Snakefile starts from it); load_schema hands out copies.  libyaml's loader where PyYAML has
    it: the project's own file needs no line numbers of duplicates, and the pure-Python parser took a
    tenth of a second of each Snakemake start."""
    return yaml.load(SCHEMA.read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # noqa: S506 (safe)


def load_schema(scenes: dict | None = None) -> dict:
    """config.schema.yaml, with one property per scene of ``scenes`` (a config's), each following
    its kind's definition (pipeline.scenes.kind_of; its row's ``schema``); without ``scenes``, one
    per row of the scene table, named after it."""
    schema = copy.deepcopy(_schema_file())
    if scenes is None:
        scenes = {name: {} for name in SCENE_KINDS}
    if not isinstance(scenes, dict):  # a list, a number or a string: the schema's type check names it
        scenes = {}
    kinds = {name: kind_of(name, sc if isinstance(sc, dict) else {}) for name, sc in scenes.items()}
    window = schema["properties"]["window"]["properties"]
    window["tolerance"].update(minimum=MIN_TOLERANCE, exclusiveMaximum=MAX_TOLERANCE)
    for margin in ("ahead", "behind"):
        window[margin].update(minimum=0, maximum=MAX_MARGIN)
    refs = {}
    for name, kind in kinds.items():
        if isinstance(kind, str) and kind in SCENE_KINDS:
            own = SCENE_KINDS[kind].schema
            if isinstance(own, dict):  # written in the row: its keys beside every scene's
                schema["definitions"][kind] = row_definition(schema["x-common"], own)
            refs[name] = {"$ref": f"#/definitions/{schema_name(kind)}"}
    schema["properties"]["scenes"]["properties"] = refs
    return schema


#: The keys every scene needs besides its kind's own (the kinds of config.schema.yaml require them too).
COMMON_REQUIRED = ("why", "k", "m", "d", "v0", "contact_model")


def row_definition(common: dict, own: dict) -> dict:
    """The definition of a kind whose row writes its schema: the keys every scene takes (``common``,
    config.schema.yaml's x-common) and the row's own, each of COMMON_REQUIRED and of its own required."""
    return {
        "type": "object",
        "additionalProperties": False,
        "required": [*COMMON_REQUIRED, *(k for k in own if k not in COMMON_REQUIRED)],
        "properties": {**common, **own},
    }


def schema_name(kind: str) -> str:
    """The definition a kind's scenes follow: its own name where the row writes its schema or names
    none, else the name the row gives."""
    own = SCENE_KINDS[kind].schema
    return own if isinstance(own, str) else kind


def schema_problems(kind: str) -> list[str]:
    """A kind whose definition is nowhere: neither written in its row nor in config.schema.yaml
    under the name it follows (a sentence of incomplete_kind's form)."""
    in_file = schema_name(kind) in _schema_file()["definitions"]
    if isinstance(SCENE_KINDS[kind].schema, dict):
        return [f"schema: written both in its row and in config.schema.yaml ({kind!r}): keep one"] if in_file else []
    if in_file:
        return []
    return [
        f"no schema: config.schema.yaml has no definition {schema_name(kind)!r} and its row of "
        "pipeline/scenes.py writes none (SceneKind.schema)"
    ]


def kind_problems(scenes) -> list[Problem]:
    """A scene whose kind (its kind key, else its name) is no row of the scene table, or a kind
    that lacks a piece to be run (pipeline.scenes.incomplete_kind: a claim, an observable, a theory
    function, a figure function; schema_problems: its schema), named."""
    if not isinstance(scenes, dict):
        return []
    out = []
    reserved = workflow_dirs()
    for name, sc in scenes.items():
        if name in reserved:  # its files would go where the workflow keeps its own
            out.append(
                Problem(
                    f"scenes.{name}",
                    f"scenes.{name}: the name {name!r} is a directory the workflow keeps its own files in "
                    f"(results/{name}/); allowed: any other identifier, not one of "
                    f"{', '.join(map(repr, sorted(reserved)))}",
                )
            )
            continue
        kind = kind_of(name, sc if isinstance(sc, dict) else {})
        if isinstance(kind, str) and kind in SCENE_KINDS:
            out += [
                Problem(f"scenes.{name}", f"scenes.{name}: the scene kind {kind!r} is incomplete: {m}")
                for m in incomplete_kind(kind) + schema_problems(kind)
            ]
            continue
        if not isinstance(kind, str) or kind not in SCENE_KINDS:
            where = f"scenes.{name}.kind" if isinstance(sc, dict) and "kind" in sc else f"scenes.{name}"
            out.append(
                Problem(
                    where,
                    f"{where}: the kind {kind!r} is no scene kind; allowed: {', '.join(map(repr, SCENE_KINDS))} "
                    f"(a scene's kind is its kind key, else its name)",
                )
            )
    return out


def _non_finite_paths(value, path=()) -> list[tuple]:
    """The paths of the keys holding NaN or +-inf."""
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in _non_finite_paths(v, (*path, k))]
    if isinstance(value, list):
        return [p for i, v in enumerate(value) for p in _non_finite_paths(v, (*path, i))]
    return [path] if isinstance(value, float) and not math.isfinite(value) else []


def _at(config, path):
    for part in path:
        config = config[part]
    return config


def _non_finite(config) -> list[Problem]:
    """Keys holding NaN or +-inf, each with its range: jsonschema's minimum lets NaN through and
    every comparison fails, so they are refused before the schema.  The range is the schema's, read
    off the error its bounds give the key once its number is made -inf, then +inf (one of them
    breaks any bound a key has)."""
    paths = _non_finite_paths(config)
    if not paths:
        return []
    ranges = {}
    for sign in (-math.inf, math.inf):
        probe = copy.deepcopy(config)
        for path in paths:
            container = _at(probe, path[:-1])
            container[path[-1]] = sign
        try:
            completed = complete_scenes(probe)
            errors = _Validator(load_schema(completed.get("scenes"))).iter_errors(completed)
            for e in errors:
                if e.validator in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
                    ranges.setdefault(tuple(_error_key(e)), _schema_message(e, "").split("allowed range ")[1])
        except Exception:  # noqa: BLE001 (a config too broken to probe: the refusal needs no range)
            pass
    out = []
    for path in paths:
        value = _at(config, path)
        sign = "-" if value < 0 else ""
        beyond = (
            f" (a number beyond float64's range, such as {sign}1e400, reads as {value!r})" if math.isinf(value) else ""
        )
        allowed = f"allowed range {ranges[path]}" if path in ranges else "allowed: a finite number"
        out.append(Problem(_key(path), f"{_key(path)} = {value!r} is not a finite number{beyond}; {allowed}"))
    return out


def _is_integer(checker, instance) -> bool:
    """An integer is an int, not 10.0: a float chain length would name runs n10.0."""
    return isinstance(instance, int) and not isinstance(instance, bool)


def _ecma(pattern: str) -> str:
    """A JSON Schema regex (ECMA-262) as Python reads it the same: each ``$`` that is an anchor (not
    escaped, not inside a [...] class) becomes ``\\Z``, the end of the string, since Python's ``$``
    also matches before a final newline, which would let a name "fast\\n" through
    ``^[a-z][a-z0-9_]*$``."""
    out, i, in_class = [], 0, False
    while i < len(pattern):
        c = pattern[i]
        if c == "\\":
            out.append(pattern[i : i + 2])
            i += 2
            continue
        if in_class:
            in_class = c != "]"
        elif c == "[":
            in_class = True
        elif c == "$":
            c = r"\Z"
        out.append(c)
        i += 1
    return "".join(out)


def _pattern(validator, pattern, instance, schema):
    """JSON Schema's ``pattern`` as the schema's own dialect reads it (_ecma)."""
    if validator.is_type(instance, "string") and not re.search(_ecma(pattern), instance):
        yield jsonschema.ValidationError(f"{instance!r} does not match {pattern!r}")


_Validator = jsonschema.validators.extend(
    jsonschema.Draft7Validator,
    validators={"pattern": _pattern},
    type_checker=jsonschema.Draft7Validator.TYPE_CHECKER.redefine("integer", _is_integer),
)


def _key(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _error_key(err: jsonschema.ValidationError) -> list:
    """The path of the key a schema error concerns: the missing or unknown key itself."""
    path = list(err.absolute_path)
    if err.validator == "required":
        return path + [err.message.split("'")[1]]
    if err.validator == "additionalProperties" and _key(path) != "scenes":
        extra = sorted(set(err.instance) - set(err.schema.get("properties", {})))
        return path + extra[:1]
    return path


def _schema_problem(err: jsonschema.ValidationError) -> Problem:
    key = _key(_error_key(err))
    return Problem(key, _schema_message(err, key))


def _yaml_number_hint(value, schema: dict) -> str:
    """Why a number written plainly is text: YAML 1.1 (PyYAML's, Snakemake's) reads 1e-3 and 1e400
    as strings, a float needing a dot and a signed exponent (1.0e-3)."""
    if schema.get("type") not in ("number", "integer") or not isinstance(value, str) or "e" not in value.lower():
        return ""  # a quoted number is text as written: no exponent to mend
    try:
        float(value)
    except ValueError:
        return ""
    mantissa, _, exponent = value.lower().partition("e")
    mantissa = mantissa if "." in mantissa else f"{mantissa}.0"
    written = f"{mantissa}e{'' if exponent[:1] in '+-' else '+'}{exponent}"
    return f" (YAML reads {value} as text: write it {written}, with a dot and a signed exponent)"


def _schema_message(err: jsonschema.ValidationError, key: str) -> str:
    value, s, v = err.instance, err.schema, err.validator
    if v == "required":
        return f"{key}: missing key (required)"
    if v == "additionalProperties":
        return f"{key}: unknown key; allowed keys: {', '.join(sorted(s.get('properties', {})))}"
    if v in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
        lo = s.get("minimum", s.get("exclusiveMinimum"))
        hi = s.get("maximum", s.get("exclusiveMaximum"))
        lb = "[" if "minimum" in s else "("
        rb = "]" if "maximum" in s else ")"
        rng = f"{lb}{lo if lo is not None else '-inf'}, {hi if hi is not None else 'inf'}{rb}"
        return f"{key} = {value!r} is out of range; allowed range {rng}"
    if v == "enum":
        return f"{key} = {value!r}; allowed values: {', '.join(map(repr, s['enum']))}"
    if v == "const":
        return f"{key} = {value!r}; allowed value: {s['const']!r} ({s.get('description', '')})"
    if v == "minItems":
        return f"{key} = {value!r} has {len(value)} entries; allowed: at least {s['minItems']}"
    if v == "maxItems":
        return f"{key} has {len(value)} entries; allowed: at most {s['maxItems']}"
    if v == "type":
        expected = "a mapping of names to values (object)" if s["type"] == "object" else s["type"]
        return f"{key} = {_shown(value)} has the wrong type; expected {expected}{_yaml_number_hint(value, s)}"
    if v == "maxLength":
        what = "the name" if "propertyNames" in err.schema_path else "the value"
        shown = repr(value) if len(value) <= 60 else repr(value[:40]) + "..."
        return f"{key}: {what} {shown} is {len(value)} characters long; allowed: at most {s['maxLength']}"
    if v == "pattern":
        what = "the name" if "propertyNames" in err.schema_path else "the value"
        return (
            f"{key}: {what} {value!r} is not an identifier; allowed: names matching {s.get('pattern', '')!r}"
            + (f" of at most {s['maxLength']} characters" if "maxLength" in s else "")
            + " (it becomes a directory and a word of shell commands)"
        )
    return f"{key} = {value!r}: {err.message}"


def _shown(value) -> str:
    """A value as a message shows it: its repr, cut to 60 characters."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _order_messages(key: str, sc: dict) -> list[Problem]:
    """Ranges given backwards, and a frame interval longer than the run: plain arithmetic."""
    msgs = []
    for name in ("fit_range", "rebound_fit_range"):
        if name in sc and not sc[name][0] < sc[name][1]:
            msgs.append(
                Problem(
                    f"{key}.{name}",
                    f"{key}.{name} = {sc[name]!r}: the range runs backwards or is empty; allowed [lo, hi] with lo < hi",
                )
            )
    if "frame_interval" in sc and sc["frame_interval"] > sc["omega_t_end"]:
        msgs.append(
            Problem(
                f"{key}.frame_interval",
                f"{key}.frame_interval = {sc['frame_interval']!r} is longer than the run (omega_t_end = "
                f"{sc['omega_t_end']!r}); allowed range [omega_dt, omega_t_end]",
            )
        )
    times = sc.get("frame_times") or []
    if times and sc.get("omega_t_end") and max(times) > sc["omega_t_end"]:
        msgs.append(
            Problem(
                f"{key}.frame_times",
                f"{key}.frame_times = {times!r}: {max(times)!r} lies beyond the run's end (omega_t_end = "
                f"{sc['omega_t_end']!r}), where no frame is written; allowed: times in (0, omega_t_end]",
            )
        )
    if len(times) > 1 and "omega_dt" in sc:
        gaps = [b - a for a, b in zip(sorted(times), sorted(times)[1:])]
        if min(gaps) < 2 * sc["omega_dt"]:  # two times within one step of each other (at 2 dt) are one frame
            msgs.append(
                Problem(
                    f"{key}.frame_times",
                    f"{key}.frame_times = {times!r}: two times lie {min(gaps):.3g} apart, closer than a step at "
                    f"2 dt (2 omega_dt = {2 * sc['omega_dt']!r}), and would be one frame; allowed: times at least "
                    "2 omega_dt apart",
                )
            )
    return msgs


def lammps_command(config: dict) -> list[str]:
    """lammps.command split into its words once, as every rule takes it (shell words, no shell syntax)."""
    return shlex.split(config["lammps"]["command"])


def job_search_path() -> str:
    """Where a job looks for a program: the PATH Snakemake gives its jobs, this environment's bin first."""
    return os.pathsep.join([os.path.dirname(sys.executable), os.environ.get("PATH", "")])


def lammps_problems(config: dict) -> list[Problem]:
    """lammps.command starts a LAMMPS that offers every style the config's inputs use (the lists
    of its help, ``lmp -h``): a program that is no LAMMPS (``true``), or a LAMMPS built without a
    package a scene needs (``pair_style lepton`` for a contact_exponent), is refused before any
    run, not in its job.  It starts a program, so it is among the checks made once per config."""
    from lammps_inputs.chain import input_styles
    from lammps_inputs.simulate import help_command, installed_styles

    from .runs import physics_of, tradeoff_run

    command = config["lammps"]["command"]
    words = lammps_command(config)
    pinned = os.path.join(os.path.dirname(sys.executable), "lmp")
    if help_command(words, job_search_path()) == [pinned]:
        return []  # the pinned LAMMPS (requirements.lock) as it is, whose styles the suite runs, each of them
    offered = installed_styles(words, job_search_path())
    if isinstance(offered, str):
        return [
            Problem(
                "lammps.command",
                f"lammps.command = {command!r}: {offered}; allowed: a LAMMPS, e.g. 'lmp' (the pinned one)",
            )
        ]
    needs: dict[tuple[str, str], str] = {}
    for name in config["scenes"]:
        sc = physics_of(resolved_scene(config, name))
        for n in {min(chain_lengths(sc)), max(chain_lengths(sc))}:
            for style in input_styles({**sc, "n": n}):
                needs.setdefault(style, f"scenes.{name}")
    for case in config.get("tradeoff", {}).get("cases", {}):
        run = tradeoff_run(config, case, config["tradeoff"]["omega_dts"][0])
        for style in input_styles(run["scene"]):
            needs.setdefault(style, f"tradeoff.cases.{case}")
    missing = sorted(
        (where, kind, style) for (kind, style), where in needs.items() if style not in offered.get(kind, ())
    )
    return [
        Problem(
            "lammps.command",
            f"lammps.command = {command!r}: this LAMMPS has no {kind.lower()} style {style!r}, which {where} uses "
            f"(its package is not built in); allowed: a LAMMPS that lists it in its help (lmp -h), e.g. 'lmp' "
            "(the pinned one)",
        )
        for where, kind, style in missing
    ]


#: LAMMPS's command-line switches that lammps_inputs.simulate gives every run itself (its input, its
#: log and its screen), long and short: a command that set one would write its files elsewhere,
#: even in the config check's ``-h``.
WORKFLOWS_OWN_SWITCHES = ("-in", "-i", "-log", "-l", "-screen", "-sc", "-plog", "-pl", "-pscreen", "-ps")


def command_problems(config: dict) -> list[Problem]:
    """lammps.command must split into words (a quote left open is refused here, not while the DAG
    is built) and name a program."""
    command = config["lammps"]["command"]
    try:
        words = lammps_command(config)
    except ValueError as e:
        return [Problem("lammps.command", f"lammps.command = {command!r} does not split into words ({e})")]
    if not words:
        return [Problem("lammps.command", f"lammps.command = {command!r} is blank; allowed: a program, e.g. 'lmp'")]
    if shutil.which(words[0], path=job_search_path()) is None:
        return [
            Problem(
                "lammps.command",
                f"lammps.command = {command!r}: no program {words[0]!r} on the PATH the jobs search "
                f"({os.path.dirname(sys.executable)} first); allowed: a program found there or a path to one, "
                "e.g. 'lmp' (the pinned LAMMPS)",
            )
        ]
    from lammps_inputs.simulate import lammps_program

    own = [w for w in lammps_program(words, job_search_path())[1:] if w in WORKFLOWS_OWN_SWITCHES]
    if own:  # LAMMPS's own arguments, past any launcher and wrapper (env -i is env's)
        return [
            Problem(
                "lammps.command",
                f"lammps.command = {command!r} sets {own[0]}, which the workflow sets itself for every run (its "
                "input, log and screen, inside the run's directory); allowed: the command without it",
            )
        ]
    return []


def step_problem(key: str, odt: float, rerun: bool = True) -> Problem | None:
    """The one check of a step omega*dt, under the key the user wrote: below velocity Verlet's
    stability limit on this chain (omega*dt < 1, the highest chain frequency is 2 omega) and,
    for a run that is repeated at twice its step for the error estimate, below half of it."""
    limit = VERLET_LIMIT / SPACINGS[COARSE] if rerun else VERLET_LIMIT
    if odt >= VERLET_LIMIT:
        return Problem(
            key,
            f"{key} = {odt!r} is at or beyond velocity Verlet's stability limit for this chain "
            f"(omega*dt < {VERLET_LIMIT}, the highest chain frequency is 2 omega); allowed range (0, {limit})",
        )
    if odt >= limit:
        return Problem(
            key,
            f"{key} = {odt!r}: the error-estimate rerun at {SPACINGS[COARSE]}*omega_dt = "
            f"{odt * SPACINGS[COARSE]!r} would be unstable (omega*dt < {VERLET_LIMIT}); allowed range (0, {limit})",
        )
    return None


def step_messages(config: dict) -> list[Problem]:
    """Every step of a config, each checked once where it is written: the presets' (selected or
    not) and their window overrides, a scene's own, the window's, and the tradeoff sweep's
    (single runs, with no rerun at twice the step)."""
    steps = [(f"presets.{name}.omega_dt", p["omega_dt"], True) for name, p in config["presets"].items()]
    steps += [
        (f"presets.{name}.window.omega_dt", p["window"]["omega_dt"], True)
        for name, p in config["presets"].items()
        if "omega_dt" in p.get("window", {})
    ]
    steps += [(f"scenes.{n}.omega_dt", s["omega_dt"], True) for n, s in config["scenes"].items() if "omega_dt" in s]
    if "window" in config:
        steps.append(("window.omega_dt", config["window"]["omega_dt"], True))
    if "tradeoff" in config:
        steps += [(f"tradeoff.omega_dts.{i}", odt, False) for i, odt in enumerate(config["tradeoff"]["omega_dts"])]
    return [p for p in (step_problem(*s) for s in steps) if p is not None]


#: The magnitudes float64 computes a quantity in together with its square and its product with
#: another such one, each still a normal number (neither overflow nor underflow nor a subnormal's
#: lost digits): the square roots of float64's normal range, about [1.5e-154, 1.3e154].  LAMMPS
#: squares velocities and compressions for every energy, and the drift check divides energies.
FLOAT64_SAFE = (math.sqrt(sys.float_info.min), math.sqrt(sys.float_info.max))


def scale_quantities(sc: dict) -> list[tuple[str, str, tuple[str, ...], float]]:
    """(name, formula, the keys it is made of, natural log of its value) of every number a run of
    the scene ``sc`` computes in lj units: its inputs k, m, d and v0, omega = sqrt(k/m), the step
    dt = omega_dt/omega, the run's length, the compression v0/omega, the farthest position N d, the
    impact energy m v0^2 and the contact force k v0/omega (Eqs. 1-2 of the paper).  In logarithms,
    so that a value float64 cannot hold is still named by its size."""
    log = {key: math.log(sc[key]) for key in ("k", "m", "d", "v0")}
    log_omega = (log["k"] - log["m"]) / 2
    out = [(key, key, (key,), log[key]) for key in ("k", "m", "d", "v0")]
    out.append(("omega", "sqrt(k/m)", ("k", "m"), log_omega))
    if "omega_dt" in sc:
        out.append(("the step dt", "omega_dt/omega", ("omega_dt", "k", "m"), math.log(sc["omega_dt"]) - log_omega))
    if sc.get("omega_t_end"):
        out.append(
            ("the run's end t", "omega_t_end/omega", ("omega_t_end", "k", "m"), math.log(sc["omega_t_end"]) - log_omega)
        )
    out.append(("the compression", "v0/omega", ("v0", "k", "m"), log["v0"] - log_omega))
    out.append(("the farthest position", "N d", ("n", "d"), math.log(max(chain_lengths(sc))) + log["d"]))
    out.append(("the impact energy", "m v0^2", ("m", "v0"), log["m"] + 2 * log["v0"]))
    out.append(("the contact force", "k v0/omega", ("k", "v0", "m"), log["k"] + log["v0"] - log_omega))
    return out


def _magnitude(log_value: float) -> str:
    """A positive number given by its natural log, written as float64 would print it, or as a
    power of ten where float64 cannot hold it."""
    if math.log(sys.float_info.min * sys.float_info.epsilon) < log_value < math.log(sys.float_info.max):
        return f"{math.exp(log_value):.3g}"
    return f"1e{log_value / math.log(10):.0f}"


def scale_problems(key: str, sc: dict, fixed: tuple[str, ...] = ()) -> list[Problem]:
    """The numbers of a scene's runs that float64 cannot compute (scale_quantities outside
    FLOAT64_SAFE), each under the first key it is made of, with its value and the range: the inputs
    first, and the numbers made of them only when every input is in range.  Checked before omega is
    computed from them, so that an overflow or a subnormal is named as such and never reaches LAMMPS.
    ``fixed``: keys the config does not set there (the window's k, m and d), never the one named."""
    lo, hi = FLOAT64_SAFE
    out = []
    for name, formula, keys, log_value in scale_quantities(sc):
        if math.log(lo) <= log_value <= math.log(hi) or (out and name != keys[0]):
            continue
        blamed = next((k for k in keys if k not in fixed), keys[0])
        where = f"{key}.{blamed}"
        given = ", ".join(f"{k} = {sc[k]!r}" for k in keys if k in sc and k != "n")
        what = (
            f"{where} = {sc[keys[0]]!r}"
            if name == keys[0]
            else f"{where}: {name} {formula} = {_magnitude(log_value)} ({given})"
        )
        bound = (
            f"below {lo:.3g}, the smallest number whose square float64 holds as a normal number "
            "(no underflow, no subnormal)"
            if log_value < math.log(lo)
            else f"above {hi:.3g}, the largest number whose square float64 holds (no overflow)"
        )
        out.append(Problem(where, f"{what} is {bound}; allowed: {formula} in [{lo:.3g}, {hi:.3g}]"))
    return out


def _physics_messages(key: str, sc: dict, fixed: tuple[str, ...] = ()) -> list[Problem]:
    """The physics of one set of runs at ``key`` (a scene, the tradeoff's cases, the window's runs):
    ranges given backwards, the compression against the spacing, round-off of absolute positions,
    thermo rows.  ``fixed``: keys the config does not set at ``key`` (scale_problems)."""
    msgs = _order_messages(key, sc) or scale_problems(key, sc, fixed)
    if msgs:
        return msgs
    alpha = contact_exponent(sc)
    # Energy bounds every compression: v0/omega for k delta, the same bound in the law's own units
    # for k delta^alpha (theory.hertz.largest_compression).
    compression = hertz.largest_compression(sc["k"], sc["m"], sc["v0"], alpha)
    bound = "v0/omega" if alpha == 1.0 else "((alpha+1) m v0^2/(2k))^(1/(alpha+1))"
    law = "" if alpha == 1.0 else f" at contact_exponent alpha = {alpha:g}"
    given = f"v0 = {sc['v0']!r}, k = {sc['k']!r}, m = {sc['m']!r}"
    lower = "" if "k" in fixed else " or raise k or d"
    if compression > MAX_COMPRESSION_RATIO * sc["d"]:
        msgs.append(
            Problem(
                f"{key}.v0",
                f"{key}.v0: the largest compression {bound}{law} = {compression:.6g} ({given}) is "
                f"{compression / sc['d']:.3g} d; it must stay below {MAX_COMPRESSION_RATIO} d = "
                f"{MAX_COMPRESSION_RATIO * sc['d']:.6g} so that particles cannot pass through each other; "
                f"allowed: {'v0/(omega d)' if alpha == 1.0 else bound + '/d'} in (0, {MAX_COMPRESSION_RATIO}]: "
                f"lower v0{lower}",
            )
        )
    roundoff = max(chain_lengths(sc)) * sc["d"] * 2.0**-52
    if compression < MIN_ROUNDOFF_RATIO * roundoff:
        msgs.append(
            Problem(
                f"{key}.v0",
                f"{key}.v0: the largest compression {bound}{law} = {compression:.6g} ({given}) is only "
                f"{compression / roundoff:.3g} times the round-off of absolute positions (N d 2^-52 = "
                f"{roundoff:.3g}); allowed ratio >= {MIN_ROUNDOFF_RATIO:.0e}: raise v0"
                + ("" if "k" in fixed else " or lower k/m or d"),
            )
        )
    if "thermo_interval" in sc and "fit_range" in sc:
        lo, hi = sc["fit_range"]
        rows = int((hi - lo) / sc["thermo_interval"]) + 1
        if rows < MIN_FIT_ROWS:
            msgs.append(
                Problem(
                    f"{key}.thermo_interval",
                    f"{key}.thermo_interval = {sc['thermo_interval']!r} leaves {rows} thermo rows in fit_range "
                    f"{sc['fit_range']!r}; the fits of K_f and the forward energy need {MIN_FIT_ROWS}: allowed "
                    f"range (0, {(hi - lo) / (MIN_FIT_ROWS - 1):.4g}]",
                )
            )
    return msgs


def window_physics(config: dict) -> dict:
    """The window's runs as _physics_messages reads a scene: scaled units (k = m = d = 1, the
    window's own), its v0, and as its chain the farthest site a run reaches (the pulse's front at
    omega t, or a fly-off chain's end), whose round-off bounds the compression from below."""
    w = resolved_window(config)
    far = max([w["omega_t"], *w["flyoff_n"]])
    return {"k": 1.0, "m": 1.0, "d": 1.0, "v0": w["v0"], "n": int(math.ceil(far))}


def requirement_messages(kind: str, key: str, scene: dict) -> list[Problem]:
    """Why a scene's chain or run is too small for its claims (empty when it is enough): the
    requirements of its row of pipeline.scenes.SCENE_KINDS."""
    return [Problem(*p) for check in SCENE_KINDS[kind].requirements for p in check(key, scene)]


def _tradeoff_messages(config: dict) -> list[Problem]:
    tr, msgs = config["tradeoff"], []
    dts = tr["omega_dts"]
    for name, p in config["presets"].items():
        if not any(abs(p["omega_dt"] - x) < 1e-12 for x in dts):
            msgs.append(
                Problem(
                    "tradeoff.omega_dts",
                    f"tradeoff.omega_dts = {dts!r} lacks presets.{name}.omega_dt = {p['omega_dt']!r}: "
                    f"the report gives each preset's measured error",
                )
            )
    # A case compares the final velocities of particles 1..particles with the exact n-chain's: the
    # whole chain's must all have detached by the run's end; a part of a longer chain must have
    # been left behind by the pulse before its front reaches the far end.  The checks follow from
    # that, whatever the case's name.
    for case, c in tr["cases"].items():
        key = f"tradeoff.cases.{case}"
        if c["particles"] > c["n"]:
            msgs.append(
                Problem(
                    f"{key}.particles",
                    f"{key}.particles = {c['particles']} exceeds n = {c['n']}; allowed range [1, {c['n']}]",
                )
            )
        elif c["particles"] == c["n"] and c["omega_t_end"] < exact_chain(c["n"]).last_detachment + 1:
            need = exact_chain(c["n"]).last_detachment + 1
            msgs.append(
                Problem(
                    f"{key}.omega_t_end",
                    f"{key}.omega_t_end = {c['omega_t_end']!r} ends before the final velocities; "
                    f"allowed range [{need:.4f}, inf)",
                )
            )
        elif c["particles"] < c["n"]:
            t = c["omega_t_end"]
            if rear_position(t) <= c["particles"]:
                msgs.append(
                    Problem(
                        f"{key}.particles",
                        f"{key}.particles = {c['particles']}: the pulse's rear is at {rear_position(t):.1f} at "
                        f"omega*t = {t!r}, so they have not all rebounded; allowed range [1, "
                        f"{int(rear_position(t))}]",
                    )
                )
            if front_position(t) >= c["n"]:
                msgs.append(
                    Problem(
                        f"{key}.n",
                        f"{key}.n = {c['n']}: the front reaches {front_position(t):.1f} by omega*t = {t!r}; "
                        f"allowed range [{int(front_position(t)) + 1}, 2000]",
                    )
                )
    return msgs


def scene_atom_steps(config: dict, name: str) -> float:
    """Estimated atom-steps of a scene's runs (every chain at omega*dt and 2 omega*dt): the cost
    guard's figure, and its simulate job's Snakemake priority, so that the longest starts first."""
    sc = resolved_scene(config, name)
    return sum(
        n * run_length(kind_of(name, sc), sc, n) / (sc["omega_dt"] * f)
        for n in chain_lengths(sc)
        for f in SPACINGS.values()
    )


def tradeoff_atom_steps(config: dict) -> float:
    """Estimated atom-steps of the tradeoff's runs (every case at every step of the sweep): the
    cost guard's figure, and its simulate job's priority among the scenes'."""
    tr = config["tradeoff"]
    return sum(c["n"] * c["omega_t_end"] / odt for c in tr["cases"].values() for odt in tr["omega_dts"])


def atom_steps(config: dict) -> dict:
    """Estimated atom-steps of each part of a config (every run at omega*dt and 2 omega*dt)."""
    est = {f"scenes.{name}": scene_atom_steps(config, name) for name in config["scenes"]}
    if "tradeoff" in config:
        est["tradeoff"] = tradeoff_atom_steps(config)
    if "window" in config:
        est["window"] = sum(window_job_atom_steps(config, window_cases(config), s) for s in SPACINGS)
    return est


def record_bytes(kind: str, scene: dict, n: int) -> float:
    """Bytes of one run's record: frames x particles x 2 float64 arrays (positions, velocities)."""
    if "frame_times" in scene:
        frames = len(scene["frame_times"]) + 1
    elif "frame_interval" in scene:
        frames = run_length(kind, scene, n) / max(scene["frame_interval"], scene["omega_dt"]) + 1
    else:
        frames = 2
    return frames * n * 16.0


def memory_messages(config: dict) -> list[Problem]:
    """Refuse a run whose record would exceed MAX_RECORD_BYTES, before anything allocates it."""
    msgs = []
    for name in config["scenes"]:
        sc = resolved_scene(config, name)
        kind = kind_of(name, sc)
        worst = max(chain_lengths(sc), key=lambda n: record_bytes(kind, sc, n))
        size = record_bytes(kind, sc, worst)
        if size > MAX_RECORD_BYTES:
            what = "frame_interval" if "frame_interval" in sc else "n"
            msgs.append(
                Problem(
                    f"scenes.{name}.{what}",
                    f"scenes.{name}.{what} = {sc[what]!r}: the {worst}-particle run would store {size:.3g} bytes of "
                    f"frames (omega_t_end = {sc.get('omega_t_end', run_length(name, sc, worst))!r}); allowed: at "
                    f"most {MAX_RECORD_BYTES:.3g} bytes a run, so fewer frames (a longer frame_interval) or a "
                    f"shorter run",
                )
            )
    return msgs


def cost_messages(config: dict) -> list[Problem]:
    """Refuse a config whose estimated cost exceeds max_atom_steps, stating atom-steps and hours."""
    limit = config.get("max_atom_steps", MAX_ATOM_STEPS)
    est = atom_steps(config)
    total = sum(est.values())
    if total <= limit:
        return []
    parts = ", ".join(f"{k} {v:.2g}" for k, v in sorted(est.items(), key=lambda kv: -kv[1]))
    ns = {k: WINDOW_NS_PER_ATOM_STEP if k == "window" else NS_PER_ATOM_STEP for k in est}
    hours = sum(v * ns[k] for k, v in est.items()) * 1e-9 / 3600
    text = (
        f"max_atom_steps = {limit:.3g}: the config needs about {total:.3g} atom-steps ({parts}), about "
        f"{hours:.3g} core-hours at {NS_PER_ATOM_STEP:g} ns per atom-step ({WINDOW_NS_PER_ATOM_STEP:g} in the "
        f"moving window); shrink the chains or runs, or raise "
        f"max_atom_steps (allowed range {_schema_range('max_atom_steps')}) to at least {total:.3g}"
    )
    return [Problem("max_atom_steps", text)]


def _schema_range(key: str) -> str:
    """A top-level key's range as config.schema.yaml states it, written as the refusals write one."""
    prop = _schema_file()["properties"][key]
    return f"[{prop['minimum']:.3g}, {prop['maximum']:.3g}]"


def _size_problem(config) -> list[Problem]:
    """A config that expands to more than MAX_CONFIG_VALUES values (an alias bomb): found by a
    walk that stops at that count, so that no later check walks it whole."""
    stack, count = [((), config)], 0
    while stack:
        path, value = stack.pop()
        count += 1
        if isinstance(value, list) and len(value) > MAX_CONFIG_VALUES // 10:
            return [
                Problem(
                    _key(path),
                    f"{_key(path)} has {len(value)} entries; allowed: at most {MAX_CONFIG_VALUES // 10} in any list "
                    "(the config's own bounds are smaller: see config.schema.yaml)",
                )
            ]
        if count > MAX_CONFIG_VALUES:
            return [
                Problem(
                    "(top level)",
                    f"(top level): the config expands to more than {MAX_CONFIG_VALUES} values (YAML aliases "
                    f"nested into each other?); allowed: at most {MAX_CONFIG_VALUES}",
                )
            ]
        if isinstance(value, dict):
            stack.extend(((*path, "(key)"), k) for k in value.keys())
            stack.extend(((*path, k), v) for k, v in value.items())
        elif isinstance(value, list):
            stack.extend(((*path, i), v) for i, v in enumerate(value))
    return []


#: Where a work directory keeps the keys of the configs whose theory checks passed (check_config).
THEORY_PASSES = Path(".snakemake/gcv/theory_checks")
#: What the theory checks read besides the config: the project's code, its claims and schema, and
#: the pinned packages (requirements.lock); a change to any of them checks every config again.
_THEORY_CHECK_SOURCES = ("theory/*.py", "theory/claims.toml", "pipeline/*.py", "analysis/**/*.py", "lammps_inputs/*.py")
_THEORY_CHECK_SOURCES += ("config.schema.yaml", "requirements.lock")
#: What the theory job's numbers are made by besides its arguments: theory's code and claims, the
#: functions that hand them to it, and the pinned packages.
_THEORY_JOB_SOURCES = ("theory/*.py", "theory/claims.toml", "analysis/judging/*.py", "requirements.lock")


def _sources_digest(digest, patterns) -> None:
    """Feed ``digest`` every file of ``patterns`` under the project (its path and bytes), and the
    versions of Python, numpy and scipy as installed."""
    from importlib.metadata import version

    digest.update(f"{sys.version} numpy {version('numpy')} scipy {version('scipy')}".encode())
    for pattern in patterns:
        for path in sorted(ROOT.glob(pattern)):
            digest.update(str(path.relative_to(ROOT)).encode() + b"\0" + path.read_bytes() + b"\0")


def theory_check_key(config: dict) -> str:
    """sha256 of a completed config and of every file its theory checks depend on, with the
    versions of Python, numpy and scipy as installed: the same key, the same outcome of the checks
    that solve exact chains and build g(x)."""
    import hashlib

    digest = hashlib.sha256(json.dumps(config, sort_keys=True, default=repr).encode())
    _sources_digest(digest, _THEORY_CHECK_SOURCES)
    digest.update(_lammps_identity(config).encode())
    return digest.hexdigest()


def _lammps_identity(config: dict) -> str:
    """The LAMMPS lammps.command starts, as the check found it (its real path, size and time): another
    binary on the PATH is asked for its styles again (lammps_problems)."""
    from lammps_inputs.simulate import lammps_program

    try:
        program = os.path.realpath(lammps_program(lammps_command(config), job_search_path())[0])
        st = os.stat(program)
    except (ValueError, IndexError, OSError, KeyError, TypeError):
        return ""
    return f"{program} {st.st_size} {st.st_mtime_ns}"


def theory_code_sha256() -> str:
    """sha256 of what the theory job's numbers are made by besides the config (_THEORY_JOB_SOURCES):
    a param of the job, so that an edit of theory/ or of the claims makes them again (and all that
    reads them), and the stamp scene_theory.json carries, which the preflight checks."""
    return _code_digest(_THEORY_JOB_SOURCES)


def _code_digest(patterns) -> str:
    """sha256 of the project's files of ``patterns`` with the versions of Python, numpy and scipy."""
    import hashlib

    digest = hashlib.sha256()
    _sources_digest(digest, patterns)
    return digest.hexdigest()


#: The project's texts the report quotes: the README's "What a verdict means" opens both pages, and
#: the HTML page holds the glossary (analysis.reporting.report).
_REPORT_TEXTS = ("README.md", "docs/glossary.md")


#: The project's code each kind of job runs, beyond the config and its inputs: a job's ``code``
#: param is its stamp (code_sha256), so that an edit of that code, or another numpy or scipy, makes
#: its outputs again and never leaves a result an older code made.  "lammps": the jobs that run
#: LAMMPS's input files and store its output (the simulate jobs); "window": the moving window's,
#: which samples the pulse as it runs (analysis.observables.window_sampler: the observables
#: package loads every module it holds); "theory": the exact chains and the similarity pulse's
#: energy; "analysis": every job after the runs.  Each covers every module its jobs import
#: (tests/test_config.py follows their imports).
_JOB_SOURCES = {
    "lammps": (
        "lammps_inputs/*.py",
        "theory/__init__.py",
        "theory/contact_law.py",
        "analysis/reading/*.py",
        "analysis/records/*.py",
        "analysis/*.py",
    ),
    "window": (
        "lammps_inputs/*.py",
        "theory/*.py",
        "analysis/observables/*.py",
        "analysis/records/*.py",
        "analysis/*.py",
    ),
    "theory": ("theory/*.py",),
    "analysis": ("analysis/**/*.py", "theory/*.py", "theory/claims.toml"),
}


def code_sha256(jobs: str) -> str:
    """sha256 of the code a kind of job runs (_JOB_SOURCES[jobs]) with the pinned packages and the
    versions of Python, numpy and scipy: a param of each such job."""
    return _code_digest((*_JOB_SOURCES[jobs], "requirements.lock"))


def report_texts_sha256() -> str:
    """sha256 of _REPORT_TEXTS: a param of the report job, so that an edit of either makes the
    report again, by content (a copy of the project elsewhere changes nothing)."""
    import hashlib

    digest = hashlib.sha256()
    for rel in _REPORT_TEXTS:
        digest.update(rel.encode() + b"\0" + (ROOT / rel).read_bytes() + b"\0")
    return digest.hexdigest()


def check_config(config: dict, with_theory: bool = True, passes: Path | None = None) -> None:
    """Raise ConfigError listing every bad value; return None when the config is valid.

    The order keeps the check bounded: the config's size, non-finite numbers, the schema (every
    range), the checks of plain arithmetic and the cost and memory guards, and only then the
    checks that solve exact chains and build g(x).  ``with_theory=False`` leaves those out (a
    scene's needs, the tradeoff's cases): the Snakefile runs them once, in the main process,
    not again in every job that parses it.

    ``passes``: a directory (a work directory's THEORY_PASSES) that remembers, by theory_check_key,
    each config whose theory checks passed: one that passed with the same code is not solved again
    (make run's preflight and Snakemake's main process then check it once).  A refused config
    leaves no key, so it is checked, and refused, every time."""
    msgs = (
        _size_problem(config)
        or ([_too_deep()] if _depth(config) > MAX_DEPTH else [])
        or _key_problems(config)
        or _non_finite(config)
    )
    if msgs:
        raise ConfigError(msgs)
    config = complete_scenes(config)  # what the workflow runs: each scene with its kind's defaults
    msgs = kind_problems(config.get("scenes"))
    if msgs:
        raise ConfigError(msgs)
    validator = _Validator(load_schema(config.get("scenes")))
    msgs = [_schema_problem(e) for e in sorted(validator.iter_errors(config), key=lambda e: list(e.path))]
    if not msgs and config["preset"] not in config["presets"]:
        msgs.append(
            Problem(
                "preset", f"preset = {config['preset']!r}; allowed values: {', '.join(map(repr, config['presets']))}"
            )
        )
    if not msgs:
        msgs += step_messages(config)
    if not msgs:
        for name in config["scenes"]:
            msgs += _physics_messages(f"scenes.{name}", resolved_scene(config, name))
        if "tradeoff" in config:
            tr = config["tradeoff"]
            lengths = [c["n"] for c in tr["cases"].values()]
            msgs += _physics_messages("tradeoff", {**{k: tr[k] for k in ("k", "m", "d", "v0")}, "n": lengths})
        if "window" in config:
            msgs += _physics_messages("window", window_physics(config), fixed=("k", "m", "d"))
        msgs += command_problems(config)
    if not msgs:
        msgs += cost_messages(config) + memory_messages(config)
    passed = None
    if not msgs and with_theory and passes is not None and not Path(passes).is_symlink():
        passed = Path(passes) / theory_check_key(config)  # never a record through a link, read or written
        with_theory = passed.is_symlink() or not passed.is_file()
    if not msgs and with_theory:
        for name in config["scenes"]:
            sc = resolved_scene(config, name)
            msgs += requirement_messages(kind_of(name, sc), f"scenes.{name}", sc)
        if "tradeoff" in config:
            msgs += _tradeoff_messages(config)
        msgs += lammps_problems(config)
    if not msgs:
        msgs += preset_messages(config, with_theory)
    if msgs:
        raise ConfigError(msgs)
    if passed is not None and with_theory:
        try:  # a record that spares the next check its work, no more: a work directory it cannot be written in
            passed.parent.mkdir(parents=True, exist_ok=True)  # is the run lock's to name (pipeline.verify)
            os.close(os.open(passed, os.O_WRONLY | os.O_CREAT | os.O_NOFOLLOW, 0o644))
        except OSError:
            pass


def preset_messages(config: dict, with_theory: bool = True) -> list[Problem]:
    """Every preset the run does not select, checked at once as if it were selected (make tradeoff
    runs each, make run-long the long one): its cost, its records' memory and, with theory, what
    the claims require of the scenes at its step, each under the preset's key.  A scene that
    resolves to the same runs as at the selected preset is not checked twice."""
    msgs = []
    for preset in config["presets"]:
        if preset == config["preset"]:
            continue
        other = {**config, "preset": preset}
        found = cost_messages(other) + memory_messages(other)
        if with_theory:
            for name in config["scenes"]:
                scene = resolved_scene(other, name)
                if scene != resolved_scene(config, name):
                    found += requirement_messages(kind_of(name, scene), f"scenes.{name}", scene)
        msgs += [
            Problem(
                f"presets.{preset}",
                f"presets.{preset} (selected by make tradeoff, make run-long or "
                f"preset={preset}) would be refused: {p.text}",
            )
            for p in found
        ]
    return msgs


def main(argv=None) -> int:
    """``python -m pipeline.config FILE``: check a config file as the workflow does; exit 2 on a bad one."""
    p = argparse.ArgumentParser(
        prog="python -m pipeline.config",
        description="Check a workflow config: schema, ranges, the claims' needs, cost.",
    )
    p.add_argument("config", type=Path, help="the YAML config file, e.g. config.yaml")
    p.add_argument(
        "--scenes",
        action="store_true",
        help="print every scene as it runs (its kind's defaults and what it gives), without its why",
    )
    a = p.parse_args(argv)
    try:
        cfg = complete_scenes(load_config_file(a.config))
        check_config(cfg)
    except ConfigError as e:
        print(f"python -m pipeline.config: {e}", file=sys.stderr)
        return 2
    if a.scenes:
        import yaml

        scenes = {name: {k: v for k, v in sc.items() if k != "why"} for name, sc in cfg["scenes"].items()}
        print(yaml.safe_dump({"scenes": scenes}, sort_keys=False, default_flow_style=None, width=100), end="")
    print(f"{a.config}: valid; about {sum(atom_steps(cfg).values()):.3g} atom-steps")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
