"""A design study: for a grid of birth-rate scales s (k(a) = s k0 a (2 - a)), plan the
fastest start-up 1 -> 3, verify it on a plant whose mortality is 30 % higher than the
model's, certify it, and plot start-up time and certified rate against s
(design_study.png).

    scripts/python examples/python/design_study.py
"""

import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import yieldtrack as yt  # noqa: E402


def model(scale, mortality=0.1):
    return {"age_max": 2.0, "mortality": "mu", "birth_kernel": "s * k0 * a * (2 - a)",
            "output_weight": "1", "constants": {"mu": mortality, "k0": 2.0, "s": scale},
            "dilution_bounds": [0.5, 1.5]}


scales = [0.9, 1.0, 1.1, 1.2]
times, rates, errors = [], [], []
print("    s     D*   start-up T   L(y_ref)   max |ln(y/y_ref)|, t >= 10 (plant mu +30 %)")
for s in scales:
    planned = yt.plan({"model": model(s), "kind": "transition", "from": 1, "to": 3,
                       "knots": 12, "degree": 3, "objective": "min_time", "margin": 0.05})
    reference = pathlib.Path(f"startup_s{s}.json")
    reference.write_text(json.dumps(planned.to_dict()))
    scenario = {"model": model(s), "plant_model": model(s, mortality=0.13),
                "initial_profile": {"formula": "exp(-1.3 * a)", "make_compatible": True},
                "reference": {"type": "file", "path": str(reference)},
                "controller": {"gamma": 2, "observer_gains": [4, 8],
                               "observer_initial": [0, 0.5]},
                "simulation": {"horizon": 20, "output_step": 0.05}}
    run = yt.simulate(scenario)
    certificate = yt.certify(scenario).certificate
    times.append(planned.domain[1])
    rates.append(certificate.rate)
    errors.append(np.abs(run.log_error[run.t >= 10]).max())
    d_star = yt.analyze(model(s)).equilibrium_dilution
    print(f"{s:5.2f} {d_star:6.3f} {times[-1]:10.4f} {rates[-1]:10.4f} {errors[-1]:14.2e}")

fig, left = plt.subplots(figsize=(6, 4))
left.plot(scales, times, "o-", color="C0")
left.set_xlabel("birth-rate scale s")
left.set_ylabel("fastest start-up time T", color="C0")
right = left.twinx()
right.plot(scales, rates, "s--", color="C1")
right.set_ylabel("certified rate L(y_ref)", color="C1")
fig.tight_layout()
fig.savefig("design_study.png", dpi=80)
print("wrote design_study.png")
