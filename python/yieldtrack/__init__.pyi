# Type stubs of the yieldtrack package (see docs/python.md).
import os
from typing import Any, Callable, Mapping, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

Path = Union[str, os.PathLike]
AgeCallable = Callable[[npt.NDArray[np.float64]], npt.ArrayLike]
# y(t), y'(t), w(t), d(t): called with a numpy array of times, sampled once.
TimeCallable = Callable[[npt.NDArray[np.float64]], npt.ArrayLike]
Times = Union[float, npt.ArrayLike]

class InputError(ValueError):
    """Bad input: `field` (JSON path or option), `value` (as text), `rule`."""
    field: str
    value: str
    rule: str

class NumericalError(RuntimeError):
    """A computation that should have worked did not."""

class _Document:
    source: str
    def to_dict(self) -> dict: ...

class Model(_Document):
    """mu(a), k(a), p(a) on [0, A], dilution bounds [D_min, D_max] (model JSON)."""
    @staticmethod
    def from_dict(document: Mapping[str, Any], base_dir: Optional[Path] = ...) -> Model: ...
    @staticmethod
    def load(path: Path) -> Model: ...

class Scenario(_Document):
    """model, plant_model, initial_profile x0, reference, controller, simulation."""
    @staticmethod
    def from_dict(document: Mapping[str, Any], base_dir: Optional[Path] = ...) -> Scenario: ...
    @staticmethod
    def load(path: Path) -> Scenario: ...

class Plan(_Document):
    """A reference-planning request (plan JSON)."""
    @staticmethod
    def from_dict(document: Mapping[str, Any], base_dir: Optional[Path] = ...) -> Plan: ...
    @staticmethod
    def load(path: Path) -> Plan: ...

class Pipeline(_Document):
    """plan, initial_profile, controller, simulation, plants, certificate (pipeline JSON)."""
    @staticmethod
    def from_dict(document: Mapping[str, Any], base_dir: Optional[Path] = ...) -> Pipeline: ...
    @staticmethod
    def load(path: Path) -> Pipeline: ...

class Sweep(_Document):
    """A design study (sweep JSON): base scenario or pipeline, vary, design, samples, seed,
    certify. The base holds formulas, not callables (its cases are built from JSON)."""
    @staticmethod
    def from_dict(document: Mapping[str, Any], base_dir: Optional[Path] = ...) -> Sweep: ...
    @staticmethod
    def load(path: Path) -> Sweep: ...

