"""One corpus of bad and extreme inputs (> 10^4 per precision) through the validated Python ``controller_step``
and the C API (init / reset / step_full of a host build, through ctypes).

Asserted for every input: the same accept/reject decision; on reject, the Python ValueError names a cause the
C API also reports (or a non-finite x / ref / lam, which Python checks before the domain rules while C's init
never sees them); on accept, bit-identical outputs and the same flags.
"""

from __future__ import annotations

import re
import shutil
import warnings

import numpy as np
import pytest

import robofish.generated as G
from robofish.generated import _spec
from _c_api_fixtures import HostCApi, have_generated

pytestmark = [pytest.mark.skipif(not have_generated(), reason="generated/c not present (make generate)"),
              pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")]

_BIT = {name: bit for name, (bit, _msg, _err) in _spec.STATUS.items()}  # robofish.h (api_tables.STATUS)
ERR_X, ERR_REF, ERR_DT, ERR_LAM = _BIT["ERR_X"], _BIT["ERR_REF"], _BIT["ERR_DT"], _BIT["ERR_LAM"]
ERR_PARAM, ERR_GAIN, ERR_CFG, ERR_NUMERIC = _BIT["ERR_PARAM"], _BIT["ERR_GAIN"], _BIT["ERR_CFG"], _BIT["ERR_NUMERIC"]
PORTS = ("x", "lam", "ref", "p", "k", "cfg")
PORT_BIT = {"x": ERR_X, "ref": ERR_REF, "lam": ERR_LAM, "p": ERR_PARAM, "k": ERR_GAIN, "cfg": ERR_CFG}
SPECIALS = (0.0, np.inf, -np.inf, np.nan, 1e300, -1e300, 1e-300, -1e-300, 1e308, -1e308, 1e39, -1e39)

LINE_REF = np.array([0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0])
CIRCLE_REF = np.array([0.0, 0.018, 0.0, -1.6e-4, 0.2, 0.0, -1.6e-3, 0.0, 0.018, 0.0, 0.0])
BASES = (
    (np.array([0.0, 0.01, 0.0, 0.02, 0.0, 0.0]), np.zeros(4), LINE_REF),
    (np.array([-0.05, 0.12, 0.4, 0.015, 0.002, -0.05]), np.array([0.01, -0.002, 0.05, 0.01]), CIRCLE_REF),
)


def _defaults() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return G.DEFAULT_PARAMS.copy(), G.DEFAULT_GAINS.copy(), G.DEFAULT_CFG.copy()


def corpus(n_random: int = 9000, seed: int = 8) -> list[tuple[np.ndarray, ...]]:
    """Every element of every input at every special value and at minus its default (or -1), on two bases;
    then random valid inputs with 0-3 elements replaced by specials, log-uniform magnitudes or scaled defaults."""
    cases = []
    for x, lam, ref in BASES:
        base = (x, lam, ref, *_defaults())
        for port, vec in zip(PORTS, base):
            for i in range(vec.size):
                negative = -abs(vec[i]) if vec[i] != 0 else -1.0
                for value in (*SPECIALS, negative):
                    case = [v.copy() for v in base]
                    case[PORTS.index(port)][i] = value
                    cases.append(tuple(case))
    rng = np.random.default_rng(seed)
    for _ in range(n_random):
        x = np.array([rng.normal(0, 0.2), rng.normal(0, 0.2), rng.uniform(-np.pi, np.pi), rng.normal(0.02, 0.05),
                      rng.normal(0, 0.02), rng.normal(0, 0.3)])
        lam = rng.normal(0, 0.05, 4)
        ref = (LINE_REF if rng.random() < 0.5 else CIRCLE_REF) * rng.uniform(0.2, 3.0)
        p, k, cfg = _defaults()
        p = p * rng.uniform(0.5, 1.5, p.size)
        k = k * rng.uniform(0.3, 3.0, k.size)
        cfg[0] = rng.uniform(0.05, 2.0)
        case = [x, lam, ref, p, k, cfg]
        for _ in range(rng.integers(0, 4)):
            vec = case[rng.integers(0, len(case))]
            i = int(rng.integers(0, vec.size))
            r = rng.random()
            if r < 0.5:
                vec[i] = SPECIALS[rng.integers(0, len(SPECIALS))]
            elif r < 0.8:
                vec[i] = rng.choice((-1, 1)) * 10.0 ** rng.uniform(-320, 308)
            else:
                with np.errstate(over="ignore"):
                    vec[i] = vec[i] * rng.uniform(-5, 5) if vec[i] else rng.uniform(-5, 5)
        cases.append(tuple(case))
    return cases


def python_cause(msg: str) -> int:
    """The C status bit a Python ValueError message corresponds to."""
    if "numerical overflow" in msg:
        return ERR_NUMERIC
    m = re.search(r"argument '(\w+)'", msg)
    if m:
        return PORT_BIT[m.group(1)]
    if "max(zeta_i) * dt" in msg or "cfg" in msg:
        return ERR_CFG
    if "parameter" in msg:
        return ERR_PARAM
    if "gain" in msg:
        return ERR_GAIN
    raise AssertionError(f"message names no cause: {msg}")


@pytest.fixture(scope="module")
def cases():
    c = corpus()
    assert len(c) >= 10_000
    return c


@pytest.mark.parametrize("precision", ["double", "float32"])
def test_python_and_c_agree_on_every_input(tmp_path_factory, cases, precision):
    capi = HostCApi(tmp_path_factory.mktemp(f"capi_{precision}"), precision)
    py = G.controller_step if precision == "double" else G.load("controller_step", precision="float32")
    counts: dict[str, int] = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for n, case in enumerate(cases):
            st, stage, c_out = capi.run(*case)
            try:
                r = py(*case)
                py_msg = None
            except ValueError as exc:
                py_msg = str(exc)
            where = f"case {n} ({precision}): {[v.tolist() for v in case]}"
            c_ok = c_out is not None
            assert (py_msg is None) == c_ok, f"{where}: C status {st:#x} at {stage}, Python: {py_msg or 'accepted'}"
            if c_ok:
                for name in ("tail", "u", "v", "lam_next"):
                    np.testing.assert_array_equal(getattr(r, name), c_out[name], err_msg=f"{where}: {name}")
                np.testing.assert_array_equal(r.flags, [st & 1 != 0, st & 2 != 0, st & 4 != 0], err_msg=where)
                counts["accepted"] = counts.get("accepted", 0) + 1
                continue
            cause = python_cause(py_msg)
            with np.errstate(over="ignore"):
                nonfinite = {PORT_BIT[p] for p, v in zip(PORTS, case) if p in ("x", "ref", "lam")
                             and not np.all(np.isfinite(v.astype(capi.dtype)))}
            assert cause & st or cause in nonfinite, f"{where}: C status {st:#x} at {stage}, Python: {py_msg}"
            counts[f"{cause:#x}"] = counts.get(f"{cause:#x}", 0) + 1
    # every cause occurs, and a good share of the corpus is accepted (outputs compared)
    for bit in (ERR_X, ERR_REF, ERR_LAM, ERR_PARAM, ERR_GAIN, ERR_CFG, ERR_NUMERIC):
        assert counts.get(f"{bit:#x}", 0) > 0, (bit, counts)
    assert counts["accepted"] > 2000, counts


def test_issue_examples_are_rejected_with_the_cause():
    """X = 1e308 (NaN internals), rho = 0 (v = [nan, -inf]), m_b < 0 (plausible answer before)."""
    x, lam, ref = BASES[0]
    p, k, cfg = _defaults()
    big = x.copy()
    big[0] = 1e308
    with pytest.raises(ValueError, match="numerical overflow: output 'v'"):
        G.controller_step(big, lam, ref, p, k, cfg)
    for name, value in (("rho", 0.0), ("m_b", -0.1)):
        bad = p.copy()
        bad[G.PARAM_NAMES.index(name)] = value
        with pytest.raises(ValueError, match=f"parameter '{name}' must be > 0"):
            G.controller_step(x, lam, ref, bad, k, cfg)


def test_float32_overflow_is_rejected_naming_the_argument():
    f32 = G.load("controller_step", precision="float32")
    x, lam, ref = BASES[0]
    p, k, cfg = _defaults()
    big = x.copy()
    big[0] = 1e39
    with pytest.raises(ValueError, match=r"argument 'x' element 0 \(X\) is 1e\+39, which overflows float32"):
        f32(big, lam, ref, p, k, cfg)
    k2 = k.copy()
    k2[0] = -1e39
    with pytest.raises(ValueError, match=r"argument 'k' element 0 \(K_Xe\).*overflows float32"):
        f32(x, lam, ref, p, k2, cfg)


def test_every_function_with_p_k_or_cfg_gets_the_checks():
    """The checks come from the input ports (generated table), not from a list of function names."""
    for name, spec in G.FUNCTIONS.items():
        ports = {i[0] for i in spec["inputs"]}
        checks = {c for c, _ in spec["checks"]}
        assert ("params" in checks) == ("p" in ports), name
        assert ("gains" in checks) == ("k" in ports), name
        assert ("cfg" in checks) == ("cfg" in ports), name
        assert ("hold" in checks) == ({"k", "cfg"} <= ports), name
    x, lam, ref = BASES[0]
    p = G.DEFAULT_PARAMS.copy()
    p[G.PARAM_NAMES.index("J_az")] = 0.01  # J3 = J_bz - J_az < 0
    with pytest.raises(ValueError, match="averaged_dynamics: non-physical parameters: J3"):
        G.averaged_dynamics(x, np.zeros(2), p)
    with pytest.raises(ValueError, match="averaged_rk4: numerical overflow"):
        G.averaged_rk4(np.array([0, 0, 0, 1e200, 0, 0.0]), np.zeros(2), G.DEFAULT_PARAMS, 0.1)
