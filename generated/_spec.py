# GENERATED FILE -- DO NOT EDIT BY HAND. Regenerate with `make generate`.
# Rendered from templates/python/spec.py.jinja by derivation/codegen/generate.py (CasADi 3.8.2, SymPy 1.14.0).

"""Signatures of the generated functions: inputs, outputs, element names, CasADi work sizes, and the
accepted-domain checks of the validated call (derivation/codegen/domain.py: (check, input ports))."""

FUNCTIONS = {
    "backstepping_law": {
        "c_name": "robofish_backstepping_law",
        "doc": 'Constrained backstepping law (eqs. 48-59); with lam = 0 the unconstrained law of eq. 46.',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("lam", 4, 1, '[lambda_1, lambda_2, lambda_3, lambda_4] (auxiliary system, eqs. 48-51)', ['lambda_1', 'lambda_2', 'lambda_3', 'lambda_4']),
            ("ref", 11, 1, "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, ...)", ['X_r', "X_r'", "X_r''", "X_r'''", 'Y_r', "Y_r'", "Y_r''", "Y_r'''", 'u_r', "u_r'", "u_r''"]),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
            ("k", 10, 1, '[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (Sec. IV)', ['K_Xe', 'K_Ze', 'K_1', 'K_2', 'zeta_1', 'zeta_2', 'zeta_3', 'zeta_4', 'k_ze1', 'k_ze2']),
        ),
        "outputs": (
            ("v", 2, 1, '[v1, v2] nominal inputs, eqs. 58-59 (eq. 46 at lam = 0)', ['v1', 'v2']),
            ("Xe", 1, 1, 'X_e (m), eq. 16', ['0']),
            ("Ye", 1, 1, 'Y_e (m), eq. 16', ['0']),
            ("psie", 1, 1, 'psi_bar_e (rad) wrapped to (-pi, pi]', ['0']),
            ("Ze", 1, 1, 'Z_e (rad), eq. 24', ['0']),
            ("mu", 1, 1, 'mu, eq. 31', ['0']),
            ("tau", 1, 1, 'tau (1/s), eq. 30', ['0']),
            ("eta", 1, 1, 'eta, eq. 43 incl. omega_a^2 (true value, before the floor)', ['0']),
            ("delta", 1, 1, 'delta (1/s^2), eq. 40 (corrected G)', ['0']),
            ("Z1", 1, 1, 'Zbar_1 (m/s), eq. 50', ['0']),
            ("Z2", 1, 1, 'Zbar_2 (rad/s), eq. 51', ['0']),
            ("V2", 1, 1, 'Vbar_2, eq. 56', ['0']),
            ("ref_slow", 1, 1, '1 if V_r < V_MIN (reference lifted)', ['0']),
            ("eta_singular", 1, 1, '1 if |eta| below its floor', ['0']),
        ),
        "sz_arg": 5, "sz_res": 14, "sz_iw": 0, "sz_w": 78,
        "checks": (('params', ('p',)), ('gains', ('k',))),
        "n_instructions": 587, "sympy_size": 4091, "has_f32": True,
    },
    "aux_rhs": {
        "c_name": "robofish_aux_rhs",
        "doc": 'Auxiliary system right-hand side (second eq. 38, corrected).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("lam", 4, 1, '[lambda_1, lambda_2, lambda_3, lambda_4] (auxiliary system, eqs. 48-51)', ['lambda_1', 'lambda_2', 'lambda_3', 'lambda_4']),
            ("ref", 11, 1, "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, ...)", ['X_r', "X_r'", "X_r''", "X_r'''", 'Y_r', "Y_r'", "Y_r''", "Y_r'''", 'u_r', "u_r'", "u_r''"]),
            ("u", 2, 1, '[u1, u2] implementable inputs of eqs. 22-23', ['u1', 'u2']),
            ("v", 2, 1, '[v1, v2] nominal inputs of eqs. 58-59', ['v1', 'v2']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
            ("k", 10, 1, '[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (Sec. IV)', ['K_Xe', 'K_Ze', 'K_1', 'K_2', 'zeta_1', 'zeta_2', 'zeta_3', 'zeta_4', 'k_ze1', 'k_ze2']),
        ),
        "outputs": (
            ("lam_dot", 4, 1, "[lambda_1' .. lambda_4'] (derived input terms; see errata)", ['0', '1', '2', '3']),
        ),
        "sz_arg": 7, "sz_res": 1, "sz_iw": 0, "sz_w": 20,
        "checks": (('params', ('p',)), ('gains', ('k',))),
        "n_instructions": 121, "sympy_size": 90, "has_f32": True,
    },
    "law_rates": {
        "c_name": "robofish_law_rates",
        "doc": 'Time derivatives used by the law, from the chain-rule operator (verification and diagnostics).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("lam", 4, 1, '[lambda_1, lambda_2, lambda_3, lambda_4] (auxiliary system, eqs. 48-51)', ['lambda_1', 'lambda_2', 'lambda_3', 'lambda_4']),
            ("ref", 11, 1, "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, ...)", ['X_r', "X_r'", "X_r''", "X_r'''", 'Y_r', "Y_r'", "Y_r''", "Y_r'''", 'u_r', "u_r'", "u_r''"]),
            ("u", 2, 1, '[u1, u2] implementable inputs of eqs. 22-23', ['u1', 'u2']),
            ("v", 2, 1, '[v1, v2] nominal inputs of eqs. 58-59', ['v1', 'v2']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
            ("k", 10, 1, '[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (Sec. IV)', ['K_Xe', 'K_Ze', 'K_1', 'K_2', 'zeta_1', 'zeta_2', 'zeta_3', 'zeta_4', 'k_ze1', 'k_ze2']),
        ),
        "outputs": (
            ("rates", 9, 1, "[X_e', Y_e', psi_bar_e', Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2'] along the averaged model with inputs u, nominal v", ["X_e'", "Y_e'", "psi_bar_e'", "Z_e'", "mu'", "tau'", "Zbar_1'", "Zbar_2'", "Vbar_2'"]),
        ),
        "sz_arg": 7, "sz_res": 1, "sz_iw": 0, "sz_w": 91,
        "checks": (('params', ('p',)), ('gains', ('k',))),
        "n_instructions": 709, "sympy_size": 2995, "has_f32": True,
    },
    "tail_map": {
        "c_name": "robofish_tail_map",
        "doc": 'Tail-beat map (alpha_0, alpha_a) -> (u1, u2).',
        "inputs": (
            ("tail", 2, 1, '[alpha_0, alpha_a] tail bias and amplitude (rad)', ['alpha_0', 'alpha_a']),
        ),
        "outputs": (
            ("u", 2, 1, '[u1, u2], eqs. 22-23 (alpha_a^2 form)', ['u1', 'u2']),
        ),
        "sz_arg": 1, "sz_res": 1, "sz_iw": 0, "sz_w": 5,
        "checks": (),
        "n_instructions": 15, "sympy_size": 12, "has_f32": True,
    },
    "tail_map_jacobian": {
        "c_name": "robofish_tail_map_jacobian",
        "doc": 'Jacobian of the tail-beat map.',
        "inputs": (
            ("tail", 2, 1, '[alpha_0, alpha_a] tail bias and amplitude (rad)', ['alpha_0', 'alpha_a']),
        ),
        "outputs": (
            ("J", 2, 2, 'd(u1, u2)/d(alpha_0, alpha_a)', ['0', '1', '2', '3']),
        ),
        "sz_arg": 1, "sz_res": 1, "sz_iw": 0, "sz_w": 6,
        "checks": (),
        "n_instructions": 25, "sympy_size": 0, "has_f32": True,
    },
    "tail_inverse": {
        "c_name": "robofish_tail_inverse",
        "doc": 'Invert eqs. 22-23 (consistent variant), saturate, and map back.\n\n    With A = alpha_a^2 and alpha_0 = v2/A, eq. 22 becomes g(A) = 0.375 A^3 - 3 A^2 + v1 A + 1.5 v2^2 = 0.\n    The thrust h(A) = 3A - 0.375A^2 - 1.5 v2^2/A reached at amplitude A is increasing on (0, A_max], so\n    the root in (0, A_max] is unique when v1 < h(A_max); otherwise A = A_max. g is concave there and\n    decreasing at its root, so Newton from any A0 >= root converges monotonically from above; A0 is the\n    root of the quadratic upper bound -a A^2 + v1 A + 1.5 v2^2 (a = 3 - 0.375 A_max), which is >= root.\n    Then alpha_0 = v2/A is clipped to [alpha0_min, alpha0_max] (alpha_0 = 0 if A = 0) and\n    alpha_a = sqrt(A) (<= alpha_a_max). u is recomputed from the clipped tail parameters.\n    ',
        "inputs": (
            ("v", 2, 1, '[v1, v2] nominal inputs of eqs. 58-59', ['v1', 'v2']),
            ("cfg", 4, 1, '[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad)', ['dt', 'alpha0_min', 'alpha0_max', 'alpha_a_max']),
        ),
        "outputs": (
            ("tail", 2, 1, '[alpha_0, alpha_a] feasible tail parameters (rad)', ['alpha_0', 'alpha_a']),
            ("u", 2, 1, '[u1, u2] implementable inputs', ['u1', 'u2']),
            ("saturated", 1, 1, '1 if u != v', ['0']),
        ),
        "sz_arg": 2, "sz_res": 3, "sz_iw": 0, "sz_w": 17,
        "checks": (('cfg', ('cfg',)),),
        "n_instructions": 173, "sympy_size": 0, "has_f32": True,
    },
    "controller_step": {
        "c_name": "robofish_controller_step",
        "doc": 'One controller period: law (eqs. 48-59) -> inversion of eqs. 22-23 -> saturation -> auxiliary update.',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("lam", 4, 1, '[lambda_1, lambda_2, lambda_3, lambda_4] (auxiliary system, eqs. 48-51)', ['lambda_1', 'lambda_2', 'lambda_3', 'lambda_4']),
            ("ref", 11, 1, "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, ...)", ['X_r', "X_r'", "X_r''", "X_r'''", 'Y_r', "Y_r'", "Y_r''", "Y_r'''", 'u_r', "u_r'", "u_r''"]),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
            ("k", 10, 1, '[K_Xe, K_Ze, K_1, K_2, zeta_1, zeta_2, zeta_3, zeta_4, k_ze1, k_ze2] (Sec. IV)', ['K_Xe', 'K_Ze', 'K_1', 'K_2', 'zeta_1', 'zeta_2', 'zeta_3', 'zeta_4', 'k_ze1', 'k_ze2']),
            ("cfg", 4, 1, '[dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad, rad, rad)', ['dt', 'alpha0_min', 'alpha0_max', 'alpha_a_max']),
        ),
        "outputs": (
            ("tail", 2, 1, '[alpha_0, alpha_a] to apply over the next period (rad)', ['alpha_0', 'alpha_a']),
            ("u", 2, 1, '[u1, u2] implementable inputs', ['u1', 'u2']),
            ("v", 2, 1, '[v1, v2] nominal inputs', ['v1', 'v2']),
            ("lam_next", 4, 1, 'lambda after dt (exact zero-order-hold discretisation, x and u - v held)', ['0', '1', '2', '3']),
            ("flags", 3, 1, '[saturated, ref_slow, eta_singular] (0/1)', ['saturated', 'ref_slow', 'eta_singular']),
        ),
        "sz_arg": 6, "sz_res": 5, "sz_iw": 0, "sz_w": 59,
        "checks": (('params', ('p',)), ('gains', ('k',)), ('cfg', ('cfg',)), ('hold', ('k', 'cfg'))),
        "n_instructions": 1077, "sympy_size": 4091, "has_f32": True,
    },
    "averaged_dynamics": {
        "c_name": "robofish_averaged_dynamics",
        "doc": 'Averaged model (consistent variant).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("u", 2, 1, '[u1, u2] implementable inputs of eqs. 22-23', ['u1', 'u2']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("xdot", 6, 1, 'state derivative, eqs. 2-4, 11-13', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 23,
        "checks": (('params', ('p',)),),
        "n_instructions": 142, "sympy_size": 146, "has_f32": True,
    },
    "averaged_dynamics_jacobian": {
        "c_name": "robofish_averaged_dynamics_jacobian",
        "doc": 'Jacobians of the averaged model.',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("u", 2, 1, '[u1, u2] implementable inputs of eqs. 22-23', ['u1', 'u2']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("A", 6, 6, 'd xdot / d x (6x6)', ['0', '1', '2', '3', '4', '5', '6', '7', '8', '9', '10', '11', '12', '13', '14', '15', '16', '17', '18', '19', '20', '21', '22', '23', '24', '25', '26', '27', '28', '29', '30', '31', '32', '33', '34', '35']),
            ("B", 6, 2, 'd xdot / d u (6x2)', ['0', '1', '2', '3', '4', '5', '6', '7', '8', '9', '10', '11']),
        ),
        "sz_arg": 3, "sz_res": 2, "sz_iw": 0, "sz_w": 31,
        "checks": (('params', ('p',)),),
        "n_instructions": 228, "sympy_size": 0, "has_f32": True,
    },
    "averaged_dynamics_printed": {
        "c_name": "robofish_averaged_dynamics_printed",
        "doc": 'Averaged model exactly as printed (f3 without 1/J3); u still in the units of eqs. 22-23.',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("u", 2, 1, '[u1, u2] implementable inputs of eqs. 22-23', ['u1', 'u2']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("xdot", 6, 1, 'state derivative, eqs. 2-4, 11-13 exactly as printed', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 23,
        "checks": (('params', ('p',)),),
        "n_instructions": 141, "sympy_size": 144, "has_f32": True,
    },
    "averaged_rk4": {
        "c_name": "robofish_averaged_rk4",
        "doc": 'One classical RK4 step of the averaged model, u held.',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("u", 2, 1, '[u1, u2] implementable inputs of eqs. 22-23', ['u1', 'u2']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
            ("h", 1, 1, 'step (s)', ['0']),
        ),
        "outputs": (
            ("x_next", 6, 1, 'state after one RK4 step', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 4, "sz_res": 1, "sz_iw": 0, "sz_w": 50,
        "checks": (('params', ('p',)),),
        "n_instructions": 398, "sympy_size": 0, "has_f32": True,
    },
    "path_speed_jet": {
        "c_name": "robofish_path_speed_jet",
        "doc": 'Path speed and its derivatives, to use as u_r (V_r lifted to V_MIN if slower).',
        "inputs": (
            ("ref", 11, 1, "[X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, ...)", ['X_r', "X_r'", "X_r''", "X_r'''", 'Y_r', "Y_r'", "Y_r''", "Y_r'''", 'u_r', "u_r'", "u_r''"]),
        ),
        "outputs": (
            ("ur", 3, 1, "[V_r, V_r', V_r''] (m/s, m/s^2, m/s^3)", ['V_r', "V_r'", "V_r''"]),
        ),
        "sz_arg": 1, "sz_res": 1, "sz_iw": 0, "sz_w": 9,
        "checks": (),
        "n_instructions": 51, "sympy_size": 49, "has_f32": True,
    },
    "resolved_dynamics": {
        "c_name": "robofish_resolved_dynamics",
        "doc": 'Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("alpha_jet", 3, 1, "[alpha, alpha', alpha''] instantaneous tail angle (rad, rad/s, rad/s^2)", ['alpha', "alpha'", "alpha''"]),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("xdot", 6, 1, 'state derivative', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 77,
        "checks": (('params', ('p',)),),
        "n_instructions": 550, "sympy_size": 7732, "has_f32": False,
    },
    "resolved_rk4": {
        "c_name": "robofish_resolved_rk4",
        "doc": 'One RK4 step (Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant)) with alpha(t) = alpha_0 + alpha_a sin(omega_a t).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("t", 1, 1, 'time (s); tail angle alpha(t) = alpha_0 + alpha_a sin(omega_a t)', ['0']),
            ("h", 1, 1, 'step (s)', ['0']),
            ("tail", 2, 1, '[alpha_0, alpha_a] tail bias and amplitude (rad)', ['alpha_0', 'alpha_a']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("x_next", 6, 1, 'state after one RK4 step', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 5, "sz_res": 1, "sz_iw": 0, "sz_w": 137,
        "checks": (('params', ('p',)),),
        "n_instructions": 1918, "sympy_size": 0, "has_f32": False,
    },
    "resolved_beat": {
        "c_name": "robofish_resolved_beat",
        "doc": 'One tail-beat period 2 pi/omega_a (Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant)) from t0, 64 RK4 steps (a loop in C).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("t0", 1, 1, 'start time of the beat (s)', ['0']),
            ("tail", 2, 1, '[alpha_0, alpha_a] tail bias and amplitude (rad)', ['alpha_0', 'alpha_a']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("x_end", 6, 1, 'state after one beat', ['0', '1', '2', '3', '4', '5']),
            ("x_sub", 6, 64, 'states after each of the 64 RK4 steps (6 x N)', ['0', '1', '2', '3', '4', '5', '6', '7', '8', '9', '10', '11', '12', '13', '14', '15', '16', '17', '18', '19', '20', '21', '22', '23', '24', '25', '26', '27', '28', '29', '30', '31', '32', '33', '34', '35', '36', '37', '38', '39', '40', '41', '42', '43', '44', '45', '46', '47', '48', '49', '50', '51', '52', '53', '54', '55', '56', '57', '58', '59', '60', '61', '62', '63', '64', '65', '66', '67', '68', '69', '70', '71', '72', '73', '74', '75', '76', '77', '78', '79', '80', '81', '82', '83', '84', '85', '86', '87', '88', '89', '90', '91', '92', '93', '94', '95', '96', '97', '98', '99', '100', '101', '102', '103', '104', '105', '106', '107', '108', '109', '110', '111', '112', '113', '114', '115', '116', '117', '118', '119', '120', '121', '122', '123', '124', '125', '126', '127', '128', '129', '130', '131', '132', '133', '134', '135', '136', '137', '138', '139', '140', '141', '142', '143', '144', '145', '146', '147', '148', '149', '150', '151', '152', '153', '154', '155', '156', '157', '158', '159', '160', '161', '162', '163', '164', '165', '166', '167', '168', '169', '170', '171', '172', '173', '174', '175', '176', '177', '178', '179', '180', '181', '182', '183', '184', '185', '186', '187', '188', '189', '190', '191', '192', '193', '194', '195', '196', '197', '198', '199', '200', '201', '202', '203', '204', '205', '206', '207', '208', '209', '210', '211', '212', '213', '214', '215', '216', '217', '218', '219', '220', '221', '222', '223', '224', '225', '226', '227', '228', '229', '230', '231', '232', '233', '234', '235', '236', '237', '238', '239', '240', '241', '242', '243', '244', '245', '246', '247', '248', '249', '250', '251', '252', '253', '254', '255', '256', '257', '258', '259', '260', '261', '262', '263', '264', '265', '266', '267', '268', '269', '270', '271', '272', '273', '274', '275', '276', '277', '278', '279', '280', '281', '282', '283', '284', '285', '286', '287', '288', '289', '290', '291', '292', '293', '294', '295', '296', '297', '298', '299', '300', '301', '302', '303', '304', '305', '306', '307', '308', '309', '310', '311', '312', '313', '314', '315', '316', '317', '318', '319', '320', '321', '322', '323', '324', '325', '326', '327', '328', '329', '330', '331', '332', '333', '334', '335', '336', '337', '338', '339', '340', '341', '342', '343', '344', '345', '346', '347', '348', '349', '350', '351', '352', '353', '354', '355', '356', '357', '358', '359', '360', '361', '362', '363', '364', '365', '366', '367', '368', '369', '370', '371', '372', '373', '374', '375', '376', '377', '378', '379', '380', '381', '382', '383']),
            ("x_mean", 6, 1, 'beat mean of the state (trapezoid)', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 16, "sz_res": 9, "sz_iw": 0, "sz_w": 2176,
        "checks": (('params', ('p',)),),
        "n_instructions": 152448, "sympy_size": 0, "has_f32": False,
    },
    "resolved_dynamics_tip": {
        "c_name": "robofish_resolved_dynamics_tip",
        "doc": 'Tail-beat-resolved model, Lighthill tip force only (no tail added-mass term).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("alpha_jet", 3, 1, "[alpha, alpha', alpha''] instantaneous tail angle (rad, rad/s, rad/s^2)", ['alpha', "alpha'", "alpha''"]),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("xdot", 6, 1, 'state derivative', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 3, "sz_res": 1, "sz_iw": 0, "sz_w": 26,
        "checks": (('params', ('p',)),),
        "n_instructions": 144, "sympy_size": 309, "has_f32": False,
    },
    "resolved_rk4_tip": {
        "c_name": "robofish_resolved_rk4_tip",
        "doc": 'One RK4 step (Tail-beat-resolved model, Lighthill tip force only (no tail added-mass term)) with alpha(t) = alpha_0 + alpha_a sin(omega_a t).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("t", 1, 1, 'time (s); tail angle alpha(t) = alpha_0 + alpha_a sin(omega_a t)', ['0']),
            ("h", 1, 1, 'step (s)', ['0']),
            ("tail", 2, 1, '[alpha_0, alpha_a] tail bias and amplitude (rad)', ['alpha_0', 'alpha_a']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("x_next", 6, 1, 'state after one RK4 step', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 5, "sz_res": 1, "sz_iw": 0, "sz_w": 66,
        "checks": (('params', ('p',)),),
        "n_instructions": 514, "sympy_size": 0, "has_f32": False,
    },
    "resolved_beat_tip": {
        "c_name": "robofish_resolved_beat_tip",
        "doc": 'One tail-beat period 2 pi/omega_a (Tail-beat-resolved model, Lighthill tip force only (no tail added-mass term)) from t0, 64 RK4 steps (a loop in C).',
        "inputs": (
            ("x", 6, 1, '[X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s)', ['X', 'Y', 'psi', 'V_cx', 'V_cy', 'omega_z']),
            ("t0", 1, 1, 'start time of the beat (s)', ['0']),
            ("tail", 2, 1, '[alpha_0, alpha_a] tail bias and amplitude (rad)', ['alpha_0', 'alpha_a']),
            ("p", 16, 1, '[m_b, m_ax, m_ay, J_bz, J_az, rho, S, C_D, C_L, K_D, L, d, c, K_f, K_m, omega_a] (Table I; omega_a in rad/s)', ['m_b', 'm_ax', 'm_ay', 'J_bz', 'J_az', 'rho', 'S', 'C_D', 'C_L', 'K_D', 'L', 'd', 'c', 'K_f', 'K_m', 'omega_a']),
        ),
        "outputs": (
            ("x_end", 6, 1, 'state after one beat', ['0', '1', '2', '3', '4', '5']),
            ("x_sub", 6, 64, 'states after each of the 64 RK4 steps (6 x N)', ['0', '1', '2', '3', '4', '5', '6', '7', '8', '9', '10', '11', '12', '13', '14', '15', '16', '17', '18', '19', '20', '21', '22', '23', '24', '25', '26', '27', '28', '29', '30', '31', '32', '33', '34', '35', '36', '37', '38', '39', '40', '41', '42', '43', '44', '45', '46', '47', '48', '49', '50', '51', '52', '53', '54', '55', '56', '57', '58', '59', '60', '61', '62', '63', '64', '65', '66', '67', '68', '69', '70', '71', '72', '73', '74', '75', '76', '77', '78', '79', '80', '81', '82', '83', '84', '85', '86', '87', '88', '89', '90', '91', '92', '93', '94', '95', '96', '97', '98', '99', '100', '101', '102', '103', '104', '105', '106', '107', '108', '109', '110', '111', '112', '113', '114', '115', '116', '117', '118', '119', '120', '121', '122', '123', '124', '125', '126', '127', '128', '129', '130', '131', '132', '133', '134', '135', '136', '137', '138', '139', '140', '141', '142', '143', '144', '145', '146', '147', '148', '149', '150', '151', '152', '153', '154', '155', '156', '157', '158', '159', '160', '161', '162', '163', '164', '165', '166', '167', '168', '169', '170', '171', '172', '173', '174', '175', '176', '177', '178', '179', '180', '181', '182', '183', '184', '185', '186', '187', '188', '189', '190', '191', '192', '193', '194', '195', '196', '197', '198', '199', '200', '201', '202', '203', '204', '205', '206', '207', '208', '209', '210', '211', '212', '213', '214', '215', '216', '217', '218', '219', '220', '221', '222', '223', '224', '225', '226', '227', '228', '229', '230', '231', '232', '233', '234', '235', '236', '237', '238', '239', '240', '241', '242', '243', '244', '245', '246', '247', '248', '249', '250', '251', '252', '253', '254', '255', '256', '257', '258', '259', '260', '261', '262', '263', '264', '265', '266', '267', '268', '269', '270', '271', '272', '273', '274', '275', '276', '277', '278', '279', '280', '281', '282', '283', '284', '285', '286', '287', '288', '289', '290', '291', '292', '293', '294', '295', '296', '297', '298', '299', '300', '301', '302', '303', '304', '305', '306', '307', '308', '309', '310', '311', '312', '313', '314', '315', '316', '317', '318', '319', '320', '321', '322', '323', '324', '325', '326', '327', '328', '329', '330', '331', '332', '333', '334', '335', '336', '337', '338', '339', '340', '341', '342', '343', '344', '345', '346', '347', '348', '349', '350', '351', '352', '353', '354', '355', '356', '357', '358', '359', '360', '361', '362', '363', '364', '365', '366', '367', '368', '369', '370', '371', '372', '373', '374', '375', '376', '377', '378', '379', '380', '381', '382', '383']),
            ("x_mean", 6, 1, 'beat mean of the state (trapezoid)', ['0', '1', '2', '3', '4', '5']),
        ),
        "sz_arg": 16, "sz_res": 9, "sz_iw": 0, "sz_w": 2078,
        "checks": (('params', ('p',)),),
        "n_instructions": 35136, "sympy_size": 0, "has_f32": False,
    },
}

C_SOURCES = (
    "robofish_backstepping_law.c",
    "robofish_aux_rhs.c",
    "robofish_law_rates.c",
    "robofish_tail_map.c",
    "robofish_tail_map_jacobian.c",
    "robofish_tail_inverse.c",
    "robofish_controller_step.c",
    "robofish_averaged_dynamics.c",
    "robofish_averaged_dynamics_jacobian.c",
    "robofish_averaged_dynamics_printed.c",
    "robofish_averaged_rk4.c",
    "robofish_path_speed_jet.c",
    "robofish_resolved_dynamics.c",
    "robofish_resolved_rk4.c",
    "robofish_resolved_beat.c",
    "robofish_resolved_dynamics_tip.c",
    "robofish_resolved_rk4_tip.c",
    "robofish_resolved_beat_tip.c",
)
C_SOURCES_F32 = (
    "robofish_backstepping_law_f32.c",
    "robofish_aux_rhs_f32.c",
    "robofish_law_rates_f32.c",
    "robofish_tail_map_f32.c",
    "robofish_tail_map_jacobian_f32.c",
    "robofish_tail_inverse_f32.c",
    "robofish_controller_step_f32.c",
    "robofish_averaged_dynamics_f32.c",
    "robofish_averaged_dynamics_jacobian_f32.c",
    "robofish_averaged_dynamics_printed_f32.c",
    "robofish_averaged_rk4_f32.c",
    "robofish_path_speed_jet_f32.c",
)
# SHA-256 of the C sources above: the key of the compiled-library cache.
SOURCE_SHA256 = "a390a48fecd6ebe69934509a2596090f9ad1c89b452772d48d0f47af2e58e3b6"
SOURCE_SHA256_F32 = "3a1451e718a2b2233a06b3d52b4b8057c9bcbd42f6dfec9cc3e80e1a0e3c8c1d"
