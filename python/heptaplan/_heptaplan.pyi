"""Type stubs of heptaplan._heptaplan (the pybind11 module); import its names from heptaplan."""

import enum
import os
from typing import Any, Iterable, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Vector = npt.NDArray[np.float64]
PathLike = Union[str, os.PathLike[str]]

class Optimizer(enum.StrEnum):
    paper_ga = "paper-ga"
    cmaes = "cmaes"
    sade = "sade"
    de = "de"
    pso = "pso"
    structured = "structured"

class DurationSearch(enum.StrEnum):
    ga = "ga"
    exact = "exact"

class Objective(enum.StrEnum):
    length = "length"
    time = "time"

class PathFamily(enum.StrEnum):
    auto = "auto"
    single = "single"
    pieces = "pieces"

class Status(enum.StrEnum):
    success = "success"
    no_collision_free_path = "no_collision_free_path"
    no_feasible_duration = "no_feasible_duration"

class Elbow(enum.StrEnum):
    up = "up"
    down = "down"

class SceneError(ValueError): ...
class ResultError(ValueError): ...

# Plain data: fields by position (in _fields order) or keyword; a nested field takes a dict.

class Circle:
    _fields: tuple[str, ...]
    center: Vector  # set from any [x, y]
    radius: float
    def __init__(self, center: ArrayLike = ..., radius: float = ...) -> None: ...

class Polygon:
    _fields: tuple[str, ...]
    vertices: Vector  # shape (n, 2)
    def __init__(self, vertices: ArrayLike = ...) -> None: ...

class Link:
    _fields: tuple[str, ...]
    length: float
    mass: float
    max_velocity: float
    max_acceleration: float
    max_jerk: float
    max_torque: float
    com: float
    inertia: float
    joint_min: float
    joint_max: float
    radius: float
    def __init__(self, length: float = ..., mass: float = ..., max_velocity: float = ...,
                 max_acceleration: float = ..., max_jerk: float = ..., max_torque: float = ..., com: float = ...,
                 inertia: float = ..., joint_min: float = ..., joint_max: float = ..., radius: float = ...) -> None: ...

class Robot:
    _fields: tuple[str, ...]
    base: Vector
    gravity: Vector
    links: tuple[Link, ...]  # a copy; assign a list of Link or dicts to change it
    @property
    def dof(self) -> int: ...
    def __init__(self, base: ArrayLike = ..., gravity: ArrayLike = ...,
                 links: Iterable[Link | Mapping[str, Any]] = ...) -> None: ...

class World:
    _fields: tuple[str, ...]
    polygons: tuple[Polygon, ...]
    circles: tuple[Circle, ...]
    def __init__(self, polygons: Iterable[Polygon | ArrayLike | Mapping[str, Any]] = ...,
                 circles: Iterable[Circle | Mapping[str, Any]] = ...) -> None: ...
    def empty(self) -> bool: ...

class Problem:
    _fields: tuple[str, ...]
    name: str
    robot: Robot
    world: World
    start: Vector
    goal: Vector
    via: tuple[Vector, ...]  # set from any list of configurations
    def __init__(self, name: str = ..., robot: Robot | Mapping[str, Any] = ..., world: World | Mapping[str, Any] = ...,
                 start: ArrayLike = ..., goal: ArrayLike = ..., via: Iterable[ArrayLike] = ...) -> None: ...
    def check(self) -> None: ...

class GeneticOptions:
    _fields: tuple[str, ...]
    population: int
    mutation_rate: float
    selection_rate: float
    def __init__(self, population: int = ..., mutation_rate: float = ..., selection_rate: float = ...) -> None: ...

class PathOptions:
    _fields: tuple[str, ...]
    family: PathFamily  # set from a PathFamily or its name
    optimizer: Optimizer  # set from an Optimizer or its name
    generations: int
    coefficients: tuple[float, float]
    evaluations: int
    population: int
    lanes: int
    min_clearance: float
    def __init__(self, family: PathFamily | str = ..., optimizer: Optimizer | str = ..., generations: int = ...,
                 coefficients: Sequence[float] = ..., evaluations: int = ..., population: int = ...,
                 lanes: int = ..., min_clearance: float = ...) -> None: ...

