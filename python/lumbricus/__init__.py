"""lumbricus: dynamics of an earthworm-inspired multi-mode underwater robot.

Python bindings of the header-only C++ library: whole simulations, sweeps and loops run in
C++ (with the GIL released) and come back as numpy arrays.

    import lumbricus as lb
    model = lb.Model("surge-yaw", lb.presets.fang2021())
    run = lb.simulate(model, [10, -5, 0, 0], duration=60, dt=0.01)
    run.t, run.x, run.y, run.states          # numpy arrays, the maneuver CSV's columns

Units SI throughout; positions global (NED: x north, y east, z down) [m], angles [rad], body
velocities [m/s, rad/s], thrust F_L, F_R, F_F, F_B [N]. Errors: lumbricus.InvalidParameter
(a ValueError; .parameter names the parameter) and lumbricus.SimulationError (.time).
"""

import inspect as _inspect

import numpy as _np

from . import _core
from ._core import (
    Gait,
    GaitKinematics,
    IdentificationResult,
    InvalidParameter,
    Model,
    PipeCrawler,
    RealtimeLoop,
    RealtimeReport,
    SimulationError,
    SteadyTrial,
    TickSummary,
    TrimResult,
    Vehicle,
    circle_trial,
    circle_trial_rate,
    forward_trial,
    linspace,
    model_names,
    sinking_trial,
    stepper_names,
)
from . import presets

__all__ = [
    "AutopilotResult", "COLUMNS", "CSV_HEADER", "Gait", "GaitKinematics", "IdentificationResult",
    "InvalidParameter", "Model", "PipeCrawler", "REFERENCE_COLUMNS", "RealtimeLoop",
    "RealtimeReport", "Result", "SimulationError", "SteadyTrial", "THRUST_COLUMNS", "TickSummary",
    "TransitionResult", "TrimResult", "TurningMap", "Vehicle", "autopilot", "circle_trial",
    "circle_trial_rate", "coupled_force_speeds", "fang2021_gait", "forward_trial",
    "identify_damping", "linspace", "model_names", "presets", "simulate", "simulate_sampled",
    "sinking_trial", "stepper_names", "transition", "trim", "trim_sweep", "turning_map",
]

#: The paper's in-pipe numbers (gait (1, 1, 1), stroke, pipe, Table 1).
fang2021_gait = _core._fang2021_gait

#: The columns of Result.states: the maneuver CSV's columns after t (absent DOFs 0).
COLUMNS = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r")
#: The maneuver tool's CSV header.
CSV_HEADER = "t," + ",".join(COLUMNS)


def _invalid(parameter, rule):
    e = InvalidParameter(f"{parameter}: {rule}")
    e.parameter = parameter
    return e


def _as_model(model):
    return Model(model) if isinstance(model, str) else model


def _as_thrust(thrust):
    """A callable f(t) becomes f(t, x); other thrusts pass unchanged."""
    if not callable(thrust):
        return thrust
    try:
        params = [p for p in _inspect.signature(thrust).parameters.values()
                  if p.default is p.empty and p.kind in (p.POSITIONAL_ONLY,
                                                         p.POSITIONAL_OR_KEYWORD)]
        takes_state = len(params) >= 2 or any(
            p.kind == p.VAR_POSITIONAL for p in _inspect.signature(thrust).parameters.values())
    except (TypeError, ValueError):  # builtins without a signature: assume f(t, x)
        takes_state = True
    return thrust if takes_state else (lambda t, x: thrust(t))


def trim(model, thrust, **options):
    return _core.trim(_as_model(model), thrust, **options)


def trim_sweep(model, forces, threads=0, **options):
    return _core.trim_sweep(_as_model(model), _np.asarray(forces, dtype=float), threads,
                            **options)


def identify_damping(prior, trials, coefficients, **options):
    return _core.identify_damping(_as_model(prior), trials, coefficients, **options)


for _f in (trim, trim_sweep, identify_damping):
    _f.__doc__ = getattr(_core, _f.__name__).__doc__ + "\n\nmodel: a Model or a model name."


