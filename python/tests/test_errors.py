"""Every error path raises the right Python exception with the C++ message:
lumbricus.InvalidParameter (a ValueError, .parameter) for invalid_parameter and
lumbricus.SimulationError (a RuntimeError, .time) for simulation_error."""

import numpy as np
import pytest

import lumbricus as lb


def raises_invalid(parameter, fn, *args, match=None, **kwargs):
    with pytest.raises(ValueError, match=match) as e:
        fn(*args, **kwargs)
    assert isinstance(e.value, lb.InvalidParameter)
    assert e.value.parameter == parameter, str(e.value)
    assert str(e.value).startswith(parameter + ":"), str(e.value)
    return e.value


def test_exception_types():
    assert issubclass(lb.InvalidParameter, ValueError)
    assert issubclass(lb.SimulationError, RuntimeError)


def test_unknown_model_and_stepper():
    e = raises_invalid("model", lb.Model, "boat")
    assert "surge|heave|surge-yaw|planar|vertical|six-dof|six-dof-quat" in str(e)
    raises_invalid("stepper", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1, stepper="rk9",
                   match="rk4|dopri5")


@pytest.mark.parametrize("kwargs,parameter", [
    (dict(duration=-1.0), "duration"),
    (dict(duration=float("inf")), "duration"),
    (dict(dt=0.0), "dt"),
    (dict(dt=float("nan")), "dt"),
    (dict(dt=2.0), "dt"),
    (dict(duration=1e9, dt=1e-3), "dt"),
    (dict(stepper="dopri5", rtol=0.0), "rtol"),
    (dict(stepper="dopri5", atol=-1.0), "atol"),
    (dict(t0=float("nan")), "t0"),
    (dict(initial_step=-1.0, stepper="dopri5"), "initial_step"),
])
def test_bad_simulate_arguments(kwargs, parameter):
    args = dict(duration=1.0, dt=0.1)
    args.update(kwargs)
    raises_invalid(parameter, lb.simulate, "surge-yaw", [1, 1, 0, 0], **args)


@pytest.mark.parametrize("thrust", [[1, 2, 3], [1, 2, 3, 4, 5], "fast", [[1, 2, 3]],
                                    [1, float("nan"), 0, 0], [[1, 1, 0, float("inf")]]])
def test_bad_thrust(thrust):
    raises_invalid("thrust", lb.simulate, "surge", thrust, 1.0, 0.1)


def test_bad_thrust_times():
    f = np.zeros((3, 4))
    raises_invalid("thrust_times", lb.simulate, "surge", f, 1.0, 0.1, thrust_times=[0, 1])
    raises_invalid("thrust_times", lb.simulate, "surge", f, 1.0, 0.1, thrust_times=[0, 2, 1])
    raises_invalid("thrust_times", lb.simulate, "surge", f, 1.0, 0.1,
                   thrust_times=[0, 1, float("nan")])
    raises_invalid("thrust_times", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1,
                   thrust_times=[0])


def test_bad_callable_thrust():
    raises_invalid("thrust", lb.simulate, "surge", lambda t: [1, 2], 1.0, 0.1,
                   match="must return 4 forces")
    raises_invalid("thrust", lb.simulate, "surge", lambda t: "x", 1.0, 0.1)
    raises_invalid("thrust", lb.simulate, "surge", lambda t, x: [float("nan")] * 4, 1.0, 0.1,
                   match="non-finite")


def test_python_exception_in_the_callable_propagates():
    def boom(t):
        if t > 0.5:
            raise ZeroDivisionError("controller failed")
        return [1, 1, 0, 0]
    with pytest.raises(ZeroDivisionError, match="controller failed"):
        lb.simulate("surge", boom, 1.0, 0.1)


def test_bad_initial_state():
    m = lb.Model("surge-yaw")
    raises_invalid("x0", lb.simulate, m, [1, 1, 0, 0], 1.0, 0.1, x0=[0, 0, 0])
    raises_invalid("x0", lb.simulate, m, [1, 1, 0, 0], 1.0, 0.1, x0=[0, 0, float("nan"), 0, 0])
    raises_invalid("x0", lb.simulate, m, [1, 1, 0, 0], 1.0, 0.1, x0=np.zeros(5),
                   nu0=np.zeros(6))
    raises_invalid("state", m.pose, np.zeros(4))


def test_simulation_error_carries_time_and_message():
    # Pitch straight up with the Euler six-DOF model: the attitude becomes singular.
    m = lb.Model("six-dof")
    with pytest.raises(lb.SimulationError, match="Euler attitude singular") as e:
        lb.simulate(m, [0, 0, 0, 0], 5.0, 0.01, nu0=[0, 0, 0, 0, 2.0, 0])
    assert 0 < e.value.time < 5.0
    # The same with the quaternion runs through.
    lb.simulate("six-dof-quat", [0, 0, 0, 0], 5.0, 0.01, nu0=[0, 0, 0, 0, 2.0, 0])


def test_unreachable_tolerance_is_refused_by_name():
    # Tolerances the scalar cannot reach are refused where the stepper is made (they would make
    # an adaptive run loop for ever), naming the parameter: an InvalidParameter (ValueError).
    with pytest.raises(lb.InvalidParameter, match="rel_tol") as e:
        lb.simulate("surge", [1, 1, 0, 0], 1.0, 0.5, stepper="cash-karp", rtol=1e-300,
                    atol=1e-300, max_rejections=3)
    assert e.value.parameter == "rel_tol"
    assert isinstance(e.value, ValueError)


