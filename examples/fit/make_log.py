#!/usr/bin/env python3
"""Writes run1.csv, the reactor log of the fit example (docs/fit.md), once.

The culture is the model of model.json with k0 = 2.2, m1 = 0.3 (mu = 0.1 + m1 a,
k = k0 a (2 - a), p = 1 on ages [0, 2]) started from x0 = exp(-3 a). The pump
holds D at 0.8 and 1.2 per hour in turn for 2 h; the yield is measured every
0.2 h for 10 h with 1 % lognormal noise (seed 2024).

The output is computed by a solver of its own, not by yieldtrack's plant:
the renewal equation for the births B(t) = x(0, t),
    B(t) = int_0^min(t,A) k(a) S(a) B(t - a) da + int_t^A k(a) x0(a - t) S(a) / S(a - t) da,
by the trapezoidal rule on t_n = n h (h = A / N), the cells present at t = 0
by Gauss-Legendre, then y(t) = exp(-int_0^t D) <p, u[t]>, Richardson-extrapolated
from N = 100 and 200 steps per age (error O(h^4), below 1e-8 here).

    python3 examples/fit/make_log.py        (needs numpy)
"""
import os

import numpy as np

A, M0 = 2.0, 0.1
K0, M1 = 2.2, 0.3
SIGMA, SEED = 0.01, 2024
STEP, HORIZON = 0.2, 10.0
X, W = np.polynomial.legendre.leggauss(20)


def mortality_integral(a):
    return M0 * a + 0.5 * M1 * a * a


def kernel(a):
    return K0 * a * (2 - a)


def weight(a):
    return np.ones_like(a)


def profile(a):
    return np.exp(-3 * a)


def old_cells(f, t):
    """int_t^A f(a) x0(a - t) S(a) / S(a - t) da, 8 panels of Gauss-Legendre."""
    if t >= A:
        return 0.0
    edges = np.linspace(t, A, 9)
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        a = 0.5 * (hi - lo) * X + 0.5 * (hi + lo)
        total += 0.5 * (hi - lo) * np.sum(
            W * f(a) * profile(a - t) * np.exp(-(mortality_integral(a) - mortality_integral(a - t))))
    return total


def free_output(steps):
    """<p, u[t_n]> on t_n = n A / steps, n = 0 .. HORIZON steps / A (D = 0)."""
    h = A / steps
    nt = int(round(HORIZON / h))
    a = np.arange(steps + 1) * h
    survival = np.exp(-mortality_integral(a))
    k, p = kernel(a) * survival, weight(a) * survival
    births, output = np.zeros(nt + 1), np.zeros(nt + 1)
    for n in range(nt + 1):
        top = min(n, steps)
        if top == 0:
            births[0], output[0] = old_cells(kernel, 0.0), old_cells(weight, 0.0)
            continue
        w = np.ones(top)
        w[-1] = 0.5
        past = births[n - np.arange(1, top + 1)]
        births[n] = (h * np.sum(w * k[1:top + 1] * past) + old_cells(kernel, n * h)) / (1 - 0.5 * h * k[0])
        output[n] = h * (0.5 * p[0] * births[n] + np.sum(w * p[1:top + 1] * past)) + old_cells(weight, n * h)
    return output


def main():
    coarse, fine = free_output(100), free_output(200)
    u = (4 * fine[::2] - coarse) / 3  # on h = 0.02
    every = int(round(STEP / (A / 100)))
    rows = int(round(HORIZON / STEP))
    t = np.arange(rows + 1) * STEP
    dilution = np.where(np.floor(t / 2 + 1e-9) % 2 == 0, 0.8, 1.2)
    integral = np.concatenate([[0.0], np.cumsum(dilution[:-1] * np.diff(t))])
    noise = np.random.default_rng(SEED).standard_normal(rows + 1)
    y = np.exp(-integral) * u[::every] * np.exp(SIGMA * noise)
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "run1.csv")
    with open(path, "w", encoding="utf-8") as f:
        f.write("t,D,y\n")
        for i in range(rows + 1):
            measured = "" if i == 0 else f"{y[i]:.5g}"  # nothing measured at the start
            f.write(f"{t[i]:.4g},{dilution[i]:.4g},{measured}\n")
    print(f"wrote {path}: {rows} samples")


if __name__ == "__main__":
    main()