#: The thrust columns of an actuated, sampled or autopilot run [N].
THRUST_COLUMNS = ("F_L", "F_R", "F_F", "F_B")
#: The set-point columns of an autopilot run [rad, m, m/s].
REFERENCE_COLUMNS = ("psi_ref", "z_ref", "u_ref")


class Result:
    """One simulated run: observation times and states as numpy arrays.

    t        (n,) float64, observation times [s] (t0, t0 + dt, ..., t0 + duration)
    states   (n, 12) float64, the columns COLUMNS = x y z phi theta psi (global pose, m and
             rad) u v w p q r (body velocity, m/s and rad/s), absent DOFs 0: the maneuver
             tool's CSV without its t column
    columns  COLUMNS
    model_states  (n, len(state_names)) float64, the model's own state (e.g. the quaternion
             qw qx qy qz of six-dof-quat; with actuators also their states F_0..F_3 [N] or
             n_0..n_3 [rev/s]); its names in state_names
    thrust   (n, 4) float64 F_L F_R F_F F_B [N] (THRUST_COLUMNS) or None: with actuators the
             delivered thrust, in a sampled or autopilot run the held controller output
    steps, rejected  accepted / rejected steps; samples (sampled runs: controller calls);
             final_time [s]

    run["x"], run.x: one column (also "t", "F_L".."F_B" and the model's state names, e.g.
    run["qw"]).
    """

    def __init__(self, model, raw):
        self.model = model.name
        self.t = raw["t"]
        self.states = raw["columns"]
        self.columns = COLUMNS
        self.model_states = raw["states"]
        self.state_names = tuple(raw["state_names"])
        self.thrust = raw.get("thrust")
        self.steps = raw["steps"]
        self.rejected = raw["rejected"]
        self.samples = raw["samples"]
        self.final_time = raw["final_time"]

    def __len__(self):
        return self.t.shape[0]

    def _names(self):
        extra = THRUST_COLUMNS if self.__dict__.get("thrust") is not None else ()
        return ("t",) + COLUMNS + extra

    def __getitem__(self, name):
        if name == "t":
            return self.t
        if name in COLUMNS:
            return self.states[:, COLUMNS.index(name)]
        if name in THRUST_COLUMNS and self.thrust is not None:
            return self.thrust[:, THRUST_COLUMNS.index(name)]
        if name in self.state_names:
            return self.model_states[:, self.state_names.index(name)]
        raise KeyError(f"{name!r}: not a column ({', '.join(self._names())}) or a state "
                       f"name ({', '.join(self.state_names)})")

    def __getattr__(self, name):
        # Only for column and state names (never for the attributes set in __init__).
        if (name in COLUMNS or name in THRUST_COLUMNS
                or name in self.__dict__.get("state_names", ())):
            return self[name]
        raise AttributeError(f"Result has no attribute or column {name!r}")

    def to_csv(self, path):
        """Writes the maneuver tool's CSV (t,x,...,r, %.10g, then F_L,F_R,F_F,F_B for a run
        with actuators): byte for byte what `maneuver --csv` writes for the same run."""
        header = CSV_HEADER + ("," + ",".join(THRUST_COLUMNS) if self.thrust is not None else "")
        rows = self.states if self.thrust is None else _np.hstack([self.states, self.thrust])
        with open(path, "w") as f:
            f.write(header + "\n")
            for t, row in zip(self.t.tolist(), rows.tolist()):
                f.write("%.10g" % t + "".join(",%.10g" % (v + 0.0) for v in row) + "\n")

    def __repr__(self):
        return f"Result(model={self.model!r}, n={len(self)}, final_time={self.final_time})"


