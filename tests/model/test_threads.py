"""Threads at once: every arm built and analysed from several threads is its own.

xacro keeps its expansion state in module globals, and a robot's Pinocchio data and batch
pools are changed by each call; these tests run many different arms side by side and hold
every result against the closed forms of its own parameters (no Pinocchio in the oracle).
"""

from __future__ import annotations

import dataclasses
import sys
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import rrp_pin
from rrp_pin.model import closed_form
from rrp_pin.model.statics import BATCH_MIN

THREADS = 4


def _designs(count: int, seed: int) -> list[dict[str, float]]:
    rng = np.random.default_rng(seed)
    return [
        {
            "d1": float(rng.uniform(0.08, 0.2)),
            "s3_max": float(rng.uniform(0.11, 0.2)),
            "m2": float(rng.uniform(1.0, 8.0)),
            "m3": float(rng.uniform(0.5, 6.0)),
        }
        for _ in range(count)
    ]


@pytest.fixture(autouse=True)
def _switch_often():
    """Threads switch every microsecond: a race shows in a few calls, not a few thousand."""
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    yield
    sys.setswitchinterval(interval)


def _run_in_threads(job, items):
    """Run ``job`` on every item (a multiple of THREADS) from THREADS threads, in step."""
    barrier = threading.Barrier(THREADS)

    def started(item):
        barrier.wait(timeout=10)
        return job(item)

    with ThreadPoolExecutor(THREADS) as pool:
        return list(pool.map(started, items))


def test_arms_built_in_threads_have_their_own_parameters():
    designs = _designs(48, seed=1)

    def build(params):
        arm = rrp_pin.build_arm(**params)
        home = np.array([0.0, 0.0, arm.params.s3_max])
        tip = arm.fk(home)
        mass = sum(inertia.mass for inertia in arm.model.inertias)
        return arm, tip, mass

    for params, (arm, tip, mass) in zip(designs, _run_in_threads(build, designs), strict=True):
        assert dataclasses.asdict(arm.params) == {**dataclasses.asdict(arm.params), **params}
        np.testing.assert_allclose(tip, [params["s3_max"], 0.0, params["d1"]], atol=1e-12)
        assert mass == pytest.approx(7.5 + params["m2"] + params["m3"], rel=1e-12)


def test_analyses_in_threads_match_their_own_closed_forms():
    designs = _designs(16, seed=2)

    def analyse(params):
        arm = rrp_pin.build_arm(**params)
        return arm, rrp_pin.analyze(arm=arm)

    for params, (arm, analysis) in zip(designs, _run_in_threads(analyse, designs), strict=True):
        assert arm.params.m3 == params["m3"]
        gravity = closed_form.gravity_torques(analysis.q, arm.params)
        force = closed_form.force_torques(analysis.q, analysis.case.force_world)
        np.testing.assert_allclose(analysis.gravity, gravity, rtol=0, atol=1e-9)
        np.testing.assert_allclose(analysis.force, force, rtol=0, atol=1e-9)


@pytest.mark.parametrize("rows", [BATCH_MIN - 1, BATCH_MIN + 36], ids=["loop", "batch"])
def test_one_arm_shared_by_threads_with_different_loads(rows):
    """The same arm, each thread its own gravity and force: the plain loop and the batch."""
    arm = rrp_pin.build_arm(m3=2.5)
    rng = np.random.default_rng(3)
    q = np.column_stack(
        [rng.uniform(-3, 3, rows), rng.uniform(-1.5, 1.5, rows), rng.uniform(0, 0.125, rows)]
    )
    loads = [(rng.normal(size=3) * 9.81, rng.normal(size=3) * 20) for _ in range(24)]

    def efforts(load):
        gravity, force = load
        return [(arm.gravity_torques(q, gravity), arm.force_torques(q, force)) for _ in range(10)]

    for (gravity, force), repeats in zip(loads, _run_in_threads(efforts, loads), strict=True):
        expected_g = closed_form.gravity_torques(q, arm.params, gravity)
        expected_f = closed_form.force_torques(q, force)
        for got_g, got_f in repeats:
            np.testing.assert_allclose(got_g, expected_g, atol=1e-9)
            np.testing.assert_allclose(got_f, expected_f, atol=1e-9)
    np.testing.assert_array_equal(arm.model.gravity.linear, [0.0, 0.0, -9.81])
