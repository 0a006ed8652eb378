/* GENERATED FILE - DO NOT EDIT.
 * Rendered from templates/c/robofish_config.h.jinja by derivation/codegen/c_api.py (robofish).
 *
 * robofish_config.h - everything of the hand-written C API (robofish.h, robofish.c) and its host harness
 * that comes from the derivation: API version and source hash, dimensions, accepted domain, element index macros,
 * defaults, rule tables, gain conditions, status codes and messages, and the sizes of the generated functions the
 * API calls. Sources: the function specs (derivation/codegen/functions.py, ports.py), the parameter tables
 * (derivation/params.py), the rules (derivation/codegen/domain.py, guards.py, derivation/lyapunov.py) and
 * derivation/codegen/api_tables.py. Include robofish.h, not this file (ROBOFISH_R comes from there).
 * The API wraps the CasADi 3.8.2 function robofish_controller_step / robofish_controller_step_f32 (1021 SX instructions).
 *
 * Rule tables are X-macros: ROBOFISH_CFG_RULES(X) expands X(element, (condition)) once per rule, in check order.
 */
#ifndef ROBOFISH_CONFIG_H
#define ROBOFISH_CONFIG_H

/* Version of this API (functions, struct layouts, vector orders): minor bumps add, major bumps change. */
#define ROBOFISH_API_VERSION_MAJOR 1
#define ROBOFISH_API_VERSION_MINOR 0
#define ROBOFISH_API_VERSION_PATCH 0
#define ROBOFISH_API_VERSION "1.0.0"
/* Which derivation this API wraps: the SHA-256 of what `sha256sum controller_step.casadi controller_step_integral.casadi reference_governor.casadi | sha256sum`
 * hashes in generated/casadi (the serialised CasADi functions robofish.c calls). */
#define ROBOFISH_SOURCE_SHA256 "c2c8d3aa61f8a7905acdd0524e39bcb602fc95d8c9223fe2c11249a08cc6d558"

/* ---- Dimensions (vector orders are part of the API: docs/interfaces.md; append, never reorder) ---- */
#define ROBOFISH_NX 6      /* measured state x [m, m, rad, m/s, m/s, rad/s] */
#define ROBOFISH_NLAM 4    /* auxiliary state lambda (and lam_next) [m, m/s, rad, rad/s] */
#define ROBOFISH_NREF 11   /* reference jet */
#define ROBOFISH_NP 16     /* model parameters */
#define ROBOFISH_NK 10     /* controller gains */
#define ROBOFISH_NCFG 4    /* configuration */
#define ROBOFISH_NTAIL 2   /* tail-beat parameters [rad] */
#define ROBOFISH_NU 2      /* implementable inputs u (and nominal v) */
#define ROBOFISH_NFLAGS 3   /* flags of the generated function (reported as status bits) */
#define ROBOFISH_NXI 2     /* integral states xi of the integral law [m s] */
#define ROBOFISH_NKI 5     /* integral-law gains ki */
#define ROBOFISH_NGOV 2    /* desired-surge governor settings */
#define ROBOFISH_LAW_PAPER 0     /* the paper's law, eqs. 48-59 (robofish_init) */
#define ROBOFISH_LAW_INTEGRAL 1  /* the integral variant (robofish_init_integral) */

/* ---- Accepted domain (the Python runtime's validate_cfg / check_hold apply the same rules) ---- */
#define ROBOFISH_DT_MAX ROBOFISH_R(0x1.4000000000000p+2)      /* 5.0 s: longest control period */
#define ROBOFISH_ZETA_DT_MAX ROBOFISH_R(0x1.0000000000000p+4) /* 16.0: max(zeta_1..zeta_4) * dt bound */
#define ROBOFISH_HALF_PI ROBOFISH_R(0x1.921fb54442d18p+0)     /* pi/2 rad: tail-limit bound */