def test_check_raises_simulation_error():
    m = lb.Model("surge")
    with pytest.raises(lb.SimulationError, match="non-finite state at t = 2 s: u"):
        m.check([0.0, float("nan")], 2.0)


def test_vehicle_dict_errors():
    good = lb.presets.fang2021().to_dict()
    def bad(path, value):
        d = lb.presets.fang2021().to_dict()
        node = d
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
        return d
    raises_invalid("rigid_body.mass", lb.Vehicle, bad(["rigid_body", "mass"], "heavy"))
    raises_invalid("mass", lb.Vehicle, bad(["rigid_body", "mass"], -1.0))
    raises_invalid("inertia", lb.Vehicle, bad(["rigid_body", "inertia"], [1.0, 1.0, 5.0]),
                   match="triangle")
    raises_invalid("rigid_body.inertia", lb.Vehicle, bad(["rigid_body", "inertia"], [1.0, 2.0]))
    raises_invalid("X_uu", lb.Vehicle, bad(["damping", "X_uu"], -1.0))
    raises_invalid("X_bogus", lb.Vehicle, bad(["damping", "X_bogus"], 1.0))
    raises_invalid("weight", lb.Vehicle, bad(["restoring", "weight"], float("nan")))
    raises_invalid("colour", lb.Vehicle, dict(good, colour="red"), match="not a field")
    raises_invalid("thrusters.L_X", lb.Vehicle, bad(["thrusters"], {"L_X": 1.0}))
    raises_invalid("thrusters", lb.Vehicle, bad(["thrusters"], [[1, 2]]))
    no_body = dict(good)
    del no_body["rigid_body"]
    raises_invalid("rigid_body", lb.Vehicle, no_body, match="is required")
    raises_invalid("added_mass", lb.Vehicle, bad(["added_mass"], [-1, 0, 0, 0, 0, 0]))
    raises_invalid("N_r|r|", lb.presets.fang2021().with_damping, {"N_r|r|": -2.0})
    raises_invalid("volume", lb.presets.fang2021().with_parameters, {"volume": 1.0})
    with pytest.raises(KeyError):
        lb.presets.fang2021()["volume"]


def test_analysis_errors():
    m = lb.Model("surge-yaw")
    raises_invalid("thrust", lb.trim, m, [1, 2, 3])
    raises_invalid("forces", lb.trim, m, [1, float("nan"), 0, 0])
    raises_invalid("options.max_iterations", lb.trim, m, [1, 1, 0, 0], max_iterations=0)
    raises_invalid("forces", lb.trim_sweep, m, np.zeros((3, 3)))
    raises_invalid("model", lb.turning_map, "surge", [1, 2], [1, 2], match="yaw DOF")
    raises_invalid("F_L", lb.turning_map, m, [], [1.0])
    raises_invalid("F_R", lb.turning_map, m, [1.0], [float("inf")])
    raises_invalid("n", lb.linspace, 0, 1, 0)
    trials = [lb.forward_trial(0.6, 0.374)]
    raises_invalid("coefficients", lb.identify_damping, m, trials, ["X_bogus"], match="X_bogus")
    raises_invalid("coefficients", lb.identify_damping, m, trials, [])
    raises_invalid("trials", lb.identify_damping, m, [], ["X_uu"])
    raises_invalid("equations", lb.SteadyTrial, [1, 1, 0, 0], np.zeros(6), [True])
    r = lb.identify_damping(m, trials * 2, ["X_u", "X_uu"])
    assert not r.ok and r.status == "rank_deficient"
    raises_invalid("X_u", r.value, "X_u")


def test_gait_errors():
    raises_invalid("nA", lb.Gait, 6, 1, 0, 1)
    raises_invalid("nR", lb.Gait, 6, 1, 1, 0)
    raises_invalid("k", lb.Gait, 6, 0, 1, 1)
    raises_invalid("N", lb.Gait, 1, 1, 1, 1)
    g = lb.Gait(6, 1, 1, 1)
    raises_invalid("dl", lb.GaitKinematics, g, -0.01, 1.0)
    raises_invalid("efficiency", lb.GaitKinematics, g, 0.01, 1.0, 1.5)
    k = lb.GaitKinematics(g, 0.02, 1.0)
    raises_invalid("t", k.mean_displacement, np.array([1.0, -1.0]))
    raises_invalid("segment", k.contracted_fraction, 6, 1.0)
    raises_invalid("t", k.node_displacements, np.zeros((2, 2)))
    raises_invalid("pipe_diameter", lb.PipeCrawler, g, 0.08, 0.105, 0.011, 0.02, 1.0, 0.05)


def test_transition_errors():
    raises_invalid("model", lb.transition, "heave", match="surge DOF")
    raises_invalid("pipe_mouth", lb.transition, "surge", pipe_mouth=0.1)
    raises_invalid("expansion_time", lb.transition, "surge", expansion_time=0.0)
    raises_invalid("thrust", lb.transition, "surge", thrust=[1, 2])


def test_realtime_errors():
    m = lb.Model("six-dof")
    raises_invalid("tick", lb.RealtimeLoop, m, tick=0.0)
    raises_invalid("x0", lb.RealtimeLoop, m, x0=np.zeros(3))
    loop = lb.RealtimeLoop(m, x0=m.make_state(nu=[0, 0, 0, 0, 2.0, 0]), tick=0.01)
    with pytest.raises(lb.SimulationError, match="Euler attitude singular"):
        loop.run(1000, [0, 0, 0, 0])
    raises_invalid("thrust", loop.run, 10, [1, 2])