class DurationOptions:
    _fields: tuple[str, ...]
    search: DurationSearch
    generations: int
    range: tuple[float, float]
    torque_weight: float
    def __init__(self, search: DurationSearch | str = ..., generations: int = ..., range: Sequence[float] = ...,
                 torque_weight: float = ...) -> None: ...

class Options:
    _fields: tuple[str, ...]
    seed: int
    samples: int
    time_limit: float
    objective: Objective
    ga: GeneticOptions
    path: PathOptions
    duration: DurationOptions
    def __init__(self, seed: int = ..., samples: int = ..., time_limit: float = ..., objective: Objective | str = ...,
                 ga: GeneticOptions | Mapping[str, Any] = ..., path: PathOptions | Mapping[str, Any] = ...,
                 duration: DurationOptions | Mapping[str, Any] = ...) -> None: ...

class Scene:
    _fields: tuple[str, ...]
    problem: Problem
    options: Options
    def __init__(self, problem: Problem | Mapping[str, Any] = ..., options: Options | Mapping[str, Any] = ...) -> None: ...

class PathPiece:
    def __init__(self, begin: float, end: float, coefficients: ArrayLike) -> None: ...
    @property
    def begin(self) -> float: ...
    @property
    def end(self) -> float: ...
    @property
    def coefficients(self) -> Vector: ...  # shape (dof, 8), powers of the piece's own u

class JointPath:
    def __init__(self, coefficients: ArrayLike) -> None: ...
    @staticmethod
    def from_genes(start: ArrayLike, goal: ArrayLike, genes: ArrayLike) -> JointPath: ...
    @staticmethod
    def from_pieces(pieces: Sequence[PathPiece]) -> JointPath: ...  # ValueError unless a C3 tiling of [0, 1]
    @property
    def joints(self) -> Vector: ...  # shape (dof, 8); ValueError for a piecewise path
    @property
    def dof(self) -> int: ...
    @property
    def pieces(self) -> list[PathPiece]: ...
    @property
    def piecewise(self) -> bool: ...
    @property
    def knots(self) -> Vector: ...  # r where pieces meet
    def value(self, joint: int, r: float, derivative: int = 0) -> float: ...
    def evaluate(self, r: ArrayLike, derivative: int = 0) -> Vector: ...  # shape r.shape + (dof,)
    def peak(self, joint: int, derivative: int) -> float: ...
    def range(self, joint: int) -> tuple[float, float]: ...

class State:
    @property
    def time(self) -> float: ...
    @property
    def angle(self) -> Vector: ...
    @property
    def velocity(self) -> Vector: ...
    @property
    def acceleration(self) -> Vector: ...
    @property
    def jerk(self) -> Vector: ...
    @property
    def torque(self) -> Vector: ...
    @property
    def tip(self) -> Vector: ...

class Samples:
    """time: t.shape; angle .. torque: t.shape + (dof,); tip: t.shape + (2,)."""
    @property
    def time(self) -> Vector: ...
    @property
    def angle(self) -> Vector: ...
    @property
    def velocity(self) -> Vector: ...
    @property
    def acceleration(self) -> Vector: ...
    @property
    def jerk(self) -> Vector: ...
    @property
    def torque(self) -> Vector: ...
    @property
    def tip(self) -> Vector: ...

class Trajectory:
    def __init__(self, robot: Robot, path: JointPath, duration: float) -> None: ...
    @property
    def robot(self) -> Robot: ...
    @property
    def path(self) -> JointPath: ...
    @property
    def duration(self) -> float: ...
    @property
    def dof(self) -> int: ...
    def state(self, t: float) -> State: ...
    def sample(self, t: ArrayLike) -> Samples: ...

class Individual:
    @property
    def genes(self) -> Vector: ...
    @property
    def fitness(self) -> float: ...
    @property
    def generation(self) -> int: ...

