"""Actuated models (maneuver --actuators), sampled-data control (a Python controller called once
per sample period, zero-order hold) and the built-in autopilots (the autopilot tool's run):
byte for byte against the tools' CSV, the closed forms and counts, and every error path."""

import math
import os
import subprocess

import numpy as np
import pytest

import lumbricus as lb


def invalid(parameter, fn, *args, match=None, **kwargs):
    with pytest.raises(ValueError, match=match) as e:
        fn(*args, **kwargs)
    assert isinstance(e.value, lb.InvalidParameter)
    assert e.value.parameter == parameter, str(e.value)
    return e.value


# --- actuated models ------------------------------------------------------------------------

@pytest.mark.parametrize("model,stepper,actuators,flags", [
    ("surge-yaw", "rk4", "lag", dict(time_constant=0.2, max_thrust=8.0)),
    ("six-dof", "dopri5", "propeller", dict(time_constant=0.05)),
    ("planar", "rk4", "propeller", dict(max_thrust=9.0)),
    ("vertical", "dopri5", "lag", {}),
    ("surge-yaw", "rk4", "ideal", dict(max_thrust=3.0)),
])
def test_actuated_csv_is_the_maneuver_csv_byte_for_byte(maneuver, tmp, model, stepper,
                                                        actuators, flags):
    cpp = tmp / "maneuver.csv"
    cmd = [maneuver, "--model", model, "--stepper", stepper, "--thrust", "10,-5,1,0.5",
           "--duration", "4", "--dt", "0.05", "--current", "0.05,0.02,0",
           "--initial", "0.1,0,0,0,0,0.1", "--actuators", actuators, "--csv", str(cpp)]
    if "time_constant" in flags:
        cmd += ["--time-constant", str(flags["time_constant"])]
    if "max_thrust" in flags:
        cmd += ["--max-thrust", str(flags["max_thrust"])]
    if model == "vertical":  # a reduced model refuses a current along a position it lacks
        cmd[cmd.index("--current") + 1] = "0.05,0,0.02"
    subprocess.run(cmd, check=True, capture_output=True)
    current = [float(c) for c in cmd[cmd.index("--current") + 1].split(",")]
    py = tmp / "python.csv"
    run = lb.simulate(lb.Model(model, current=current), [10, -5, 1, 0.5], 4.0, 0.05,
                      stepper=stepper, nu0=[0.1, 0, 0, 0, 0, 0.1], actuators=actuators, **flags)
    run.to_csv(py)
    assert py.read_text() == cpp.read_text()


def test_thrust_lag_closed_form_and_limit():
    # F_i' = (sat(F_c) - F_i) / T from rest: F_i(t) = sat(F_c) (1 - exp(-t / T)), exactly the
    # state F_0..F_3, and never beyond the magnitude limit.
    T = 0.25
    run = lb.simulate("surge", [2.0, 12.0, 0, 0], 2.0, 0.001, actuators="lag", time_constant=T,
                      max_thrust=5.0)
    assert run.state_names == ("x", "u", "F_0", "F_1", "F_2", "F_3")
    assert run.model_states.shape == (len(run), 6) and run.thrust.shape == (len(run), 4)
    assert run.thrust.dtype == np.float64
    expected = 1.0 - np.exp(-run.t / T)
    assert np.max(np.abs(run["F_L"] - 2.0 * expected)) < 1e-10
    assert np.max(np.abs(run["F_R"] - 5.0 * expected)) < 1e-10  # 12 N clamped to 5 N
    assert np.all(np.abs(run.thrust) <= 5.0)
    np.testing.assert_array_equal(run["F_L"], run["F_0"])  # delivered = the lag state
    # The lag is part of the ODE, integrated by the model's stepper: rk4's fourth order.
    err = []
    for dt in (0.02, 0.01):
        r = lb.simulate("surge", [2.0, 0, 0, 0], 2.0, dt, actuators="lag", time_constant=T)
        err.append(np.max(np.abs(r["F_L"] - 2.0 * (1.0 - np.exp(-r.t / T)))))
    assert 14 < err[0] / err[1] < 18, err


