"""Notebook API: Scenario -> Result with recorded parameters, custom trajectories, model mismatch, plot."""

from __future__ import annotations


import numpy as np
import pytest

from robofish.runtime import trajectories as T
from robofish.runtime.scenario import Scenario

pytestmark = pytest.mark.usefixtures("quiet_warnings")


def test_run_records_everything_and_plots():
    import matplotlib

    matplotlib.use("Agg")
    tr = T.from_callable(lambda t: [[0.02 * t, 0.02, 0, 0], [0.1, 0, 0, 0]], name="shifted line")
    sc = Scenario(trajectory=tr, controller="pi", duration=20, x0=[-0.05, 0.05, 0.0, 0, 0, 0],
                  gains={"K_P1": 3.0}, params={"K_D": 5e-3})
    r = sc.run()
    assert r.ok
    assert r.config["trajectory"] == "shifted line"
    assert r.config["gains_used"]["K_P1"] == 3.0 and r.config["params_used"]["K_D"] == 5e-3
    assert r.config["x0_used"] == [-0.05, 0.05, 0.0, 0, 0, 0]
    assert r.config["hold_period"] == pytest.approx(2 * np.pi / (3 * np.pi))
    n = r.tail.shape[1]
    assert r.t.shape == (n + 1,) and r.x.shape == (6, n + 1) and r.u.shape == (2, n)
    assert r.x_fine.shape[1] == r.t_fine.size == r.ref_fine.shape[1]
    assert np.all(np.degrees(r.tail[1]) <= 30 + 1e-9) and np.all(np.abs(np.degrees(r.tail[0])) <= 50 + 1e-9)
    fig = r.plot()
    assert len(fig.axes) == 3


def test_plant_only_parameters_make_a_model_mismatch():
    a = Scenario(trajectory="line", duration=30, seed=2).run()
    b = Scenario(trajectory="line", duration=30, seed=2, plant_params={"C_D": 1.5}).run()
    assert b.config["plant_params_used"]["C_D"] == 1.5 and b.config["params_used"]["C_D"] == 0.97
    assert a.ok and b.ok
    # More drag on the plant than the controller assumes: the fish is slower on average and lags (same x0),
    # and the controller, seeing the lag, asks for more thrust.
    assert b.x_fine[3].mean() < a.x_fine[3].mean() - 1e-4
    assert b.x[0, -1] < a.x[0, -1] - 0.005
    assert b.u[0].mean() > 1.2 * a.u[0].mean()


@pytest.mark.parametrize("d, match", [({"durration": 3}, "durration"), ({"controller": "lqr"}, "controller"),
                                       ({"plant": "sea"}, "plant"), ({"x0": [0, 0]}, "x0"),
                                       ({"n_sub": 0}, "n_sub"), ({"limits": {"alpha0_max_deg": -60}}, "alpha0"),
                                       ({"estimator": "kalman"}, "estimator"), ({"params": {"m_q": 1}}, "m_q")])
def test_bad_scenarios(d, match):
    with pytest.raises(ValueError, match=match):
        Scenario.from_dict(d).run()
