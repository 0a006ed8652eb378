"""Validated calls return frozen dataclasses with real fields (dir(), tab completion), in output order; flags
are bools everywhere (the controller_step flags vector: a bool array); importing robofish.generated compiles
nothing."""

from __future__ import annotations

import dataclasses
import os
import subprocess
import sys

import numpy as np
import pytest

import robofish.generated as G

REF = np.array([0.0, 0.05, 0, 0, 0.0, 0, 0, 0, 0.05, 0, 0])
X = np.array([0.02, 0.01, 0.1, 0.0, 0.0, 0.0])


def test_fields_are_real_and_in_output_order():
    for name in ("backstepping_law", "controller_step", "tail_map", "reference_governor"):
        f = getattr(G, name)
        fields = tuple(fl.name for fl in dataclasses.fields(f.result_type))
        assert fields == f.output_names
        assert set(fields) <= set(dir(f.result_type))  # what tab completion lists
    r = G.controller_step(X, np.zeros(4), REF, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    assert isinstance(r, G.results.ControllerStepResult) and set(r.fields) <= set(dir(r))
    raw = G.controller_step.clone().fast(X, np.zeros(4), REF, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    for got, fast in zip(r, raw):  # unpacks like .fast
        np.testing.assert_array_equal(np.asarray(got, float).ravel(), np.asarray(fast, float).ravel())
    assert r["tail"] is r.tail and r.as_dict()["eta"] == r.eta
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.tail = None
    with pytest.raises(KeyError, match="fields"):
        r["nope"]


def test_flags_are_bools_everywhere():
    law = G.backstepping_law(X, np.zeros(4), REF, G.DEFAULT_PARAMS, G.DEFAULT_GAINS)
    step = G.controller_step(X, np.zeros(4), REF, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    gov = G.reference_governor(X, REF, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_GOVERNOR)
    assert type(law.ref_slow) is bool and type(law.eta_singular) is bool and type(gov.governed) is bool
    assert step.flags.dtype == np.bool_ and step.flags.shape == (3,)
    assert step.flags[1] == law.ref_slow and step.flags[2] == law.eta_singular
    assert isinstance(step.eta, float) and step.tail.dtype == np.float64


def test_import_compiles_nothing(tmp_path):
    env = dict(os.environ, ROBOFISH_CACHE=str(tmp_path))
    code = ("import robofish.generated as g, robofish.runtime.cli, robofish.runtime.experiments; "
            "assert 'controller_step' not in vars(g) and 'controller_step' in dir(g); print(g._backend._LIBS)")
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and p.stdout.strip() == "{}", p.stderr
    assert list(tmp_path.iterdir()) == []