/* ---- Array layouts (element index macros) ---- */
/* x[6]: [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): plant state: position and heading in {I}, velocities in {B}, eqs. 2-4, 11-13 */
#define ROBOFISH_X_X 0
#define ROBOFISH_X_Y 1
#define ROBOFISH_X_PSI 2
#define ROBOFISH_X_V_CX 3
#define ROBOFISH_X_V_CY 4
#define ROBOFISH_X_OMEGA_Z 5
/* lam[4]: [lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): auxiliary system state, eqs. 48-51 */
#define ROBOFISH_LAM_LAMBDA_1 0
#define ROBOFISH_LAM_LAMBDA_2 1
#define ROBOFISH_LAM_LAMBDA_3 2
#define ROBOFISH_LAM_LAMBDA_4 3
/* ref[11]: [X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m, m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): reference jet: path X_r, Y_r and desired surge u_r with their derivatives, eq. 19 */
#define ROBOFISH_REF_X_R 0
#define ROBOFISH_REF_X_R1 1
#define ROBOFISH_REF_X_R2 2
#define ROBOFISH_REF_X_R3 3
#define ROBOFISH_REF_Y_R 4
#define ROBOFISH_REF_Y_R1 5
#define ROBOFISH_REF_Y_R2 6
#define ROBOFISH_REF_Y_R3 7
#define ROBOFISH_REF_U_R 8
#define ROBOFISH_REF_U_R1 9
#define ROBOFISH_REF_U_R2 10
/* tail[2]: [alpha_0, alpha_a] (rad): tail bias and amplitude to apply over the next period, eqs. 22-23 */
#define ROBOFISH_TAIL_ALPHA_0 0
#define ROBOFISH_TAIL_ALPHA_A 1
/* u[2]: [u1, u2] (rad^2, rad^3): implementable inputs (eqs. 22-23 of the saturated tail), eqs. 22-23 */
#define ROBOFISH_U_U_1 0
#define ROBOFISH_U_U_2 1
/* v[2]: [v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59 */
#define ROBOFISH_V_V_1 0
#define ROBOFISH_V_V_2 1
/* lam_next[4]: [lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): lambda after dt (exact zero-order-hold discretisation, x and u - v held), eqs. 48-51 */
#define ROBOFISH_LAM_NEXT_LAMBDA_1 0
#define ROBOFISH_LAM_NEXT_LAMBDA_2 1
#define ROBOFISH_LAM_NEXT_LAMBDA_3 2
#define ROBOFISH_LAM_NEXT_LAMBDA_4 3
/* flags[3]: [saturated, ref_slow, eta_singular] (0/1): status flags */
#define ROBOFISH_FLAGS_SATURATED 0
#define ROBOFISH_FLAGS_REF_SLOW 1
#define ROBOFISH_FLAGS_ETA_SINGULAR 2
/* xi[2]: [xi_x, xi_y] (m s): integral states of the integral law */
#define ROBOFISH_XI_XI_X 0
#define ROBOFISH_XI_XI_Y 1

/* p[16]: model parameters (Table I of the paper). */
#define ROBOFISH_P_M_B 0  /* m_b [kg] body mass; default 0.725; must be positive */
#define ROBOFISH_P_M_AX 1  /* m_ax [kg] added mass along x (negative by convention); default -0.217 */
#define ROBOFISH_P_M_AY 2  /* m_ay [kg] added mass along y (negative by convention); default -0.7888 */
#define ROBOFISH_P_J_BZ 3  /* J_bz [kg m^2] body yaw inertia; default 0.00266; must be positive */
#define ROBOFISH_P_J_AZ 4  /* J_az [kg m^2] added yaw inertia (negative by convention); default -0.000793 */
#define ROBOFISH_P_RHO 5  /* rho [kg/m^3] water density; default 1000.0; must be positive */
#define ROBOFISH_P_S 6  /* S [m^2] body reference area; default 0.03; must be positive */
#define ROBOFISH_P_C_D 7  /* C_D [1] drag coefficient; default 0.97; must be nonnegative */
#define ROBOFISH_P_C_L 8  /* C_L [1] lift coefficient; default 3.9047; must be nonnegative */
#define ROBOFISH_P_K_D 9  /* K_D [kg m^2] drag moment coefficient; default 0.0045; must be nonnegative */
#define ROBOFISH_P_L 10  /* L [m] tail length; default 0.071; must be positive */
#define ROBOFISH_P_D 11  /* d [m] tail depth; default 0.04; must be positive */
#define ROBOFISH_P_C 12  /* c [m] distance body centre -> tail pivot; default 0.105; must be positive */
#define ROBOFISH_P_K_F 13  /* K_f [1] force scaling constant; default 0.7; must be positive */
#define ROBOFISH_P_K_M 14  /* K_m [1] moment scaling (averaged over alpha_0); default 0.45; must be positive */
#define ROBOFISH_P_OMEGA_A 15  /* omega_a [rad/s] tail-beat frequency (1.5 Hz); default 9.42477796076938; must be positive */

