"""yieldtrack: plan, verify and certify yield references for age-structured chemostats.

The McKendrick-von Foerster chemostat x_t + x_a = -(mu(a) + D(t)) x, x(0,t) = <k, x[t]>,
y = <p, x[t]>, controlled by the paper's output feedback (D_FF)-(D_CL).

Inputs are the JSON formats of the command-line program, as dicts or files:
``Model``, ``Scenario``, ``Plan``, ``Pipeline``, ``Sweep`` (``from_dict`` / ``load``); a function
that accepts a file name or a dict accepts those objects too. Where a formula is accepted
for mortality, birth_kernel, output_weight or initial_profile, a vectorised Python callable
of a numpy array of ages may stand instead; so may a callable of a numpy array of times
for a formula reference's ``y`` and ``derivative`` and a plan's ``weight`` and ``demand``.
Each is sampled once, when the document is built (piecewise Chebyshev, to about 1e-14 of
its largest value; a reference's y' is the interpolant's derivative when not given).

Functions: analyze, plan, simulate, certify, tune, pipeline, sweep, fit, design_experiment.
Every result has ``to_dict()``
equal to the JSON file the command-line program writes for the same input; its series are
read-only numpy arrays (``result.t``, ``result.y``, ...) and its other sections attributes
(``result.metrics.settling_time``, ``result.certificate.rate``).

Errors: ``InputError`` (a ValueError with ``.field``, ``.value``, ``.rule``) for bad input,
``NumericalError`` (a RuntimeError) for a computation that failed.

Threads: computations release the GIL and the library is thread-safe, so Python threads
run simulations in parallel (``sweep(..., threads=N)`` does it on C++ threads).
"""

import copy as _copy
import os as _os

from . import _yieldtrack as _c
from ._yieldtrack import (
    InputError,
    Model,
    NumericalError,
    Pipeline,
    Plan,
    Plant,
    Reference,
    Scenario,
    Sweep,
    __version__,
)

__all__ = [
    "InputError", "NumericalError", "Model", "Scenario", "Plan", "Pipeline", "Sweep",
    "Reference", "Plant", "Record", "Result", "analyze", "plan", "simulate", "certify", "tune",
    "pipeline", "sweep", "fit", "design_experiment", "__version__",
]


class Record:
    """A read-only attribute view of one section of a result (a JSON object)."""

    def __init__(self, document):
        self._document = document

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return _wrap(self._document[name])
        except KeyError:
            raise AttributeError(f"no field {name!r}; fields: {sorted(self._document)}") from None

    def __getitem__(self, key):
        return _wrap(self._document[key])

    def __contains__(self, key):
        return key in self._document

    def __dir__(self):
        return sorted(self._document)

    def to_dict(self):
        """A copy of the section as plain Python values."""
        return _copy.deepcopy(self._document)

    def __repr__(self):
        return f"Record({self._document!r})"


def _wrap(value):
    return Record(value) if isinstance(value, dict) else value


class Result(Record):
    """A result: ``to_dict()`` equals the JSON the command-line program writes;
    series are numpy arrays (read-only views, no copies), other fields attributes."""

    def __init__(self, document, extra):
        super().__init__(document)
        self._extra = extra

    def __getattr__(self, name):
        if not name.startswith("_") and name in self._extra:
            return self._extra[name]
        return super().__getattr__(name)

    def __dir__(self):
        return sorted(set(self._document) | set(self._extra))

    def __repr__(self):
        return f"{type(self).__name__}(fields={sorted(self._document)}, series={sorted(self._extra)})"


class AnalysisResult(Result):
    """analyze(): D* (``equilibrium_dilution``), the spectrum, the assumption checks."""


