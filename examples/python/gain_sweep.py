"""A gain study as a sweep: the paper's transition for gamma x l1 on a 5 x 5 grid
(examples/sweep/gains.json), run on two C++ threads, each finished case handed to a
Python callback. The fitted decay rate of every case is compared with the closed form
of the exactly linear closed loop, r = min(|Re s1|, gamma, slower observer pole |Re|)
(s1 the dominant non-zero characteristic root; the poles of s^2 + l1 s + l2), and the
settling time and that comparison are plotted over the grid (gain_sweep.png).

    scripts/python examples/python/gain_sweep.py
"""

import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import yieldtrack as yt  # noqa: E402

EXAMPLES = pathlib.Path(__file__).resolve().parents[1]
sweep = yt.Sweep.load(EXAMPLES / "sweep" / "gains.json")
l2 = yt.Scenario.load(EXAMPLES / "paper" / "transition.json").to_dict()["controller"]["observer_gains"][1]
spectrum = yt.analyze(EXAMPLES / "paper" / "model.json").spectrum
s1 = min(abs(re) for re, _ in spectrum if abs(re) > 1e-9)  # |Re s1|, the model's decay

cases = []
result = yt.sweep(sweep, "gain_sweep", threads=2, figures=False, on_case=cases.append)
print(f"{result.cases} cases on 2 threads, {result.plants_built} plant built, "
      f"by status {result.by_status.to_dict()}")


def closed_form(gamma, l1):
    observer = min(-np.roots([1, l1, l2]).real)
    return min(s1, gamma, observer)


gammas = sorted({c["values"]["controller.gamma"] for c in cases})
gains = sorted({c["values"]["controller.observer_gains[0]"] for c in cases})
settling = np.zeros((len(gammas), len(gains)))
ratio = np.zeros_like(settling)
for c in cases:
    gamma, l1 = c["values"]["controller.gamma"], c["values"]["controller.observer_gains[0]"]
    i, j = gammas.index(gamma), gains.index(l1)
    settling[i, j] = c["metrics"]["settling_time_1_percent"]
    ratio[i, j] = c["metrics"]["decay_rate"] / closed_form(gamma, l1)

i, j = np.unravel_index(np.argmin(settling), settling.shape)
print(f"fastest settling (1 %): gamma = {gammas[i]}, l1 = {gains[j]}: {settling[i, j]:.2f}")
k = np.unravel_index(np.argmax(np.abs(ratio - 1)), ratio.shape)
print(f"fitted decay rate / closed form: from {ratio.min():.3f} to {ratio.max():.3f}, "
      f"farthest at gamma = {gammas[k[0]]}, l1 = {gains[k[1]]}")

fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, values, title in ((axes[0], settling, "settling time (1 %)"),
                          (axes[1], ratio, "fitted decay rate / closed form")):
    image = ax.imshow(values, origin="lower", cmap="viridis", aspect="auto")
    ax.set_xticks(range(len(gains)), [f"{g:g}" for g in gains])
    ax.set_yticks(range(len(gammas)), [f"{g:g}" for g in gammas])
    ax.set_xlabel("observer gain l1")
    ax.set_ylabel("gamma")
    ax.set_title(title)
    fig.colorbar(image, ax=ax)
fig.tight_layout()
fig.savefig("gain_sweep.png", dpi=100)
print("wrote gain_sweep.png")