class Peaks:
    @property
    def velocity(self) -> Vector: ...
    @property
    def acceleration(self) -> Vector: ...
    @property
    def jerk(self) -> Vector: ...
    @property
    def torque(self) -> Vector: ...

class PathReport:
    path: JointPath | None
    fitness: float
    joint_distance: Vector
    history: Vector
    history_unit: str
    escape_evaluations: int | None
    escape: Individual | None
    evolved: Individual | None
    evaluations: int
    rejected: int
    restarts: int
    samples_added: int
    violation: float | None
    family: PathFamily
    single_evaluations: int
    single_cut_short: bool
    waypoint_failure: str
    obstruction: Obstruction | None
    escape_generation: int | None

class Contact:
    link: int
    obstacle: int
    circle: bool
    depth: float
    r: float

class JointExcursion:
    joint: int
    excess: float
    above: bool
    r: float

class Obstruction:
    closest: JointPath | None
    contacts: list[Contact]
    excursions: list[JointExcursion]
    advice: list[str]

class DurationReport:
    fitness: float
    peak: Peaks | None
    feasible: tuple[float, float]
    binding: str
    torque_points_added: int
    history: Vector
    escape: Individual | None
    evolved: Individual | None

class Certificates:
    clearance: float | None
    intervals: int
    torque: bool

class Timings:
    path_seconds: float
    duration_seconds: float
    total_seconds: float

class Result:
    @property
    def problem(self) -> str: ...
    @property
    def status(self) -> Status: ...
    @property
    def success(self) -> bool: ...
    @property
    def options(self) -> Options: ...
    @property
    def trajectory(self) -> Trajectory | None: ...
    @property
    def path(self) -> PathReport: ...
    @property
    def duration(self) -> DurationReport: ...
    @property
    def certificates(self) -> Certificates: ...
    @property
    def timing(self) -> Timings: ...
    @property
    def time_limit_reached(self) -> bool: ...
    def to_json(self) -> str: ...
    @staticmethod
    def from_json(text: str, problem: Problem, source: str = "result.json") -> Result: ...

class Check:
    name: str
    measured: float
    limit: float
    relation: str
    passed: bool
    detail: str

class Verification:
    checks: list[Check]
    passed: bool

def plan(problem: Problem, options: Options | None = None, seed: int | None = None) -> Result: ...
def verify(problem: Problem, result: Result) -> Verification: ...
def load_scene(path: PathLike) -> Scene: ...
def parse_scene(text: str, source: str = "<string>") -> Scene: ...
def to_json(result: Result) -> str: ...
def from_json(text: str, problem: Problem, source: str = "result.json") -> Result: ...
def read_result(path: PathLike, problem: Problem) -> Result: ...
def trajectory_csv(trajectory: Trajectory, rows: int = 1001) -> str: ...
def write_outputs(folder: PathLike, result: Result) -> None: ...
def settings_text(options: Options) -> list[tuple[str, str]]: ...
def write_report(folder: PathLike, problem: Problem, result: Result, png: bool = False) -> list[os.PathLike[str]]: ...
def report_html(problem: Problem, result: Result) -> str: ...
def study_csv_header(dof: int) -> str: ...
def study_csv_row(seed: int, result: Result) -> str: ...
def study_table(runs: Iterable[tuple[int, Result]]) -> str: ...
def study_svg(runs: Iterable[tuple[int, Result]]) -> str: ...
def joint_positions(robot: Robot, theta: ArrayLike) -> Vector: ...  # shape (..., dof + 1, 2)
def inverse_kinematics(robot: Robot, position: ArrayLike, orientation: float,
                       elbow: Elbow | str = ...) -> list[float] | None: ...
def arm_clearance(robot: Robot, world: World, theta: ArrayLike) -> float: ...
def link_clearances(robot: Robot, world: World, theta: ArrayLike) -> Vector: ...
def arm_collides(robot: Robot, world: World, theta: ArrayLike) -> bool: ...
def polygon_defect(polygon: Polygon) -> str | None: ...
