# GENERATED FILE -- DO NOT EDIT BY HAND. Regenerate with `make generate`.
# Rendered from templates/python/spec.py.jinja by derivation/codegen/generate.py (CasADi 3.8.2, SymPy 1.14.0).

"""Signatures of the generated functions: inputs, outputs, element names, CasADi work sizes, and the
accepted-domain checks of the validated call (derivation/codegen/domain.py: (check, input ports))."""

from typing import TypedDict

# (name, rows, cols, doc, element names) of an input or output
Port = tuple[str, int, int, str, list[str]]


class FunctionSpec(TypedDict):
    """One generated function: its C name, ports, CasADi work sizes, domain checks and size statistics."""

    c_name: str
    doc: str
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    sz_arg: int
    sz_res: int
    sz_iw: int
    sz_w: int
    checks: tuple[tuple[str, tuple[str, ...]], ...]
    n_instructions: int
    sympy_size: int
    has_f32: bool
    lane_kernel: bool  # a four-row batch kernel in c/sim/robofish_batch_lanes.c (double)


FUNCTIONS: dict[str, FunctionSpec] = {
    "backstepping_law": {
        "c_name": "robofish_backstepping_law",
        "doc": "Constrained backstepping law (eqs. 48-59); with lam = 0 the unconstrained law of eq. 46.",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
        ),
        "outputs": (
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs (eq. 46 at lam = 0), eqs. 58-59", ["v1", "v2"]),
            ("Xe", 1, 1, "X_e (m), eq. 16", ["Xe"]),
            ("Ye", 1, 1, "Y_e (m), eq. 16", ["Ye"]),
            ("psie", 1, 1, "psi_bar_e wrapped to (-pi, pi] (rad)", ["psie"]),
            ("Ze", 1, 1, "Z_e (rad), eq. 24", ["Ze"]),
            ("mu", 1, 1, "mu (1), eq. 31", ["mu"]),
            ("tau", 1, 1, "tau (1/s), eq. 30", ["tau"]),
            ("eta", 1, 1, "eta incl. omega_a^2 (true value, before the floor), eq. 43", ["eta"]),
            ("delta", 1, 1, "delta (corrected G) (1/s^2), eq. 40", ["delta"]),
            ("Z1", 1, 1, "Zbar_1 (m/s), eq. 50", ["Z1"]),
            ("Z2", 1, 1, "Zbar_2 (rad/s), eq. 51", ["Z2"]),
            ("V2", 1, 1, "Vbar_2, eq. 56", ["V2"]),
            ("ref_slow", 1, 1, "1 if V_r < V_MIN (reference lifted) (0/1)", ["ref_slow"]),
            ("eta_singular", 1, 1, "1 if |eta| below its floor (0/1)", ["eta_singular"]),
        ),
        "sz_arg": 5, "sz_res": 14, "sz_iw": 0, "sz_w": 75,
        "checks": (("params", ("p",)), ("gains", ("k",))),
        "n_instructions": 519, "sympy_size": 2919, "has_f32": True,
        "lane_kernel": True,
    },
    "aux_rhs": {
        "c_name": "robofish_aux_rhs",
        "doc": "Auxiliary system right-hand side (second eq. 38, corrected).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59", ["v1", "v2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
        ),
        "outputs": (
            (
                "lam_dot", 4, 1,
                (
                    "[lambda_1', lambda_2', lambda_3', lambda_4'] (m/s, m/s^2, rad/s, rad/s^2): auxiliary system rates "
                    "(derived input terms; docs/errata.md), eq. 38"
                ),
                ["lambda_1'", "lambda_2'", "lambda_3'", "lambda_4'"],
            ),
        ),
        "sz_arg": 7, "sz_res": 1, "sz_iw": 0, "sz_w": 20,
        "checks": (("params", ("p",)), ("gains", ("k",))),
        "n_instructions": 121, "sympy_size": 90, "has_f32": True,
        "lane_kernel": True,
    },
    "law_rates": {
        "c_name": "robofish_law_rates",
        "doc": "Time derivatives used by the law, from the chain-rule operator (verification and diagnostics).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59", ["v1", "v2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
        ),
        "outputs": (
            (
                "rates", 9, 1,
                (
                    "[X_e', Y_e', psi_bar_e', Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2'] (m/s, m/s, rad/s, rad/s, "
                    "1/s, 1/s^2, m/s^2, rad/s^2, ): along the averaged model with inputs u, nominal v"
                ),
                ["X_e'", "Y_e'", "psi_bar_e'", "Z_e'", "mu'", "tau'", "Zbar_1'", "Zbar_2'", "Vbar_2'"],
            ),
        ),
        "sz_arg": 7, "sz_res": 1, "sz_iw": 0, "sz_w": 86,
        "checks": (("params", ("p",)), ("gains", ("k",))),
        "n_instructions": 700, "sympy_size": 2274, "has_f32": True,
        "lane_kernel": True,
    },
    "tail_map": {
        "c_name": "robofish_tail_map",
        "doc": "Tail-beat map (alpha_0, alpha_a) -> (u1, u2).",
        "inputs": (
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
        ),
        "outputs": (
            (
                "u", 2, 1, "[u1, u2] (rad^2, rad^3): inputs of the tail parameters (alpha_a^2 form), eqs. 22-23",
                ["u1", "u2"],
            ),
        ),
        "sz_arg": 1, "sz_res": 1, "sz_iw": 0, "sz_w": 5,
        "checks": (),
        "n_instructions": 15, "sympy_size": 12, "has_f32": True,
        "lane_kernel": True,
    },
    "tail_map_jacobian": {
        "c_name": "robofish_tail_map_jacobian",
        "doc": "Jacobian of the tail-beat map.",
        "inputs": (
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
        ),
        "outputs": (
            ("J", 2, 2, "d(u1, u2)/d(alpha_0, alpha_a) (2 x 2)", []),
        ),
        "sz_arg": 1, "sz_res": 1, "sz_iw": 0, "sz_w": 6,
        "checks": (),
        "n_instructions": 25, "sympy_size": 0, "has_f32": True,
        "lane_kernel": True,
    },
    "tail_inverse": {
        "c_name": "robofish_tail_inverse",
        "doc": (
            "Invert eqs. 22-23 (consistent variant), saturate, and map back.\n\n    With A = alpha_a^2 and alpha_0 = "
            "v2/A, eq. 22 becomes g(A) = 0.375 A^3 - 3 A^2 + v1 A + 1.5 v2^2 = 0.\n    The thrust h(A) = 3A - 0.375A^2 "
            "- 1.5 v2^2/A reached at amplitude A is increasing on (0, A_max], so\n    the root in (0, A_max] is unique "
            "when v1 < h(A_max); otherwise A = A_max. g is concave there and\n    decreasing at its root, so Newton "
            "from any A0 >= root converges monotonically from above; A0 is the\n    root of the quadratic upper bound "
            "-a A^2 + v1 A + 1.5 v2^2 (a = 3 - 0.375 A_max), which is >= root.\n    Then alpha_0 = v2/A is clipped to "
            "[alpha0_min, alpha0_max] (alpha_0 = 0 if A = 0) and\n    alpha_a = sqrt(A) (<= alpha_a_max). u is "
            "recomputed from the clipped tail parameters.\n    "
        ),
        "inputs": (
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59", ["v1", "v2"]),
            (
                "cfg", 4, 1,
                "[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad): controller configuration, Sec. IV",
                ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"],
            ),
        ),
        "outputs": (
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): feasible tail parameters, eqs. 22-23", ["alpha_0", "alpha_a"]),
            (
                "u", 2, 1,
                "[u1, u2] (rad^2, rad^3): implementable inputs (eqs. 22-23 of the saturated tail), eqs. 22-23",
                ["u1", "u2"],
            ),
            ("saturated", 1, 1, "1 if u != v (0/1)", ["saturated"]),
        ),
        "sz_arg": 2, "sz_res": 3, "sz_iw": 0, "sz_w": 17,
        "checks": (("cfg", ("cfg",)),),
        "n_instructions": 173, "sympy_size": 0, "has_f32": True,
        "lane_kernel": True,
    },
    "controller_step": {
        "c_name": "robofish_controller_step",
        "doc": "One controller period: law (eqs. 48-59) -> inversion of eqs. 22-23 -> saturation -> auxiliary update.",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            (
                "cfg", 4, 1,
                "[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad): controller configuration, Sec. IV",
                ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"],
            ),
        ),
        "outputs": (
            (
                "tail", 2, 1,
                "[alpha_0, alpha_a] (rad): tail bias and amplitude to apply over the next period, eqs. 22-23",
                ["alpha_0", "alpha_a"],
            ),
            (
                "u", 2, 1,
                "[u1, u2] (rad^2, rad^3): implementable inputs (eqs. 22-23 of the saturated tail), eqs. 22-23",
                ["u1", "u2"],
            ),
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59", ["v1", "v2"]),
            (
                "lam_next", 4, 1,
                (
                    "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): lambda after dt (exact "
                    "zero-order-hold discretisation, x and u - v held), eqs. 48-51"
                ),
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "flags", 3, 1, "[saturated, ref_slow, eta_singular] (0/1): status flags",
                ["saturated", "ref_slow", "eta_singular"],
            ),
            ("eta", 1, 1, "eta incl. omega_a^2 (true value, before the floor), eq. 43", ["eta"]),
        ),
        "sz_arg": 6, "sz_res": 6, "sz_iw": 0, "sz_w": 60,
        "checks": (("params", ("p",)), ("gains", ("k",)), ("cfg", ("cfg",)), ("hold", ("k", "cfg"))),
        "n_instructions": 1021, "sympy_size": 2919, "has_f32": True,
        "lane_kernel": True,
    },
    "averaged_dynamics": {
        "c_name": "robofish_averaged_dynamics",
        "doc": "Averaged model (consistent variant).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "xdot", 6, 1,
                (
                    "[X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state "
                    "derivative, eqs. 2-4, 11-13"
                ),
                ["X'", "Y'", "psi'", "V_cx'", "V_cy'", "omega_z'"],
            ),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 23,
        "checks": (("params", ("p",)),),
        "n_instructions": 142, "sympy_size": 146, "has_f32": True,
        "lane_kernel": True,
    },
    "averaged_dynamics_jacobian": {
        "c_name": "robofish_averaged_dynamics_jacobian",
        "doc": "Jacobians of the averaged model.",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            ("A", 6, 6, "d xdot / d x (6 x 6)", []),
            ("B", 6, 2, "d xdot / d u (6 x 2)", []),
        ),
        "sz_arg": 3, "sz_res": 2, "sz_iw": 0, "sz_w": 31,
        "checks": (("params", ("p",)),),
        "n_instructions": 230, "sympy_size": 0, "has_f32": True,
        "lane_kernel": True,
    },
    "averaged_dynamics_printed": {
        "c_name": "robofish_averaged_dynamics_printed",
        "doc": "Averaged model exactly as printed (f3 without 1/J3); u still in the units of eqs. 22-23.",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "xdot", 6, 1,
                (
                    "[X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative "
                    "exactly as printed, eqs. 2-4, 11-13"
                ),
                ["X'", "Y'", "psi'", "V_cx'", "V_cy'", "omega_z'"],
            ),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 23,
        "checks": (("params", ("p",)),),
        "n_instructions": 141, "sympy_size": 144, "has_f32": True,
        "lane_kernel": True,
    },
    "averaged_rk4": {
        "c_name": "robofish_averaged_rk4",
        "doc": "One classical RK4 step of the averaged model, u held.",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            ("h", 1, 1, "step (s)", ["h"]),
        ),
        "outputs": (
            (
                "x_next", 6, 1,
                "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one RK4 step",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
        ),
        "sz_arg": 4, "sz_res": 1, "sz_iw": 0, "sz_w": 50,
        "checks": (("params", ("p",)),),
        "n_instructions": 398, "sympy_size": 0, "has_f32": True,
        "lane_kernel": True,
    },
    "path_speed_jet": {
        "c_name": "robofish_path_speed_jet",
        "doc": "Path speed and its derivatives, to use as u_r (V_r lifted to V_MIN if slower).",
        "inputs": (
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
        ),
        "outputs": (
            (
                "ur", 3, 1, "[V_r, V_r', V_r''] (m/s, m/s^2, m/s^3): path speed and its derivatives",
                ["V_r", "V_r'", "V_r''"],
            ),
        ),
        "sz_arg": 1, "sz_res": 1, "sz_iw": 0, "sz_w": 9,
        "checks": (),
        "n_instructions": 59, "sympy_size": 49, "has_f32": True,
        "lane_kernel": True,
    },
    "resolved_dynamics": {
        "c_name": "robofish_resolved_dynamics",
        "doc": "Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "alpha_jet", 3, 1, "[alpha, alpha', alpha''] (rad, rad/s, rad/s^2): instantaneous tail angle, eq. 1",
                ["alpha", "alpha'", "alpha''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "xdot", 6, 1,
                "[X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative",
                ["X'", "Y'", "psi'", "V_cx'", "V_cy'", "omega_z'"],
            ),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 49,
        "checks": (("params", ("p",)),),
        "n_instructions": 415, "sympy_size": 7366, "has_f32": False,
        "lane_kernel": True,
    },
    "resolved_rk4": {
        "c_name": "robofish_resolved_rk4",
        "doc": (
            "One RK4 step (Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant)) with "
            "alpha(t) = alpha_0 + alpha_a sin(omega_a t)."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("t", 1, 1, "time; tail angle alpha(t) = alpha_0 + alpha_a sin(omega_a t) (s)", ["t"]),
            ("h", 1, 1, "step (s)", ["h"]),
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "x_next", 6, 1,
                "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one RK4 step",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
        ),
        "sz_arg": 5, "sz_res": 1, "sz_iw": 0, "sz_w": 107,
        "checks": (("params", ("p",)),),
        "n_instructions": 1392, "sympy_size": 0, "has_f32": False,
        "lane_kernel": True,
    },
    "resolved_beat": {
        "c_name": "robofish_resolved_beat",
        "doc": (
            "One tail-beat period 2 pi/omega_a (Tail-beat-resolved model (Lighthill tip force + tail added mass; "
            "default variant)) from t0, 64 RK4 steps (a loop in C)."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("t0", 1, 1, "start time of the beat (s)", ["t0"]),
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "x_end", 6, 1, "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("x_sub", 6, 64, "states after each of the 64 RK4 steps (6 x 64; units of x)", []),
            (
                "x_mean", 6, 1,
                "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
        ),
        "sz_arg": 16, "sz_res": 6, "sz_iw": 0, "sz_w": 2498,
        "checks": (("params", ("p",)),),
        "n_instructions": 90088, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
    "resolved_beat_sensitivity": {
        "c_name": "robofish_resolved_beat_sensitivity",
        "doc": (
            "One beat (Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant)) as "
            "resolved_beat, with the exact Jacobians of x_end and x_mean (variational RK4)."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("t0", 1, 1, "start time of the beat (s)", ["t0"]),
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "x_end", 6, 1, "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "x_mean", 6, 1,
                "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("J_end", 6, 8, "d x_end / d(x, tail); columns X..omega_z, alpha_0, alpha_a (6 x 8)", []),
            ("J_mean", 6, 8, "d x_mean / d(x, tail) (6 x 8)", []),
        ),
        "sz_arg": 19, "sz_res": 10, "sz_iw": 0, "sz_w": 9765,
        "checks": (("params", ("p",)),),
        "n_instructions": 529984, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
    "resolved_dynamics_tip": {
        "c_name": "robofish_resolved_dynamics_tip",
        "doc": "Tail-beat-resolved model, Lighthill tip force only (no tail added-mass term).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "alpha_jet", 3, 1, "[alpha, alpha', alpha''] (rad, rad/s, rad/s^2): instantaneous tail angle, eq. 1",
                ["alpha", "alpha'", "alpha''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "xdot", 6, 1,
                "[X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative",
                ["X'", "Y'", "psi'", "V_cx'", "V_cy'", "omega_z'"],
            ),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 26,
        "checks": (("params", ("p",)),),
        "n_instructions": 144, "sympy_size": 309, "has_f32": False,
        "lane_kernel": True,
    },
    "resolved_rk4_tip": {
        "c_name": "robofish_resolved_rk4_tip",
        "doc": (
            "One RK4 step (Tail-beat-resolved model, Lighthill tip force only (no tail added-mass term)) with alpha(t) "
            "= alpha_0 + alpha_a sin(omega_a t)."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("t", 1, 1, "time; tail angle alpha(t) = alpha_0 + alpha_a sin(omega_a t) (s)", ["t"]),
            ("h", 1, 1, "step (s)", ["h"]),
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "x_next", 6, 1,
                "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one RK4 step",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
        ),
        "sz_arg": 5, "sz_res": 1, "sz_iw": 0, "sz_w": 66,
        "checks": (("params", ("p",)),),
        "n_instructions": 514, "sympy_size": 0, "has_f32": False,
        "lane_kernel": True,
    },
    "resolved_beat_tip": {
        "c_name": "robofish_resolved_beat_tip",
        "doc": (
            "One tail-beat period 2 pi/omega_a (Tail-beat-resolved model, Lighthill tip force only (no tail added-mass "
            "term)) from t0, 64 RK4 steps (a loop in C)."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("t0", 1, 1, "start time of the beat (s)", ["t0"]),
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
        ),
        "outputs": (
            (
                "x_end", 6, 1, "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("x_sub", 6, 64, "states after each of the 64 RK4 steps (6 x 64; units of x)", []),
            (
                "x_mean", 6, 1,
                "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
        ),
        "sz_arg": 16, "sz_res": 6, "sz_iw": 0, "sz_w": 2457,
        "checks": (("params", ("p",)),),
        "n_instructions": 33896, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
    "backstepping_law_integral": {
        "c_name": "robofish_backstepping_law_integral",
        "doc": (
            "Integral backstepping law (beyond the paper, docs/derivation.md): the design of eqs. 48-59 on E_x = X_e + "
            "k_ix xi_x and Z_e = psi_bar_e + phi + k_iy xi_y, xi' = g(e; band), re-derived."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            ("xi", 2, 1, "[xi_x, xi_y] (m s): integral states of the integral law", ["xi_x", "xi_y"]),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            (
                "ki", 5, 1,
                "[k_ix, k_iy, band_x, band_y, angle_max] (1/s, rad/(m s), m, m, rad): gains of the integral law",
                ["k_ix", "k_iy", "band_x", "band_y", "angle_max"],
            ),
        ),
        "outputs": (
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs (eq. 46 at lam = 0), eqs. 58-59", ["v1", "v2"]),
            ("Xe", 1, 1, "X_e (m), eq. 16", ["Xe"]),
            ("Ye", 1, 1, "Y_e (m), eq. 16", ["Ye"]),
            ("psie", 1, 1, "psi_bar_e wrapped to (-pi, pi] (rad)", ["psie"]),
            ("Ex", 1, 1, "E_x = X_e + k_ix xi_x (m)", ["Ex"]),
            ("Ze", 1, 1, "Z_e + k_iy xi_y (rad), eq. 24", ["Ze"]),
            ("mu", 1, 1, "mu (1), eq. 31", ["mu"]),
            ("tau", 1, 1, "tau + k_iy xi_y' (1/s), eq. 30", ["tau"]),
            ("eta", 1, 1, "eta incl. omega_a^2 (true value, before the floor), eq. 43", ["eta"]),
            ("delta", 1, 1, "delta (corrected G) (1/s^2), eq. 40", ["delta"]),
            ("Z1", 1, 1, "Zbar_1 (m/s), eq. 50", ["Z1"]),
            ("Z2", 1, 1, "Zbar_2 (rad/s), eq. 51", ["Z2"]),
            ("V2", 1, 1, "Vbar_2, eq. 56", ["V2"]),
            ("xi_dot", 2, 1, "[xi_x', xi_y'] (m): integrands g(X_e; band_x), g(Y_e; band_y)", ["xi_x'", "xi_y'"]),
            ("ref_slow", 1, 1, "1 if V_r < V_MIN (reference lifted) (0/1)", ["ref_slow"]),
            ("eta_singular", 1, 1, "1 if |eta| below its floor (0/1)", ["eta_singular"]),
        ),
        "sz_arg": 7, "sz_res": 16, "sz_iw": 0, "sz_w": 84,
        "checks": (("params", ("p",)), ("gains", ("k",)), ("integral_gains", ("ki",))),
        "n_instructions": 582, "sympy_size": 3336, "has_f32": True,
        "lane_kernel": True,
    },
    "law_rates_integral": {
        "c_name": "robofish_law_rates_integral",
        "doc": "Time derivatives used by the law, from the chain-rule operator (verification and diagnostics).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            ("xi", 2, 1, "[xi_x, xi_y] (m s): integral states of the integral law", ["xi_x", "xi_y"]),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59", ["v1", "v2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            (
                "ki", 5, 1,
                "[k_ix, k_iy, band_x, band_y, angle_max] (1/s, rad/(m s), m, m, rad): gains of the integral law",
                ["k_ix", "k_iy", "band_x", "band_y", "angle_max"],
            ),
        ),
        "outputs": (
            (
                "rates", 10, 1,
                (
                    "[X_e', Y_e', psi_bar_e', Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2', E_x'] (m/s, m/s, rad/s, "
                    "rad/s, 1/s, 1/s^2, m/s^2, rad/s^2, , m/s): along the averaged model with inputs u, nominal v"
                ),
                ["X_e'", "Y_e'", "psi_bar_e'", "Z_e'", "mu'", "tau'", "Zbar_1'", "Zbar_2'", "Vbar_2'", "E_x'"],
            ),
        ),
        "sz_arg": 9, "sz_res": 1, "sz_iw": 0, "sz_w": 99,
        "checks": (("params", ("p",)), ("gains", ("k",)), ("integral_gains", ("ki",))),
        "n_instructions": 794, "sympy_size": 2731, "has_f32": True,
        "lane_kernel": True,
    },
    "controller_step_integral": {
        "c_name": "robofish_controller_step_integral",
        "doc": (
            "One controller period: integral law -> inversion of eqs. 22-23 -> saturation -> auxiliary update -> "
            "integral update."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            ("xi", 2, 1, "[xi_x, xi_y] (m s): integral states of the integral law", ["xi_x", "xi_y"]),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            (
                "ki", 5, 1,
                "[k_ix, k_iy, band_x, band_y, angle_max] (1/s, rad/(m s), m, m, rad): gains of the integral law",
                ["k_ix", "k_iy", "band_x", "band_y", "angle_max"],
            ),
            (
                "cfg", 4, 1,
                "[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad): controller configuration, Sec. IV",
                ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"],
            ),
        ),
        "outputs": (
            (
                "tail", 2, 1,
                "[alpha_0, alpha_a] (rad): tail bias and amplitude to apply over the next period, eqs. 22-23",
                ["alpha_0", "alpha_a"],
            ),
            (
                "u", 2, 1,
                "[u1, u2] (rad^2, rad^3): implementable inputs (eqs. 22-23 of the saturated tail), eqs. 22-23",
                ["u1", "u2"],
            ),
            ("v", 2, 1, "[v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59", ["v1", "v2"]),
            (
                "lam_next", 4, 1,
                (
                    "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): lambda after dt (exact "
                    "zero-order-hold discretisation, x and u - v held), eqs. 48-51"
                ),
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "xi_next", 2, 1,
                (
                    "[xi_x, xi_y] (m s): xi after dt: xi + dt g(e) (rectangle rule), frozen while saturated, clamped "
                    "to |k_ix xi_x| <= band_x, |k_iy xi_y| <= angle_max"
                ),
                ["xi_x", "xi_y"],
            ),
            (
                "flags", 3, 1, "[saturated, ref_slow, eta_singular] (0/1): status flags",
                ["saturated", "ref_slow", "eta_singular"],
            ),
            ("eta", 1, 1, "eta incl. omega_a^2 (true value, before the floor), eq. 43", ["eta"]),
        ),
        "sz_arg": 8, "sz_res": 7, "sz_iw": 0, "sz_w": 68,
        "checks": (
            ("params", ("p",)), ("gains", ("k",)), ("cfg", ("cfg",)), ("integral_gains", ("ki",)),
            ("hold", ("k", "cfg")),
        ),
        "n_instructions": 1091, "sympy_size": 3336, "has_f32": True,
        "lane_kernel": True,
    },
    "reference_governor": {
        "c_name": "robofish_reference_governor",
        "doc": (
            "Desired-surge governor: the reference jet with u_r, u_r', u_r'' scaled by g (docs/derivation.md).\n\n    "
            "eta (eq. 43) vanishes on a parabola X_e = 1/(k_ze1 k_ze2 u_r) + K_f c8/(K_m c9) + (k_ze2 u_r/k_ze1) Y_e^2 "
            "inside\n    the operating range (fish ahead of its reference); beyond it eta changes sign and the law "
            "turns the fish\n    the wrong way. u_r enters the law only through phi, mu, tau (eqs. 25, 30-31) and eta; "
            "a smaller u_r moves the\n    parabola away (~1/u_r). g is the largest value in [g_min, 1] with rho(g) = "
            "eta(X_e, Y_e, g u_r) / eta(u_r = 0)\n    >= rho_min, found by bisection (eta(u_r = 0) = K_m c9 omega_a^2 "
            "< 0); g = 1 (the jet unchanged) whenever\n    rho(1) >= rho_min. The law itself is untouched; the path "
            "X_r, Y_r and its timing are unchanged.\n    "
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            ("gov", 2, 1, "[rho_min, g_min] (1): desired-surge governor settings", ["rho_min", "g_min"]),
        ),
        "outputs": (
            (
                "ref_gov", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): the reference jet with [u_r, u_r', u_r''] scaled by g"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            ("g", 1, 1, "scale of the desired surge u_r (1: unchanged) (1)", ["g"]),
            ("rho", 1, 1, "eta(X_e, Y_e, g u_r) / eta(u_r = 0) at the chosen g (eta = 0 at rho = 0) (1)", ["rho"]),
            ("rho_nominal", 1, 1, "the same at g = 1 (the jet as given) (1)", ["rho_nominal"]),
            ("governed", 1, 1, "1 if g < 1 (0/1)", ["governed"]),
        ),
        "sz_arg": 5, "sz_res": 5, "sz_iw": 0, "sz_w": 21,
        "checks": (("params", ("p",)), ("gains", ("k",)), ("governor", ("gov",))),
        "n_instructions": 371, "sympy_size": 0, "has_f32": True,
        "lane_kernel": True,
    },
    "aux_update": {
        "c_name": "robofish_aux_update",
        "doc": (
            "Exact zero-order-hold update of the auxiliary system over cfg[0] = dt with its input terms held (the last "
            "stage of controller_step)."
        ),
        "inputs": (
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "delta", 2, 1,
                (
                    "[delta_2, delta_4] (m/s^2, rad/s^2): input terms B[0,:] (u - v), B[1,:] (u - v) of lambda_2', "
                    "lambda_4', eq. 38"
                ),
                ["delta_2", "delta_4"],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            (
                "cfg", 4, 1,
                "[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad): controller configuration, Sec. IV",
                ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"],
            ),
        ),
        "outputs": (
            (
                "lam_next", 4, 1,
                (
                    "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): lambda after dt (the update "
                    "controller_step applies), eqs. 48-51"
                ),
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
        ),
        "sz_arg": 4, "sz_res": 1, "sz_iw": 0, "sz_w": 42,
        "checks": (("gains", ("k",)), ("cfg", ("cfg",)), ("hold", ("k", "cfg"))),
        "n_instructions": 398, "sympy_size": 0, "has_f32": True,
        "lane_kernel": True,
    },
    "ekf_predict": {
        "c_name": "robofish_ekf_predict",
        "doc": (
            "EKF prediction over one RK4 step h of the averaged model, u held: x_next, P_next = F P F^T + diag(q) h."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("cov", 6, 6, "state covariance, symmetric (6 x 6; units of x squared)", []),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            ("h", 1, 1, "step (s)", ["h"]),
            (
                "q", 6, 1,
                (
                    "[q_X, q_Y, q_psi, q_Vcx, q_Vcy, q_omega] (m^2/s, m^2/s, rad^2/s, m^2/s^3, m^2/s^3, rad^2/s^3): "
                    "process noise spectral densities"
                ),
                ["q_X", "q_Y", "q_psi", "q_Vcx", "q_Vcy", "q_omega"],
            ),
        ),
        "outputs": (
            (
                "x_next", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): predicted state (one RK4 step of "
                    "the averaged model)"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("cov_next", 6, 6, "predicted covariance (6 x 6)", []),
            ("F", 6, 6, "d x_next / d x (6 x 6)", []),
        ),
        "sz_arg": 6, "sz_res": 3, "sz_iw": 0, "sz_w": 140,
        "checks": (("params", ("p",)),),
        "n_instructions": 2005, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
    "ekf_update": {
        "c_name": "robofish_ekf_update",
        "doc": "EKF measurement update with the pose z = [X, Y, psi] (heading innovation wrapped).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("cov", 6, 6, "state covariance, symmetric (6 x 6; units of x squared)", []),
            ("z", 3, 1, "[X_meas, Y_meas, psi_meas] (m, m, rad): measured pose", ["X_meas", "Y_meas", "psi_meas"]),
            ("r", 3, 1, "[r_X, r_Y, r_psi] (m^2, m^2, rad^2): measurement noise variances", ["r_X", "r_Y", "r_psi"]),
        ),
        "outputs": (
            (
                "x_upd", 6, 1, "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): updated state",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("cov_upd", 6, 6, "updated covariance (Joseph form) (6 x 6)", []),
            (
                "innovation", 3, 1, "[y_X, y_Y, y_psi] (m, m, rad): z - [X, Y, psi] (heading wrapped)",
                ["y_X", "y_Y", "y_psi"],
            ),
            ("nis", 1, 1, "normalised innovation squared (1)", ["nis"]),
        ),
        "sz_arg": 4, "sz_res": 4, "sz_iw": 0, "sz_w": 95,
        "checks": (),
        "n_instructions": 985, "sympy_size": 0, "has_f32": False,
        "lane_kernel": True,
    },
    "resolved_dynamics_current": {
        "c_name": "robofish_resolved_dynamics_current",
        "doc": (
            "Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant) in a uniform water "
            "current."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "alpha_jet", 3, 1, "[alpha, alpha', alpha''] (rad, rad/s, rad/s^2): instantaneous tail angle, eq. 1",
                ["alpha", "alpha'", "alpha''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            ("w", 2, 1, "[w_x, w_y] (m/s): uniform water current in {I}", ["w_x", "w_y"]),
        ),
        "outputs": (
            (
                "xdot", 6, 1,
                (
                    "[X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative "
                    "(velocities relative to the water)"
                ),
                ["X'", "Y'", "psi'", "V_cx'", "V_cy'", "omega_z'"],
            ),
        ),
        "sz_arg": 4, "sz_res": 1, "sz_iw": 0, "sz_w": 49,
        "checks": (("params", ("p",)),),
        "n_instructions": 419, "sympy_size": 7368, "has_f32": False,
        "lane_kernel": True,
    },
    "resolved_beat_current": {
        "c_name": "robofish_resolved_beat_current",
        "doc": (
            "One tail-beat period 2 pi/omega_a (Tail-beat-resolved model (Lighthill tip force + tail added mass; "
            "default variant) in a uniform water current) from t0, 64 RK4 steps (a loop in C), current w(t) = cur[0:2] "
            "+ cur[2:4] (t - t0)."
        ),
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("t0", 1, 1, "start time of the beat (s)", ["t0"]),
            ("tail", 2, 1, "[alpha_0, alpha_a] (rad): tail bias and amplitude, eqs. 22-23", ["alpha_0", "alpha_a"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "cur", 4, 1,
                (
                    "[w_x, w_y, w_x', w_y'] (m/s, m/s, m/s^2, m/s^2): water current in {I} at t0 and its rate: w(t) = "
                    "w(t0) + w' (t - t0)"
                ),
                ["w_x", "w_y", "w_x'", "w_y'"],
            ),
        ),
        "outputs": (
            (
                "x_end", 6, 1, "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("x_sub", 6, 64, "states after each of the 64 RK4 steps (6 x 64; units of x)", []),
            (
                "x_mean", 6, 1,
                "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)",
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
        ),
        "sz_arg": 26, "sz_res": 9, "sz_iw": 0, "sz_w": 2899,
        "checks": (("params", ("p",)),),
        "n_instructions": 90944, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
    "controller_step_jacobian": {
        "c_name": "robofish_controller_step_jacobian",
        "doc": "Jacobian of controller_step (sampled-data linearisation, robofish.runtime.sampled_data).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            (
                "cfg", 4, 1,
                "[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad): controller configuration, Sec. IV",
                ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"],
            ),
        ),
        "outputs": (
            ("J", 8, 10, "d(tail, u, lam_next) / d(x, lam); x is the state the controller sees (8 x 10)", []),
        ),
        "sz_arg": 6, "sz_res": 1, "sz_iw": 0, "sz_w": 258,
        "checks": (("params", ("p",)), ("gains", ("k",)), ("cfg", ("cfg",)), ("hold", ("k", "cfg"))),
        "n_instructions": 3773, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
    "averaged_rk4_jacobian": {
        "c_name": "robofish_averaged_rk4_jacobian",
        "doc": "Jacobian of one averaged_rk4 step (sampled-data linearisation).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            ("u", 2, 1, "[u1, u2] (rad^2, rad^3): implementable inputs, eqs. 22-23", ["u1", "u2"]),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            ("h", 1, 1, "step (s)", ["h"]),
        ),
        "outputs": (
            ("J", 6, 8, "d x_next / d(x, u) (6 x 8)", []),
        ),
        "sz_arg": 4, "sz_res": 1, "sz_iw": 0, "sz_w": 121,
        "checks": (("params", ("p",)),),
        "n_instructions": 1865, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
    "controller_step_integral_jacobian": {
        "c_name": "robofish_controller_step_integral_jacobian",
        "doc": "Jacobian of controller_step_integral (sampled-data linearisation, robofish.runtime.sampled_data).",
        "inputs": (
            (
                "x", 6, 1,
                (
                    "[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading "
                    "in {I}, velocities in {B}, eqs. 2-4, 11-13"
                ),
                ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"],
            ),
            (
                "lam", 4, 1,
                "[lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51",
                ["lambda_1", "lambda_2", "lambda_3", "lambda_4"],
            ),
            ("xi", 2, 1, "[xi_x, xi_y] (m s): integral states of the integral law", ["xi_x", "xi_y"]),
            (
                "ref", 11, 1,
                (
                    "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, "
                    "m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with "
                    "their derivatives, eq. 19"
                ),
                ["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"],
            ),
            (
                "p", 16, 1,
                (
                    "[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (kg, kg, kg, kg "
                    "m^2, kg m^2, kg/m^3, m^2, 1, 1, kg m^2, m, m, m, 1, 1, rad/s): model parameters, Table I"
                ),
                [
                    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m",
                    "omega_a",
                ],
            ),
            (
                "k", 10, 1,
                (
                    "[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (1/s, 1/s, 1/s, 1/s, 1/s, "
                    "1/s, 1/s, 1/s, 1, s/m^2): controller gains, Sec. IV"
                ),
                ["K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2"],
            ),
            (
                "ki", 5, 1,
                "[k_ix, k_iy, band_x, band_y, angle_max] (1/s, rad/(m s), m, m, rad): gains of the integral law",
                ["k_ix", "k_iy", "band_x", "band_y", "angle_max"],
            ),
            (
                "cfg", 4, 1,
                "[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad): controller configuration, Sec. IV",
                ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"],
            ),
        ),
        "outputs": (
            (
                "J", 10, 12,
                "d(tail, u, lam_next, xi_next) / d(x, lam, xi); x is the state the controller sees (10 x 12)", [],
            ),
        ),
        "sz_arg": 8, "sz_res": 1, "sz_iw": 0, "sz_w": 294,
        "checks": (
            ("params", ("p",)), ("gains", ("k",)), ("cfg", ("cfg",)), ("integral_gains", ("ki",)),
            ("hold", ("k", "cfg")),
        ),
        "n_instructions": 4456, "sympy_size": 0, "has_f32": False,
        "lane_kernel": False,
    },
}

# C sources of the host shared library, relative to generated/c (kernels/ and sim/), and its -I folders.
C_SOURCES = (
    "kernels/robofish_backstepping_law.c",
    "kernels/robofish_aux_rhs.c",
    "kernels/robofish_law_rates.c",
    "kernels/robofish_tail_map.c",
    "kernels/robofish_tail_map_jacobian.c",
    "kernels/robofish_tail_inverse.c",
    "kernels/robofish_controller_step.c",
    "sim/robofish_averaged_dynamics.c",
    "sim/robofish_averaged_dynamics_jacobian.c",
    "sim/robofish_averaged_dynamics_printed.c",
    "sim/robofish_averaged_rk4.c",
    "sim/robofish_path_speed_jet.c",
    "sim/robofish_resolved_dynamics.c",
    "sim/robofish_resolved_rk4.c",
    "sim/robofish_resolved_beat.c",
    "sim/robofish_resolved_beat_sensitivity.c",
    "sim/robofish_resolved_dynamics_tip.c",
    "sim/robofish_resolved_rk4_tip.c",
    "sim/robofish_resolved_beat_tip.c",
    "kernels/robofish_backstepping_law_integral.c",
    "kernels/robofish_law_rates_integral.c",
    "kernels/robofish_controller_step_integral.c",
    "kernels/robofish_reference_governor.c",
    "kernels/robofish_aux_update.c",
    "sim/robofish_ekf_predict.c",
    "sim/robofish_ekf_update.c",
    "sim/robofish_resolved_dynamics_current.c",
    "sim/robofish_resolved_beat_current.c",
    "sim/robofish_controller_step_jacobian.c",
    "sim/robofish_averaged_rk4_jacobian.c",
    "sim/robofish_controller_step_integral_jacobian.c",
    "sim/robofish_batch.c",
    "sim/robofish_batch_lanes.c",
    "sim/robofish_sim_loop.c",
)
C_SOURCES_F32 = (
    "kernels/robofish_backstepping_law_f32.c",
    "kernels/robofish_aux_rhs_f32.c",
    "kernels/robofish_law_rates_f32.c",
    "kernels/robofish_tail_map_f32.c",
    "kernels/robofish_tail_map_jacobian_f32.c",
    "kernels/robofish_tail_inverse_f32.c",
    "kernels/robofish_controller_step_f32.c",
    "sim/robofish_averaged_dynamics_f32.c",
    "sim/robofish_averaged_dynamics_jacobian_f32.c",
    "sim/robofish_averaged_dynamics_printed_f32.c",
    "sim/robofish_averaged_rk4_f32.c",
    "sim/robofish_path_speed_jet_f32.c",
    "kernels/robofish_backstepping_law_integral_f32.c",
    "kernels/robofish_law_rates_integral_f32.c",
    "kernels/robofish_controller_step_integral_f32.c",
    "kernels/robofish_reference_governor_f32.c",
    "kernels/robofish_aux_update_f32.c",
    "sim/robofish_batch_f32.c",
)
# SHA-256 of the C sources above: the key of the compiled-library cache.
SOURCE_SHA256 = "a920803857070cc3ad787a630294672fb3d9783b2a6b665c7803f9cdba83fd1f"
SOURCE_SHA256_F32 = "517816dd6c4c799664a021209bca669fb2aeb4f12e3ec9107e5f44223b080ac9"
C_INCLUDE_DIRS = ("kernels", "sim")

# The C API's contract (derivation/codegen/api_tables.py, the tables robofish.h is rendered from):
# status bits {name: (bit, robofish_status_str message, is_error)}, the order in which status_str picks its
# message, the API version (ROBOFISH_API_VERSION) and the golden-vector tolerances of the C checks.
STATUS: dict[str, tuple[int, str, bool]] = {
    "SATURATED": (0x0001, "saturated", False),
    "REF_SLOW": (0x0002, "reference speed ~ 0 (guarded)", False),
    "ETA_SINGULAR": (0x0004, "eta singular (guarded)", False),
    "GOVERNED": (0x0008, "desired surge governed (eta near its zero)", False),
    "ERR_NULL": (0x0010, "null pointer argument", True),
    "ERR_X": (0x0020, "non-finite state x", True),
    "ERR_REF": (0x0040, "non-finite reference", True),
    "ERR_DT": (0x0080, "dt non-finite, not positive or above DT_MAX", True),
    "ERR_LAM": (0x0100, "non-finite lambda", True),
    "ERR_NOT_INIT": (0x0200, "controller not initialised", True),
    "ERR_PARAM": (0x0400, "invalid parameter", True),
    "ERR_GAIN": (0x0800, "invalid gain", True),
    "ERR_CFG": (0x1000, "invalid configuration", True),
    "ERR_WORK": (0x2000, "generated code does not fit the fixed buffers", True),
    "ERR_NUMERIC": (0x4000, "numerical overflow", True),
    "ERR_NOT_BUILT": (0x8000, "integral law / governor not compiled in", True),
}
STATUS_PRIORITY = (
    "ERR_WORK", "ERR_NOT_BUILT", "ERR_NULL", "ERR_NOT_INIT", "ERR_PARAM", "ERR_GAIN", "ERR_CFG", "ERR_X", "ERR_REF",
    "ERR_DT", "ERR_LAM", "ERR_NUMERIC", "ETA_SINGULAR", "GOVERNED", "REF_SLOW", "SATURATED",
)
FLAG_MASK = 0x000F
ERR_MASK = 0xFFF0
API_VERSION = (1, 0, 0)
TOLERANCES = {
    "double": {"tail": 1e-12, "floor_tail": 1e-09, "other": 1e-12, "floor_other": 0.001},
    "float32": {"tail": 0.0001, "floor_tail": 0.001, "other": 0.0001, "floor_other": 0.001},
}
