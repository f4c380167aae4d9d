"""Computations release the GIL: another Python thread runs while one simulates."""

import threading
import time

import yieldtrack as yt


def test_simulate_releases_the_gil(workdir):
    scenario = yt.Scenario.load("examples/paper/transition.json")
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    results = []
    worker = threading.Thread(target=lambda: results.append(yt.simulate(scenario)))
    t = threading.Thread(target=ticker)
    t.start()
    start = time.perf_counter()
    worker.start()
    worker.join()
    end = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # the ticker kept running while the simulation held no GIL (it sleeps 1 ms per tick)
    assert len(during) >= 0.2 * (end - start) / 0.001 or (end - start) < 0.05
    assert results and abs(results[0].log_error[-1]) < 1e-3


def test_threads_give_the_same_results(workdir):
    scenario = yt.Scenario.load("examples/paper/transition.json")
    serial = yt.simulate(scenario).to_dict()
    out = [None] * 3

    def run(i):
        out[i] = yt.simulate(scenario).to_dict()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(3)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert all(o == serial for o in out)