class Reference:
    """y_ref(t) > 0 for t >= 0; value/derivative/log_derivative are vectorised.
    A formula reference's y and derivative may be TimeCallables (sampled once)."""
    type: str
    @staticmethod
    def from_dict(reference: Mapping[str, Any], base_dir: Optional[Path] = ...) -> Reference: ...
    @staticmethod
    def load(path: Path) -> Reference: ...
    @overload
    def value(self, t: float) -> float: ...
    @overload
    def value(self, t: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    @overload
    def derivative(self, t: float) -> float: ...
    @overload
    def derivative(self, t: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    @overload
    def log_derivative(self, t: float) -> float: ...
    @overload
    def log_derivative(self, t: npt.ArrayLike) -> npt.NDArray[np.float64]: ...

class Plant:
    """h(t) = e^{-D* t} <p, u[t]>: y(t) = exp(-int_0^t (D - D*)) h(t) for any input D."""
    name: str
    scaling_dilution: float
    horizon: float
    @staticmethod
    def from_scenario(scenario: Scenario, plant: Optional[str] = ...) -> Plant: ...
    @overload
    def free_output(self, t: float) -> float: ...
    @overload
    def free_output(self, t: npt.ArrayLike) -> npt.NDArray[np.float64]: ...

class Record:
    """Attribute view of a JSON section."""
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, key: str) -> Any: ...
    def to_dict(self) -> dict: ...

class Result(Record): ...

class AnalysisResult(Result):
    equilibrium_dilution: float
    spectrum: list
    assumptions: Record

class SimulationResult(Result):
    t: npt.NDArray[np.float64]
    y: npt.NDArray[np.float64]
    y_ref: npt.NDArray[np.float64]
    dilution: npt.NDArray[np.float64]
    z1: npt.NDArray[np.float64]
    z2: npt.NDArray[np.float64]
    log_error: npt.NDArray[np.float64]
    theta: npt.NDArray[np.float64]
    feedforward: npt.NDArray[np.float64]
    compute_seconds: float
    compute_interval: tuple[float, float]  # (start, end) on the steady clock
    metrics: Record
    validity: Record
    certificate: Record
    # with an uncertainty box: verify-tracking's "robust" block (also in to_dict()) and
    # certify's "robust" block (not in to_dict())
    robust: dict[str, Any]
    robust_certificate: dict[str, Any]

class CertificateResult(Result):
    certificate: Record
    validity: Record

class TuningResult(Result):
    tuning: Record

class PlanResult(Result):
    reference: Reference
    report: str
    samples: Record

class PipelineResult(Result):
    runs: dict
    files: list
    reference: Reference

class SweepResult(Result):
    """summary.json as to_dict(); cases, design, parameters, by_status, metrics."""
    cases: int
    by_status: Record
    metrics: Record
    run: int
    resumed: int
    seconds: float
    ranks: int
    plants_built: int
    files: list[str]
    out_dir: str

# The case given to sweep()'s on_case: {"case": int, "values": {path: value},
# "status": "ok" | "input_error" | "numerical_error", "message": str, "metrics": {name: value}}
SweepCase = dict[str, Any]
# progress of sweep(): {"done": int, "total": int, "seconds": float, "eta_seconds": float}
SweepProgress = dict[str, Any]

ModelLike = Union[Model, Mapping[str, Any], Path]
ScenarioLike = Union[Scenario, Mapping[str, Any], Path]

def analyze(model: ModelLike, initial_profile: Union[None, str, AgeCallable] = ..., *,
            make_compatible: bool = ..., spectrum_box: Optional[Sequence[float]] = ...) -> AnalysisResult: ...
def simulate(scenario: ScenarioLike, *, plant: Optional[str] = ..., compare: bool = ...,
             samples: int = ..., seed: int = ..., proof_boxes: int = ...) -> SimulationResult: ...
def certify(scenario: ScenarioLike, *, check_simulation: bool = ..., series: bool = ...,
            samples: int = ..., seed: int = ..., proof_boxes: int = ...,
            target_fraction: float = ..., overshoot_cap: Optional[float] = ...,
            overshoot_deviation: float = ..., sigma: Optional[float] = ..., M: Optional[float] = ...,
            alpha1: Optional[float] = ..., alpha2: float = ...) -> CertificateResult: ...
def tune(scenario: ScenarioLike, *, objective: str = ..., gamma_range: Optional[Sequence[float]] = ...,
         l1_range: Optional[Sequence[float]] = ..., l2_range: Optional[Sequence[float]] = ...,
         max_evaluations: Optional[int] = ..., supremum: bool = ...,
         progress: Optional[Callable[[str], None]] = ...) -> TuningResult: ...
def plan(plan: Union[Plan, Mapping[str, Any], Path], *, samples: int = ..., max_iterations: int = ...,
         tolerance: float = ...) -> PlanResult: ...
def pipeline(pipeline: Union[Pipeline, Mapping[str, Any], Path], out_dir: Path, *, csv: bool = ...,
             progress: Optional[Callable[[str], None]] = ...) -> PipelineResult: ...
def sweep(sweep: Union[Sweep, Mapping[str, Any], Path], out_dir: Path, *, threads: int = ...,
          on_case: Optional[Callable[[SweepCase], None]] = ...,
          progress: Optional[Callable[[SweepProgress], None]] = ..., resume: bool = ...,
          figures: bool = ..., allow_many_cases: bool = ...) -> SweepResult: ...

class FitResult(Result):
    fitted_model: Model
    experiments: list[dict[str, Any]]

class DesignResult(Result):
    times: npt.NDArray[np.float64]
    equal_times: npt.NDArray[np.float64]
    plan_t: npt.NDArray[np.float64]
    plan_D: npt.NDArray[np.float64]
    plan_measure: npt.NDArray[np.bool_]
    plan_csv: str

def fit(spec: Union[Mapping[str, Any], Path], *, base_dir: Optional[Path] = ...) -> FitResult: ...
def design_experiment(spec: Union[Mapping[str, Any], Path], *,
                      base_dir: Optional[Path] = ...) -> DesignResult: ...