class SimulationResult(Result):
    """simulate(): series t, y, y_ref, dilution, z1, z2, log_error, theta, feedforward
    (numpy), and metrics, validity, certificate, warnings as in the result JSON; with an
    uncertainty box ``robust`` (a dict, the result JSON's ``robust``: the closed loop on the
    box's plants) and ``robust_certificate`` (a dict, certify's ``robust``: their
    certificates of Theorem 1; not in ``to_dict()``)."""


class CertificateResult(Result):
    """certify(): the certificate of Theorem 1, the validity of y_ref, warnings."""


class TuningResult(Result):
    """tune(): the gains and certificates before and after (``tuning``)."""


class PlanResult(Result):
    """plan(): the reference JSON (to_dict), ``reference`` (a Reference) and ``report``."""


class PipelineResult(Result):
    """pipeline(): summary.json (to_dict), ``runs`` {plant: series}, ``files``, ``reference``."""


class SweepResult(Result):
    """sweep(): summary.json (to_dict: cases, design, parameters, by_status, metrics), and
    ``run``, ``resumed`` (case counts), ``seconds``, ``plants_built``, ``files`` (the paths
    written: cases.csv, summary.json, summary.md, figures), ``out_dir``. A base scenario
    with an uncertainty box certifies every case over it: the metrics robust_certified,
    robust_plants, robust_worst_rate and ``certified_over_box`` in to_dict()."""


class FitResult(Result):
    """fit(): the result JSON (to_dict: estimates, covariance, correlation, warnings, notes,
    fitted_model, ...), ``fitted_model`` (a Model), ``experiments`` (per log: numpy arrays t, D,
    y, fitted, residuals, used, curve_t, curve_y, band_low, band_high), ``estimates`` by name."""

    def __init__(self, document, extra):
        extra = dict(extra)
        extra["fitted_model"] = Model.from_dict(document["fitted_model"])
        super().__init__(document, extra)


class DesignResult(Result):
    """design_experiment(): times, equal_times (numpy), the predicted standard errors of both,
    log det F of both (to_dict), and the plan: plan_t, plan_D, plan_measure (numpy), plan_csv
    (the text design-experiment writes)."""


def _document(kind, value, name):
    if isinstance(value, kind):
        return value
    if isinstance(value, dict):
        return kind.from_dict(value)
    if isinstance(value, (str, _os.PathLike)):
        return kind.load(value)
    raise _input_error(name, repr(value)[:60],
                      f"must be a {kind.__name__}, a dict in its JSON format or a file name")


def _input_error(field, value, rule):
    error = InputError(f"{field} = {value}: {rule}")
    error.field, error.value, error.rule = field, value, rule
    return error


def analyze(model, initial_profile=None, *, make_compatible=False, spectrum_box=None):
    """Analyse a model (``yieldtrack analyze-model``): D* (LotkaSharpe), the mean age of k~,
    the spectrum 1 = int k~(a) e^{-s a} da in the box ``spectrum_box = (re_min, re_max,
    im_max)`` (default (-10, 1, 40)), the checks A1, A2, B1, B3 and, with an initial profile
    x0 (a formula in a, or a callable of ages), A3 and Pi(x0) (def_Pi).

    Raises InputError for a failed A1, A2, B1 or A3 (as the CLI's exit code 2)."""
    m = _document(Model, model, "model")
    return AnalysisResult(*_c._analyze(m, initial_profile, make_compatible, spectrum_box))


