"""A model written as numpy functions instead of formula strings: age-dependent
mortality mu(a) = 0.1 + 0.2 a^2, the paper's kernel and an output weight
p(a) = 1 + 0.5 sin(a). Each function is sampled once, vectorised, and gives the same
D*, spectrum and closed loop as the same model written as formulas.

    scripts/python examples/python/numpy_model.py
"""

import numpy as np

import yieldtrack as yt


def mortality(a):
    return 0.1 + 0.2 * a**2


def birth_kernel(a):
    return 2.0 * a * (2 - a)


def output_weight(a):
    return 1 + 0.5 * np.sin(a)


numpy_model = {"age_max": 2.0, "mortality": mortality, "birth_kernel": birth_kernel,
               "output_weight": output_weight, "dilution_bounds": [0.3, 1.8]}
formula_model = dict(numpy_model, mortality="0.1 + 0.2 * a^2",
                     birth_kernel="2 * a * (2 - a)", output_weight="1 + 0.5 * sin(a)")

for name, model in (("numpy", numpy_model), ("formula", formula_model)):
    analysis = yt.analyze(model)
    s1 = analysis.spectrum[1]
    print(f"{name:>8}: D* = {analysis.equilibrium_dilution:.15f}, "
          f"s1 = {s1[0]:.12f} {s1[1]:+.12f}j, B3 {'holds' if analysis.assumptions.B3.ok else 'fails'}")


def scenario(model):
    return {"model": model, "initial_profile": {"formula": "exp(-1.3 * a)",
                                                "make_compatible": True},
            "reference": {"type": "polynomial_transition", "from": 1, "to": 2, "duration": 4},
            "simulation": {"horizon": 12, "output_step": 0.05}}


a, b = yt.simulate(scenario(numpy_model)), yt.simulate(scenario(formula_model))
print(f"closed loop: max |y_numpy / y_formula - 1| = {np.abs(a.y / b.y - 1).max():.1e}")