/* k[10]: controller gains (Section IV); every gain must be > 0 unless stated. */
#define ROBOFISH_K_K_XE 0  /* K_Xe [1/s] X_e gain (eqs. 33, 53); default 0.6; must be positive */
#define ROBOFISH_K_K_ZE 1  /* K_Ze [1/s] Z_e gain (eqs. 34, 54); default 0.7; must be positive */
#define ROBOFISH_K_K_1 2  /* K_1 [1/s] Z_1 decay rate (eq. 38, printed K_Z1); default 0.46; must be positive */
#define ROBOFISH_K_K_2 3  /* K_2 [1/s] Z_2 decay rate (eq. 39, printed K_Z2); default 0.2; must be positive */
#define ROBOFISH_K_ZETA_1 4  /* zeta_1 [1/s] auxiliary pole of lambda_1; default 0.4; must be positive */
#define ROBOFISH_K_ZETA_2 5  /* zeta_2 [1/s] auxiliary pole of lambda_2; default 0.8; must be positive */
#define ROBOFISH_K_ZETA_3 6  /* zeta_3 [1/s] auxiliary pole of lambda_3; default 0.9; must be positive */
#define ROBOFISH_K_ZETA_4 7  /* zeta_4 [1/s] auxiliary pole of lambda_4; default 0.9; must be positive */
#define ROBOFISH_K_K_ZE1 8  /* k_ze1 [1] correction-angle weight (eq. 25); default 5.0; must be positive */
#define ROBOFISH_K_K_ZE2 9  /* k_ze2 [s/m^2] correction-angle slope (eq. 25); default 63.3; must be positive */

/* ki[5]: gains of the integral law (every element finite and > 0). */
#define ROBOFISH_KI_K_IX 0  /* k_ix [1/s] along-track integral weight (E_x = X_e + k_ix xi_x); default 0.09 */
#define ROBOFISH_KI_K_IY 1  /* k_iy [rad/(m s)] lateral integral weight (Z_e = psi_bar_e + phi + k_iy xi_y); default 0.23 */
#define ROBOFISH_KI_BAND_X 2  /* band_x [m] along-track integration band (xi_x' = g(X_e; band_x)); default 0.05 */
#define ROBOFISH_KI_BAND_Y 3  /* band_y [m] lateral integration band (xi_y' = g(Y_e; band_y)); default 0.05 */
#define ROBOFISH_KI_ANGLE_MAX 4  /* angle_max [rad] bound of the integral heading correction |k_iy xi_y| (and |k_ix xi_x| <= band_x); default 0.5 */

/* gov[2]: desired-surge governor settings (rho_min > 0 and rho_min < 1; g_min > 0 and g_min <= 1). */
#define ROBOFISH_GOV_RHO_MIN 0  /* rho_min [1] least admitted eta / eta(u_r = 0) (eta = 0 at rho = 0); default 0.4 */
#define ROBOFISH_GOV_G_MIN 1  /* g_min [1] least scale of the desired surge u_r; default 0.05 */

/* cfg[4]: configuration (rules: ROBOFISH_CFG_RULES below; cross rule with the gains in robofish.h). */
#define ROBOFISH_CFG_DT 0  /* dt [s] hold period over which lambda is advanced; default 0.66 */
#define ROBOFISH_CFG_ALPHA0_MIN 1  /* alpha0_min [rad] lower tail-bias limit (Sec. IV: -50 deg); default -0.8726646259971648 */
#define ROBOFISH_CFG_ALPHA0_MAX 2  /* alpha0_max [rad] upper tail-bias limit (Sec. IV: 50 deg); default 0.8726646259971648 */
#define ROBOFISH_CFG_ALPHA_A_MAX 3  /* alpha_a_max [rad] tail-amplitude limit (Sec. IV: 30 deg; the minimum is 0); default 0.5235987755982988 */

/* ---- Status: an int bitmask. The FLAG_MASK bits are informational (the output is valid), the ERR_MASK bits are
 * errors (the input was rejected or the result was unusable; the safe output was written). ---- */
