"""The Python API: documented shapes and dtypes, the vehicle by name and from a dict, the
thrust kinds, the registry, the GIL released during long runs, and the physics it returns."""

import math
import threading
import time

import numpy as np
import pytest

import lumbricus as lb

STATE_NAMES = {
    "surge": ["x", "u"],
    "heave": ["z", "w"],
    "surge-yaw": ["x", "y", "psi", "u", "r"],
    "planar": ["x", "y", "psi", "u", "v", "r"],
    "vertical": ["x", "z", "theta", "u", "w", "q"],
    "six-dof": ["x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"],
    "six-dof-quat": ["x", "y", "z", "qw", "qx", "qy", "qz", "u", "v", "w", "p", "q", "r"],
}


def test_registry_names():
    assert lb.model_names == ("surge", "heave", "surge-yaw", "planar", "vertical", "six-dof",
                              "six-dof-quat")
    assert lb.stepper_names == ("rk4", "dopri5", "cash-karp", "fehlberg78", "bulirsch-stoer")


@pytest.mark.parametrize("name", list(STATE_NAMES))
def test_every_model_with_every_stepper_shapes_and_dtypes(name):
    m = lb.Model(name)
    assert m.name == name and m.state_names == STATE_NAMES[name]
    assert m.state_size == len(STATE_NAMES[name])
    for stepper in lb.stepper_names:
        run = lb.simulate(m, [0.4, 0.2, 0.3, 0.1], 2.0, 0.1, stepper=stepper)
        assert run.t.dtype == np.float64 and run.t.shape == (21,)
        assert run.states.dtype == np.float64 and run.states.shape == (21, 12)
        assert run.model_states.shape == (21, m.state_size)
        assert run.columns == lb.COLUMNS and len(run) == 21
        np.testing.assert_array_equal(run.t[:-1], np.arange(20) * 0.1)  # t0 + k dt, as C++
        assert run.t[0] == 0.0 and run.t[-1] == 2.0 and run.final_time == 2.0
        for i, c in enumerate(lb.COLUMNS):
            assert run[c] is not None
            np.testing.assert_array_equal(getattr(run, c), run.states[:, i])
        for i, s in enumerate(m.state_names):
            np.testing.assert_array_equal(run[s], run.model_states[:, i])
        assert run.steps > 0
        assert np.all(np.isfinite(run.states))


def test_absent_dofs_are_zero_and_pose_velocity_roundtrip():
    m = lb.Model("surge-yaw")
    run = lb.simulate(m, [10, -5, 0, 0], 5.0, 0.1)
    for c in ("z", "phi", "theta", "v", "w", "p", "q"):
        assert np.all(run[c] == 0.0)
    x = run.model_states[-1]
    np.testing.assert_array_equal(m.make_state(m.pose(x), m.velocity(x)), x)


def test_unknown_column():
    run = lb.simulate("surge", [1, 1, 0, 0], 1.0, 0.5)
    assert np.all(run["psi"] == 0.0)  # every CSV column exists, absent DOFs 0
    with pytest.raises(KeyError):
        run["qw"]
    with pytest.raises(AttributeError):
        run.qw


