#!/usr/bin/env python3
"""The cost of the Python layer (a script, not a Google Benchmark program):

1. simulate() on the paper's transition (examples/paper/transition.json, exact plant,
   horizon 20, output step 0.01), called again on one Scenario: the whole Python call
   against the C++ computation inside it (the closed loop on the scenario's analysis,
   which the Scenario carries from its first call, + the certificate + the result JSON,
   timed in C++ and reported as compute_seconds); the difference is the binding's
   overhead (the JSON document converted to Python values, the numpy views, the result
   object). Beside it, the first call on a fresh Scenario (the analysis included: D*,
   x0, the plant, the spectrum's rightmost roots, A1-A3, B3) and Scenario.load.
2. A model written as numpy callables against the same model as formulas: building the
   model (the callables are sampled) and the closed loop on it.
3. Four simulations on four Python threads against the same run one after another.

    scripts/python bench/python_overhead.py [repeats] [--json]

With --json it prints one JSON object of the figures (ms) instead of the text
(scripts/bench reads it).
"""

import json
import pathlib
import statistics
import sys
import threading
import time

import numpy as np

import yieldtrack as yt

ROOT = pathlib.Path(__file__).resolve().parents[1]
ARGS = [a for a in sys.argv[1:] if a != "--json"]
AS_JSON = "--json" in sys.argv[1:]
REPEATS = int(ARGS[0]) if ARGS else 7
FIGURES = {}


def report(text, **figures):
    FIGURES.update(figures)
    if not AS_JSON:
        print(text)


def best(f):
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        value = f()
        times.append(time.perf_counter() - start)
    return min(times), statistics.median(times), value


TRANSITION = ROOT / "examples" / "paper" / "transition.json"
loads, first_calls = [], []
for _ in range(REPEATS):
    start = time.perf_counter()
    fresh = yt.Scenario.load(TRANSITION)
    loaded = time.perf_counter()
    yt.simulate(fresh)
    loads.append(loaded - start)
    first_calls.append(time.perf_counter() - loaded)
    del fresh  # freed here, not inside the next load (it holds its analysis)
report(f"Scenario.load {statistics.median(loads) * 1e3:.2f} ms, first simulate on it "
       f"{statistics.median(first_calls) * 1e3:.1f} ms (median)",
       scenario_load_ms=statistics.median(loads) * 1e3,
       simulate_first_call_ms=statistics.median(first_calls) * 1e3)

scenario = yt.Scenario.load(TRANSITION)
yt.simulate(scenario)  # its analysis, carried by the Scenario from now on
calls, inner = [], []
for _ in range(REPEATS):
    start = time.perf_counter()
    result = yt.simulate(scenario)
    calls.append(time.perf_counter() - start)
    inner.append(result.compute_seconds)
overhead = [c - i for c, i in zip(calls, inner)]
report(f"simulate(transition): Python call {min(calls) * 1e3:.1f} ms (median "
       f"{statistics.median(calls) * 1e3:.1f}), C++ computation {min(inner) * 1e3:.1f} ms, "
       f"overhead {statistics.median(overhead) * 1e3:.2f} ms = "
       f"{100 * statistics.median(overhead) / statistics.median(inner):.1f} %",
       simulate_call_ms=statistics.median(calls) * 1e3,
       simulate_compute_ms=statistics.median(inner) * 1e3,
       simulate_overhead_ms=statistics.median(overhead) * 1e3)

formulas = {"age_max": 2.0, "mortality": "0.1 + 0.2 * a^2", "birth_kernel": "2 * a * (2 - a)",
            "output_weight": "1 + 0.5 * sin(a)", "dilution_bounds": [0.3, 1.8]}
callables = dict(formulas, mortality=lambda a: 0.1 + 0.2 * a**2,
                 birth_kernel=lambda a: 2 * a * (2 - a), output_weight=lambda a: 1 + 0.5 * np.sin(a))
for name, model in (("formulas", formulas), ("numpy callables", callables)):
    build, _, m = best(lambda: yt.Model.from_dict(model))
    run = {"model": model, "initial_profile": {"formula": "exp(-1.3 * a)", "make_compatible": True},
           "reference": {"type": "polynomial_transition", "from": 1, "to": 2, "duration": 4},
           "simulation": {"horizon": 20, "output_step": 0.01}}
    s = yt.Scenario.from_dict(run)
    loop, _, _ = best(lambda: yt.simulate(s))  # the first call analyses s
    key = name.replace(" ", "_")
    report(f"{name:>16}: Model.from_dict {build * 1e3:.2f} ms, simulate {loop * 1e3:.1f} ms",
           **{f"model_from_dict_{key}_ms": build * 1e3, f"simulate_{key}_ms": loop * 1e3})

# 3. Threads: four simulations of the transition on four Python threads against the same
# four one after another (the computations release the GIL and run in parallel; the
# speed-up is bounded by the machine's free cores).

def four_on_threads():
    threads = [threading.Thread(target=yt.simulate, args=(scenario,)) for _ in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()


serial, _, _ = best(lambda: [yt.simulate(scenario) for _ in range(4)])
parallel, _, _ = best(four_on_threads)
report(f"4 x simulate(transition): one after another {serial * 1e3:.0f} ms, on 4 threads "
       f"{parallel * 1e3:.0f} ms (speed-up {serial / parallel:.2f})",
       four_simulate_serial_ms=serial * 1e3, four_simulate_threads_ms=parallel * 1e3)
if AS_JSON:
    print(json.dumps(FIGURES))