#define ROBOFISH_OK 0x0000 /* valid output, no flag */
#define ROBOFISH_SATURATED 0x0001 /* tail-beat parameters were clipped to the actuator limits */
#define ROBOFISH_REF_SLOW 0x0002 /* reference speed V_r ~ 0: heading reference held (guarded) */
#define ROBOFISH_ETA_SINGULAR 0x0004 /* eta ~ 0 in the law: guarded division (sign-preserving eps) */
#define ROBOFISH_GOVERNED 0x0008 /* the governor scaled the desired surge u_r (g < 1): eta near its zero */
#define ROBOFISH_ERR_NULL 0x0010 /* a required pointer argument is NULL */
#define ROBOFISH_ERR_X 0x0020 /* measured state x has a NaN/inf element */
#define ROBOFISH_ERR_REF 0x0040 /* reference jet has a NaN/inf element */
#define ROBOFISH_ERR_DT 0x0080 /* dt is NaN/inf, <= 0, > ROBOFISH_DT_MAX or max(zeta) * dt > ROBOFISH_ZETA_DT_MAX */
#define ROBOFISH_ERR_LAM 0x0100 /* lambda or xi in the struct (or lambda passed to reset) is NaN/inf */
#define ROBOFISH_ERR_NOT_INIT 0x0200 /* struct not initialised by a successful init (or its cfg no longer valid) */
#define ROBOFISH_ERR_PARAM 0x0400 /* init: a parameter is non-finite or violates a physical rule */
#define ROBOFISH_ERR_GAIN 0x0800 /* init: a gain is non-finite or violates its rule */
#define ROBOFISH_ERR_CFG 0x1000 /* init: configuration invalid, or max(zeta) * cfg[dt] too large (cfg rules) */
#define ROBOFISH_ERR_WORK 0x2000 /* generated code's sizes do not fit the fixed buffers */
#define ROBOFISH_ERR_NUMERIC 0x4000 /* finite inputs, but a result overflowed to NaN/inf */
#define ROBOFISH_ERR_NOT_BUILT 0x8000 /* the integral law / governor was not compiled in (-DROBOFISH_WITH_INTEGRAL) */
#define ROBOFISH_FLAG_MASK 0x000F
#define ROBOFISH_ERR_MASK 0xFFF0
#define ROBOFISH_ERR_NONFINITE (ROBOFISH_ERR_X | ROBOFISH_ERR_REF | ROBOFISH_ERR_DT | ROBOFISH_ERR_LAM)
/* robofish_status_str's messages, X(bit, message), in its priority order (not the numeric order of the bits). */
#define ROBOFISH_STATUS_MESSAGES(X) \
    X(ROBOFISH_ERR_WORK, "generated code does not fit the fixed buffers") \
    X(ROBOFISH_ERR_NOT_BUILT, "integral law / governor not compiled in") \
    X(ROBOFISH_ERR_NULL, "null pointer argument") \
    X(ROBOFISH_ERR_NOT_INIT, "controller not initialised") \
    X(ROBOFISH_ERR_PARAM, "invalid parameter") \
    X(ROBOFISH_ERR_GAIN, "invalid gain") \
    X(ROBOFISH_ERR_CFG, "invalid configuration") \
    X(ROBOFISH_ERR_X, "non-finite state x") \
    X(ROBOFISH_ERR_REF, "non-finite reference") \
    X(ROBOFISH_ERR_DT, "dt non-finite, not positive or above DT_MAX") \
    X(ROBOFISH_ERR_LAM, "non-finite lambda") \
    X(ROBOFISH_ERR_NUMERIC, "numerical overflow") \
    X(ROBOFISH_ETA_SINGULAR, "eta singular (guarded)") \
    X(ROBOFISH_GOVERNED, "desired surge governed (eta near its zero)") \
    X(ROBOFISH_REF_SLOW, "reference speed ~ 0 (guarded)") \
    X(ROBOFISH_SATURATED, "saturated")