def test_propeller_thrust_is_the_command_at_zero_inflow_only():
    # Commands from the static curve at zero inflow: the vertical propellers of the surge
    # model see no inflow (w = 0), so their thrust tends to the command as the motors spin up
    # (T = 0.1 s, 15 T here); the horizontal ones push a moving robot (inflow u > 0) and
    # deliver less (K_T falls with the advance ratio J).
    run = lb.simulate("surge", [4.0, 4.0, 1.0, 1.0], 1.5, 0.001, actuators="propeller")
    assert run.state_names[2:] == ("n_0", "n_1", "n_2", "n_3")
    assert run["F_F"][0] == 0.0 and abs(run["F_F"][-1] - 1.0) < 1e-5
    assert run.u[-1] > 0.5 and 1.0 < run["F_L"][-1] < 3.9
    assert np.all(np.diff(run["n_0"]) >= 0)  # the motor spins up monotonically


def test_actuator_errors():
    invalid("actuators", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1, actuators="jet")
    invalid("stepper", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1, actuators="lag",
            stepper="cash-karp", match="rk4|dopri5")
    invalid("time_constant", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1, time_constant=0.2)
    invalid("time_constant", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1, actuators="lag",
            time_constant=-1.0)
    invalid("max_thrust", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1, actuators="lag",
            max_thrust=0.0)
    invalid("x0", lb.simulate, "surge", [1, 1, 0, 0], 1.0, 0.1, actuators="lag",
            x0=[0.0, 0.0, 0.0])


# --- sampled controllers --------------------------------------------------------------------

def test_the_controller_is_called_once_per_period_at_the_sample_instants():
    calls = []

    def controller(t, x):
        calls.append((t, x.copy()))
        return [1.0 + t, 1.0, 0.0, 0.0]

    run = lb.simulate_sampled("surge-yaw", controller, 2.0, 0.1, step=0.01)
    assert len(calls) == 20 and run.samples == 20 and len(run) == 21
    assert [t for t, _ in calls] == [0.1 * k for k in range(20)]  # t0 + k T, as C++ computes
    np.testing.assert_array_equal(run.t[:-1], [t for t, _ in calls])
    # The state handed to the controller is the observed state at that instant; the output
    # is held over the period (the last row repeats the last sample's output).
    for k, (t, x) in enumerate(calls):
        np.testing.assert_array_equal(run.model_states[k], x)
        assert run.thrust[k].tolist() == [1.0 + t, 1.0, 0.0, 0.0]
    assert run.thrust[-1].tolist() == run.thrust[-2].tolist()


def test_a_constant_controller_is_the_constant_thrust_run():
    # Zero-order hold of a constant is the constant: rk4 with one step per period gives the
    # plain rk4 run at that step, bit for bit.
    f = [10.0, -5.0, 0.0, 0.0]
    sampled = lb.simulate_sampled("planar", lambda t, x: f, 3.0, 0.01)
    plain = lb.simulate("planar", f, 3.0, 0.01)
    assert sampled.model_states.tobytes() == plain.model_states.tobytes()


def test_a_python_pi_controller_holds_the_speed():
    # A stateful discrete PI on surge (its integral kept between calls) brings u to 0.3 m/s.
    state = {"i": 0.0}

    def pi(t, x):
        e = 0.3 - x[1]
        state["i"] += 0.1 * e * 4.0
        F = 8.0 * e + state["i"]
        return [F / 2, F / 2, 0, 0]

    run = lb.simulate_sampled("surge", pi, 40.0, 0.1, step=0.01)
    assert abs(run.u[-1] - 0.3) < 1e-3


