"""Refusals of bad input: each names the key, the value and the allowed range."""

import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pipeline.config import ConfigError, check_config, load_config
from tests.conftest import BIN, refused, snakemake

ROOT = Path(__file__).resolve().parent.parent


def scene(config):
    return config["scenes"]["ten_particle"]


def test_default_config_is_valid(config):
    check_config(config)


def test_the_schema_reads_the_same_through_libyaml():
    """pipeline.config reads config.schema.yaml with libyaml's loader: the same schema as PyYAML's
    own parser reads."""
    from pipeline.config import SCHEMA, _schema_file

    assert yaml.CSafeLoader is not yaml.SafeLoader and _schema_file() == yaml.safe_load(SCHEMA.read_text())


def stray_keys(node, path="") -> list[str]:
    """The keys of a schema whose value is null: what a flow map's unquoted description with a
    comma falls apart into (``{description: time between rows, 1/omega}`` has a key "1/omega")."""
    if isinstance(node, dict):
        return [p for k, v in node.items() for p in ([f"{path}/{k}"] if v is None else stray_keys(v, f"{path}/{k}"))]
    return [p for i, v in enumerate(node) for p in stray_keys(v, f"{path}[{i}]")] if isinstance(node, list) else []


def test_the_schema_has_no_stray_keys():
    """Every description of config.schema.yaml reads as one string, with no key split off it."""
    from pipeline.config import _schema_file

    assert stray_keys(_schema_file()) == []
    assert stray_keys(yaml.safe_load("a: {type: number, description: time between rows, 1/omega}")) == ["/a/1/omega"]


def test_missing_key(config):
    """A key no default fills: a scene's why (its kind's row gives every other key)."""
    del scene(config)["why"]
    refused(config, "scenes.ten_particle.why", "missing key", key="scenes.ten_particle.why")
    del config["window"]["v0"]
    refused(config, "window.v0", "missing key", key="window.v0")


def test_unknown_key(config):
    scene(config)["stiffness"] = 2.0
    refused(config, "scenes.ten_particle.stiffness", "unknown key", "allowed keys", key="scenes.ten_particle.stiffness")


def test_unknown_scene(config):
    """A scene whose name is no kind, and that names none: refused, listing the kinds of the scene
    table (whatever they are)."""
    from pipeline.scenes import SCENE_KINDS

    config["scenes"]["fig99"] = dict(scene(config))
    refused(config, "scenes.fig99: the kind 'fig99' is no scene kind", ", ".join(map(repr, SCENE_KINDS)))


def test_n_below_one(config):
    scene(config)["n"] = 0
    refused(config, "scenes.ten_particle.n = 0", "allowed range [1, inf)")


@pytest.mark.parametrize("key", ["k", "m", "omega_dt"])
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_non_positive_k_m_dt(config, key, value):
    scene(config)[key] = value
    refused(config, f"scenes.ten_particle.{key} = {value}", "allowed range (0, ")


@pytest.mark.parametrize("odt", [1.0, 1.5])
def test_step_at_or_beyond_verlet_limit(config, odt):
    scene(config)["omega_dt"] = odt
    refused(config, f"omega_dt = {odt}", "stability limit", "omega*dt < 1.0", "allowed range (0, 0.5)")


def test_step_whose_error_rerun_would_be_unstable(config):
    scene(config)["omega_dt"] = 0.6
    refused(config, "omega_dt = 0.6", "2*omega_dt", "allowed range (0, 0.5)", key="scenes.ten_particle.omega_dt")


def test_run_too_short_for_its_claims(config):
    scene(config)["omega_t_end"] = 8.0
    msg = refused(config, "omega_t_end = 8.0", "too short", "n10.final_velocities", "allowed range [12.06")
    assert "11.0689" in msg  # the theory's last detachment, computed


def test_compression_near_the_spacing(config):
    scene(config)["v0"] = 0.5
    refused(config, "v0/omega = 0.5", "allowed: v0/(omega d) in (0, 0.1]", key="scenes.ten_particle.v0")


def test_displacements_below_position_roundoff(config):
    scene(config)["v0"] = 1e-12
    refused(config, "round-off of absolute positions", "allowed ratio >= 1e+07")


def test_wrong_type(config):
    scene(config)["n"] = "ten"
    refused(config, "scenes.ten_particle.n = 'ten'", "wrong type")