/* ---- Defaults: initialisers of robofish_real arrays (exact hex literals) ---- */
#define ROBOFISH_P_DEFAULTS \
    ROBOFISH_R(0x1.7333333333333p-1), /* m_b = 0.725 */ \
    ROBOFISH_R(-0x1.bc6a7ef9db22dp-3), /* m_ax = -0.217 */ \
    ROBOFISH_R(-0x1.93dd97f62b6aep-1), /* m_ay = -0.7888 */ \
    ROBOFISH_R(0x1.5ca6ca03c4b0ap-9), /* J_bz = 0.00266 */ \
    ROBOFISH_R(-0x1.9fc2a8869c66dp-11), /* J_az = -0.000793 */ \
    ROBOFISH_R(0x1.f400000000000p+9), /* rho = 1000.0 */ \
    ROBOFISH_R(0x1.eb851eb851eb8p-6), /* S = 0.03 */ \
    ROBOFISH_R(0x1.f0a3d70a3d70ap-1), /* C_D = 0.97 */ \
    ROBOFISH_R(0x1.f3cd35a858794p+1), /* C_L = 3.9047 */ \
    ROBOFISH_R(0x1.26e978d4fdf3bp-8), /* K_D = 0.0045 */ \
    ROBOFISH_R(0x1.22d0e56041893p-4), /* L = 0.071 */ \
    ROBOFISH_R(0x1.47ae147ae147bp-5), /* d = 0.04 */ \
    ROBOFISH_R(0x1.ae147ae147ae1p-4), /* c = 0.105 */ \
    ROBOFISH_R(0x1.6666666666666p-1), /* K_f = 0.7 */ \
    ROBOFISH_R(0x1.ccccccccccccdp-2), /* K_m = 0.45 */ \
    ROBOFISH_R(0x1.2d97c7f3321d2p+3) /* omega_a = 9.42477796076938 */
#define ROBOFISH_K_DEFAULTS \
    ROBOFISH_R(0x1.3333333333333p-1), /* K_Xe = 0.6 */ \
    ROBOFISH_R(0x1.6666666666666p-1), /* K_Ze = 0.7 */ \
    ROBOFISH_R(0x1.d70a3d70a3d71p-2), /* K_1 = 0.46 */ \
    ROBOFISH_R(0x1.999999999999ap-3), /* K_2 = 0.2 */ \
    ROBOFISH_R(0x1.999999999999ap-2), /* zeta_1 = 0.4 */ \
    ROBOFISH_R(0x1.999999999999ap-1), /* zeta_2 = 0.8 */ \
    ROBOFISH_R(0x1.ccccccccccccdp-1), /* zeta_3 = 0.9 */ \
    ROBOFISH_R(0x1.ccccccccccccdp-1), /* zeta_4 = 0.9 */ \
    ROBOFISH_R(0x1.4000000000000p+2), /* k_ze1 = 5.0 */ \
    ROBOFISH_R(0x1.fa66666666666p+5) /* k_ze2 = 63.3 */
#define ROBOFISH_CFG_DEFAULTS \
    ROBOFISH_R(0x1.51eb851eb851fp-1), /* dt = 0.66 */ \
    ROBOFISH_R(-0x1.becde5da115a9p-1), /* alpha0_min = -0.8726646259971648 */ \
    ROBOFISH_R(0x1.becde5da115a9p-1), /* alpha0_max = 0.8726646259971648 */ \
    ROBOFISH_R(0x1.0c152382d7365p-1) /* alpha_a_max = 0.5235987755982988 */
#define ROBOFISH_KI_DEFAULTS \
    ROBOFISH_R(0x1.70a3d70a3d70ap-4), /* k_ix = 0.09 */ \
    ROBOFISH_R(0x1.d70a3d70a3d71p-3), /* k_iy = 0.23 */ \
    ROBOFISH_R(0x1.999999999999ap-5), /* band_x = 0.05 */ \
    ROBOFISH_R(0x1.999999999999ap-5), /* band_y = 0.05 */ \
    ROBOFISH_R(0x1.0000000000000p-1) /* angle_max = 0.5 */
#define ROBOFISH_GOV_DEFAULTS \
    ROBOFISH_R(0x1.999999999999ap-2), /* rho_min = 0.4 */ \
    ROBOFISH_R(0x1.999999999999ap-5) /* g_min = 0.05 */
/* The gain preset "sampled_data" (the integral law's default k; docs/derivation.md "Sampled-data gain check"). */
#define ROBOFISH_K_SAMPLED_DATA \
    ROBOFISH_R(0x1.7ae147ae147aep-2), /* K_Xe */ \
    ROBOFISH_R(0x1.1eb851eb851ecp-1), /* K_Ze */ \
    ROBOFISH_R(0x1.3333333333333p-3), /* K_1 */ \
    ROBOFISH_R(0x1.d70a3d70a3d71p-2), /* K_2 */ \
    ROBOFISH_R(0x1.999999999999ap-2), /* zeta_1 */ \
    ROBOFISH_R(0x1.999999999999ap-1), /* zeta_2 */ \
    ROBOFISH_R(0x1.ccccccccccccdp-1), /* zeta_3 */ \
    ROBOFISH_R(0x1.ccccccccccccdp-1), /* zeta_4 */ \
    ROBOFISH_R(0x1.0cccccccccccdp+2), /* k_ze1 */ \
    ROBOFISH_R(0x1.9000000000000p+6) /* k_ze2 */