def test_circle_of_the_paper():
    # Fig. 12a/b with the paper's circle model: 1.733 m at 1.079 m/s (ODE45).
    run = lb.simulate("surge-yaw", [10, -5, 0, 0], 60.0, 0.01)
    u, r = run.u[-1], run.r[-1]
    assert abs(2 * u / r - 1.733) < 0.002 and abs(u - 1.079) < 0.002
    # The path is a circle of that diameter: x and y span it over the second half.
    second = slice(len(run) // 2, None)
    assert abs(np.ptp(run.y[second]) - 2 * u / r) < 0.01


def test_trim_agrees_with_the_end_of_a_run():
    m = lb.Model("planar")
    t = lb.trim(m, [10, -5, 0, 0])
    assert t.converged and t.stability == "stable"
    assert t.nu.shape == (6,) and t.jacobian.shape == (3, 3)
    assert t.eigenvalues.dtype == np.complex128 and t.eigenvalues.shape == (3,)
    assert t.velocity.shape == (3,) and t.state.shape == (6,)
    run = lb.simulate(m, [10, -5, 0, 0], 200.0, 0.5, stepper="dopri5", rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(run.states[-1, 6:], t.nu, atol=1e-7)
    assert t.turning["category"] == "circle" and t.turning["direction"] == "right"
    assert any("diameter" in line for line in t.lines)


def test_trim_sweep_and_coupled_force_speeds():
    forces = np.array([[0.3, 0.3, 0, 0], [1, 1, 0, 0], [2, 2, 0, 0]])
    rs = lb.trim_sweep("surge", forces)
    speeds = np.array([r.nu[0] for r in rs])
    # Eq. (6): u = sqrt(X_T / X_uu).
    X_uu = lb.presets.fang2021().damping["X_uu"]
    np.testing.assert_allclose(speeds, np.sqrt(forces[:, 0] * 2 / X_uu), rtol=1e-12)
    a = lb.coupled_force_speeds("surge", "heave", [0.5, 1.0, 2.0])
    assert a["horizontal_speed"].shape == (3,) and a["vertical_speed"].dtype == np.float64
    d = lb.presets.fang2021().damping
    # Pure quadratic damping: the speed ratio is sqrt(Z_w|w| / X_uu) at every force.
    np.testing.assert_allclose(a["horizontal_speed"] / a["vertical_speed"],
                               math.sqrt(d["Z_w|w|"] / d["X_uu"]), rtol=1e-10)
    assert list(a["horizontal_status"]) == ["converged"] * 3


def test_turning_map_shapes_and_regions():
    FL = lb.linspace(-10, 10, 21)
    FR = lb.linspace(-10, 10, 11)
    m = lb.turning_map("surge-yaw", FL, FR)
    assert m.shape == (11, 21)
    for k in ("u", "v", "r", "speed", "diameter", "log10_diameter"):
        a = getattr(m, k)
        assert a.shape == (11, 21) and a.dtype == np.float64
    assert m.status.shape == (11, 21) and m.status.dtype.kind == "U"
    assert m.F_L.shape == (21,) and m.F_R.shape == (11,)
    # F_L = F_R: straight (LD = +inf); F_L = -F_R: spinning on the spot (LD = -inf).
    for iR, fr in enumerate(FR):
        for iL, fl in enumerate(FL):
            if fl == fr and fl != 0:
                assert m.category[iR, iL] == "straight" and m.log10_diameter[iR, iL] == np.inf
            if fl == -fr and fl != 0:
                assert m.category[iR, iL] == "spinning" and m.log10_diameter[iR, iL] == -np.inf
    # Mirror symmetry: swapping F_L and F_R mirrors the turn, the speed is the same.
    sq = lb.turning_map("surge-yaw", FL, FL)
    np.testing.assert_array_equal(sq.speed, sq.speed.T)
    np.testing.assert_array_equal(sq.r, -sq.r.T)


def test_linspace_is_exactly_symmetric():
    g = lb.linspace(-10, 10, 41)
    assert len(g) == 41 and g[20] == 0.0 and all(g[i] == -g[40 - i] for i in range(41))


def test_vehicle_preset_and_parameters_by_name():
    v = lb.presets.fang2021()
    d = lb.presets.fang2021_data()
    assert v.mass == d["mass"] == v["mass"]
    assert v["Ix"] == d["Ix"] and v["Iz"] == d["Iz"]
    assert v["X_uu"] == pytest.approx(0.6 / 0.374 ** 2, rel=1e-15)
    assert v["X_u|u|"] == v["X_uu"]
    assert v.damping == lb.presets.fang2021_damping()
    # Every coefficient of the C++ table by its paper name (Eq. 3/8 and the lift-type terms).
    assert len(v.damping) >= 31 and "N_r|r|" in v.damping and "Y_uv" in v.damping
    assert v.mass_matrix.shape == (6, 6) and v.thruster_matrix.shape == (6, 4)
    np.testing.assert_array_equal(v.mass_matrix, v.rigid_body_mass_matrix + v.added_mass)
    p = v.parameters()
    assert p["lambda11"] == v.added_mass[0, 0] and p["weight"] == p["buoyancy"]
    w = v.with_parameters({"X_uu": 5.0, "N_r|r|": 0.3}, mass=6.0)
    assert w["X_uu"] == 5.0 and w["N_r|r|"] == 0.3 and w.mass == 6.0
    assert v["X_uu"] != 5.0  # immutable: a copy changed
    assert v.with_damping({"X_uu": 5.0})["X_uu"] == 5.0
    lam = v.with_parameters(lambda26=0.01)
    assert lam.added_mass[1, 5] == lam.added_mass[5, 1] == 0.01


def test_vehicle_dict_roundtrip_is_exact():
    v = lb.presets.fang2021()
    d = v.to_dict()
    assert set(d) == {"rigid_body", "added_mass", "damping", "restoring", "thrusters"}
    w = lb.Vehicle.from_dict(d)
    assert w.to_dict() == d
    a = lb.simulate(lb.Model("six-dof", v), [1, 0.5, 0.2, 0.1], 3.0, 0.1)
    b = lb.simulate(lb.Model("six-dof", w), [1, 0.5, 0.2, 0.1], 3.0, 0.1)
    assert a.states.tobytes() == b.states.tobytes()


def test_vehicle_from_a_short_dict():
    # Diagonals and the four-propeller layout by its arms; missing damping coefficients are 0.
    v = lb.Vehicle({
        "rigid_body": {"mass": 5.542, "inertia": [0.007239, 0.684939, 0.685918]},
        "added_mass": [0.078, 5.39, 5.39, 0.0, 0.5, 0.5],
        "damping": {"X_uu": 4.29, "Y_v|v|": 36.5, "Z_w|w|": 36.5, "K_p": 0.01,
                    "M_q|q|": 1.2, "N_r|r|": 1.2},
        "restoring": {"weight": 54.3, "buoyancy": 54.3},
        "thrusters": {"L_L": 0.0725, "L_R": 0.0725, "L_F": 0.4, "L_B": 0.4},
    })
    B = v.thruster_matrix
    # X_T = F_L + F_R, N_T = F_L L_L - F_R L_R, Z_T = F_F + F_B, M_T = -F_F L_F + F_B L_B.
    np.testing.assert_allclose(B @ [1, 0, 0, 0], [1, 0, 0, 0, 0, 0.0725], atol=1e-15)
    np.testing.assert_allclose(B @ [0, 0, 1, 0], [0, 0, 1, 0, -0.4, 0], atol=1e-15)
    assert v["X_vv"] == 0.0
    t = lb.trim(lb.Model("surge", v), [0.3, 0.3, 0, 0])
    assert t.nu[0] == pytest.approx(math.sqrt(0.6 / 4.29), rel=1e-12)


def test_model_derivative_is_the_equation_of_motion():
    v = lb.presets.fang2021()
    m = lb.Model("surge", v)
    # (m + lambda11) u_dot = F_L + F_R - X_uu u|u|.
    d = m.derivative([0.0, 0.5], [1.0, 0.5, 0, 0])
    assert d.shape == (2,)
    assert d[0] == 0.5
    assert d[1] == pytest.approx((1.5 - v["X_uu"] * 0.25) / (v.mass + v["lambda11"]), rel=1e-14)


def test_current_is_used():
    still = lb.simulate(lb.Model("planar"), [0, 0, 0, 0], 20.0, 0.1)
    drift = lb.simulate(lb.Model("planar", current=[0.2, 0, 0]), [0, 0, 0, 0], 20.0, 0.1)
    assert np.all(still.x == 0) and drift.x[-1] > 1.0


def test_thrust_callable_forms_agree():
    m = lb.Model("surge-yaw")
    f1 = lb.simulate(m, lambda t: [10 * math.sin(t), 1.0, 0, 0], 3.0, 0.05)
    f2 = lb.simulate(m, lambda t, x: np.array([10 * math.sin(t), 1.0, 0, 0]), 3.0, 0.05)
    assert f1.states.tobytes() == f2.states.tobytes()
    # Feedback: the callable sees the model state (a yaw-rate controller holding r = 0.2).
    fb = lb.simulate(m, lambda t, x: [1 + 20 * (0.2 - x[4]), 1 - 20 * (0.2 - x[4]), 0, 0],
                     30.0, 0.05)
    assert abs(fb.r[-1] - 0.2) < 0.02


def test_the_gil_is_released_during_a_long_run():
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    def share(call):
        """Counting done by the other thread during call(), relative to its rate."""
        before, t0 = counter[0], time.perf_counter()
        call()
        elapsed = time.perf_counter() - t0
        return (counter[0] - before) / (rate * elapsed), elapsed

    th = threading.Thread(target=count)
    th.start()
    try:
        before, t0 = counter[0], time.perf_counter()
        time.sleep(0.1)
        rate = (counter[0] - before) / (time.perf_counter() - t0)
        # Holding the GIL, the counting thread would get one switch interval (5 ms) at most.
        sim, t_sim = share(lambda: lb.simulate("surge", [1, 1, 0, 0], 300.0, 0.001))
        loop, t_loop = share(lambda: lb.RealtimeLoop(lb.Model("six-dof-quat"), measure=False)
                             .run(500_000, [1, 1, 0.5, 0.5]))
    finally:
        stop.set()
        th.join()
    assert t_sim > 0.05 and sim > 0.2, (t_sim, sim)
    assert t_loop > 0.05 and loop > 0.2, (t_loop, loop)


def test_docstrings_carry_units_and_frames():
    assert "[N]" in lb.simulate.__doc__ and "global" in lb.simulate.__doc__
    assert "body frame" in lb.Model.__doc__ and "NED" in lb.Model.__doc__
    assert "[kg]" in lb.Vehicle.__doc__
    assert "Newton" in lb.trim.__doc__
    assert "[1/s]" in lb.TrimResult.jacobian.__doc__
    assert "(nR, nL)" in lb.TurningMap.__doc__
    assert "Eq. (11)" in lb.Gait.__doc__