class AutopilotResult(Result):
    """An autopilot run (lumbricus.autopilot): a Result sampled at every controller sample,
    whose u..r columns are the body velocity relative to the water (the state's, as the
    autopilot tool's CSV), thrust the propeller forces F_L..F_B [N] of each sample, and

    references  (n, 3) float64 psi_ref [rad], z_ref [m], u_ref [m/s]: the set-points
                (REFERENCE_COLUMNS; run["psi_ref"] etc.)
    """

    def __init__(self, model, raw):
        super().__init__(model, raw)
        self.references = raw["references"]

    def __getitem__(self, name):
        if name in REFERENCE_COLUMNS:
            return self.references[:, REFERENCE_COLUMNS.index(name)]
        return super().__getitem__(name)

    def __getattr__(self, name):
        if name in REFERENCE_COLUMNS:
            return self[name]
        return super().__getattr__(name)

    def to_csv(self, path):
        """Writes the autopilot tool's CSV (t,x,..,r,F_L,F_R,F_F,F_B,psi_ref,z_ref,u_ref, 10
        significant digits): byte for byte what `autopilot --csv` writes for the same run."""
        header = ",".join(("t",) + COLUMNS + THRUST_COLUMNS + REFERENCE_COLUMNS)
        rows = _np.hstack([self.t[:, None], self.states, self.thrust, self.references])
        with open(path, "w") as f:
            f.write(header + "\n")
            for row in rows.tolist():
                f.write(",".join("%.10g" % (v + 0.0) for v in row) + "\n")


def _initial_state(model, x0, eta0, nu0):
    if x0 is None:
        return model.make_state(eta0, nu0)
    if eta0 is not None or nu0 is not None:
        raise _invalid("x0", "give either x0 or eta0/nu0, not both")
    return x0


def simulate(model, thrust, duration, dt=0.01, *, stepper="rk4", rtol=1e-6, atol=1e-9,
             x0=None, eta0=None, nu0=None, t0=0.0, thrust_times=None, initial_step=0.0,
             max_rejections=500, normalize_tolerance=1e-12, actuators="ideal",
             time_constant=None, max_thrust=None):
    """Integrates a model from t0 to t0 + duration [s], observing every dt [s] (simulate()).

    model     a Model, or a model name (then on the fang2021 preset)
    thrust    F_L, F_R, F_F, F_B [N] as
              - 4 numbers: constant (C++ speed, GIL released);
              - an (m, 4) array over time: rows at thrust_times [s] (default t0 + k dt),
                linearly interpolated (numpy.interp's formula), held beyond the ends (C++ speed);
              - a callable f(t) or f(t, x) returning 4 forces (x: the model state as a numpy
                array). Called from C++ for every derivative evaluation with the GIL: slow
                (~1-2 us per call), use it for feedback that cannot be tabulated (a controller
                with a state, sampled at a fixed rate, belongs in simulate_sampled).
    stepper   one of stepper_names: rk4 (fixed step dt), dopri5 (MATLAB's ode45 pair, dense
              output), cash-karp, fehlberg78, bulirsch-stoer (adaptive, rtol / atol; dt is
              then the output interval)
    x0        initial model state; or eta0 (pose x y z phi theta psi, global frame, m and
              rad) and nu0 (body-frame velocity u v w p q r, m/s and rad/s), default rest at
              the origin
    initial_step, max_rejections, normalize_tolerance: SimulationOptions
    actuators the actuator dynamics, as `maneuver --actuators` (models/actuated_model.hpp with
              presets/fang2021_actuators.hpp):
              - "ideal" (default): thrust as commanded, instantly (clamped to +-max_thrust
                when given);
              - "lag": each delivered thrust F_i [N] a first-order lag of the commanded one
                (time constant, |F_i| <= max_thrust, default 13.5 N);
              - "propeller": propellers and motors, the commanded thrust turned into rotor
                speeds [rev/s] by the static curve at zero inflow (motor time constant,
                n_max giving max_thrust ahead at zero inflow, default 35 rev/s).
              With lag or propeller: stepper rk4 or dopri5; the state gains the actuator
              states (F_0..F_3 [N] or n_0..n_3 [rev/s], at rest (0) unless x0 holds them);
              Result.thrust is the delivered thrust and to_csv appends F_L,F_R,F_F,F_B.
    time_constant  lag / motor time constant [s] (> 0; default 0.1; not with "ideal")
    max_thrust     per-propeller thrust limit [N] (> 0)

    Returns a Result. Raises InvalidParameter (a ValueError) for bad arguments and
    SimulationError (.time) when the state becomes non-finite, an Euler attitude reaches
    theta = +-90 deg or the adaptive step underflows.
    """
    model = _as_model(model)
    x0 = _initial_state(model, x0, eta0, nu0)
    raw = _core._simulate(model, _as_thrust(thrust), float(duration), float(dt), stepper,
                          float(rtol), float(atol), _np.asarray(x0, dtype=float), float(t0),
                          thrust_times, float(initial_step), int(max_rejections),
                          float(normalize_tolerance), str(actuators),
                          _positive_or_default(time_constant, "time_constant"),
                          _positive_or_default(max_thrust, "max_thrust"))
    return Result(model, raw)