def simulate(scenario, *, plant=None, compare=False, samples=16, seed=1, proof_boxes=64):
    """Run the paper's controller (D_FF)-(D_CL) on the scenario's plant
    (``yieldtrack verify-tracking``): A3 and the validity class Y (ValidYref) are checked
    first; ``plant`` overrides simulation.plant ('characteristics', 'galerkin', 'upwind');
    ``compare`` also runs the characteristics and galerkin plants and reports the difference.
    The result carries the certificate of Theorem 1 like the CLI's result JSON;
    ``compute_seconds`` and ``compute_interval`` (start, end on the steady clock) time the
    C++ computation, which runs without the GIL (threads simulate in parallel).

    A scenario with ``uncertainty`` runs on the model as given, then on the box's vertices
    and ``samples`` interior plants drawn with ``seed`` (the controller unchanged, on
    ``plant``): ``result.robust`` is the result JSON's ``robust`` block (worst final error,
    latest settling time, harvest range, ... as ``verify-tracking --samples --seed`` writes
    it) and ``result.robust_certificate`` the certificates of those plants (``robust`` of
    ``certify``, with its proof of the rate over the whole box: ``proof_boxes``). The runs
    are a sample of the box, not a proof for it."""
    s = _document(Scenario, scenario, "scenario")
    return SimulationResult(*_c._simulate(s, plant, compare, samples, seed, proof_boxes))


def certify(scenario, *, check_simulation=False, series=False, samples=16, seed=1,
            proof_boxes=64, **options):
    """The certificate of Theorem 1 (``yieldtrack certify``): the guaranteed rate L(y_ref)
    (def_L(yref)), its supremum min(beta1, sigma_max, mu1), the binding term, the analysis
    parameters and the rate/overshoot trade-off. ``options``: target_fraction (0.9),
    overshoot_cap (log10), overshoot_deviation (0.1), sigma, M, alpha1, alpha2 (1).
    ``check_simulation`` checks V along a run on the exact plant (``series``: the V series).
    A scenario with ``uncertainty`` is also certified on the box's vertices and ``samples``
    interior plants drawn with ``seed`` (``robust`` in ``to_dict()``); when they are all
    certified, a rate is proven for every plant of the box with at most ``proof_boxes``
    sub-boxes (``robust["proof"]``; 0: not tried), as ``certify --proof-boxes``."""
    s = _document(Scenario, scenario, "scenario")
    return CertificateResult(*_c._certify(s, check_simulation, series, samples, seed,
                                          proof_boxes, **options))


def tune(scenario, *, objective="guaranteed", gamma_range=None, l1_range=None, l2_range=None,
         max_evaluations=None, supremum=False, progress=None):
    """Tune the gains (gamma, l1, l2) within ranges (``yieldtrack tune``): maximise the
    guaranteed rate L of Theorem 1 ('guaranteed') or minimise int ln(y/y_ref)^2 dt on the
    exact plant ('simulated'). ``progress``: a callable receiving one line per few evaluations."""
    s = _document(Scenario, scenario, "scenario")
    return TuningResult(*_c._tune(s, objective, gamma_range, l1_range, l2_range,
                                  max_evaluations, supremum, progress))


def plan(plan, *, samples=201, max_iterations=500, tolerance=1e-9):
    """Plan an optimal yield reference with Ipopt (``yieldtrack plan-reference``): ln y_ref
    a B-spline, inside the validity class Y (ValidYref) for every t >= 0. Raises InputError
    for an infeasible request (naming the nearest feasible one), NumericalError when Ipopt
    fails. ``to_dict()`` is the reference JSON with ``samples`` samples. The objective's
    ``weight`` w(t) (harvest, yield) and ``demand`` d(t) may be callables of a numpy array
    of times, sampled once: a periodic plan's on the period (then repeated), a
    transition's on [0, horizon] (held beyond)."""
    p = _document(Plan, plan, "plan")
    return PlanResult(*_c._plan(p, samples, max_iterations, tolerance))


def pipeline(pipeline, out_dir, *, csv=False, progress=None):
    """Plan, verify on the Galerkin and exact plants, certify, and write reference.json,
    result.json, certificate.json, summary.md, summary.json and the SVG figures into
    ``out_dir`` (``yieldtrack pipeline``). ``to_dict()`` is summary.json."""
    p = _document(Pipeline, pipeline, "pipeline")
    return PipelineResult(*_c._pipeline(p, out_dir, csv, progress))


