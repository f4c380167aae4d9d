"""Computations release the GIL and run in parallel: another Python thread runs while
one simulates, two simulations are inside the C++ computation at the same time, and
threads give exactly the serial results."""

import threading
import time

import numpy as np

import yieldtrack as yt


def ticks_during(scenario, plant):
    """Runs a simulation while another Python thread ticks; returns the ticks that fall
    inside the C++ computation (its compute_interval, on time.monotonic()'s clock)."""
    ticks, done = [], threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.0005)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        result = yt.simulate(scenario, plant=plant)
    finally:
        done.set()
        t.join()
    begin, end = result.compute_interval
    assert abs(result.log_error[-1]) < 1e-3
    return [x for x in ticks if begin < x < end]


def test_simulate_releases_the_gil(workdir):
    # The ticker needs the GIL to append: if the computation held it, no tick could fall
    # inside its interval. The upwind plant computes long enough (tens of ms) for ticks.
    scenario = yt.Scenario.load("examples/paper/transition.json")
    inside = []
    for _ in range(5):
        inside = ticks_during(scenario, "upwind")
        if len(inside) >= 3:
            break
    assert len(inside) >= 3, inside


def run_in_threads(jobs):
    """Runs every job on a thread of its own, released together by a barrier."""
    barrier = threading.Barrier(len(jobs))
    out = [None] * len(jobs)

    def run(i):
        barrier.wait()
        out[i] = jobs[i]()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(jobs))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    return out


def numpy_scenario():
    """The transition on a model written as numpy callables (sampled before the threads)."""
    return yt.Scenario.from_dict({
        "model": {"age_max": 2.0, "mortality": lambda a: 0.1 + 0.2 * a**2,
                  "birth_kernel": lambda a: 2.0 * a * (2 - a), "output_weight": "1",
                  "dilution_bounds": [0.5, 1.8]},
        "initial_profile": {"formula": "exp(-a)", "make_compatible": True},
        "reference": {"type": "polynomial_transition", "from": 1, "to": 2, "duration": 4},
        "controller": {"gamma": 2, "observer_gains": [4, 8], "observer_initial": [0, 0.5]},
        "simulation": {"horizon": 8, "output_step": 0.05}})


def test_threads_give_the_serial_results(workdir):
    transition = yt.Scenario.load("examples/paper/transition.json")
    jobs = [lambda: yt.simulate(transition),
            lambda: yt.simulate(transition, plant="galerkin"),
            lambda: yt.simulate(transition, plant="upwind"),
            lambda: yt.simulate(numpy_scenario()),
            lambda: yt.certify(transition)]
    serial = [job() for job in jobs]
    parallel = run_in_threads(jobs)
    for s, p in zip(serial, parallel):
        assert p.to_dict() == s.to_dict()
    for s, p in zip(serial[:4], parallel[:4]):
        for name in ("t", "y", "dilution", "z1", "z2"):
            np.testing.assert_array_equal(getattr(p, name), getattr(s, name))


def overlap(a, b):
    """The length of time both computations were running (negative: none)."""
    return min(a[1], b[1]) - max(a[0], b[0])


def test_two_simulations_run_at_the_same_time(workdir):
    # compute_interval is taken inside the C++ call, after the GIL is released: a lock
    # serialising the library would make the two intervals disjoint on every attempt.
    # The upwind plant computes for tens of ms (the exact plant's half millisecond can
    # end before a busy machine starts the other thread).
    scenario = yt.Scenario.load("examples/paper/transition.json")
    attempts = []
    for _ in range(5):
        a, b = run_in_threads([lambda: yt.simulate(scenario, plant="upwind")] * 2)
        attempts.append(overlap(a.compute_interval, b.compute_interval))
        if attempts[-1] > 0:
            break
    assert max(attempts) > 0, attempts