def test_sampled_errors():
    invalid("controller", lb.simulate_sampled, "surge", [1, 1, 0, 0], 1.0, 0.1)
    invalid("period", lb.simulate_sampled, "surge", lambda t, x: [0] * 4, 1.0, 0.0)
    invalid("step", lb.simulate_sampled, "surge", lambda t, x: [0] * 4, 1.0, 0.1, step=-1.0)
    invalid("thrust", lb.simulate_sampled, "surge", lambda t, x: [0] * 3, 1.0, 0.1,
            match="must return 4 forces")
    invalid("x0", lb.simulate_sampled, "surge", lambda t, x: [0] * 4, 1.0, 0.1, x0=[0.0])
    with pytest.raises(ZeroDivisionError):
        lb.simulate_sampled("surge", lambda t, x: [1 / 0] * 4, 1.0, 0.1)


# --- the autopilots -------------------------------------------------------------------------

@pytest.fixture(scope="module")
def autopilot_tool():
    path = os.environ.get("LUMBRICUS_AUTOPILOT")
    if not path or not os.path.exists(path):
        pytest.skip("LUMBRICUS_AUTOPILOT not set (run the tests through ctest)")
    return path


@pytest.mark.parametrize("flags,kwargs", [
    (["--model", "six-dof", "--heading", "30", "--depth", "1", "--speed", "0.3",
      "--duration", "30"],
     dict(model="six-dof", heading=30 * math.pi / 180.0, depth=1.0, speed=0.3, duration=30.0)),
    (["--model", "planar", "--speed", "0.2", "--heading", "-45", "--rate", "20", "--noise", "7",
      "--duration", "10", "--current", "0.05,0.02,0"],
     dict(model=lb.Model("planar", current=[0.05, 0.02, 0]), speed=0.2,
          heading=-45 * math.pi / 180.0, rate=20.0, noise=7, duration=10.0)),
    (["--model", "six-dof-quat", "--depth", "0.5", "--duration", "15"],
     dict(model="six-dof-quat", depth=0.5, duration=15.0)),
])
def test_autopilot_csv_is_the_autopilot_csv_byte_for_byte(autopilot_tool, tmp, flags, kwargs):
    cpp = tmp / "autopilot.csv"
    subprocess.run([autopilot_tool, *flags, "--csv", str(cpp)], check=True, capture_output=True)
    run = lb.autopilot(**kwargs)
    py = tmp / "python.csv"
    run.to_csv(py)
    assert py.read_text() == cpp.read_text()
    assert run.references.shape == (len(run), 3) and run.thrust.shape == (len(run), 4)


def test_autopilot_reaches_its_set_points():
    run = lb.autopilot("six-dof", heading=math.radians(30), depth=1.0, speed=0.3, duration=120.0)
    assert len(run) == 1201 and run.samples == 1200  # 10 Hz for 120 s, and the end
    assert abs(run.psi[-1] - math.radians(30)) < math.radians(0.5)
    assert abs(run.z[-1] - 1.0) < 0.01 and abs(run.u[-1] - 0.3) < 0.005
    assert np.all(np.abs(run.thrust) <= 10.0 + 1e-12)  # the allocator's limits
    assert run["psi_ref"][0] == math.radians(30) and run["u_ref"][-1] == 0.3


def test_autopilot_errors():
    invalid("speed", lb.autopilot, "six-dof", match="at least one")
    invalid("heading", lb.autopilot, "vertical", heading=0.5, match="no yaw")
    invalid("depth", lb.autopilot, "planar", depth=0.5, match="no heave")
    invalid("model", lb.autopilot, "surge-yaw", speed=0.2)
    invalid("rate", lb.autopilot, "six-dof", speed=0.2, duration=1.0, rate=0.5)
    invalid("step", lb.autopilot, "six-dof", speed=0.2, rate=200.0)
    invalid("max_thrust", lb.autopilot, "six-dof", speed=0.2, max_thrust=0.0)