/* ---- Rules ---- */
/* Element rules, one code per element: 0 any, 1 > 0, 2 >= 0, 3 <= 0, 4 < 0 (every element must also be finite). */
#define ROBOFISH_P_RULES 1, 0, 0, 1, 0, 1, 1, 2, 2, 2, 1, 1, 1, 1, 1, 1
#define ROBOFISH_K_RULES 1, 1, 1, 1, 1, 1, 1, 1, 1, 1
#define ROBOFISH_KI_RULES 1, 1, 1, 1, 1
/* Parameter combination rules over p, X(index, (condition)); robofish_check_params' *bad = ROBOFISH_NP + index:
 *   0: m_b - m_ax > 0 (m1 = m_b - m_ax must be positive)
 *   1: m_b - m_ay > 0 (m2 = m_b - m_ay must be positive)
 *   2: J_bz - J_az > 0 (J3 = J_bz - J_az must be positive)
 */
#define ROBOFISH_PARAM_COMBINATION_RULES(X) \
    X(0, (-p[ROBOFISH_P_M_AX] + p[ROBOFISH_P_M_B] > ROBOFISH_R(0))) \
    X(1, (-p[ROBOFISH_P_M_AY] + p[ROBOFISH_P_M_B] > ROBOFISH_R(0))) \
    X(2, (-p[ROBOFISH_P_J_AZ] + p[ROBOFISH_P_J_BZ] > ROBOFISH_R(0)))
/* Configuration rules over cfg in check order, X(element, (condition)); the comparisons are false for NaN and
 * fail for +-inf, so they also enforce finiteness (derivation/codegen/domain.py CFG_RULES, as the Python check):
 *   dt > 0 and dt <= DT_MAX
 *   alpha0_min >= -HALF_PI
 *   alpha0_max > alpha0_min and alpha0_max <= HALF_PI
 *   alpha_a_max > 0 and alpha_a_max <= HALF_PI
 */
#define ROBOFISH_CFG_RULES(X) \
    X(ROBOFISH_CFG_DT, (cfg[ROBOFISH_CFG_DT] > ROBOFISH_R(0) && cfg[ROBOFISH_CFG_DT] <= ROBOFISH_DT_MAX)) \
    X(ROBOFISH_CFG_ALPHA0_MIN, (cfg[ROBOFISH_CFG_ALPHA0_MIN] >= -ROBOFISH_HALF_PI)) \
    X(ROBOFISH_CFG_ALPHA0_MAX, (cfg[ROBOFISH_CFG_ALPHA0_MAX] > cfg[ROBOFISH_CFG_ALPHA0_MIN] && cfg[ROBOFISH_CFG_ALPHA0_MAX] <= ROBOFISH_HALF_PI)) \
    X(ROBOFISH_CFG_ALPHA_A_MAX, (cfg[ROBOFISH_CFG_ALPHA_A_MAX] > ROBOFISH_R(0) && cfg[ROBOFISH_CFG_ALPHA_A_MAX] <= ROBOFISH_HALF_PI))
/* Governor rules over gov in check order, X(element, (condition)) (domain.py GOV_RULES). */
#define ROBOFISH_GOV_RULES(X) \
    X(ROBOFISH_GOV_RHO_MIN, (gov[ROBOFISH_GOV_RHO_MIN] > ROBOFISH_R(0) && gov[ROBOFISH_GOV_RHO_MIN] < ROBOFISH_R(1))) \
    X(ROBOFISH_GOV_G_MIN, (gov[ROBOFISH_GOV_G_MIN] > ROBOFISH_R(0) && gov[ROBOFISH_GOV_G_MIN] <= ROBOFISH_R(1)))
