/* COPIED by `make generate` from csrc/robofish.h (hand-written; edit that file, not this copy). */
/* robofish.h: hand-written (no generated content); `make generate` copies it into generated/c/api.
 *
 * robofish.h - stable, allocation-free C99 API of the Castano & Tan backstepping controller. Everything that
 * comes from the derivation (dimensions, element index macros, defaults, rules, gain conditions, status codes,
 * API version, source hash) is in the generated robofish_config.h, included below.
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

/* Generated: API version and source hash, dimensions (ROBOFISH_NX, ...), accepted domain (ROBOFISH_DT_MAX, ...),
 * element index macros (ROBOFISH_P_M_B, ...), defaults, rule tables, gain conditions and the status bits
 * (ROBOFISH_OK, ROBOFISH_SATURATED, ..., ROBOFISH_ERR_MASK). Vector orders are part of the API
 * (docs/interfaces.md; append, never reorder).
 * cfg[dt] is the default period; robofish_step's dt overrides it per call. cfg rules (all elements finite;
 * compared in robofish_real): ROBOFISH_CFG_RULES (robofish_check_cfg: ERR_CFG); cross rule with the gains:
 * max(zeta_1..zeta_4) * dt <= ROBOFISH_ZETA_DT_MAX (the generated auxiliary update is exact only there; outside it
 * the generated code clamps dt, which would silently shorten the update): robofish_init rejects it for cfg[dt]
 * (ERR_CFG), robofish_step for its dt (ERR_DT).
 * Status: an int bitmask. The ROBOFISH_FLAG_MASK bits are informational (the output is valid), the
 * ROBOFISH_ERR_MASK bits are errors (the input was rejected or the result was unusable; the safe output was
 * written). */
#include "robofish_config.h"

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

/* Validate without initialising (check_cfg: the cfg rules except the cross rule with the gains, which
 * init checks). Return ROBOFISH_OK or the error bit; *bad (if not NULL) receives the
 * index of the first offending element (or, for parameter combination rules, ROBOFISH_NP + rule index),
 * -1 when valid. Parameter rules: every element finite, the element rules ROBOFISH_P_RULES and the combination
 * rules ROBOFISH_PARAM_COMBINATION_RULES of robofish_config.h.
 */
int robofish_check_params(const robofish_real p[ROBOFISH_NP], int *bad);
int robofish_check_gains(const robofish_real k[ROBOFISH_NK], int *bad);
int robofish_check_cfg(const robofish_real cfg[ROBOFISH_NCFG], int *bad);

/* Lyapunov gain conditions (advisory, as the Python check_gains: init does not reject them). Returns a
 * bitmask, bit i set when condition i is violated (0: all hold); the conditions and their bits:
 * ROBOFISH_GAIN_CONDITIONS of robofish_config.h.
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
