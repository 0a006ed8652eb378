/* GENERATED FILE - DO NOT EDIT.
 * Rendered from templates/c/robofish.h.jinja by derivation/codegen/c_api.py (robofish).
 * Wraps the CasADi 3.8.2 function robofish_controller_step / robofish_controller_step_f32
 * (1021 SX instructions).
 *
 * robofish.h - stable, allocation-free C99 API of the Castano & Tan backstepping controller.
 *
 * One call per control period:
 *
 *     robofish_ctrl c;
 *     robofish_real p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG];
 *     robofish_default_params(p); robofish_default_gains(k); robofish_default_cfg(cfg);
 *     if (robofish_init(&c, p, k, cfg) != ROBOFISH_OK) { ... }   // validates, sets lambda = 0
 *     for (;;) {
 *         int st = robofish_step(&c, x, ref, dt, tail);  // tail = {alpha_0, alpha_a} in rad
 *         if (st & ROBOFISH_ERR_MASK) { ... }            // tail holds the safe output
 *     }
 *
 * Guarantees: no malloc, no stdio, no mutable global state, no threads, no recursion. All state
 * (parameters, gains, configuration, the auxiliary system state lambda) lives in the caller-owned
 * robofish_ctrl; distinct structs may be used concurrently. For every input, the outputs written by
 * robofish_step are finite and tail is inside [alpha0_min, alpha0_max] x [0, alpha_a_max].
 * Do not compile with -ffast-math / -ffinite-math-only (the non-finite input checks rely on IEEE 754).
 *
 * Two laws (docs/derivation.md): the paper's (robofish_init) and the derived integral variant with the
 * desired-surge governor (robofish_init_integral, robofish_set_governor), compiled in with
 * -DROBOFISH_WITH_INTEGRAL and the sources of robofish.mk's ROBOFISH_INTEGRAL = 1 (its default); without it
 * those two return ROBOFISH_ERR_NOT_BUILT and the paper's law costs no more code than before.
 *
 * Precision: double by default; define ROBOFISH_FLOAT32 (for every file that includes this header,
 * e.g. -DROBOFISH_FLOAT32) to use the float32 generated function (robofish_controller_step_f32) and
 * robofish_real = float. The float32 build renames the API symbols (robofish_f32_*) so that
 * objects of mixed precision fail to link instead of silently misbehaving.
 */
#ifndef ROBOFISH_H
#define ROBOFISH_H

/* Version of this API (functions, struct layouts, vector orders): minor bumps add, major bumps change. */
#define ROBOFISH_API_VERSION_MAJOR 1
#define ROBOFISH_API_VERSION_MINOR 0
#define ROBOFISH_API_VERSION_PATCH 0
#define ROBOFISH_API_VERSION "1.0.0"

