"""The paper's start-up (y from 1 to 3), planned as fast as the validity class allows,
verified in closed loop on the exact plant and on the Galerkin model, certified
(Theorem 1), and plotted into paper_startup.png.

    scripts/python examples/python/paper_startup.py        (writes into the current folder)
"""

import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import yieldtrack as yt  # noqa: E402

EXAMPLES = pathlib.Path(__file__).resolve().parent.parent

planned = yt.plan(EXAMPLES / "planner" / "startup_min_time.json")
duration = planned.domain[1]
print(f"planned start-up 1 -> 3 in T = {duration:.4f} (min_time, margin 0.05)")
pathlib.Path("startup_reference.json").write_text(json.dumps(planned.to_dict()))

scenario = yt.Scenario.from_dict({
    "model": str(EXAMPLES / "paper" / "model.json"),
    "initial_profile": {"formula": "exp(-1.3 * a)", "make_compatible": True},
    "reference": {"type": "file", "path": "startup_reference.json"},
    "controller": {"gamma": 2, "observer_gains": [4, 8], "observer_initial": [0, 0.5]},
    "simulation": {"horizon": 20, "output_step": 0.02, "pairs": 2},
})
runs = {plant: yt.simulate(scenario, plant=plant) for plant in ("characteristics", "galerkin")}
for plant, run in runs.items():
    print(f"{plant:>15}: max |ln(y/y_ref)| for t >= 10 = "
          f"{abs(run.log_error[run.t >= 10]).max():.2e}, final {abs(run.log_error[-1]):.2e}")
gap = abs(runs["galerkin"].y / runs["characteristics"].y - 1).max()
print(f"galerkin vs exact plant: max relative difference in y = {gap:.2e}")
certificate = yt.certify(scenario).certificate
print(f"certificate: valid = {certificate.valid}, L(y_ref) = {certificate.rate:.4f}, "
      f"binding = {certificate.binding}")

fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
exact = runs["characteristics"]
top.plot(exact.t, exact.y_ref, "k--", label="y_ref (planned)")
for plant, run in runs.items():
    top.plot(run.t, run.y, label=f"y ({plant})")
top.set_ylabel("yield y")
top.legend()
bottom.plot(exact.t, exact.dilution, label="D (exact plant)")
bottom.set_xlabel("t")
bottom.set_ylabel("dilution D")
fig.suptitle(f"paper start-up: T = {duration:.3f}, L(y_ref) = {certificate.rate:.3f}")
fig.savefig("paper_startup.png", dpi=80)
print("wrote paper_startup.png")