/* The gains of the hold rule max(zeta) * dt <= ZETA_DT_MAX: k[ZETA_FIRST..ZETA_LAST] (contiguous). */
#define ROBOFISH_ZETA_FIRST ROBOFISH_K_ZETA_1
#define ROBOFISH_ZETA_LAST ROBOFISH_K_ZETA_4
/* Lyapunov gain conditions over k (advisory, as the Python check_gains), X(bit, (condition)):
 *   bit 0: K_Xe > 0 (V2' < 0 needs the X_e/Z_1 block of Q positive (eq. 45/60))
 *   bit 1: K_1*K_Xe - 1/4 > 0 (V2' < 0 needs det of the X_e/Z_1 block of Q positive (eq. 45/60))
 *   bit 2: K_Ze > 0 (V2' < 0 needs the Z_e/Z_2 block of Q positive (eq. 45/60))
 *   bit 3: K_2*K_Ze - 1/4 > 0 (V2' < 0 needs det of the Z_e/Z_2 block of Q positive (eq. 45/60))
 *   bit 4: zeta_1 > 0 (auxiliary system (lambda) must be Hurwitz when u = v)
 *   bit 5: zeta_2 > 0 (auxiliary system (lambda) must be Hurwitz when u = v)
 *   bit 6: zeta_3 > 0 (auxiliary system (lambda) must be Hurwitz when u = v)
 *   bit 7: zeta_4 > 0 (auxiliary system (lambda) must be Hurwitz when u = v)
 *   bit 8: k_ze1 > 0 (eq. 25 takes k_ze1 > 0)
 *   bit 9: k_ze2 > 0 (eq. 25 takes k_ze2 > 0)
 */
#define ROBOFISH_GAIN_CONDITIONS(X) \
    X(0, (k[ROBOFISH_K_K_XE] > ROBOFISH_R(0))) \
    X(1, (k[ROBOFISH_K_K_1]*k[ROBOFISH_K_K_XE] - ROBOFISH_R(1)/ROBOFISH_R(4) > ROBOFISH_R(0))) \
    X(2, (k[ROBOFISH_K_K_ZE] > ROBOFISH_R(0))) \
    X(3, (k[ROBOFISH_K_K_2]*k[ROBOFISH_K_K_ZE] - ROBOFISH_R(1)/ROBOFISH_R(4) > ROBOFISH_R(0))) \
    X(4, (k[ROBOFISH_K_ZETA_1] > ROBOFISH_R(0))) \
    X(5, (k[ROBOFISH_K_ZETA_2] > ROBOFISH_R(0))) \
    X(6, (k[ROBOFISH_K_ZETA_3] > ROBOFISH_R(0))) \
    X(7, (k[ROBOFISH_K_ZETA_4] > ROBOFISH_R(0))) \
    X(8, (k[ROBOFISH_K_K_ZE1] > ROBOFISH_R(0))) \
    X(9, (k[ROBOFISH_K_K_ZE2] > ROBOFISH_R(0)))

/* ---- The generated functions the API calls: numbers of arguments / results, their sizes, CasADi work sizes ---- */
/* robofish_controller_step: bounds of the SX function (sz_arg, sz_res, sz_iw, sz_w, at least 1) */
#define ROBOFISH_STEP_N_IN 6
#define ROBOFISH_STEP_N_OUT 6
#define ROBOFISH_STEP_IN_SIZES 6, 4, 11, 16, 10, 4
#define ROBOFISH_STEP_OUT_SIZES 2, 2, 2, 4, 3, 1
#define ROBOFISH_SZ_ARG_BOUND 6
#define ROBOFISH_SZ_RES_BOUND 6
#define ROBOFISH_SZ_IW_BOUND 1
#define ROBOFISH_SZ_W_BOUND 60
/* robofish_controller_step_integral: sizes of the SX function */
#define ROBOFISH_INTEGRAL_N_IN 8
#define ROBOFISH_INTEGRAL_N_OUT 7
#define ROBOFISH_INTEGRAL_SZ_ARG 8
#define ROBOFISH_INTEGRAL_SZ_RES 7
#define ROBOFISH_INTEGRAL_SZ_IW 0
#define ROBOFISH_INTEGRAL_SZ_W 68
/* robofish_reference_governor: sizes of the SX function */
#define ROBOFISH_GOVERNOR_N_IN 5
#define ROBOFISH_GOVERNOR_N_OUT 5
#define ROBOFISH_GOVERNOR_SZ_ARG 5
#define ROBOFISH_GOVERNOR_SZ_RES 5
#define ROBOFISH_GOVERNOR_SZ_IW 0
#define ROBOFISH_GOVERNOR_SZ_W 21

#endif /* ROBOFISH_CONFIG_H */