#ifdef __cplusplus
extern "C" {
#endif

#ifdef ROBOFISH_FLOAT32
typedef float robofish_real;
#define ROBOFISH_R(x) ((float)(x))
#define ROBOFISH_PRECISION "float32"
#else
typedef double robofish_real;
#define ROBOFISH_R(x) ((double)(x))
#define ROBOFISH_PRECISION "double"
#endif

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

/* gov[2]: desired-surge governor settings (0 < rho_min < 1, 0 < g_min <= 1). */
#define ROBOFISH_GOV_RHO_MIN 0  /* rho_min [1] least admitted eta / eta(u_r = 0) (eta = 0 at rho = 0); default 0.4 */
#define ROBOFISH_GOV_G_MIN 1  /* g_min [1] least scale of the desired surge u_r; default 0.05 */

/* cfg[4]: configuration. cfg[dt] is the default period; robofish_step's dt overrides it per call.
 * Rules (all elements finite; compared in robofish_real):
 *   0 < dt <= ROBOFISH_DT_MAX,  -ROBOFISH_HALF_PI <= alpha0_min < alpha0_max <= ROBOFISH_HALF_PI (strict <),
 *   0 < alpha_a_max <= ROBOFISH_HALF_PI  (robofish_check_cfg: ERR_CFG);
 *   cross rule with the gains: max(zeta_1..zeta_4) * dt <= ROBOFISH_ZETA_DT_MAX (the generated auxiliary
 *   update is exact only there; outside it the generated code clamps dt, which would silently shorten the
 *   update): robofish_init rejects it for cfg[dt] (ERR_CFG), robofish_step for its dt (ERR_DT). */
#define ROBOFISH_CFG_DT 0  /* dt [s] hold period over which lambda is advanced; default 0.66 */
#define ROBOFISH_CFG_ALPHA0_MIN 1  /* alpha0_min [rad] lower tail-bias limit (Sec. IV: -50 deg); default -0.8726646259971648 */
#define ROBOFISH_CFG_ALPHA0_MAX 2  /* alpha0_max [rad] upper tail-bias limit (Sec. IV: 50 deg); default 0.8726646259971648 */
#define ROBOFISH_CFG_ALPHA_A_MAX 3  /* alpha_a_max [rad] tail-amplitude limit (Sec. IV: 30 deg; the minimum is 0); default 0.5235987755982988 */

/* ---- Status: an int bitmask. Bits 0..2 are informational (the output is valid), bits 4..14 are errors
 * (the input was rejected or the result was unusable; the safe output was written). ---- */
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

/* Safe output, written on any error (every field of robofish_output; step writes its tail part):
 *   tail[0] = alpha_0 = 0 clipped into [alpha0_min, alpha0_max] (0 if the struct is not initialised or its cfg
 *   is invalid), tail[1] = alpha_a = 0 (no thrust), u = v = 0, and per element lam_next[i] = lambda[i] if that
 *   element is finite (and the struct initialised), else 0; the same for xi_next from xi; eta = 0, g = 1. lambda
 *   and xi in the struct are NOT modified by a rejected step. The generated functions' flags are not reported on
 *   error (no SATURATED/REF_SLOW/ETA_SINGULAR/GOVERNED bit). */

#ifdef ROBOFISH_FLOAT32
#define robofish_init robofish_f32_init
#define robofish_init_integral robofish_f32_init_integral
#define robofish_set_governor robofish_f32_set_governor
#define robofish_check_integral_gains robofish_f32_check_integral_gains
#define robofish_check_governor robofish_f32_check_governor
#define robofish_default_integral_gains robofish_f32_default_integral_gains
#define robofish_default_governor robofish_f32_default_governor
#define robofish_sampled_data_gains robofish_f32_sampled_data_gains
#define robofish_reset robofish_f32_reset
#define robofish_step robofish_f32_step
#define robofish_step_full robofish_f32_step_full
#define robofish_check_params robofish_f32_check_params
#define robofish_check_gains robofish_f32_check_gains
#define robofish_check_cfg robofish_f32_check_cfg
#define robofish_check_gain_conditions robofish_f32_check_gain_conditions
#define robofish_default_params robofish_f32_default_params
#define robofish_default_gains robofish_f32_default_gains
#define robofish_default_cfg robofish_f32_default_cfg
#define robofish_status_str robofish_f32_status_str
#endif

/* Controller instance: caller-owned, plain data (may be static, on the stack, or in a struct).
 * Fields are readable; write them only through the functions below. */
typedef struct robofish_ctrl {
    robofish_real p[ROBOFISH_NP];     /* validated parameters */
    robofish_real k[ROBOFISH_NK];     /* validated gains */
    robofish_real cfg[ROBOFISH_NCFG]; /* validated configuration */
    robofish_real lam[ROBOFISH_NLAM]; /* auxiliary system state lambda (eqs. 48-51) [m, m/s, rad, rad/s] */
    robofish_real xi[ROBOFISH_NXI];   /* integral states (integral law; 0 for the paper's) [m s] */
    robofish_real ki[ROBOFISH_NKI];   /* validated integral-law gains */
    robofish_real gov[ROBOFISH_NGOV]; /* validated governor settings (used when governor != 0) */
    int law;                           /* ROBOFISH_LAW_PAPER or ROBOFISH_LAW_INTEGRAL */
    int governor;                      /* 1: the reference passes the desired-surge governor first */
    unsigned int init_key;             /* ROBOFISH_INIT_KEY once initialised */
} robofish_ctrl;

#define ROBOFISH_INIT_KEY 0x52C0F15Eu

/* All outputs of one step (see robofish_step_full). */
typedef struct robofish_output {
    robofish_real tail[ROBOFISH_NTAIL];      /* alpha_0, alpha_a [rad]: apply these */
    robofish_real u[ROBOFISH_NU];            /* implementable u1, u2 (eqs. 22-23 of the saturated tail) */
    robofish_real v[ROBOFISH_NU];            /* nominal backstepping inputs v1, v2 */
    robofish_real lam_next[ROBOFISH_NLAM];   /* lambda after the ZOH update over dt (also stored in the struct) */
    robofish_real xi_next[ROBOFISH_NXI];     /* xi after dt (integral law; the paper's: 0) */
    robofish_real eta;                     /* eta of eq. 43 (true value) at this step */
    robofish_real g;                       /* the governor's scale of u_r (1: unchanged, also without governor) */
    int status;                           /* same value as returned */
} robofish_output;

/* Fill the defaults (Table I, Section IV, configuration). Arrays must hold NP / NK / NCFG elements. */
void robofish_default_params(robofish_real p[ROBOFISH_NP]);
void robofish_default_gains(robofish_real k[ROBOFISH_NK]);
void robofish_default_cfg(robofish_real cfg[ROBOFISH_NCFG]);

/* Validate without initialising (check_cfg: the cfg rules above except the cross rule with the gains, which
 * init checks). Return ROBOFISH_OK or the error bit; *bad (if not NULL) receives the
 * index of the first offending element (or, for parameter combination rules, ROBOFISH_NP + rule index),
 * -1 when valid. Parameter rules: every element finite; m_b positive, J_bz positive, rho positive, S positive, C_D nonnegative, C_L nonnegative, K_D nonnegative, L positive, d positive, c positive, K_f positive, K_m positive, omega_a positive;
 * m_b - m_ax > 0 (m1 = m_b - m_ax must be positive);
 * m_b - m_ay > 0 (m2 = m_b - m_ay must be positive);
 * J_bz - J_az > 0 (J3 = J_bz - J_az must be positive).
 */
int robofish_check_params(const robofish_real p[ROBOFISH_NP], int *bad);
int robofish_check_gains(const robofish_real k[ROBOFISH_NK], int *bad);
int robofish_check_cfg(const robofish_real cfg[ROBOFISH_NCFG], int *bad);

/* Lyapunov gain conditions (advisory, as the Python check_gains: init does not reject them). Returns a
 * bitmask, bit i set when condition i is violated (0: all hold):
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
int robofish_check_gain_conditions(const robofish_real k[ROBOFISH_NK]);

/* Validate p, k, cfg and max(zeta) * cfg[dt] <= ZETA_DT_MAX (ERR_CFG), check the generated code's work sizes,
 * copy them into *c and set lambda = 0.
 * Returns ROBOFISH_OK, or an OR of ERR_NULL / ERR_PARAM / ERR_GAIN / ERR_CFG / ERR_WORK; on error *c is
 * marked uninitialised (every later step returns ERR_NOT_INIT with the safe output). */
int robofish_init(robofish_ctrl *c, const robofish_real p[ROBOFISH_NP], const robofish_real k[ROBOFISH_NK],
                  const robofish_real cfg[ROBOFISH_NCFG]);

/* Integral law (docs/derivation.md): like robofish_init, plus ki (checked by robofish_check_integral_gains,
 * ERR_GAIN); sets lambda = xi = 0, no governor. ERR_NOT_BUILT without -DROBOFISH_WITH_INTEGRAL. */
int robofish_init_integral(robofish_ctrl *c, const robofish_real p[ROBOFISH_NP], const robofish_real k[ROBOFISH_NK],
                           const robofish_real ki[ROBOFISH_NKI], const robofish_real cfg[ROBOFISH_NCFG]);

/* Desired-surge governor for either law (gov checked by robofish_check_governor, ERR_CFG; NULL: off). The
 * governor scales u_r, u_r', u_r'' of every step's reference by the largest g in [g_min, 1] that keeps
 * eta / eta(u_r = 0) >= rho_min (status bit GOVERNED when g < 1). ERR_NOT_INIT before init; ERR_NOT_BUILT without
 * -DROBOFISH_WITH_INTEGRAL (for a non-NULL gov). */
int robofish_set_governor(robofish_ctrl *c, const robofish_real gov[ROBOFISH_NGOV]);

void robofish_default_integral_gains(robofish_real ki[ROBOFISH_NKI]);
void robofish_default_governor(robofish_real gov[ROBOFISH_NGOV]);
/* The gain preset "sampled_data" (the integral law's default k; docs/derivation.md "Sampled-data gain check"). */
void robofish_sampled_data_gains(robofish_real k[ROBOFISH_NK]);
int robofish_check_integral_gains(const robofish_real ki[ROBOFISH_NKI], int *bad);
int robofish_check_governor(const robofish_real gov[ROBOFISH_NGOV], int *bad);

/* Set lambda (NULL: zeros) and xi = 0. Returns ROBOFISH_OK, ERR_NULL (c), ERR_NOT_INIT, or ERR_LAM (non-finite: unchanged). */
int robofish_reset(robofish_ctrl *c, const robofish_real lam0[ROBOFISH_NLAM]);

/* One control period: [governor ->] law -> inversion of eqs. 22-23 -> saturation -> exact ZOH update of lambda
 * (and, for the integral law, the xi update) over dt. The law is the one chosen at init.
 *   x[NX]     measured state X, Y, psi, V_cx, V_cy, omega_z [m, m, rad, m/s, m/s, rad/s]
 *   ref[NREF] reference jet X_r..X_r''', Y_r..Y_r''', u_r, u_r', u_r'' [m, m/s, m/s^2, m/s^3, ...]
 *   dt        hold period until the next call [s]: 0 < dt <= DT_MAX and max(zeta) * dt <= ZETA_DT_MAX (overrides cfg[dt])
 *   tail[2]   out: alpha_0, alpha_a [rad] to apply (always written unless tail == NULL)
 * Returns the status bitmask; on success lambda in *c is advanced. x, ref and tail must not alias *c.
 * Each call re-validates the cached cfg with robofish_check_cfg (an invalid one: ERR_NOT_INIT) and checks
 * the cross rule for dt with the cached gains; the cached p and k are not re-validated (init did). */
int robofish_step(robofish_ctrl *c, const robofish_real x[ROBOFISH_NX], const robofish_real ref[ROBOFISH_NREF],
                  robofish_real dt, robofish_real tail[ROBOFISH_NTAIL]);

/* Same as robofish_step, with every output (out must not be NULL: ERR_NULL otherwise). */
int robofish_step_full(robofish_ctrl *c, const robofish_real x[ROBOFISH_NX], const robofish_real ref[ROBOFISH_NREF],
                       robofish_real dt, robofish_output *out);

/* Description of one bit set in status (a string constant; "ok" for 0), chosen in this priority order:
 * ERR_WORK, ERR_NOT_BUILT, ERR_NULL, ERR_NOT_INIT, ERR_PARAM, ERR_GAIN, ERR_CFG, ERR_X, ERR_REF, ERR_DT, ERR_LAM,
 * ERR_NUMERIC, ETA_SINGULAR, GOVERNED, REF_SLOW, SATURATED (not the numeric order of the bits). */
const char *robofish_status_str(int status);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ROBOFISH_H */