def _positive_or_default(value, name):
    """None -> 0.0 (the C++ side's "default"); otherwise a positive float."""
    if value is None:
        return 0.0
    value = float(value)
    if not value > 0:
        raise _invalid(name, f"must be positive (got {value})")
    return value


def simulate_sampled(model, controller, duration, period, *, step=0.0, x0=None, eta0=None,
                     nu0=None, t0=0.0, normalize_tolerance=1e-12):
    """Sampled-data (digital) control (C++ simulate_sampled, integration/sampled.hpp).

    controller(t, x) -> F_L, F_R, F_F, F_B [N] is called exactly once per sample period
    `period` [s] (> 0), at t_k = t0 + k period with the model state x(t_k) (a numpy array,
    the model's state_names), in order; it may keep a state between calls (an integrator, a
    filter). Its output is held until the next sample (zero-order hold) while rk4 integrates
    the model in C++ (GIL released between calls) with steps of `step` [s] (0: one step per
    period; a period that is not a multiple of it ends with a shorter step), never across a
    sample instant. The last period ends at t0 + duration.

    model, x0 / eta0 / nu0, t0, normalize_tolerance: as simulate(). Returns a Result observed at
    every sample instant and at the end (u..r over ground), with thrust the held controller
    output of each sample (at the end: the last one) and samples = the controller calls.
    For the built-in autopilots, which run entirely in C++, see autopilot().
    """
    model = _as_model(model)
    x0 = _initial_state(model, x0, eta0, nu0)
    raw = _core._simulate_sampled(model, controller, float(duration), float(period), float(step),
                                  _np.asarray(x0, dtype=float), float(t0),
                                  float(normalize_tolerance))
    return Result(model, raw)


def autopilot(model="six-dof", *, speed=None, heading=None, depth=None, duration=120.0,
              rate=10.0, step=0.01, max_thrust=10.0, noise=None):
    """The robot's autopilots (control/autopilot.hpp) stepped from rest at the origin, entirely
    in C++: sensors -> surge-speed, heading, depth and pitch autopilots (gains placed on the
    model at the cruise speed) -> thrust allocation (|F_i| <= max_thrust [N]) -> propellers,
    sampled at `rate` [Hz] with zero-order hold, integrated by rk4 at `step` [s] (<= 1 / rate):
    the run of the `autopilot` tool (autopilot --model --speed --heading --depth --duration
    --rate --noise), whose CSV AutopilotResult.to_csv writes byte for byte.

    model     "six-dof" (default), "six-dof-quat", "planar" or "vertical" (a name: the fang2021
              preset; or a Model of those, with its vehicle and current (global frame, m/s);
              the plants are placed on the vehicle in still water)
    speed     surge speed set-point u_ref [m/s] (body frame)
    heading   heading set-point psi_ref [rad] (from north, east positive; needs yaw)
    depth     depth set-point z_ref [m] (down positive; needs heave)
              At least one of them; every DOF the model can control is held at 0 otherwise.
    duration  [s]; noise: a sensor noise and bias seed (SensorSpec::typical()), None: exact
    Returns an AutopilotResult (one row per sample and the end).
    """
    model = _as_model(model)
    opt = lambda v: None if v is None else float(v)
    raw = _core._autopilot(model, opt(speed), opt(heading), opt(depth), float(duration),
                           float(rate), float(step), float(max_thrust),
                           None if noise is None else int(noise))
    return AutopilotResult(model, raw)


