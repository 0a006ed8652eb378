"""Structural properties of the SymPy derivation (chain rule, error model, first stage, u cancellation)."""

from __future__ import annotations

import pytest
import sympy as sp

from robofish.derivation import symbols as S
from robofish.derivation.chain_rule import TimeDerivative, UnknownRateError
from robofish.derivation.functions import wrap_angle
from robofish.derivation.lyapunov import first_stage_identities
from robofish.derivation.params import K
from robofish.derivation.tracking import derive


def test_chain_rule_refuses_unknown_rates():
    d = TimeDerivative({S.X: S.Vcx}, constants=[S.P["m_b"]])
    assert d(S.X**2 * S.P["m_b"]) == 2 * S.X * S.Vcx * S.P["m_b"]
    with pytest.raises(UnknownRateError, match="u_1"):
        d(S.X * S.u1)
    with pytest.raises(ValueError, match="both constant"):
        TimeDerivative({S.X: S.Vcx}, constants=[S.X])


def test_wrap_angle_differentiates_as_identity():
    a = sp.Symbol("a", real=True)
    assert sp.diff(wrap_angle(3 * a), a) == 3
    assert float(wrap_angle(sp.Float(7.0))) == pytest.approx(7.0 - 2 * float(sp.pi))


def test_error_rates_are_eq21_in_error_coordinates():
    r = derive().error_rates
    assert sp.simplify(r[S.Xe] - (S.Vcx - S.Vr * sp.cos(S.psie) + S.wz * S.Ye)) == 0
    assert sp.simplify(r[S.Ye] - (S.Vcy + S.Vr * sp.sin(S.psie) - S.wz * S.Xe)) == 0
    assert r[S.psie] == S.wz - S.wr


def test_first_stage_closed_loop_conditions_hold_symbolically():
    assert first_stage_identities(derive()) == (0, 0)


def test_law_is_triangular_and_u_free():
    d = derive()
    assert d.B[1, 0] == 0 and d.eta == d.B[1, 1]
    residual = sp.Matrix([d.dt(d.Z1) + K["K_1"] * d.Z1, d.dt(d.Z2) + K["K_2"] * d.Z2])
    assert all(sp.expand(e) == 0 for e in residual.jacobian([S.u1, S.u2]))
    # v solves B v = Gamma
    v = sp.Matrix(d.v_solution)
    assert all(sp.simplify(e) == 0 for e in (d.B * v - d.Gamma))


def test_printed_model_variant_is_available():
    assert derive("printed").model.variant == "printed"
    with pytest.raises(ValueError, match="unknown model variant"):
        derive("other")
