"""Gait kinematics (Eq. 11), the crawl -> swim transition (Fig. 10) and the real-time loop's
statistics from Python."""

import numpy as np
import pytest

import lumbricus as lb

fg = lb.fang2021_gait


def test_eq11_and_table1():
    g = lb.Gait(6, 1, 1, 1)
    assert (g.N, g.k, g.nA, g.nR, g.moves) == (6, 1, 1, 1, True)
    # Eq. (11): V = (N - k(nA + nR)) / N * nR dl / dt, T = N / nR dt.
    assert g.ideal_speed(fg.stroke, 1.0) == pytest.approx(4 / 6 * fg.stroke, rel=1e-15)
    assert g.period(1.0) == 6.0
    assert not lb.Gait(6, 2, 2, 1).moves
    speeds = fg.table1_speeds()
    np.testing.assert_allclose(speeds, fg.table1_paper_speeds, rtol=5e-3)
    assert fg.table1_gaits[0] == g


def test_kinematics_arrays():
    k = lb.GaitKinematics(lb.Gait(6, 1, 1, 1), fg.stroke, 1.0, fg.stroke_efficiency)
    t = np.linspace(0.0, 60.0, 601)
    s = k.sample(t)
    assert set(s) == {"t", "head", "tail", "mean"}
    assert all(s[key].shape == (601,) and s[key].dtype == np.float64 for key in s)
    # The experiment: 0.428 m in 10 periods (Fig. 6a).
    assert s["mean"][-1] == pytest.approx(fg.measured_displacement, rel=1e-12)
    np.testing.assert_array_equal(k.mean_displacement(t), s["mean"])
    # Progress is monotone and each period advances eta V T.
    assert np.all(np.diff(s["mean"]) >= 0)
    assert k.mean_displacement(6.0) == pytest.approx(k.average_speed * k.period, rel=1e-12)
    nodes = k.node_displacements(t[:5])
    assert nodes.shape == (5, 7)
    np.testing.assert_array_equal(nodes[:, 0], s["head"][:5])
    np.testing.assert_array_equal(nodes[:, -1], s["tail"][:5])
    grid = k.mean_displacement(t.reshape(601, 1))
    assert grid.shape == (601, 1)
    frac = k.contracted_fraction(0, t)
    assert frac.min() >= 0.0 and frac.max() <= 1.0
    # The gait anchors; a GaitKinematics.unanchored one does not ("anchored": the old name).
    loose = lb.GaitKinematics.unanchored(lb.Gait(6, 1, 1, 1), fg.stroke, 1.0)
    assert k.anchors and k.anchored and not loose.anchors and loose.average_speed == 0.0


def test_pipe_crawler_anchors_only_in_a_narrow_pipe():
    args = (lb.Gait(6, 1, 1, 1), fg.belt_length, fg.relaxed_body_diameter, fg.drum_radius,
            fg.stroke, 1.0)
    narrow = lb.PipeCrawler(*args, fg.pipe_inner_diameter, fg.stroke_efficiency)
    wide = lb.PipeCrawler(*args, 0.5, fg.stroke_efficiency)
    assert narrow.anchors and narrow.average_speed > 0
    assert not wide.anchors and wide.average_speed == 0.0
    assert wide.sample(np.array([30.0]))["mean"][0] == 0.0
    assert fg.experiment_crawler().average_speed == pytest.approx(fg.measured_speed, rel=1e-3)


def test_transition_fig10():
    tr = lb.transition("surge-yaw")
    n = tr.t.shape[0]
    for k in ("t", "x", "y", "z", "heading", "u", "speed", "deployment", "module_x"):
        assert getattr(tr, k).shape == (n,) and getattr(tr, k).dtype == np.float64
    assert tr.mode.shape == (n,)
    assert np.all(np.diff(tr.t) > 0)
    assert tr.mode[0] == "crawling" and tr.mode[-1] == "swimming"
    assert tr.mode[tr.exit_index] == "expanding" and tr.t[tr.exit_index] == tr.exit_time
    assert tr.t[tr.expanded_index] == tr.expanded_time == tr.exit_time + 1.0
    assert tr.end_time == pytest.approx(tr.expanded_time + 10.0)
    # Position and velocity continuous across the switch to swimming.
    i = tr.expanded_index
    assert abs(tr.x[i + 1] - tr.x[i]) < 0.02 and abs(tr.u[i + 1] - tr.u[i]) < 0.05
    # The deployment goes 0 -> 1 while expanding.
    assert tr.deployment[tr.exit_index] == 0.0 and tr.deployment[i] == 1.0
    # The module passes the pipe mouth (1.8 m) at the exit event.
    assert tr.module_x[tr.exit_index] == pytest.approx(1.8, abs=1e-9)
    # Swimming at 0.6 N tends to the paper's 0.374 m/s.
    long = lb.transition("six-dof-quat", swim_duration=60.0, sample_interval=0.05)
    assert long.u[-1] == pytest.approx(0.374, rel=2e-3)
    callable_thrust = lb.transition("surge", thrust=lambda t: [0.3, 0.3, 0, 0])
    np.testing.assert_array_equal(callable_thrust.x, lb.transition("surge").x)


def test_realtime_loop_statistics():
    m = lb.Model("six-dof-quat")
    loop = lb.RealtimeLoop(m, tick=1e-3)
    rep = loop.run(2000, [1, 1, 0.5, 0.5])
    assert isinstance(rep, lb.RealtimeReport)
    assert rep.ticks == 2000 and rep.overruns == 0
    assert rep.simulated_time == pytest.approx(2.0, rel=1e-12)
    assert loop.time == pytest.approx(2.0) and loop.ticks == 2000
    s = rep.compute
    assert s.count == 2000
    assert 0 < s.min <= s.p50 * 1.02 and s.p50 <= s.p99 * 1.02 and s.p99 <= s.max * 1.02
    assert s.mean < 1e-3 and rep.real_time_factor > 1.0
    # rk4 ticks under constant forces are simulate(rk4, dt = tick) bit for bit.
    run = lb.simulate(m, [1, 1, 0.5, 0.5], 2.0, 1e-3)
    assert loop.state.tobytes() == run.model_states[-1].tobytes()
    loop.reset(m.make_state(), 0.0)
    assert loop.ticks == 0 and loop.time == 0.0


def test_realtime_loop_with_a_python_controller_and_pacing():
    m = lb.Model("surge")
    calls = []

    def controller(t, x):
        calls.append(t)
        return [2.0 * (0.3 - x[1]), 2.0 * (0.3 - x[1]), 0, 0]

    loop = lb.RealtimeLoop(m, tick=0.01)
    loop.run(100, controller)
    assert len(calls) == 100  # once per tick
    assert calls[:3] == [0.0, 0.01, 0.02]
    paced = lb.RealtimeLoop(m, tick=0.002, paced=True)
    rep = paced.run(50, [1, 1, 0, 0])
    assert rep.wall_time >= 0.09 and rep.real_time_factor < 1.2