class TurningMap:
    """The Fig. 13(b)/(c) maps on a grid F_L x F_R [N].

    F_L (nL,), F_R (nR,) float64; every map is an (nR, nL) array indexed [iR, iL] (F_L along
    the columns, as imshow / pcolormesh(F_L, F_R, map) expect):
    u, v [m/s], r [rad/s], speed = sqrt(u^2 + v^2) [m/s] (Fig. 13b), diameter [m] and
    log10_diameter (Fig. 13c; +inf straight, -inf spinning) as float64; status, category,
    direction, stability as str arrays.
    """

    _CATEGORIES = ("status", "category", "direction", "stability")

    def __init__(self, raw):
        self.F_L = raw["F_L"]
        self.F_R = raw["F_R"]
        for k in ("u", "v", "r", "speed", "diameter", "log10_diameter"):
            setattr(self, k, raw[k])
        # (int8 codes, names) from C++; the str arrays are built on first use.
        self._codes = {k: raw[k] for k in self._CATEGORIES}

    def __getattr__(self, name):
        codes = self.__dict__.get("_codes", {})
        if name not in codes:
            raise AttributeError(f"TurningMap has no attribute {name!r}")
        code, names = codes[name]
        value = _np.array(names, dtype=str)[code]
        setattr(self, name, value)
        return value

    @property
    def shape(self):
        return self.speed.shape


def turning_map(model, F_L, F_R, F_F=0.0, F_B=0.0, threads=0, **trim_options):
    """Fig. 13(b)/(c): the steady turning state at every (F_L, F_R) [N] of a grid with the
    vertical propellers at (F_F, F_B), trimmed in C++ on `threads` threads (0: all cores),
    bit-identical whatever the thread count (analysis::turning_map). The paper's map uses
    its circle model, "surge-yaw". Returns a TurningMap; trim_options as for trim()."""
    model = _as_model(model)
    F_L = [float(f) for f in _np.asarray(F_L, dtype=float).ravel()]
    F_R = [float(f) for f in _np.asarray(F_R, dtype=float).ravel()]
    return TurningMap(_core._turning_map(model, F_L, F_R, float(F_F), float(F_B), int(threads),
                                         **trim_options))


def coupled_force_speeds(horizontal, vertical, coupled_forces, threads=0, **trim_options):
    """Fig. 13(a): steady straight-line speed against the coupled force F [N], with
    F_L = F_R = F/2 on `horizontal` (e.g. "surge") and F_F = F_B = F/2 on `vertical`
    (e.g. "heave"); the same trims as analysis::coupled_force_speeds. Returns a dict of
    (n,) arrays: coupled_force, horizontal_speed, vertical_speed [m/s] = |(u, v, w)|, and
    horizontal_status, vertical_status (str)."""
    F = _np.asarray(coupled_forces, dtype=float).ravel()
    z = _np.zeros_like(F)
    h = trim_sweep(_as_model(horizontal), _np.column_stack([F / 2, F / 2, z, z]), threads,
                   **trim_options)
    v = trim_sweep(_as_model(vertical), _np.column_stack([z, z, F / 2, F / 2]), threads,
                   **trim_options)
    speed = lambda rs: _np.array([_np.linalg.norm(r.nu[:3]) for r in rs])
    return {
        "coupled_force": F,
        "horizontal_speed": speed(h),
        "vertical_speed": speed(v),
        "horizontal_status": _np.array([r.status for r in h], dtype=str),
        "vertical_status": _np.array([r.status for r in v], dtype=str),
    }