@pytest.mark.workflow
def test_snakemake_refuses_before_any_job(tmp_path, config):
    scene(config)["omega_dt"] = 1.0
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(config))
    r = subprocess.run(
        [
            str(Path(sys.executable).parent / "snakemake"),
            "-n",
            "--cores",
            "1",
            "--configfile",
            str(bad),
            "-s",
            str(ROOT / "Snakefile"),
            "-d",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode != 0
    assert "scenes.ten_particle.omega_dt = 1.0" in r.stdout + r.stderr
    assert not (tmp_path / "results").exists()


def test_pulse_chain_too_short_for_its_run(config):
    config["scenes"]["pulse"]["n"] = 700
    from pipeline.scenes import front_position, full_chain_length

    t_end = config["scenes"]["pulse"]["omega_t_end"]  # the front and 6 Airy lengths must stay inside
    refused(
        config,
        "scenes.pulse.n = 700",
        f"front reaches {front_position(t_end):.1f}",
        f"allowed range [{full_chain_length(t_end)}, inf)",
    )


def test_pulse_fit_range_needs_frames(config):
    config["scenes"]["pulse"]["frame_times"] = [10, 20, 800]
    refused(config, "the fits need at least 5 frames inside fit_range")


def test_a_pulse_run_that_ends_before_a_claims_window_is_refused(config):
    """pulse.energy_shed averages the forward energy over omega t = 180..200: a run to 150 cannot."""
    config["scenes"]["pulse"].update(omega_t_end=150.0, fit_range=[50, 150], frame_times=[10, 50, 100, 150])
    refused(config, "scenes.pulse.omega_t_end = 150.0 ends before", "pulse.energy_shed", "allowed range [200, inf)")


def test_rebound_range_must_lie_behind_the_pulse(config):
    config["scenes"]["pulse"]["rebound_fit_range"] = [20, 790]
    refused(config, "rebound_fit_range = [20, 790]", "whose rear is at 775.8")


@pytest.mark.parametrize(
    "key, value, fragment",
    [
        ("fit_range", [1, 800], "allowed 10 <= lo < hi <= omega_t_end = 800.0"),
        ("rebound_fit_range", [1, 600], "allowed 10 <= lo < hi < 775.8"),
    ],
)
def test_a_fit_through_the_pulses_formation_is_refused(config, key, value, fragment):
    """The impact forms the pulse before omega t = 10 and particle 10, where the laws' series
    start: a fit range that reaches into that transient fits another thing than the law (it had
    passed, and changed a verdict)."""
    config["scenes"]["pulse"][key] = value
    refused(config, f"scenes.pulse.{key} = {value!r}", fragment, key=f"scenes.pulse.{key}")


def test_short_chains_need_six_and_seven(config):
    config["scenes"]["short_chains"]["n"] = [10, 11, 12, 13, 14]
    refused(config, "lacks [6, 7]")


def test_short_chains_need_fig4s_chains(config):
    config["scenes"]["short_chains"]["n"] = [6, 7, 10, 12]
    refused(config, "lacks [11, 13, 14]", "fig4.*")


def test_flyoff_needs_three_lengths(config):
    config["scenes"]["flyoff"]["n"] = [200, 400]
    refused(config, "needs at least 3 chain lengths")


def test_unknown_preset(config):
    config["preset"] = "turbo"
    allowed = "allowed values: " + ", ".join(map(repr, config["presets"]))
    refused(config, "preset = 'turbo'", allowed, key="preset")


def test_preset_step_is_refused_once_under_the_key_the_user_wrote(config):
    config["presets"]["standard"]["omega_dt"] = 0.7
    text = refused(config, "presets.standard.omega_dt = 0.7", "allowed range (0, 0.5)", key="presets.standard.omega_dt")
    assert text.count("omega_dt = 0.7") == 1 and "scenes." not in text


@pytest.mark.parametrize(
    "where,key",
    [
        (("presets", "fast", "omega_dt"), "presets.fast.omega_dt"),
        (("presets", "long", "window", "omega_dt"), "presets.long.window.omega_dt"),
        (("window", "omega_dt"), "window.omega_dt"),
    ],
)
def test_every_step_has_one_limit_checked_at_once(config, where, key):
    """A preset that is not selected, its window override and the window: the same check."""
    node = config
    for k in where[:-1]:
        node = node.setdefault(k, {})
    node[where[-1]] = 0.6
    refused(config, f"{key} = 0.6", "2*omega_dt", "allowed range (0, 0.5)", key=key)


def test_tradeoff_must_measure_every_preset(config):
    config["presets"]["precise"]["omega_dt"] = 0.003
    refused(config, "lacks presets.precise.omega_dt = 0.003")


def test_tradeoff_step_beyond_the_limit(config):
    config["tradeoff"]["omega_dts"].append(1.2)
    refused(config, "tradeoff.omega_dts.10 = 1.2 is at or beyond velocity Verlet's", "allowed range (0, 1.0)")


@pytest.mark.parametrize(
    "key, value, fragments",
    [
        ("tolerance", 1e-9, ["window.tolerance = 1e-09", "allowed range [1e-07, 0.01)"]),
        ("omega_dt", 0.6, ["window.omega_dt = 0.6", "allowed range (0, 0.5)"]),
        ("omega_t", 100.0, ["window.omega_t = 100.0", "allowed range [1000, 1000000]"]),
        ("flyoff_n", [100, 200], ["window.flyoff_n = [100, 200]", "allowed: at least 3"]),
        ("flyoff_n", [10, 200, 300], ["window.flyoff_n.0 = 10", "allowed range [100, 1000000]"]),
        ("behind", -1.0, ["window.behind = -1.0", "allowed range [0, 20]"]),
        ("v0", 0.5, ["window.v0 = 0.5", "allowed range (0, 0.1]"]),
    ],
)
def test_window_refusals(config, key, value, fragments):
    config["window"][key] = value
    refused(config, *fragments)


def test_the_long_preset_reaches_omega_t_a_million(config):
    from pipeline.runs import window_cases, window_run

    config["preset"] = "long"
    check_config(config)
    pulse = window_run(config, "pulse", "dt")["args"]
    assert pulse["omega_t"] == 1e6 and pulse["samples"][0] == 10.0 and pulse["samples"][-1] == 1e6
    assert "flyoff_n100000" in window_cases(config)
    config["presets"]["long"]["window"]["omega_t"] = 1e7
    refused(config, "presets.long.window.omega_t = 10000000.0", "allowed range [1000, 1000000]")


def test_the_longest_window_job_starts_first(config):
    """Snakemake runs ready jobs by priority: the pulse window at dt, the long pole of a long
    run, before its 2 dt twin and the fly-off jobs (every chain at one spacing), which fill the
    other cores; a job's estimate grows with its chains."""
    from pipeline.runs import window_cases, window_job_atom_steps

    config["preset"] = "long"
    flyoff = [c for c in window_cases(config) if c != "pulse"]
    jobs = [(cases, s) for cases in (["pulse"], flyoff) for s in ("dt", "2dt")]
    ranked = sorted(jobs, key=lambda j: -window_job_atom_steps(config, *j))
    assert ranked[:2] == [(["pulse"], "dt"), (["pulse"], "2dt")]
    each = [window_job_atom_steps(config, [f"flyoff_n{n}"], "dt") for n in (100, 1000, 100000)]
    assert each == sorted(each) and each[0] > 0
    assert window_job_atom_steps(config, flyoff, "dt") == pytest.approx(
        sum(window_job_atom_steps(config, [c], "dt") for c in flyoff)
    )


def test_a_preset_that_is_not_selected_is_checked_at_once(config):
    """A preset the run does not select is refused when the config is read, under its own key, not
    first when make tradeoff (or make run-long) selects it: here its cost, and the frames its step
    leaves the short chains."""
    config["presets"]["precise"]["omega_dt"] = 1e-6
    config["tradeoff"]["omega_dts"].append(1e-6)
    text = refused(config, "presets.precise (selected by make tradeoff", "max_atom_steps", key="presets.precise")
    assert config["preset"] == "standard" and "presets.standard" not in text


def test_a_preset_step_too_coarse_for_the_frames_is_refused_under_the_preset(config, monkeypatch):
    """A frame-dumping scene that takes the preset's step (short_chains without its own omega_dt):
    a preset whose step exceeds its frame interval is refused under the preset's key, naming the step."""
    from pipeline.scenes import SCENE_KINDS

    monkeypatch.delitem(SCENE_KINDS["short_chains"].defaults, "omega_dt")
    del config["scenes"]["short_chains"]["omega_dt"]
    config["scenes"]["short_chains"]["frame_interval"] = 0.2
    config["presets"]["rough"]["omega_dt"] = 0.45
    config["tradeoff"]["omega_dts"].append(0.45)
    refused(config, "presets.rough (selected by", "scenes.short_chains.omega_dt = 0.45", key="presets.rough")


# ---------------------------------------------------------------- every section checked alike (issue 27)


@pytest.mark.parametrize(
    "k, fragment, key",
    [
        (1e-4, "tradeoff.v0: the largest compression v0/omega = 1 (", "tradeoff.v0"),
        (1e-300, "the smallest number", "tradeoff.k"),
    ],
)
def test_the_tradeoff_gets_the_scenes_physics_checks(config, k, fragment, key):
    """A tradeoff stiffness whose compression reaches the spacing (1e-4: v0/omega = 1 d) is refused
    under tradeoff.v0, and one beyond what float64 computes a run in (1e-300) under tradeoff.k,
    before any run."""
    config["tradeoff"]["k"] = k
    refused(config, "tradeoff", fragment, key=key)


@pytest.mark.parametrize(
    "command, fragment",
    [
        ('lmp "x', "does not split into words"),
        ("  ", "is blank"),
        ("nonexistent_lmp -sf omp", "no program 'nonexistent_lmp' on the PATH the jobs search"),
    ],
)
def test_the_lammps_command_is_split_once_in_the_check(config, command, fragment):
    config["lammps"]["command"] = command
    refused(config, "lammps.command", fragment, key="lammps.command")


def test_a_command_that_is_no_lammps_is_refused_before_any_run(config):
    """A program that runs and exits 0 (true) passes the PATH check; its help shows no LAMMPS."""
    config["lammps"]["command"] = "true"
    refused(config, "lammps.command = 'true'", "without LAMMPS's banner", "it is no LAMMPS", key="lammps.command")


def test_a_lammps_without_a_style_a_scene_uses_is_refused_by_scene_and_style(config, tmp_path):
    """A LAMMPS built without LEPTON (its help lists no lepton style): the Hertz scenes' pair
    lepton is named with the first scene that uses it; the scenes of the paper's contact run."""
    from tests.conftest import lmp

    fake = tmp_path / "lmp_without_lepton"
    fake.write_text(f'#!/bin/sh\n"{lmp()}" "$@" | sed "s/lepton[^ ]*//g"\n')
    fake.chmod(0o755)
    config["lammps"]["command"] = str(fake)
    text = refused(config, "no pair style 'lepton', which scenes.hertz uses", key="lammps.command")
    assert "harmonic/cut" not in text and "bond style" not in text
    from lammps_inputs.simulate import lammps_program

    # under an MPI launcher, the LAMMPS alone is asked (the launch itself may not be allowed there)
    assert lammps_program(["mpirun", "-np", "2", str(fake), "-sf", "omp"]) == [str(fake), "-sf", "omp"]
    # and through the wrappers that run the program after them, under a launcher or not
    nice = shutil.which("nice")
    assert lammps_program(["mpirun", "-np", "2", "nice", "-n", "5", str(fake), "-sf", "omp"]) == [
        str(fake),
        "-sf",
        "omp",
    ]
    assert lammps_program(["env", "OMP_NUM_THREADS=2", "nice", str(fake)]) == [str(fake)]
    odd = tmp_path / "a=b" / "lmp"  # a "=" in a LAMMPS's path is no env assignment
    odd.parent.mkdir()
    odd.symlink_to(fake)
    assert lammps_program(["env", "OMP_NUM_THREADS=2", str(odd)]) == [str(odd)]
    assert lammps_program(["nice"]) == [nice]  # a wrapper of nothing is what it is: no LAMMPS, said so
    config["lammps"]["command"] = f"nice -n 5 {fake}"  # the LAMMPS after the wrapper is asked, through it
    refused(config, "no pair style 'lepton', which scenes.hertz uses", key="lammps.command")


@pytest.mark.parametrize("command", ["env -i lmp", "nice -n lmp", "nice nosuchlmp"])
def test_a_wrapper_whose_own_arguments_fail_is_refused_before_any_run(config, command):
    """A wrapper runs as the jobs would run it, its own arguments with it (env -i clears the PATH
    the jobs find lmp on; nice -n takes lmp for its number): refused, not failed in every job."""
    config["lammps"]["command"] = command
    text = refused(config, f"lammps.command = {command!r}", key="lammps.command")
    assert "-h exited" in text
    if command == "nice nosuchlmp":
        assert "a program it runs is not on the jobs' PATH" in text, text


def test_the_pinned_lammps_through_a_wrapper_passes_the_check(config):
    """nice and env before the pinned lmp, found on the jobs' PATH as a job's wrapper finds it."""
    from pipeline.config import lammps_problems

    for command in ("nice -n 5 lmp", "env OMP_NUM_THREADS=1 lmp"):
        config["lammps"]["command"] = command
        assert lammps_problems(config) == [], command


def test_a_lammps_that_refuses_the_commands_arguments_is_refused_before_any_run(config):
    """The pinned lmp with an argument it does not take: its own error, quoted, before any run."""
    config["lammps"]["command"] = "lmp -nonsense"
    refused(config, "lammps.command = 'lmp -nonsense'", "ERROR: Invalid command-line argument: -nonsense")


def test_a_why_too_long_for_the_report_is_refused(config):
    """A why is a line of the HTML report, whose renderer drops the whole page for a line of 10000
    characters: at most 4000, by key."""
    config["scenes"]["pulse"]["why"] = "word " * 2400
    refused(config, "scenes.pulse.why", "12000 characters long; allowed: at most 4000", key="scenes.pulse.why")


@pytest.mark.parametrize("text", ["[" * 1000 + "]" * 1000, "a: " + "{b: " * 3000 + "1" + "}" * 3000])
def test_a_config_nested_beyond_any_of_the_workflows_is_one_line(tmp_path, text):
    """Lists or mappings nested a thousand deep (the parsers and the checks recurse): one line."""
    from pipeline.config import load_config_file

    (tmp_path / "deep.yaml").write_text(text)
    with pytest.raises(ConfigError, match="nests lists or mappings more than 20 deep"):
        load_config_file(tmp_path / "deep.yaml")
    deep = {"b": 1}
    for _ in range(30):
        deep = {"b": deep}
    with pytest.raises(ConfigError, match="more than 20 deep"):
        check_config({"scenes": {}, "x": deep})


def test_a_long_list_is_named_for_its_length_not_as_an_alias_bomb(config):
    config["scenes"]["flyoff"]["n"] = list(range(200, 100_200))
    text = refused(config, "scenes.flyoff.n has 100000 entries", key="scenes.flyoff.n")
    assert "aliases" not in text


def test_every_list_has_a_bound_and_the_check_is_linear(config):
    """A 10,000-entry window.flyoff_n is refused by its bound; each case's identity hashes its own
    run, not the whole config, so the work per case does not grow with the number of cases."""
    from pipeline.runs import window_run

    one = window_run(config, "flyoff_n1000", "dt")
    config["window"]["flyoff_n"] = list(range(100, 10_100))
    refused(config, "window.flyoff_n has 10000 entries; allowed: at most 100", key="window.flyoff_n")
    assert window_run(config, "flyoff_n1000", "dt") == one
    schema = yaml.safe_load((ROOT / "config.schema.yaml").read_text())

    def arrays(node):
        if isinstance(node, dict):
            if node.get("type") == "array":
                yield node
            for v in node.values():
                yield from arrays(v)

    assert all("maxItems" in a for a in arrays(schema))


def test_a_scene_of_an_unknown_kind_is_refused_by_name():
    from pipeline.config import ConfigError, check_config
    from tests.conftest import tiny_config

    cfg = tiny_config()
    cfg["scenes"]["pulse_soft"] = {**cfg["scenes"]["pulse"], "kind": "plus"}
    with pytest.raises(
        ConfigError, match=r"scenes.pulse_soft.kind: the kind 'plus' is no scene kind; allowed: 'ten_particle'"
    ):
        check_config(cfg, with_theory=False)
    cfg["scenes"]["pulse_soft"]["kind"] = "pulse"
    cfg["scenes"]["Pulse Soft"] = cfg["scenes"].pop("pulse_soft")
    with pytest.raises(ConfigError, match="scenes: the name 'Pulse Soft' is not an identifier"):
        check_config(cfg, with_theory=False)


def test_a_scene_gives_only_what_differs_from_its_kind(tmp_path, capsys):
    """A scene of a kind is completed from the kind's defaults (its row in SCENE_KINDS):
    pulse_stiff, giving only its kind, k and why, runs the pulse at k = 4; its resolved run
    differs from the pulse's in k alone, the config check takes the file, and
    ``python -m pipeline.config FILE --scenes`` prints both as they run.  The shipped config's
    scenes give only their why: every value they run with is their row's."""
    from pipeline.config import main as config_main
    from pipeline.runs import run_scene
    from pipeline.scenes import SCALED_UNITS, SCENE_KINDS, complete_scenes

    shipped = yaml.safe_load((ROOT / "config.yaml").read_text())
    # A scene named after its kind gives only its why; a variant (hertz_quadratic) its kind and
    # only keys whose values differ from that kind's.
    assert all(set(sc) == {"why"} for sc in shipped["scenes"].values() if "kind" not in sc)
    for name, sc in complete_scenes(shipped)["scenes"].items():
        given = shipped["scenes"][name]
        kind = given.get("kind", name)
        assert sc == {**SCALED_UNITS, **SCENE_KINDS[kind].defaults, **given}
        assert all(SCENE_KINDS[kind].defaults.get(k) != v for k, v in given.items() if k not in ("why", "kind"))
    cfg = shipped | {"scenes": shipped["scenes"] | {"pulse_stiff": {"kind": "pulse", "k": 4.0, "why": "stiffer"}}}
    done = complete_scenes(cfg)
    n = done["scenes"]["pulse"]["n"]
    soft, stiff = (run_scene(done, s, n, "dt")["scene"] for s in ("pulse", "pulse_stiff"))
    assert {k for k in soft.keys() | stiff.keys() if soft.get(k) != stiff.get(k)} == {"k", "kind"}
    (tmp_path / "stiff.yaml").write_text(yaml.safe_dump(cfg))
    assert config_main([str(tmp_path / "stiff.yaml")]) == 0
    capsys.readouterr()
    assert config_main([str(tmp_path / "stiff.yaml"), "--scenes"]) == 0
    printed = yaml.safe_load(capsys.readouterr().out.rsplit("\n", 2)[0])["scenes"]
    assert printed["pulse_stiff"] == {k: v for k, v in done["scenes"]["pulse_stiff"].items() if k != "why"}
    assert printed["pulse_stiff"]["k"] == 4.0 and printed["pulse"]["k"] == 1.0


# ---------------------------------------------------------------- refusals found by the reliability probes

HOSTILE_NAMES = ["'$(touch pwned) #", "../../../../x", "Bob's", "my fast", "Fast"]


def _bomb(levels: int = 9, width: int = 9) -> str:
    lines = ['x-a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    lines += [f"x-a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]" for i in range(1, levels + 1)]
    return "\n".join(lines) + "\n"


def test_a_frame_interval_too_coarse_for_t_star_is_refused(config):
    config["scenes"]["ten_particle"]["frame_interval"] = 0.5
    refused(config, "scenes.ten_particle.frame_interval = 0.5", "allowed range [omega_dt, 0.2]")


def test_too_few_thermo_rows_in_the_fit_range_are_refused(config):
    config["scenes"]["pulse"]["thermo_interval"] = 1.0e6
    refused(config, "scenes.pulse.thermo_interval = 1000000.0", "thermo rows", "allowed range (0, ")


def test_flyoff_chains_too_short_for_the_law_are_refused(config):
    config["scenes"]["flyoff"]["n"] = [2, 3, 4]
    refused(config, "scenes.flyoff.n = [2, 3, 4]", "allowed range [11, inf)")


@pytest.mark.parametrize(
    "where,key,value",
    [
        (("scenes", "ten_particle"), "m", float("inf")),
        (("scenes", "pulse"), "omega_t_end", float("nan")),
        (("scenes", "ten_particle"), "k", float("-inf")),
    ],
)
def test_non_finite_numbers_are_refused(config, where, key, value):
    """Refused with the key's range as the schema states it (k, m: (0, 1e12]; omega_t_end: (0, inf));
    an infinity says that a number beyond float64 (1e400) reads so."""
    config[where[0]][where[1]][key] = value
    text = refused(config, f"{'.'.join(where)}.{key} = {value!r}", "not a finite number", "allowed range (0, ")
    assert ("1e400, reads as" in text) == math.isinf(value)


def test_nan_in_a_list_is_refused(config):
    config["tradeoff"]["omega_dts"][2] = float("nan")
    refused(config, "tradeoff.omega_dts.2 = nan", "not a finite number", key="tradeoff.omega_dts.2")


def test_a_number_beyond_float64_in_a_file_is_named_as_such(tmp_path):
    """1.0e+400 in a config file reads as inf: the refusal says so, with the key's range; 1e400
    and 1e-3, which YAML reads as text, are told how to write a number."""
    from pipeline.config import ConfigError, check_config, load_config_file

    def refusal(k: str) -> str:
        text = (ROOT / "config.yaml").read_text().replace("  ten_particle:\n", f"  ten_particle:\n    k: {k}\n", 1)
        (tmp_path / "c.yaml").write_text(text)
        with pytest.raises(ConfigError) as e:
            check_config(load_config_file(tmp_path / "c.yaml"))
        return str(e.value)

    text = refusal("1.0e+400")
    assert "scenes.ten_particle.k = inf is not a finite number (a number beyond float64's range, such as 1e400" in text
    assert "allowed range (0, 1000000000000.0]" in text
    assert "YAML reads 1e400 as text: write it 1.0e+400, with a dot and a signed exponent" in refusal("1e400")
    assert "YAML reads 1e-3 as text: write it 1.0e-3" in refusal("1e-3")


@pytest.mark.parametrize("where,value", [(("ten_particle", "n"), 10.0), (("short_chains", "n"), [6.0, 7, 10])])
def test_a_float_is_not_an_integer(config, where, value):
    config["scenes"][where[0]][where[1]] = value
    refused(config, f"scenes.{where[0]}.n", "wrong type", "integer")


@pytest.mark.workflow
def test_duplicate_keys_are_refused_with_both_lines(tmp_path):
    text = (ROOT / "config.yaml").read_text() + "preset: fast\n"
    (tmp_path / "dup.yaml").write_text(text)
    with pytest.raises(ConfigError) as e:
        load_config(tmp_path / "dup.yaml")
    first = next(i for i, line in enumerate(text.splitlines(), 1) if line.startswith("preset:"))
    assert e.value.keys == ["preset"]
    assert f"key 'preset' appears twice, on lines {first} and {len(text.splitlines())}" in str(e.value)
    assert str(e.value).startswith(f"{tmp_path / 'dup.yaml'}:")  # the file is named
    r = snakemake(tmp_path, tmp_path / "dup.yaml", "-n")
    assert r.returncode != 0 and "appears twice" in r.stdout + r.stderr


def test_a_json_config_is_read_as_snakemake_reads_it(tmp_path, default_config):
    """JSON first, then YAML, as Snakemake's --configfile: the config json.dumps writes (make
    tradeoff's preset runs) keeps window.tolerance = 1e-06 a number, which YAML 1.1 would read
    as a string and the check would refuse; a key twice in one JSON object is refused by name."""
    import json

    from pipeline.config import load_config_file

    cfg = {**default_config, "window": {**default_config["window"], "tolerance": 1e-06}}
    (tmp_path / "config.json").write_text(json.dumps(cfg))
    assert "1e-06" in (tmp_path / "config.json").read_text()
    loaded = load_config_file(tmp_path / "config.json")
    assert loaded["window"]["tolerance"] == 1e-06 and loaded == cfg
    check_config(loaded)
    (tmp_path / "dup.json").write_text('{"preset": "fast", "preset": "standard"}')
    with pytest.raises(ConfigError) as e:
        load_config(tmp_path / "dup.json")
    assert e.value.keys == ["preset"] and "appears twice" in str(e.value)
    assert str(e.value).startswith(f"{tmp_path / 'dup.json'}:")


def test_a_run_far_beyond_the_machine_is_refused_with_its_cost(config):
    config["scenes"]["flyoff"]["n"] = [200, 400, 400000]
    msg = refused(config, "max_atom_steps = 1e+11", "atom-steps", "core-hours", "scenes.flyoff", key="max_atom_steps")
    config["max_atom_steps"] = 1e14
    check_config(config)  # the key raises the ceiling
    assert "e+13" in msg


def test_the_cost_estimate_prices_the_window_at_its_own_rate(config):
    """Core-hours: the window's atom-steps at its measured rate, the scenes' at the plain chain's."""
    import re

    from pipeline.config import NS_PER_ATOM_STEP, WINDOW_NS_PER_ATOM_STEP, atom_steps

    config["max_atom_steps"] = 1e6
    est = atom_steps(config)
    msg = refused(config, "core-hours", key="max_atom_steps")
    hours = float(re.search(r"about ([0-9.e+-]+) core-hours", msg).group(1))
    scenes = sum(v for k, v in est.items() if k != "window")
    want = (scenes * NS_PER_ATOM_STEP + est["window"] * WINDOW_NS_PER_ATOM_STEP) * 1e-9 / 3600
    assert est["window"] > 0 and hours == pytest.approx(want, rel=2e-3)  # printed to 3 digits
    assert hours > sum(est.values()) * NS_PER_ATOM_STEP * 1e-9 / 3600


@pytest.mark.parametrize("name", HOSTILE_NAMES)
def test_a_preset_name_must_be_an_identifier(config, name):
    config["presets"][name] = {"omega_dt": 0.01}
    refused(config, "presets: the name", repr(name), "'^[a-z][a-z0-9_]*$'", key="presets")


@pytest.mark.parametrize("length", [41, 300])
def test_a_long_preset_name_is_refused_for_its_length(config, length):
    """A name too long is refused as too long, not as a non-identifier."""
    config["presets"]["a" * length] = {"omega_dt": 0.01}
    text = refused(config, "presets: the name", f"is {length} characters long; allowed: at most 40", key="presets")
    assert "not an identifier" not in text


def test_the_selected_preset_must_be_an_identifier(config):
    config["preset"] = "../x"
    refused(config, "preset: the value '../x' is not an identifier", key="preset")


def test_a_yaml_alias_bomb_is_refused_at_once(tmp_path):
    """Nine levels of nine aliases expand to 9^10 values: the walk that checks the size stops at
    MAX_CONFIG_VALUES, so no later check walks the expansion."""
    from pipeline.config import MAX_CONFIG_VALUES

    (tmp_path / "bomb.yaml").write_text((ROOT / "config.yaml").read_text() + _bomb())
    r = subprocess.run(
        [str(BIN / "python"), "-m", "pipeline.config", str(tmp_path / "bomb.yaml")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 2 and f"more than {MAX_CONFIG_VALUES} values" in r.stderr
    # The default config's anchors stay legal.
    check_config(load_config(ROOT / "config.yaml"), with_theory=False)


@pytest.mark.parametrize(
    "where,value,fragment",
    [
        (("pulse", "omega_t_end"), 1e40, "scenes.pulse.omega_t_end = 1e+40 is out of range"),
        (("short_chains", "frame_interval"), 1e40, "scenes.short_chains.frame_interval = 1e+40 is out of range"),
        (("pulse", "k"), 1e300, "scenes.pulse.k = 1e+300 is out of range"),
        (("pulse", "n"), 10**40, f"scenes.pulse.n = {10**40} is out of range"),
        (("pulse", "n"), 10**9, "scenes.pulse.n = 1000000000 is out of range; allowed range [1, 1000000]"),
        (("pulse", "fit_range"), [800, 50], "scenes.pulse.fit_range = [800, 50]: the range runs backwards"),
        (("ten_particle", "frame_interval"), 20, "scenes.ten_particle.frame_interval = 20 is longer than the run"),
    ],
)
def test_huge_reversed_and_overlong_values_are_refused_under_their_key(config, where, value, fragment):
    scene, key = where
    config["scenes"][scene][key] = value
    refused(config, fragment, key=f"scenes.{scene}.{key}")


def test_a_run_whose_frames_cannot_fit_in_memory_is_refused_before_any_solve(config, monkeypatch):
    """omega_t_end = 1e6 on ten_particle: 2e7 frames.  Refused by arithmetic, with the size; the
    exact solver is never called (it would have sampled every frame)."""
    import pipeline.scenes

    def no_solve(*a, **k):
        raise AssertionError("the exact solver ran before the memory guard")

    monkeypatch.setattr(pipeline.scenes, "solve_chain", no_solve)
    config["scenes"]["ten_particle"]["omega_t_end"] = 1e6
    refused(config, "scenes.ten_particle.frame_interval = 0.05", "3.2e+09 bytes", "omega_t_end = 1000000.0")


def test_a_tradeoff_case_is_checked_by_what_it_measures_not_by_its_name(config):
    """A case compares particles 1..particles with the exact n-chain: the whole chain's velocities
    need every contact open by the run's end, a part of a longer chain the pulse's rear past it and
    its front short of the far end; a case of any name gets the check its numbers call for."""
    cases = config["tradeoff"]["cases"]
    cases["my_short"] = dict(cases.pop("ten_particle"), omega_t_end=10.0)
    refused(config, "tradeoff.cases.my_short.omega_t_end = 10.0 ends before the final velocities")
    cases["my_short"]["omega_t_end"] = 13.0
    cases["my_long"] = dict(cases.pop("rebound"), particles=250)
    refused(config, "tradeoff.cases.my_long.particles = 250", "have not all rebounded")
    cases["my_long"].update(particles=150, n=230)
    refused(config, "tradeoff.cases.my_long.n = 230: the front reaches")


def test_a_config_that_passed_its_theory_checks_is_not_solved_again(tmp_path, config, monkeypatch):
    """A work directory remembers, by key, each config whose theory checks passed: the same config
    is then not solved again (make run's preflight, then Snakemake's main process), while another
    config is, and one the theory refuses is refused every time and leaves no key."""
    import pipeline.config as pc

    passes = tmp_path / pc.THEORY_PASSES
    check_config(config, passes=passes)
    assert [p.name for p in passes.iterdir()] == [pc.theory_check_key(pc.complete_scenes(config))]

    def solved(*args):
        raise AssertionError("the theory checks ran again")

    monkeypatch.setattr(pc, "requirement_messages", solved)
    check_config(config, passes=passes)  # remembered: nothing solved
    with pytest.raises(AssertionError, match="ran again"):
        check_config(config)  # without a work directory's memory, solved
    monkeypatch.undo()
    scene(config)["omega_t_end"] = 8.0  # too short for the 10-chain's final velocities (theory.exact)
    for _ in range(2):
        with pytest.raises(ConfigError, match="too short"):
            check_config(config, passes=passes)
    assert len(list(passes.iterdir())) == 1


def test_the_theory_check_key_follows_the_config_and_the_code(tmp_path, config, monkeypatch):
    """The key of a passed theory check changes with any value of the config and with any file
    the checks read (an edit of theory/exact.py here), and with nothing else."""
    import shutil

    import pipeline.config as pc

    key = pc.theory_check_key(config)
    for pattern in pc._THEORY_CHECK_SOURCES:
        for path in pc.ROOT.glob(pattern):
            (tmp_path / path.relative_to(pc.ROOT)).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(path, tmp_path / path.relative_to(pc.ROOT))
    monkeypatch.setattr(pc, "ROOT", tmp_path)
    assert pc.theory_check_key(config) == key
    (tmp_path / "README.md").write_text("not read by the checks")
    assert pc.theory_check_key(config) == key
    with open(tmp_path / "theory/exact.py", "a") as f:
        f.write("\n# an edit\n")
    edited = pc.theory_check_key(config)
    assert edited != key
    scene(config)["omega_t_end"] += 1e-9
    assert pc.theory_check_key(config) not in (key, edited)
    # A module of a stage sub-package is read by the checks (pipeline.scenes's requirements).
    assert any(p.startswith("analysis/") and p.count("/") == 2 for p in _sources(pc, pc._THEORY_CHECK_SOURCES))


def _sources(pc, patterns) -> list[str]:
    return [str(p.relative_to(pc.ROOT)) for pattern in patterns for p in pc.ROOT.glob(pattern)]


def test_the_theory_jobs_stamp_follows_theorys_code_and_claims(tmp_path, monkeypatch):
    """pipeline.config.theory_code_sha256, the theory job's param and scene_theory.json's stamp:
    changed by an edit of theory/ or of the claims, not by one of a doc or of the pipeline."""
    import shutil

    import pipeline.config as pc

    key = pc.theory_code_sha256()
    for rel in _sources(pc, pc._THEORY_JOB_SOURCES):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(pc.ROOT / rel, tmp_path / rel)
    monkeypatch.setattr(pc, "ROOT", tmp_path)
    assert pc.theory_code_sha256() == key
    (tmp_path / "pipeline").mkdir()
    (tmp_path / "pipeline/runs.py").write_text("# not theory")
    assert pc.theory_code_sha256() == key
    for rel in ("theory/claims.toml", "theory/pulse.py"):
        with open(tmp_path / rel, "a") as f:
            f.write("\n# an edit\n")
        assert pc.theory_code_sha256() != key
        key = pc.theory_code_sha256()


def test_a_flyoff_run_too_short_for_its_last_contact_is_refused_before_any_job(config):
    """run_beyond below its floor (tests/test_flyoff.py: twice what the exact chains need), in the
    flyoff scene and in the window alike: refused by the check, naming the key and the range (it had
    passed, and the comparison then blamed and removed the exact chains' file)."""
    config["scenes"]["flyoff"] = {"why": "x", "run_beyond": 0.001}
    refused(config, "scenes.flyoff.run_beyond = 0.001", "allowed range [2, 1000]", key="scenes.flyoff.run_beyond")
    del config["scenes"]["flyoff"]
    config["window"]["run_beyond"] = 1.5
    refused(config, "window.run_beyond = 1.5", "allowed range [2, 1000]", key="window.run_beyond")


@pytest.mark.parametrize(
    ("v0", "fragment"),
    [(1e-150, "the impact energy m v0^2 = 1e-300"), (1e-11, "the round-off of absolute positions"), (1e-320, "1e-320")],
)
def test_a_window_speed_float64_cannot_run_is_refused_by_its_key(config, v0, fragment):
    """The window's v0 passes the checks of the scenes' numbers (float64's range, the round-off of
    the farthest site its runs reach): it had reached LAMMPS, whose neighbour clock overflowed."""
    config["window"]["v0"] = v0
    refused(config, "window.v0", fragment, key="window.v0")


def test_the_neighbour_clock_of_a_slow_impactor_fits_lammps_int():
    """A rebuild clock longer than a C int (a slow impactor) is written as the longest one LAMMPS
    reads, which changes no force (a rebuild sooner misses nothing)."""
    from lammps_inputs.chain import MAX_REBUILD_STEPS, neighbour_rebuild_steps

    assert neighbour_rebuild_steps(1.0, 1e-150) == MAX_REBUILD_STEPS < 2**31
    assert neighbour_rebuild_steps(1.0, 1e-4) < MAX_REBUILD_STEPS


def test_a_tradeoff_case_of_one_particle_is_refused(config):
    """A lone particle moves with no step error: its error exponent would be nan in the report."""
    config["tradeoff"]["cases"]["one"] = {"n": 1, "omega_t_end": 5.0, "particles": 1}
    refused(config, "tradeoff.cases.one.n = 1", "allowed range [2, 2000]", key="tradeoff.cases.one.n")


@pytest.mark.parametrize("name", ["limits", "window", "similarity", "presets", "logs", "bench", "captions", "tradeoff"])
def test_a_scene_named_after_a_workflow_directory_is_refused(config, name):
    """A scene's files go to results/<scene>/: one named after a directory the workflow keeps its
    own files in (analysis.paths.workflow_dirs) is refused by name (its figures had been removed
    and made again at every run, as orphans of the other)."""
    config["scenes"][name] = {"kind": "ten_particle", "why": "y", "k": 4.0}
    refused(config, f"scenes.{name}: the name {name!r} is a directory the workflow keeps", key=f"scenes.{name}")


def test_short_chains_without_a_chain_whose_frames_are_read_are_refused_by_what_they_lack(config):
    """short_chains at N = 1 alone: refused for lacking the 6- and 7-chains, in one line (the frames'
    check had found no chain to sample, and the check had crashed on an empty max)."""
    config["scenes"]["short_chains"]["n"] = [1]
    refused(config, "scenes.short_chains.n = [1] lacks [6, 7]", key="scenes.short_chains.n")


def test_frame_times_beyond_the_run_or_within_a_step_are_refused(config):
    """A pulse frame time past the run's end (its record had held the last frame instead) and two
    times closer than a step at 2 dt (one had been dropped): refused by frame_times."""
    pulse = config["scenes"]["pulse"]
    end = pulse.get("omega_t_end") or 800.0
    pulse["frame_times"] = [10, 20, 50, 100, 150, 200, 300, 500, 650, end + 100]
    refused(config, "lies beyond the run's end", key="scenes.pulse.frame_times")
    pulse["frame_times"] = [10, 20, 50, 100, 150, 200, 300, 500, 650, 650.004]
    refused(config, "closer than a step at 2 dt", key="scenes.pulse.frame_times")


def test_a_tradeoff_sweep_of_one_step_repeated_is_refused(config):
    """omega_dts = [0.01] * 4 passed minItems and was one step: no error exponent can be fitted."""
    config["tradeoff"]["omega_dts"] = [0.01, 0.01, 0.01, 0.01]
    refused(config, "tradeoff.omega_dts", key="tradeoff.omega_dts")


def test_frames_too_sparse_because_of_the_step_name_the_step(config):
    """frame_interval 0.05 with omega_dt 0.3: the frames come once a step, so the refusal names
    omega_dt and its bound, not a frame_interval the file does not hold."""
    config["scenes"]["ten_particle"]["omega_dt"] = 0.3
    text = refused(config, "scenes.ten_particle.omega_dt = 0.3", key="scenes.ten_particle.omega_dt")
    assert "frame_interval" not in text.split("allowed")[0].split(":", 1)[0], text


def test_the_exact_solver_bench_refuses_a_bad_chain_length_in_one_line():
    for bad in ("0", "-5", "abc"):
        r = subprocess.run([sys.executable, "bench/exact_solver.py", bad], cwd=ROOT, capture_output=True, text=True)
        assert r.returncode == 1 and "Traceback" not in r.stderr and f"N = '{bad}'" in r.stderr, r.stderr


def test_a_rebound_fit_through_too_few_particles_is_refused(config):
    """rebound_fit_range = [599, 600]: a free power law through two particles (its exponent had
    flipped a verdict) is refused by the range."""
    config["scenes"]["pulse"]["rebound_fit_range"] = [599, 600]
    refused(config, "holds 2 particles", key="scenes.pulse.rebound_fit_range")
    config["scenes"]["pulse"]["rebound_fit_range"] = [596, 600]
    check_config(config, with_theory=True)


def test_a_long_list_out_of_range_is_refused_in_a_few_lines(config):
    """5000 chain lengths beyond the schema's range: its count and the first entries named, the rest
    counted in one line (each entry had been a line of its own); every problem stays in .problems."""
    from pipeline.config import ENTRIES_NAMED

    config["scenes"]["short_chains"]["n"] = list(range(6, 5001))
    text = refused(config, "scenes.short_chains.n has 4995 entries; allowed: at most 200", key="scenes.short_chains.n")
    assert "scenes.short_chains.n.195 = 201 is out of range" in text
    assert f"scenes.short_chains.n: {4800 - ENTRIES_NAMED} more entries refused as these are" in text
    assert len(text.splitlines()) < 10


@pytest.mark.parametrize(
    ("text", "where", "read_as"),
    [
        ("scenes:\n  on:\n    kind: ten_particle\n    why: x\n", "scenes", "True (bool)"),
        ("scenes:\n  1:\n    kind: ten_particle\n    why: x\n", "scenes", "1 (int)"),
        ("x-anchors: {1: one, b: two}\nscenes: {}\n", "x-anchors", "1 (int)"),
        ("scenes:\n  pulse:\n    why: x\n    null: 3\n", "scenes.pulse", "None (NoneType)"),
    ],
)
def test_a_key_that_is_no_string_is_refused_by_where_it_is(tmp_path, text, where, read_as):
    """YAML reads on, 1 and null as a bool, an int and None: as a key, one line naming where it is
    and what it was read as, by the file's loader and by the check of a config Snakemake loaded
    (their comparison with the names had raised a TypeError)."""
    from pipeline.config import load_config_file

    (tmp_path / "c.yaml").write_text(text)
    with pytest.raises(ConfigError, match=rf"{where}: a key read as {re.escape(read_as)}: .*put the key in quotes"):
        load_config_file(tmp_path / "c.yaml")
    with pytest.raises(ConfigError, match=rf"{where}: a key read as {re.escape(read_as)}"):
        check_config(yaml.safe_load(text))


def test_an_integer_beyond_pythons_digits_is_one_line(tmp_path):
    """An integer of 5000 digits (Python's int() takes 4300): one line naming the file, in YAML and JSON."""
    from pipeline.config import load_config_file

    for name, text in (("c.yaml", f"samples_per_decade: {'9' * 5000}\n"), ("c.json", f'{{"a": {"9" * 5000}}}')):
        (tmp_path / name).write_text(text)
        with pytest.raises(ConfigError, match=r"a value no config holds \(Exceeds the limit \(4300 digits\)"):
            load_config_file(tmp_path / name)


@pytest.mark.parametrize("where", ["scene", "preset", "case"])
def test_a_name_with_a_final_newline_is_no_identifier(config, where):
    """Python's $ matches before a final newline; the schema's names are read as its dialect reads
    them, to the end of the string: "flyoff2\\n" is refused by name (it had reached LAMMPS)."""
    if where == "scene":
        config["scenes"]["flyoff2\n"] = {"kind": "flyoff", "why": "x"}
        refused(config, "the name 'flyoff2\\n' is not an identifier", key="scenes")
    elif where == "preset":
        config["presets"]["fast\n"] = dict(config["presets"][config["preset"]])
        refused(config, "'fast\\n' is not an identifier")
    else:
        case = next(iter(config["tradeoff"]["cases"]))
        config["tradeoff"]["cases"][case + "\n"] = config["tradeoff"]["cases"].pop(case)
        refused(config, f"'{case}\\n' is not an identifier")


def test_the_theory_checks_record_is_never_kept_through_a_link(tmp_path, config):
    """The work directory's record of passed theory checks is its own: a folder of records that is a
    link elsewhere, or a record that is one, is neither believed nor written (the key file had been
    written through it, outside the work directory)."""
    import pipeline.config as pc

    outside = tmp_path / "outside"
    outside.mkdir()
    passes = tmp_path / "work" / pc.THEORY_PASSES
    passes.parent.mkdir(parents=True)
    passes.symlink_to(outside)
    check_config(config, passes=passes)
    assert list(outside.iterdir()) == []
    passes.unlink()
    passes.mkdir()
    key = pc.theory_check_key(pc.complete_scenes(config))
    (passes / key).symlink_to(outside / "made")
    check_config(config, passes=passes)
    assert not (outside / "made").exists()


@pytest.mark.parametrize("switch", ["-log", "-l", "-screen", "-sc", "-in", "-i"])
def test_a_lammps_command_that_sets_the_workflows_own_switches_is_refused_before_it_runs(tmp_path, config, switch):
    """-log, -screen and -in are the workflow's for every run: a command that sets one is refused,
    and the check never runs it (its -h had written the log it names, outside the work directory)."""
    outside = tmp_path / "outside.log"
    config["lammps"]["command"] = f"nice lmp {switch} {outside}"
    refused(config, f"sets {switch}, which the workflow sets itself", key="lammps.command")
    assert not outside.exists()


@pytest.mark.parametrize(
    ("pattern", "name"),
    [("^[a-z][a-z0-9_]*$", "fast"), ("^a$|^b$", "b"), ("^(a$)", "a"), ("^a\\\\$", "a\\"), ("^[$]x$", "$x")],
)
def test_a_schema_pattern_anchors_at_the_strings_end_as_its_dialect_does(pattern, name):
    """Every anchor $ of a schema pattern (in an alternative, a group, after an escaped backslash)
    ends the string, as ECMA-262's does; a $ escaped or inside a class is a character."""
    import re

    from pipeline.config import _ecma

    assert re.search(_ecma(pattern), name) and not re.search(_ecma(pattern), name + "\n"), _ecma(pattern)
    assert re.search(_ecma("^a\\$$"), "a$") and re.search(_ecma("^[$]$"), "$")