def sweep(sweep, out_dir, *, threads=1, on_case=None, progress=None, resume=False,
          figures=True, allow_many_cases=False):
    """Run a design study (``yieldtrack sweep``): every case of a grid, Monte Carlo or Latin
    hypercube design over parameters of a base scenario or pipeline, on ``threads`` C++
    threads without the GIL; writes cases.csv, summary.json, summary.md, SVG figures and
    the journal (journal.sqlite) into ``out_dir``, as the command does.

    ``sweep``: a Sweep, a dict in the sweep JSON format or a file name. Each case is the
    base with the case's values at the parameters' JSON paths; a gain or reference study
    shares one plant h(t) among its cases (the input factors out). A base scenario with an
    ``uncertainty`` box: each case is also certified on the box's plants (the sweep's
    ``box_sample``: samples, seed), as ``certify`` does on the case (metrics
    robust_certified, robust_plants, robust_worst_rate); a varied constant of the box is an
    InputError naming it.

    ``on_case(case)`` is called once per finished case, in the order cases finish, on the
    calling thread with the GIL held, with a dict ``{"case": index, "values": {path:
    value}, "status": "ok" | "input_error" | "numerical_error", "message": str, "metrics":
    {name: value}}`` (the row of cases.csv). ``progress(p)`` receives ``{"done", "total",
    "seconds", "eta_seconds"}`` after each batch. An exception raised by either stops the
    sweep: the running cases finish, no summary files are written, the exception reaches
    the caller; the journal keeps the finished cases, so ``resume=True`` continues.
    Ctrl-C (KeyboardInterrupt, checked after each batch of cases) stops it the same way.

    ``resume``: run only the cases missing from the journal in ``out_dir``. ``figures``:
    write the SVG figures. More than 100000 cases need ``allow_many_cases=True``.
    Returns a SweepResult whose ``to_dict()`` is summary.json."""
    s = _document(Sweep, sweep, "sweep")
    return SweepResult(*_c._sweep(s, out_dir, threads, resume, figures, on_case, progress,
                                  allow_many_cases))


def _inline_logs(spec):
    """A copy of a fit's dict whose inline logs hold lists, NaN in y as None (not measured)."""
    import math

    def log(entry):
        if not isinstance(entry, dict) or "t" not in entry:
            return entry
        entry = dict(entry)
        for key in ("t", "D", "y"):
            if key in entry and hasattr(entry[key], "__iter__") and not isinstance(entry[key], str):
                entry[key] = [float(v) for v in entry[key]]
        if isinstance(entry.get("y"), list):
            entry["y"] = [None if math.isnan(v) else v for v in entry["y"]]
        return entry

    spec = dict(spec)
    data = spec.get("data")
    spec["data"] = [log(e) for e in data] if isinstance(data, (list, tuple)) else log(data)
    return spec


def fit(spec, *, base_dir=None):
    """Estimate a model's constants from reactor logs (``yieldtrack fit``): bounded least squares
    on the exact plant's free output, standard errors, interval_95 and profile_interval_95,
    correlations, and what the data cannot tell (``warnings``, ``notes``).

    ``spec``: a dict in the FIT.json format or a file name. A log may be given inline as
    ``{"t": ..., "D": ..., "y": ...}`` with numpy arrays (NaN in y: not measured); relative
    file names resolve against ``base_dir`` (default: the current folder) or the file's folder.
    ``to_dict()`` is the result JSON; ``result.fitted_model`` is a Model."""
    if isinstance(spec, dict):
        spec = _inline_logs(spec)
    return FitResult(*_c._fit(spec, base_dir))


def design_experiment(spec, *, base_dir=None):
    """D-optimal sampling times (``yieldtrack design-experiment``): maximise log det of the
    Fisher information for the names to estimate; the predicted standard errors against equally
    spaced samples. ``spec``: a dict in the EXPERIMENT.json format or a file name."""
    return DesignResult(*_c._design_experiment(spec, base_dir))