class TransitionResult:
    """A crawl -> expand -> swim trajectory (Fig. 10), one sample per row.

    t, x, y, z (body-frame origin, global, m), heading [rad], u [m/s], speed [m/s],
    deployment (0 contracted .. 1 expanded), module_x [m]: (n,) float64; mode: (n,) str
    ('crawling', 'expanding', 'swimming'); exit_time, expanded_time, end_time [s] and the
    indices exit_index, expanded_index of those instants; crawl_speed = eta V [m/s].
    """

    def __init__(self, raw):
        for k, v in raw.items():
            setattr(self, k, _np.array(v, dtype=str) if k == "mode" else v)


def transition(model="surge-yaw", thrust=(0.3, 0.3, 0.0, 0.0), **setup):
    """The multi-mode transition of Fig. 10 (fang2021_transition): the experiment's crawler
    (gait (1, 1, 1), 129 mm pipe, fitted efficiency) leaves the pipe, expands its left/right
    propellers and swims with `model` (any model with surge; its vehicle and current are
    used) under `thrust` (4 forces [N], an (m, 4) table on the sample grid, or f(t[, x])),
    swimming phase integrated by rk4 at the sample interval.

    setup (defaults: the paper's scenario): swim_duration [s] (10), sample_interval [s]
    (0.01), expansion_time [s] (1), pipe_mouth [m] (1.8), head_start [m] (1.34), station,
    origin [m behind the head] (0.67), body_length [m] (1.34). Returns a TransitionResult."""
    model = _as_model(model)
    return TransitionResult(_core._transition(model, _as_thrust(thrust), **setup))


def _vehicle_parameters(self):
    """Every scalar parameter by name: mass, Ix, Iy, Iz [kg, kg m^2], lambda11 .. lambda66
    (added mass, paper notation), the damping coefficients (paper names, e.g. "X_uu",
    "N_r|r|"), weight, buoyancy [N]."""
    d = self.to_dict()
    p = {"mass": d["rigid_body"]["mass"]}
    for i, n in enumerate(("Ix", "Iy", "Iz")):
        p[n] = d["rigid_body"]["inertia"][i][i]
    for i in range(6):
        for j in range(i, 6):
            p[f"lambda{i + 1}{j + 1}"] = d["added_mass"][i][j]
    p.update(d["damping"])
    p["weight"] = d["restoring"]["weight"]
    p["buoyancy"] = d["restoring"]["buoyancy"]
    return p


def _vehicle_getitem(self, name):
    p = _vehicle_parameters(self)
    if name == "X_u|u|":
        name = "X_uu"
    if name not in p:
        raise KeyError(f"{name!r} is not a vehicle parameter ({', '.join(p)})")
    return p[name]


def _vehicle_with_parameters(self, changes=None, **kwargs):
    """A copy with parameters changed by name (see parameters()), e.g.
    v.with_parameters({"X_uu": 4.5, "N_r|r|": 0.3}, mass=6.0). Validated as in C++."""
    changes = dict(changes or {}, **kwargs)
    d = self.to_dict()
    for name, value in changes.items():
        value = float(value)
        if name == "mass":
            d["rigid_body"]["mass"] = value
        elif name in ("Ix", "Iy", "Iz"):
            i = ("Ix", "Iy", "Iz").index(name)
            d["rigid_body"]["inertia"][i][i] = value
        elif (name.startswith("lambda") and len(name) == 8 and name[6] in "123456"
              and name[7] in "123456"):
            i, j = int(name[6]) - 1, int(name[7]) - 1
            d["added_mass"][i][j] = d["added_mass"][j][i] = value
        elif name in ("weight", "buoyancy"):
            d["restoring"][name] = value
        elif name in d["damping"] or name == "X_u|u|":
            d["damping"]["X_uu" if name == "X_u|u|" else name] = value
        else:
            raise _invalid(name, "is not a vehicle parameter (mass, Ix, Iy, Iz, lambda11.."
                                 "lambda66, the damping names, weight, buoyancy)")
    return Vehicle.from_dict(d)


Vehicle.parameters = _vehicle_parameters
Vehicle.__getitem__ = _vehicle_getitem
Vehicle.with_parameters = _vehicle_with_parameters
