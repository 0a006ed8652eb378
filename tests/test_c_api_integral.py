"""The stable C API's integral law and governor (robofish_init_integral, robofish_set_governor; built with
-DROBOFISH_WITH_INTEGRAL): the same closed loop as the Python runtime, bit for bit in double, and their rules."""

from __future__ import annotations

import numpy as np
import pytest
from _c_api_fixtures import ERR_MASK, HostCApi, have_generated

from robofish import generated as G
from robofish.runtime import trajectories as trj
from robofish.runtime.backstepping import build_backstepping
from robofish.runtime.control import ControlOutput
from robofish.runtime.estimator import StateEstimator
from robofish.runtime.loop import simulate
from robofish.runtime.plants import make_plant
from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition

pytestmark = [pytest.mark.skipif(not have_generated(), reason="generated C missing"),
              pytest.mark.usefixtures("quiet_warnings")]
NOT_BUILT, NOT_INIT, GOVERNED = 0x8000, 0x0200, 0x0008


class CApiController:
    """The host-built C API as a runtime Controller (what a firmware does per hold)."""

    def __init__(self, api: HostCApi, like) -> None:
        self.api, self.like = api, like
        self.name, self.ref_at_estimate_time = "c_api", like.ref_at_estimate_time

    def reset(self) -> None:
        like = self.like
        assert self.api.init(like.p, like.k, like.limits.cfg(0.66), like.ki) == 0
        assert self.api.set_governor(like.governor) == 0
        self.state = np.zeros(like.internal_state().size)

    def internal_state(self) -> np.ndarray:
        return self.state.copy()

    def step(self, t, x_hat, ref, dt):
        st, o = self.api.step(x_hat, ref, dt)
        if st & ERR_MASK:
            raise ValueError(f"C API status {st:#x}")
        self.state = np.concatenate([o["lam_next"], o["xi_next"]]) if self.like.ki is not None else o["lam_next"]
        return ControlOutput(o["tail"], o["u"], o["v"], bool(st & 1), {"eta": float(o["eta"]), "g": float(o["g"])})


@pytest.fixture(scope="module")
def api(tmp_path_factory):
    return HostCApi(tmp_path_factory.mktemp("capi_integral"), "double", integral=True)


@pytest.mark.parametrize("name,options,traj,ahead", [
    ("backstepping_integral", {}, "circle", False),
    ("backstepping_integral", {}, "line", True),
    ("backstepping", {"governor": True}, "line", True),
    ("backstepping", {}, "circle", False),
])
def test_c_api_closed_loop_is_bit_identical_to_python(api, name, options, traj, ahead):
    tr = trj.make(traj)
    spec = InitialConditionSpec(along_min=0.0, along_max=0.4, heading_deg=180) if ahead else InitialConditionSpec()
    x0 = random_initial_condition(tr, 2020, spec)
    runs = []
    for use_c in (False, True):
        py, _ = build_backstepping(name, G.DEFAULT_PARAMS, dict(options))
        ctrl = CApiController(api, py) if use_c else py
        runs.append(simulate(make_plant("resolved", G.DEFAULT_PARAMS), ctrl, tr, x0, 80.0, 0.66,
                             StateEstimator("beat_mean")))
    a, b = runs
    assert a.ok and b.ok
    for series in ("tail", "u", "v", "ctrl_state", "x", "x_fine"):
        assert getattr(a, series).tobytes() == getattr(b, series).tobytes(), series
    if "g" in a.diagnostics and options.get("governor", name == "backstepping_integral"):
        assert a.diagnostics["g"].tobytes() == b.diagnostics["g"].tobytes()
        if ahead:
            assert np.any(a.diagnostics["g"] < 1), "the governor must act in this case"


def test_c_api_integral_rules(api):
    p, k, cfg, ki = G.DEFAULT_PARAMS, G.GAIN_PRESETS["sampled_data"], G.DEFAULT_CFG, G.DEFAULT_INTEGRAL_GAINS
    for bad_i in range(ki.size):
        for bad in (0.0, -1.0, np.nan, np.inf):
            kb = ki.copy()
            kb[bad_i] = bad
            assert api.init(p, k, cfg, kb) & 0x0800, (bad_i, bad)  # ERR_GAIN
            with pytest.raises(ValueError):
                G.validate_integral_gains(kb)
    assert api.init(p, k, cfg, ki) == 0
    for gov in ([0.0, 0.05], [1.0, 0.05], [0.4, 0.0], [0.4, 1.5], [np.nan, 0.05], [0.4, np.inf]):
        assert api.set_governor(np.array(gov)) & 0x1000, gov  # ERR_CFG
        with pytest.raises(ValueError):
            G.validate_governor(np.array(gov))
    assert api.set_governor(G.DEFAULT_GOVERNOR) == 0 and api.set_governor(None) == 0
    # the governor flags its action in the status
    assert api.set_governor(G.DEFAULT_GOVERNOR) == 0
    st, o = api.step(np.array([0.35, 0.0, 0.0, 0.0, 0.0, 0.0]), np.array([0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0.0]),
                     0.6667)
    assert st & GOVERNED and 0 < o["g"] < 1 and not st & ERR_MASK


def test_without_the_build_flag_the_integral_law_is_refused(tmp_path):
    plain = HostCApi(tmp_path, "double", integral=False)
    p, k, cfg = G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG
    assert plain.init(p, k, cfg, G.DEFAULT_INTEGRAL_GAINS) == NOT_BUILT
    assert plain.init(p, k, cfg) == 0
    assert plain.set_governor(G.DEFAULT_GOVERNOR) == NOT_BUILT
    assert plain.set_governor(None) == 0
    st, o = plain.step(np.zeros(6), np.array([0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0.0]), 0.6667)
    assert not st & ERR_MASK and np.all(o["xi_next"] == 0) and o["g"] == 1
