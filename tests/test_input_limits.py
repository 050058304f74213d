"""Input that is too big, too deep, of the wrong kind or type: refused fast, in one line.

Issue 23: a config that is a device or a FIFO, over 1 MiB or nested thousands deep; numbers
so large that the efforts overflow; too many via points or samples; a robot config that
would take the seed's move; the wrong types at the Python entry points.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import time
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import event, given, settings
from hypothesis import strategies as st

import rrp_pin
from rrp_pin import _validate, cli
from rrp_pin.config.case import SEED_FORCE_N, SEED_MOVE_M, Case
from rrp_pin.config.parse import MAX_CONFIG_BYTES, SCHEMA, case_as_config, load_config, parse_config
from rrp_pin.errors import ConfigError, InvalidValueError, RRPError
from rrp_pin.motion.sampling import grid_count
from rrp_pin.motion.task import MAX_VIA_POINTS

UR5 = {"example_robot_data": "ur5", "tip_frame": "tool0"}


def _refusal(config: Path, tmp_path: Path) -> tuple[int, list[str]]:
    """Exit status and stderr lines of the command on ``config``."""
    stdout, stderr = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
        status = cli.main(["--config", str(config), "--out", str(tmp_path / "out"), "--no-still"])
    return status, stderr.getvalue().splitlines()


# --- The config file itself ------------------------------------------------------------


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_is_refused_without_being_opened(tmp_path):
    fifo = tmp_path / "case.toml"
    os.mkfifo(fifo)
    start = time.perf_counter()
    status, errors = _refusal(fifo, tmp_path)  # opening it to read would block forever
    assert time.perf_counter() - start < 10
    assert status == 2
    assert errors == [
        f"error: {fifo}: a FIFO (named pipe), not a regular file; give the path of a TOML "
        "config file"
    ]
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("path", "kind"), [("/dev/zero", "a character device"), ("/dev/null", "a character device")]
)
def test_a_device_is_refused(path, kind):
    if not Path(path).exists():
        pytest.skip(f"no {path}")
    with pytest.raises(ConfigError, match=rf"^{path}: {kind}, not a regular file; give the path"):
        load_config(path)


def test_a_folder_is_refused(tmp_path):
    with pytest.raises(ConfigError, match=r": a folder, not a regular file; give the path of a"):
        load_config(tmp_path)


def test_a_config_over_1_mib_is_refused_and_one_of_1_mib_is_read(tmp_path):
    assert MAX_CONFIG_BYTES == 2**20
    head = "[profile]\nrate = 20\n"
    fits = tmp_path / "fits.toml"
    fits.write_text(head + "#" * (MAX_CONFIG_BYTES - len(head) - 1) + "\n")
    assert fits.stat().st_size == MAX_CONFIG_BYTES
    assert load_config(fits).rate_hz == 20.0
    big = tmp_path / "big.toml"
    big.write_text(head + "#" * (MAX_CONFIG_BYTES - len(head)) + "\n")
    with pytest.raises(ConfigError) as info:
        load_config(big)
    assert str(info.value) == (
        f"{big}: 1048577 bytes, more than a config may have (1048576 bytes, 1 MiB); give a "
        "TOML config file of at most 1 MiB"
    )


def test_windows_and_old_mac_newlines_read_as_before(tmp_path):
    config = tmp_path / "case.toml"
    config.write_bytes(b"[profile]\r\nrate = 20\r\n[load]\rforce = [0, 0, 1]\r")
    case = load_config(config)
    assert (case.rate_hz, case.force_world) == (20.0, (0.0, 0.0, 1.0))


@pytest.mark.parametrize(
    "text", ["a = " + "[" * 5000 + "]" * 5000, "x = " + "{y = " * 3000 + "1" + "}" * 3000]
)
def test_nesting_thousands_deep_is_one_config_error(tmp_path, text):
    config = tmp_path / "deep.toml"
    config.write_text(text + "\n")
    status, errors = _refusal(config, tmp_path)
    assert status == 2
    assert errors == [
        f"error: {config}: not valid TOML here: arrays or tables nested too deep; flatten them"
    ]


def test_a_long_value_or_key_gives_a_short_line(tmp_path):
    config = tmp_path / "case.toml"
    config.write_text("[load]\nforce = [" + ", ".join(["1.0"] * 150_000) + "]\n")
    assert config.stat().st_size < MAX_CONFIG_BYTES
    with pytest.raises(InvalidValueError) as info:
        load_config(config)
    assert str(info.value) == (
        "[load] force = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, "
        "1.0, 1...: expected a vector of 3 numbers [x, y, z] in N (it has 150000)"
    )
    assert len(info.value.value) == 150_000  # the value itself is kept whole
    config.write_text("[load]\n" + "f" * 100_000 + " = 1\n")
    with pytest.raises(ConfigError) as info:
        load_config(config)
    assert len(str(info.value)) < len(str(config)) + 250
    assert "fff..." in str(info.value)
    with pytest.raises(ConfigError) as info:
        parse_config({"t" * 100_000: {}}, "c.toml")
    assert str(info.value) == (
        f"c.toml: unknown table [{'t' * 76}...]; valid tables: arm, load, path, profile, robot, "
        "limits, trajectory"
    )


# --- Bounds on every number --------------------------------------------------------------

# (table, key, a good value at the bound, a refused one, the end of its message)
BOUNDS = [
    (
        "arm",
        "m3",
        1e-30,
        5e-324,
        "expected 0 or at least 1e-30 kg (numbers beyond these overflow the efforts)",
    ),
    (
        "load",
        "force",
        [0, 0, 1e-30],
        [0, 0, 1e-320],
        "expected 0 or numbers of at least 1e-30 N "
        "in size (numbers beyond these overflow the efforts)",
    ),
    (
        "load",
        "gravity",
        [0, 0, 0],
        [0, 0, -5e-324],
        "expected 0 or numbers of at least 1e-30 "
        "m/s^2 in size (numbers beyond these overflow the efforts)",
    ),
    (
        "arm",
        "m2",
        1e5,
        1.0001e5,
        "expected at most 100000 kg (numbers beyond these overflow the efforts)",
    ),
    (
        "arm",
        "d1",
        10.0,
        10.5,
        "expected metres, at most 10 m in size (lengths are in metres, not millimetres: did "
        "you mean 0.0105 m?)",
    ),
    (
        "load",
        "force",
        [1e6, -1e6, 0],
        [0, -1.01e6, 0],
        "expected numbers of at most 1e+06 N in size (numbers beyond these overflow the efforts)",
    ),
    (
        "load",
        "moment",
        [1e6, 0, 0],
        [0, 0, 2e6],
        "expected numbers of at most 1e+06 N·m in size (numbers beyond these overflow the efforts)",
    ),
    (
        "load",
        "gravity",
        [0, 0, -1e3],
        [0, 0, -1e4],
        "expected numbers of at most 1000 m/s^2 in size (numbers beyond these overflow the "
        "efforts)",
    ),
    ("profile", "v_max", 100.0, 101.0, "expected at most 100 m/s"),
    ("profile", "v_max", 1e-6, 9e-7, "expected at least 1e-06 m/s"),
    ("profile", "a_max", 1e4, 1.1e4, "expected at most 10000 m/s^2"),
    ("profile", "a_max", 1e-6, 1e-300, "expected at least 1e-06 m/s^2"),
    ("profile", "rate", 1e-6, 5e-324, "expected at least 1e-06 Hz"),
    (
        "profile",
        "rate",
        1e-6,
        1e308,
        "samples) (lower the rate, or raise v_max and a_max if the move is slower than meant)",
    ),
    ("profile", "dwell", 1e6, 1.5e6, "expected at most 1e+06 s"),
    (
        "limits",
        "effort",
        [1e9, 1e-6, 1],
        [1, 1e-7, 1],
        "expected numbers of at least 1e-06 N·m or N in size",
    ),
    (
        "limits",
        "effort",
        [1e9, 1e-6, 1],
        [1e308, 1, 1],
        "expected numbers of at most 1e+09 N·m or N in size",
    ),
]


@pytest.mark.parametrize(("table", "key", "good", "bad", "message"), BOUNDS)
def test_every_number_has_bounds_that_name_the_key(table, key, good, bad, message):
    extra = {"path": {"end": [0.1, 0.0, 0.125]}}  # a short move: a low v_max stays few samples
    if key in ("v_max", "a_max", "dwell", "rate"):
        extra = {"path": {"start": [0.1, 0.0, 0.125], "end": [0.1, 1e-5, 0.125]}}
        extra["profile"] = {"rate": 1e-6} if key != "rate" else {"v_max": 1.0}
    data = {**extra, table: {**extra.get(table, {}), key: good}}
    parse_config(data)
    data[table][key] = bad
    with pytest.raises(InvalidValueError) as info:
        parse_config(data)
    assert str(info.value).startswith(f"[{table}] {key} = ")
    assert str(info.value).endswith(message)


def test_robot_numbers_have_bounds_too():
    path = {"move": [0.0, 0.05, 0.0]}
    q = [0.0, -1.2, 1.5, -1.9, -1.57, 0.0]
    parse_config({"robot": {**UR5, "q_start": [1e3, *q[1:]]}, "path": path})
    with pytest.raises(
        InvalidValueError,
        match=r"^\[robot\] q_start = \(1e\+308, -1.2, .*\): expected numbers of at most 1000 rad",
    ):
        parse_config({"robot": {**UR5, "q_start": [1e308, *q[1:]]}, "path": path})
    with pytest.raises(
        InvalidValueError,
        match=r"^\[robot\] tip_offset = \(0.0, 1e\+308, 0.0\): expected metres, "
        r"at most 10 m in size$",  # no "did you mean 1e+305 m?"
    ):
        parse_config({"robot": {**UR5, "tip_offset": [0, 1e308, 0]}, "path": path})
    with pytest.raises(InvalidValueError, match=r"^\[path\] move = \(0.0, 50.0, 0.0\): expected "):
        parse_config({"robot": UR5, "path": {"move": [0, 50, 0]}})


NUMBER_KEYS = [
    (table, key, spec.kind)
    for table, keys in SCHEMA.items()
    if table not in ("robot", "path")
    for key, spec in keys.items()
    if spec.kind in ("number", "vector", "numbers")
]


@settings(max_examples=100, deadline=None)
@given(
    where=st.sampled_from(NUMBER_KEYS),
    exponent=st.integers(-324, 308),
    sign=st.sampled_from([1.0, -1.0]),
    element=st.integers(0, 2),
)
def test_a_huge_or_tiny_number_anywhere_is_refused_or_analysed_without_a_warning(
    where, exponent, sign, element
):
    table, key, kind = where
    number = sign * float(f"1e{exponent}")
    value: object = number
    if kind in ("vector", "numbers"):
        value = [0.5, 0.5, 0.5]
        value[element] = number
    try:
        case = parse_config({table: {key: value}})
    except InvalidValueError as error:
        message = str(error)
    else:
        message = ""
    if message:  # a slow profile may give too many samples, which names the rate
        assert message.startswith((f"[{table}] {key} = ", "[profile] rate = "))
        assert "\n" not in message
        event("refused")
        return
    event("analysed")
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an overflow warning fails the test
        try:
            analysis = rrp_pin.analyze(case)
        except RRPError:  # out of reach: bad input, fine
            return
        for part in (analysis.gravity, analysis.force, analysis.total):
            assert np.all(np.isfinite(part))
        assert np.all(np.isfinite(analysis.sizing.margin))


def test_the_sample_cap_holds_where_duration_times_rate_overflows():
    with pytest.raises(
        InvalidValueError, match=r"^rate = 10000000000.0: expected at most 1e-294 Hz"
    ):
        grid_count(1e300, 1e10)  # 1e310 samples: inf, not an OverflowError
    assert grid_count(99_999.9, 10.0) == 1_000_000


# --- Via points and samples --------------------------------------------------------------


def _via(count: int) -> list[list[float]]:
    angles = np.linspace(-0.5, 0.5, count)
    return [
        [0.1 * math.cos(a), 0.1 * math.sin(a), 0.12 + 0.001 * (k % 2)] for k, a in enumerate(angles)
    ]


def test_10000_via_points_are_refused_at_once_and_1000_are_taken(tmp_path):
    assert MAX_VIA_POINTS == 1000
    case = parse_config({"path": {"via": _via(1000), "end": [0.09, 0.0, 0.1]}})
    assert len(case.task().segments) == 1001
    config = tmp_path / "case.toml"
    points = ", ".join(f"[{x!r}, {y!r}, {z!r}]" for x, y, z in _via(10_000))
    config.write_text(f"[path]\nvia = [{points}]\nend = [0.09, 0.0, 0.1]\n")
    start = time.perf_counter()
    status, errors = _refusal(config, tmp_path)
    assert time.perf_counter() - start < 5
    assert status == 2
    assert len(errors) == 1
    assert errors[0].startswith("error: [path] via = ((0.08775825618903728, -0.04794255")
    assert errors[0].endswith(
        "...: expected at most 1000 via points (it has 10000: split the task into several runs)"
    )
    with pytest.raises(InvalidValueError, match=r"^via = '1001 points': expected at most 1000"):
        rrp_pin.Task.through([[0.1, 0, 0.1], *_via(1001), [0.1, 0, 0.2]], 0.1, 0.1)


def test_too_many_samples_are_refused_before_any_work(tmp_path):
    config = tmp_path / "case.toml"
    config.write_text("[profile]\nv_max = 1e-6\nrate = 1e3\n")
    start = time.perf_counter()
    with pytest.raises(InvalidValueError, match=r"^\[profile\] rate = 1000.0: expected at most "):
        load_config(config)
    assert time.perf_counter() - start < 2


# --- Robot configs: no seed defaults -----------------------------------------------------


def test_a_robot_config_without_an_end_says_which_key_to_add():
    with pytest.raises(ConfigError) as info:
        parse_config({"robot": {"example_robot_data": "ur5"}}, "ur5.toml")
    assert str(info.value) == (
        "ur5.toml: a [robot] path needs an end, and [path] has no end or move; add [path] end = "
        "[x, y, z] (m, world axes) or [path] move = [dx, dy, dz] (m, from the start); a robot "
        "takes no seed move"
    )
    with pytest.raises(ConfigError, match=r"^c.toml: \[path\] end and \[path\] move are both "):
        parse_config({"path": {"end": [0.1, 0, 0.1], "move": [0, 0, -0.01]}}, "c.toml")


def test_a_robot_takes_no_seed_force_and_the_rrp_arm_keeps_it():
    robot = parse_config({"robot": UR5, "path": {"move": [0.0, 0.05, 0.0]}})
    assert robot.force_world == (0.0, 0.0, 0.0)
    assert robot.moment_world == (0.0, 0.0, 0.0)
    assert parse_config({}).force_world == SEED_FORCE_N == (15.0, -20.0, 15.0)
    assert parse_config({"arm": {"m1": 1.0}}).force_world == SEED_FORCE_N
    with pytest.raises(
        InvalidValueError, match=r"^end = None: expected an end point .* for a robot"
    ):
        Case(arm=rrp_pin.RobotSpec(**UR5))
    assert Case(arm=rrp_pin.RobotSpec(**UR5), end_m=(0.4, 0.1, 0.3)).force_world == (0, 0, 0)


def test_move_is_the_end_relative_to_the_start():
    move = (0.0, 0.01, -0.02)
    task = parse_config({"path": {"start": [0.1, 0.0, 0.12], "move": list(move)}}).task()
    np.testing.assert_array_equal(task.points_m[-1], np.array([0.1, 0.0, 0.12]) + move)
    seed = Case().task().points_m
    np.testing.assert_array_equal(seed[-1], seed[0] + SEED_MOVE_M)  # the RRP arm's default
    robot = parse_config({"robot": UR5, "path": {"move": list(move)}})
    task = robot.task(home_tip_m=[0.4, 0.1, 0.3])
    np.testing.assert_allclose(task.points_m[-1], np.array([0.4, 0.1, 0.3]) + move, atol=1e-15)


# --- Types at the Python entry points ----------------------------------------------------


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: rrp_pin.analyze(42), r"^case = 42: expected a Case, the path of a TOML config"),
        (lambda: rrp_pin.analyze(arm="rrp"), r"^arm = 'rrp': expected a Robot \(rrp_pin.build_arm"),
        (lambda: rrp_pin.analyze(near_axis_fraction=None), r"^near_axis_fraction = None: expect"),
        (lambda: Case(arm="rrp"), r"^arm = 'rrp': expected an ArmParams \(the RRP arm\) or a "),
        (lambda: Case(via_m=3), r"^via = 3: expected a sequence of points"),
        (lambda: Case(effort_limits=5.0), r"^effort = 5.0: expected a list of numbers$"),
        (lambda: Case(rate_hz=np.bool_(True)), r"^rate = np.True_: expected a number$"),
        (lambda: load_config(3.5), r"^config path = 3.5: expected the path of a TOML file"),
        (lambda: parse_config([]), r"^config = \[\]: expected a dict of tables"),
    ],
)
def test_wrong_types_at_the_entry_points_are_one_line(call, message):
    with pytest.raises(InvalidValueError, match=message) as info:
        call()
    assert "\n" not in str(info.value)


def test_numpy_numbers_are_numbers():
    case = Case(
        arm=rrp_pin.ArmParams(d1=np.float64(0.2), m1=np.float32(2.5), m2=np.int64(4)),
        force_world=np.array([1, 2, 3], dtype=np.float32),
        v_max_mps=np.float32(0.02),
        a_max_mps2=np.int32(1),
        rate_hz=np.float32(20),
        dwell_s=np.float16(0.5),
        effort_limits=(np.float32(5), np.int8(6), 7),
    )
    assert (case.rate_hz, case.a_max_mps2, case.dwell_s) == (20.0, 1.0, 0.5)
    assert type(case.rate_hz) is float
    assert case.arm.m1 == 2.5
    assert case.effort_limits == (5.0, 6.0, 7.0)
    config = parse_config(
        {"profile": {"rate": np.float32(20)}, "load": {"force": [np.int64(1), 0, 0]}}
    )
    assert (config.rate_hz, config.force_world) == (20.0, (1.0, 0.0, 0.0))


def test_bounds_are_the_documented_numbers():
    assert (_validate.MAX_LENGTH_M, _validate.MAX_MASS_KG) == (10.0, 1e5)
    assert (_validate.MAX_FORCE_N, _validate.MAX_MOMENT_NM, _validate.MAX_GRAVITY_MPS2) == (
        1e6,
        1e6,
        1e3,
    )
    assert _validate.SPEED_RANGE_MPS == (1e-6, 100.0)
    assert _validate.ACCEL_RANGE_MPS2 == (1e-6, 1e4)
    assert _validate.MIN_RATE_HZ == 1e-6
    assert (_validate.MAX_DWELL_S, _validate.EFFORT_LIMIT_RANGE) == (1e6, (1e-6, 1e9))
    assert _validate.MAX_JOINT_VALUE == 1e3


def test_the_sizes_of_large_runs_stay_accepted():
    duration = Case().task().duration_s  # scripts/large_runs.py: SEED_DURATION_S
    assert duration == pytest.approx(2.3797916666666667, rel=1e-15)
    for samples in (100_000, 1_000_000):
        case = parse_config({"profile": {"rate": (samples - 1) / duration}})
        assert case.task().sample_times(case.rate_hz).size == samples + 2  # with t1 and t2
    with pytest.raises(InvalidValueError, match=r"^\[profile\] rate = .*at most 1e\+06 samples"):
        parse_config({"profile": {"rate": 1_000_001 / duration}})


def test_a_robot_move_reads_back_as_its_end():
    case = parse_config({"robot": UR5, "path": {"move": [0.0, 0.05, 0.0]}})
    task = case.task(home_tip_m=[0.4, 0.1, 0.3])
    data = case_as_config(case, task)
    assert data["path"] == {"start": [0.4, 0.1, 0.3], "end": pytest.approx([0.4, 0.15, 0.3])}
    assert data["load"]["force"] == [0.0, 0.0, 0.0]
    assert parse_config(data).end_m == pytest.approx((0.4, 0.15, 0.3))
    assert case_as_config(case)["path"] == {"move": [0.0, 0.05, 0.0]}


ISSUE_23_CONFIGS = {
    "force": (
        "[load]\nforce = [1e308, 1e308, 0]\n",
        "[load] force = (1e+308, 1e+308, 0.0): expected numbers of at most 1e+06 N in size "
        "(numbers beyond these overflow the efforts)",
    ),
    "gravity": (
        "[load]\ngravity = [0, 0, -1e300]\n",
        "[load] gravity = (0.0, 0.0, -1e+300): expected numbers of at most 1000 m/s^2 in size "
        "(numbers beyond these overflow the efforts)",
    ),
    "mass": (
        "[arm]\nm1 = 1e308\n",
        "[arm] m1 = 1e+308: expected at most 100000 kg (numbers beyond these overflow the efforts)",
    ),
    "speed": (
        "[profile]\nv_max = 1e300\na_max = 1e300\n",
        "[profile] v_max = 1e+300: expected at most 100 m/s",
    ),
    "limits": (
        "[limits]\neffort = [1e308, 1e308, 1e308]\n",
        "[limits] effort = (1e+308, 1e+308, 1e+308): expected numbers of at most 1e+09 N·m or N "
        "in size",
    ),
    "rate": (
        "[profile]\nrate = 1e308\n",
        "[profile] rate = 1e+308: expected at most 4.2e+05 Hz for",
    ),
    "robot without an end": (
        '[robot]\nexample_robot_data = "ur5"\n',
        "case.toml: a [robot] path needs an end, and [path] has no end or move; add [path] end",
    ),
    "just out of reach": (
        "[path]\nstart = [0.12, 0.0, 0.125]\nend = [0.125000001, 0.0, 0.125]\n",
        "point (125, 0, 125) mm at t = 0.7301 s is out of reach: it needs s3 just above 125 mm "
        "but the stroke is [0, 125] mm; move the point or change a2/s3_max",
    ),
}


@pytest.mark.parametrize(
    ("text", "message"), ISSUE_23_CONFIGS.values(), ids=ISSUE_23_CONFIGS.keys()
)
def test_the_configs_of_issue_23_exit_2_with_one_line(tmp_path, monkeypatch, text, message):
    monkeypatch.chdir(tmp_path)
    Path("case.toml").write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # NumPy's overflow warnings
        status, errors = _refusal(Path("case.toml"), tmp_path)
    assert status == 2
    assert len(errors) == 1
    assert errors[0].startswith(f"error: {message}")
    assert not (tmp_path / "out").exists()


# --- Integers past the float range -------------------------------------------------------

HUGE = "1" + "0" * 400


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (f"[arm]\nm1 = {HUGE}\n", "error: [arm] m1 = 1000"),
        (f"[load]\nforce = [{HUGE}, 0, 0]\n", "error: [load] force = 1000"),
        (f"[profile]\nrate = {HUGE}\n", "error: [profile] rate = 1000"),
        (f"[path]\nvia = [[{HUGE}, 0, 0]]\n", "error: [path] via[0] = 1000"),
        ("[profile]\nrate = 1" + "0" * 5000 + "\n", "error: {config}: an integer with thou"),
    ],
    ids=["number", "vector", "rate", "point", "past Python's digit limit"],
)
def test_an_integer_past_the_float_range_is_one_line(tmp_path, text, message):
    config = tmp_path / "case.toml"
    config.write_text(text)
    status, errors = _refusal(config, tmp_path)
    assert status == 2
    (line,) = errors
    assert line.startswith(message.format(config=config))
    assert len(line) < 200


@pytest.mark.parametrize(
    "call",
    [
        lambda: rrp_pin.build_arm(m1=10**400),
        lambda: Case(force_world=(0, 0, 10**400)),
        lambda: rrp_pin.build_arm(m1=10**5000),
    ],
    ids=["build_arm", "Case", "past Python's digit limit"],
)
def test_an_integer_past_the_float_range_in_python_is_an_invalid_value(call):
    with pytest.raises(
        InvalidValueError, match=r"expected (an array of )?(a )?numbers? below 1.8e308"
    ):
        call()
