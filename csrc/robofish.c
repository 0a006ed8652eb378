/* robofish.c: hand-written (no generated content); `make generate` copies it into generated/c/api.
 *
 * Implementation of robofish.h around the CasADi-generated function robofish_controller_step (double) /
 * robofish_controller_step_f32 (float32, -DROBOFISH_FLOAT32). Every number that comes from the derivation (sizes,
 * defaults, rules, gain conditions, status codes and messages, the kernels' work sizes) is a macro of the generated
 * robofish_config.h (included by robofish.h).
 * Link with exactly one of robofish_controller_step.c / robofish_controller_step_f32.c and libm; with -DROBOFISH_WITH_INTEGRAL
 * also robofish_controller_step_integral.c and robofish_reference_governor.c (or their _f32 twins).
 * No malloc, no stdio, no mutable globals: only const tables and caller-provided memory.
 */
#include "robofish.h"

#include <math.h>

#ifdef ROBOFISH_FLOAT32
#include "robofish_controller_step_f32.h"
#define ROBOFISH_GEN robofish_controller_step_f32
#define ROBOFISH_GEN_WORK robofish_controller_step_f32_work
#define ROBOFISH_GEN_N_IN robofish_controller_step_f32_n_in
#define ROBOFISH_GEN_N_OUT robofish_controller_step_f32_n_out
#define ROBOFISH_GEN_SP_IN robofish_controller_step_f32_sparsity_in
#define ROBOFISH_GEN_SP_OUT robofish_controller_step_f32_sparsity_out
#define ROBOFISH_GEN_SZ_ARG robofish_controller_step_f32_SZ_ARG
#define ROBOFISH_GEN_SZ_RES robofish_controller_step_f32_SZ_RES
#define ROBOFISH_GEN_SZ_IW robofish_controller_step_f32_SZ_IW
#define ROBOFISH_GEN_SZ_W robofish_controller_step_f32_SZ_W
#else
#include "robofish_controller_step.h"
#define ROBOFISH_GEN robofish_controller_step
#define ROBOFISH_GEN_WORK robofish_controller_step_work
#define ROBOFISH_GEN_N_IN robofish_controller_step_n_in
#define ROBOFISH_GEN_N_OUT robofish_controller_step_n_out
#define ROBOFISH_GEN_SP_IN robofish_controller_step_sparsity_in
#define ROBOFISH_GEN_SP_OUT robofish_controller_step_sparsity_out
#define ROBOFISH_GEN_SZ_ARG robofish_controller_step_SZ_ARG
#define ROBOFISH_GEN_SZ_RES robofish_controller_step_SZ_RES
#define ROBOFISH_GEN_SZ_IW robofish_controller_step_SZ_IW
#define ROBOFISH_GEN_SZ_W robofish_controller_step_SZ_W
#endif

#ifdef ROBOFISH_WITH_INTEGRAL
#ifdef ROBOFISH_FLOAT32
#include "robofish_controller_step_integral_f32.h"
#include "robofish_reference_governor_f32.h"
#define ROBOFISH_INT robofish_controller_step_integral_f32
#define ROBOFISH_INT_WORK robofish_controller_step_integral_f32_work
#define ROBOFISH_INT_N_IN robofish_controller_step_integral_f32_n_in
#define ROBOFISH_INT_N_OUT robofish_controller_step_integral_f32_n_out
#define ROBOFISH_GOV robofish_reference_governor_f32
#define ROBOFISH_GOV_WORK robofish_reference_governor_f32_work
#define ROBOFISH_GOV_N_IN robofish_reference_governor_f32_n_in
#define ROBOFISH_GOV_N_OUT robofish_reference_governor_f32_n_out
#else
#include "robofish_controller_step_integral.h"
#include "robofish_reference_governor.h"
#define ROBOFISH_INT robofish_controller_step_integral
#define ROBOFISH_INT_WORK robofish_controller_step_integral_work
#define ROBOFISH_INT_N_IN robofish_controller_step_integral_n_in
#define ROBOFISH_INT_N_OUT robofish_controller_step_integral_n_out
#define ROBOFISH_GOV robofish_reference_governor
#define ROBOFISH_GOV_WORK robofish_reference_governor_work
#define ROBOFISH_GOV_N_IN robofish_reference_governor_n_in
#define ROBOFISH_GOV_N_OUT robofish_reference_governor_n_out
#endif
#define ROBOFISH_MAX3(a, b, c) ((a) > (b) ? ((a) > (c) ? (a) : (c)) : ((b) > (c) ? (b) : (c)))
/* work sizes of the three generated functions the API calls (the integral step, the governor) */
#define ROBOFISH_NEED_ARG ROBOFISH_MAX3(ROBOFISH_GEN_SZ_ARG, ROBOFISH_INTEGRAL_SZ_ARG, ROBOFISH_GOVERNOR_SZ_ARG)
#define ROBOFISH_NEED_RES ROBOFISH_MAX3(ROBOFISH_GEN_SZ_RES, ROBOFISH_INTEGRAL_SZ_RES, ROBOFISH_GOVERNOR_SZ_RES)
#define ROBOFISH_NEED_IW ROBOFISH_MAX3(ROBOFISH_GEN_SZ_IW, ROBOFISH_INTEGRAL_SZ_IW, ROBOFISH_GOVERNOR_SZ_IW)
#define ROBOFISH_NEED_W ROBOFISH_MAX3(ROBOFISH_GEN_SZ_W, ROBOFISH_INTEGRAL_SZ_W, ROBOFISH_GOVERNOR_SZ_W)
#else
#define ROBOFISH_NEED_ARG ROBOFISH_GEN_SZ_ARG
#define ROBOFISH_NEED_RES ROBOFISH_GEN_SZ_RES
#define ROBOFISH_NEED_IW ROBOFISH_GEN_SZ_IW
#define ROBOFISH_NEED_W ROBOFISH_GEN_SZ_W
#endif

/* Fixed work buffers. Generation-time bounds from CasADi's Function (ROBOFISH_SZ_*_BOUND of robofish_config.h:
 * sz_arg, sz_res, sz_iw, sz_w of the SX function, at least 1); the buffers take the exact need of the generated C
 * (its header's *_SZ_* macros: CasADi's C keeps SX temporaries in locals, so it may need less), at least 1
 * element (C99 has no empty arrays). Static asserts: need <= bound; runtime (init): *_work() <= buffer. */
#define ROBOFISH_AT_LEAST_1(n) ((n) > 0 ? (n) : 1)
#define ROBOFISH_BUF_ARG ROBOFISH_AT_LEAST_1(ROBOFISH_NEED_ARG)
#define ROBOFISH_BUF_RES ROBOFISH_AT_LEAST_1(ROBOFISH_NEED_RES)
#define ROBOFISH_BUF_IW ROBOFISH_AT_LEAST_1(ROBOFISH_NEED_IW)
#define ROBOFISH_BUF_W ROBOFISH_AT_LEAST_1(ROBOFISH_NEED_W)
#define ROBOFISH_N_IN ROBOFISH_STEP_N_IN
#define ROBOFISH_N_OUT ROBOFISH_STEP_N_OUT

/* C99 static assertion: a negative array size is a compile error. */
#define ROBOFISH_STATIC_ASSERT(cond, tag) typedef char robofish_static_assert_##tag[(cond) ? 1 : -1]
ROBOFISH_STATIC_ASSERT(ROBOFISH_GEN_SZ_ARG <= ROBOFISH_SZ_ARG_BOUND, sz_arg_fits);
ROBOFISH_STATIC_ASSERT(ROBOFISH_GEN_SZ_RES <= ROBOFISH_SZ_RES_BOUND, sz_res_fits);
ROBOFISH_STATIC_ASSERT(ROBOFISH_GEN_SZ_IW <= ROBOFISH_SZ_IW_BOUND, sz_iw_fits);
ROBOFISH_STATIC_ASSERT(ROBOFISH_GEN_SZ_W <= ROBOFISH_SZ_W_BOUND, sz_w_fits);
ROBOFISH_STATIC_ASSERT(ROBOFISH_BUF_ARG >= ROBOFISH_N_IN, n_in_fits);
ROBOFISH_STATIC_ASSERT(ROBOFISH_BUF_RES >= ROBOFISH_N_OUT, n_out_fits);
ROBOFISH_STATIC_ASSERT(sizeof(casadi_real) == sizeof(robofish_real), casadi_real_matches_precision);
ROBOFISH_STATIC_ASSERT(sizeof(casadi_int) == sizeof(int), casadi_int_is_int);
ROBOFISH_STATIC_ASSERT(ROBOFISH_NFLAGS == 3, three_flags);
#ifdef ROBOFISH_WITH_INTEGRAL
#ifdef ROBOFISH_FLOAT32
ROBOFISH_STATIC_ASSERT(robofish_controller_step_integral_f32_SZ_ARG <= ROBOFISH_BUF_ARG && robofish_reference_governor_f32_SZ_W <= ROBOFISH_BUF_W, integral_fits);
#else
ROBOFISH_STATIC_ASSERT(robofish_controller_step_integral_SZ_ARG <= ROBOFISH_BUF_ARG && robofish_reference_governor_SZ_W <= ROBOFISH_BUF_W, integral_fits);
#endif
#endif

#define ROBOFISH_ISFINITE(v) isfinite(v)

static const robofish_real robofish_p_default[ROBOFISH_NP] = { ROBOFISH_P_DEFAULTS };
static const robofish_real robofish_k_default[ROBOFISH_NK] = { ROBOFISH_K_DEFAULTS };
static const robofish_real robofish_cfg_default[ROBOFISH_NCFG] = { ROBOFISH_CFG_DEFAULTS };
static const robofish_real robofish_ki_default[ROBOFISH_NKI] = { ROBOFISH_KI_DEFAULTS };
static const robofish_real robofish_gov_default[ROBOFISH_NGOV] = { ROBOFISH_GOV_DEFAULTS };
static const robofish_real robofish_k_sampled_data[ROBOFISH_NK] = { ROBOFISH_K_SAMPLED_DATA };
#ifdef ROBOFISH_CHECK_LAYOUT
static const int robofish_in_size[ROBOFISH_N_IN] = { ROBOFISH_STEP_IN_SIZES };
static const int robofish_out_size[ROBOFISH_N_OUT] = { ROBOFISH_STEP_OUT_SIZES };
#endif

static void robofish_copy(robofish_real *dst, const robofish_real *src, int n)
{
    int i;
    for (i = 0; i < n; ++i) dst[i] = src[i];
}

static int robofish_all_finite(const robofish_real *v, int n)
{
    int i, ok = 1;
    for (i = 0; i < n; ++i) ok &= ROBOFISH_ISFINITE(v[i]) ? 1 : 0;
    return ok;
}

static robofish_real robofish_clamp(robofish_real v, robofish_real lo, robofish_real hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

void robofish_default_params(robofish_real p[ROBOFISH_NP])
{
    if (p) robofish_copy(p, robofish_p_default, ROBOFISH_NP);
}

void robofish_default_gains(robofish_real k[ROBOFISH_NK])
{
    if (k) robofish_copy(k, robofish_k_default, ROBOFISH_NK);
}

void robofish_default_cfg(robofish_real cfg[ROBOFISH_NCFG])
{
    if (cfg) robofish_copy(cfg, robofish_cfg_default, ROBOFISH_NCFG);
}

/* Element rules, table-driven (small code): 0 any, 1 > 0, 2 >= 0, 3 <= 0, 4 < 0; every element must be finite. */
/* One step of a rule chain X(element, condition): the first rule that fails names its element. */
#define ROBOFISH_FIRST_FAILING(element, cond) if (!(cond)) where = (element); else
static const unsigned char robofish_p_rule[ROBOFISH_NP] = { ROBOFISH_P_RULES };
static const unsigned char robofish_k_rule[ROBOFISH_NK] = { ROBOFISH_K_RULES };

static int robofish_first_bad(const robofish_real *v, const unsigned char *rule, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        robofish_real a = v[i];
        int ok = ROBOFISH_ISFINITE(a);
        switch (rule[i]) {
        case 1: ok = ok && a > 0; break;
        case 2: ok = ok && a >= 0; break;
        case 3: ok = ok && a <= 0; break;
        case 4: ok = ok && a < 0; break;
        default: break;
        }
        if (!ok) return i;
    }
    return -1;
}

int robofish_check_params(const robofish_real p[ROBOFISH_NP], int *bad)
{
    int where;
    if (bad) *bad = -1;
    if (!p) return ROBOFISH_ERR_NULL;
    where = robofish_first_bad(p, robofish_p_rule, ROBOFISH_NP);
#define ROBOFISH_COMBINATION_RULE(index, cond) if (where < 0 && !(cond)) where = ROBOFISH_NP + (index);
    ROBOFISH_PARAM_COMBINATION_RULES(ROBOFISH_COMBINATION_RULE)
#undef ROBOFISH_COMBINATION_RULE
    if (bad) *bad = where;
    return where < 0 ? ROBOFISH_OK : ROBOFISH_ERR_PARAM;
}

int robofish_check_gains(const robofish_real k[ROBOFISH_NK], int *bad)
{
    int where;
    if (bad) *bad = -1;
    if (!k) return ROBOFISH_ERR_NULL;
    where = robofish_first_bad(k, robofish_k_rule, ROBOFISH_NK);
    if (bad) *bad = where;
    return where < 0 ? ROBOFISH_OK : ROBOFISH_ERR_GAIN;
}

static const unsigned char robofish_ki_rule[ROBOFISH_NKI] = { ROBOFISH_KI_RULES };

void robofish_default_integral_gains(robofish_real ki[ROBOFISH_NKI])
{
    if (ki) robofish_copy(ki, robofish_ki_default, ROBOFISH_NKI);
}

void robofish_default_governor(robofish_real gov[ROBOFISH_NGOV])
{
    if (gov) robofish_copy(gov, robofish_gov_default, ROBOFISH_NGOV);
}

void robofish_sampled_data_gains(robofish_real k[ROBOFISH_NK])
{
    if (k) robofish_copy(k, robofish_k_sampled_data, ROBOFISH_NK);
}

int robofish_check_integral_gains(const robofish_real ki[ROBOFISH_NKI], int *bad)
{
    int where;
    if (bad) *bad = -1;
    if (!ki) return ROBOFISH_ERR_NULL;
    where = robofish_first_bad(ki, robofish_ki_rule, ROBOFISH_NKI);
    if (bad) *bad = where;
    return where < 0 ? ROBOFISH_OK : ROBOFISH_ERR_GAIN;
}

/* The rules of the Python validate_governor (derivation/codegen/domain.py GOV_RULES; false for NaN, fail for +-inf). */
int robofish_check_governor(const robofish_real gov[ROBOFISH_NGOV], int *bad)
{
    int where = -1;
    if (bad) *bad = -1;
    if (!gov) return ROBOFISH_ERR_NULL;
    ROBOFISH_GOV_RULES(ROBOFISH_FIRST_FAILING) {}
    if (bad) *bad = where;
    return where < 0 ? ROBOFISH_OK : ROBOFISH_ERR_CFG;
}

int robofish_check_gain_conditions(const robofish_real k[ROBOFISH_NK])
{
    int violated = 0;
    if (!k) return -1;
#define ROBOFISH_GAIN_CONDITION(bit, cond) if (!(cond)) violated |= 1 << (bit);
    ROBOFISH_GAIN_CONDITIONS(ROBOFISH_GAIN_CONDITION)
#undef ROBOFISH_GAIN_CONDITION
    return violated;
}

int robofish_check_cfg(const robofish_real cfg[ROBOFISH_NCFG], int *bad)
{
    int where = -1;
#if ROBOFISH_NCFG > 4
    int i;
#endif
    if (cfg) {
        /* Rules of derivation/codegen/domain.py (the Python validated call renders the same table). The
         * comparisons are false for NaN and fail for +-inf, so they also enforce finiteness. */
        ROBOFISH_CFG_RULES(ROBOFISH_FIRST_FAILING) {}
#if ROBOFISH_NCFG > 4
        for (i = 4; i < ROBOFISH_NCFG && where < 0; ++i)
            if (!ROBOFISH_ISFINITE(cfg[i])) where = i;
#endif
    }
    if (bad) *bad = where;
    return !cfg ? ROBOFISH_ERR_NULL : where < 0 ? ROBOFISH_OK : ROBOFISH_ERR_CFG;
}

/* Per-call dt rule: 0 < dt <= DT_MAX and the cross rule max(zeta_1..zeta_4) * dt <= ZETA_DT_MAX (false for NaN).
 * Shared by init (cfg[dt], ERR_CFG) and step (ERR_DT); kept out of line: it is smaller than two copies. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int robofish_dt_ok(const robofish_real k[ROBOFISH_NK], robofish_real dt)
{
    robofish_real m = k[ROBOFISH_ZETA_FIRST];
    int i;
    for (i = ROBOFISH_ZETA_FIRST + 1; i <= ROBOFISH_ZETA_LAST; ++i)
        if (k[i] > m) m = k[i];
    return dt > ROBOFISH_R(0) && dt <= ROBOFISH_DT_MAX && m * dt <= ROBOFISH_ZETA_DT_MAX;
}

/* Runtime check of the linked generated code against the fixed buffers and the documented layout. */
static int robofish_check_generated(void)
{
    casadi_int n_arg = 0, n_res = 0, n_iw = 0, n_w = 0;
#ifdef ROBOFISH_CHECK_LAYOUT
    casadi_int i;
#endif
    if (ROBOFISH_GEN_WORK(&n_arg, &n_res, &n_iw, &n_w) != 0) return ROBOFISH_ERR_WORK;
    if (n_arg > ROBOFISH_BUF_ARG || n_res > ROBOFISH_BUF_RES || n_iw > ROBOFISH_BUF_IW || n_w > ROBOFISH_BUF_W)
        return ROBOFISH_ERR_WORK;
    if (ROBOFISH_GEN_N_IN() != ROBOFISH_N_IN || ROBOFISH_GEN_N_OUT() != ROBOFISH_N_OUT) return ROBOFISH_ERR_WORK;
#ifdef ROBOFISH_WITH_INTEGRAL
    if (ROBOFISH_INT_WORK(&n_arg, &n_res, &n_iw, &n_w) != 0 || n_arg > ROBOFISH_BUF_ARG || n_res > ROBOFISH_BUF_RES ||
        n_iw > ROBOFISH_BUF_IW || n_w > ROBOFISH_BUF_W || ROBOFISH_INT_N_IN() != ROBOFISH_INTEGRAL_N_IN ||
        ROBOFISH_INT_N_OUT() != ROBOFISH_INTEGRAL_N_OUT)
        return ROBOFISH_ERR_WORK;
    if (ROBOFISH_GOV_WORK(&n_arg, &n_res, &n_iw, &n_w) != 0 || n_arg > ROBOFISH_BUF_ARG || n_res > ROBOFISH_BUF_RES ||
        n_iw > ROBOFISH_BUF_IW || n_w > ROBOFISH_BUF_W || ROBOFISH_GOV_N_IN() != ROBOFISH_GOVERNOR_N_IN ||
        ROBOFISH_GOV_N_OUT() != ROBOFISH_GOVERNOR_N_OUT)
        return ROBOFISH_ERR_WORK;
#endif
#ifdef ROBOFISH_CHECK_LAYOUT
    /* Optional (-DROBOFISH_CHECK_LAYOUT, ~300 B of code): every argument/result is a dense vector of the
     * documented length. Enabled by the host tests and the test firmware. */
    for (i = 0; i < ROBOFISH_N_IN + ROBOFISH_N_OUT; ++i) {
        const casadi_int *sp = i < ROBOFISH_N_IN ? ROBOFISH_GEN_SP_IN(i) : ROBOFISH_GEN_SP_OUT(i - ROBOFISH_N_IN);
        int n = i < ROBOFISH_N_IN ? robofish_in_size[i] : robofish_out_size[i - ROBOFISH_N_IN];
        /* dense column vector: compact form {n, 1, 1} or full form {n, 1, 0, n, rows...} */
        if (!sp || sp[0] != n || sp[1] != 1 || !(sp[2] == 1 || sp[3] == n)) return ROBOFISH_ERR_WORK;
    }
#endif
    return ROBOFISH_OK;
}

int robofish_init(robofish_ctrl *c, const robofish_real p[ROBOFISH_NP], const robofish_real k[ROBOFISH_NK],
                  const robofish_real cfg[ROBOFISH_NCFG])
{
    int st = ROBOFISH_OK, i;
    if (!c) return ROBOFISH_ERR_NULL;
    c->init_key = 0u;
    if (!p || !k || !cfg) return ROBOFISH_ERR_NULL;
    st |= robofish_check_params(p, 0);
    st |= robofish_check_gains(k, 0);
    st |= robofish_check_cfg(cfg, 0);
    if (!(st & (ROBOFISH_ERR_GAIN | ROBOFISH_ERR_CFG)) && !robofish_dt_ok(k, cfg[ROBOFISH_CFG_DT])) st |= ROBOFISH_ERR_CFG;
    st |= robofish_check_generated();
    if (st != ROBOFISH_OK) return st;
    robofish_copy(c->p, p, ROBOFISH_NP);
    robofish_copy(c->k, k, ROBOFISH_NK);
    robofish_copy(c->cfg, cfg, ROBOFISH_NCFG);
    for (i = 0; i < ROBOFISH_NLAM; ++i) c->lam[i] = ROBOFISH_R(0);
    for (i = 0; i < ROBOFISH_NXI; ++i) c->xi[i] = ROBOFISH_R(0);
#ifdef ROBOFISH_WITH_INTEGRAL
    robofish_copy(c->ki, robofish_ki_default, ROBOFISH_NKI);
    robofish_copy(c->gov, robofish_gov_default, ROBOFISH_NGOV);
#endif
    c->law = ROBOFISH_LAW_PAPER;
    c->governor = 0;
    c->init_key = ROBOFISH_INIT_KEY;
    return ROBOFISH_OK;
}

int robofish_init_integral(robofish_ctrl *c, const robofish_real p[ROBOFISH_NP], const robofish_real k[ROBOFISH_NK],
                           const robofish_real ki[ROBOFISH_NKI], const robofish_real cfg[ROBOFISH_NCFG])
{
#ifdef ROBOFISH_WITH_INTEGRAL
    int st;
    if (!c) return ROBOFISH_ERR_NULL;
    c->init_key = 0u;
    if (!ki) return ROBOFISH_ERR_NULL;
    st = robofish_check_integral_gains(ki, 0);
    st |= robofish_init(c, p, k, cfg);
    if (st != ROBOFISH_OK) {
        c->init_key = 0u;
        return st;
    }
    robofish_copy(c->ki, ki, ROBOFISH_NKI);
    c->law = ROBOFISH_LAW_INTEGRAL;
    return ROBOFISH_OK;
#else
    (void)p; (void)k; (void)ki; (void)cfg;
    if (c) c->init_key = 0u;
    return ROBOFISH_ERR_NOT_BUILT;
#endif
}

int robofish_set_governor(robofish_ctrl *c, const robofish_real gov[ROBOFISH_NGOV])
{
    int st;
    if (!c) return ROBOFISH_ERR_NULL;
    if (c->init_key != ROBOFISH_INIT_KEY) return ROBOFISH_ERR_NOT_INIT;
    if (!gov) {
        c->governor = 0;
        return ROBOFISH_OK;
    }
#ifdef ROBOFISH_WITH_INTEGRAL
    st = robofish_check_governor(gov, 0);
    if (st != ROBOFISH_OK) return st;
    robofish_copy(c->gov, gov, ROBOFISH_NGOV);
    c->governor = 1;
    return ROBOFISH_OK;
#else
    st = ROBOFISH_ERR_NOT_BUILT;
    return st;
#endif
}

int robofish_reset(robofish_ctrl *c, const robofish_real lam0[ROBOFISH_NLAM])
{
    int i;
    if (!c) return ROBOFISH_ERR_NULL;
    if (c->init_key != ROBOFISH_INIT_KEY) return ROBOFISH_ERR_NOT_INIT;
    if (lam0 && !robofish_all_finite(lam0, ROBOFISH_NLAM)) return ROBOFISH_ERR_LAM;
    for (i = 0; i < ROBOFISH_NLAM; ++i) c->lam[i] = lam0 ? lam0[i] : ROBOFISH_R(0);
    for (i = 0; i < ROBOFISH_NXI; ++i) c->xi[i] = ROBOFISH_R(0);
    return ROBOFISH_OK;
}

/* The defined output for rejected steps (documented in robofish.h). */
static void robofish_safe_output(const robofish_ctrl *c, int initialised, robofish_output *out, int status)
{
    int i;
    robofish_real a0 = ROBOFISH_R(0);
    if (initialised)
        a0 = robofish_clamp(a0, c->cfg[ROBOFISH_CFG_ALPHA0_MIN], c->cfg[ROBOFISH_CFG_ALPHA0_MAX]);
    out->tail[0] = a0;
    out->tail[1] = ROBOFISH_R(0);
    for (i = 0; i < ROBOFISH_NU; ++i) {
        out->u[i] = ROBOFISH_R(0);
        out->v[i] = ROBOFISH_R(0);
    }
    for (i = 0; i < ROBOFISH_NLAM; ++i)
        out->lam_next[i] = (initialised && ROBOFISH_ISFINITE(c->lam[i])) ? c->lam[i] : ROBOFISH_R(0);
    for (i = 0; i < ROBOFISH_NXI; ++i)
        out->xi_next[i] = (initialised && ROBOFISH_ISFINITE(c->xi[i])) ? c->xi[i] : ROBOFISH_R(0);
    out->eta = ROBOFISH_R(0);
    out->g = ROBOFISH_R(1);
    out->status = status;
}

int robofish_step_full(robofish_ctrl *c, const robofish_real x[ROBOFISH_NX], const robofish_real ref[ROBOFISH_NREF],
                       robofish_real dt, robofish_output *out)
{
    const robofish_real *arg[ROBOFISH_BUF_ARG];
    robofish_real *res[ROBOFISH_BUF_RES];
    casadi_int iw[ROBOFISH_BUF_IW];
    robofish_real w[ROBOFISH_BUF_W];
    robofish_real cfg[ROBOFISH_NCFG];
    robofish_real flags[ROBOFISH_NFLAGS];
    robofish_real lo0, hi0, hia, a;
    robofish_real eta = ROBOFISH_R(0), g = ROBOFISH_R(1);
#ifdef ROBOFISH_WITH_INTEGRAL
    robofish_real ref_gov[ROBOFISH_NREF], rho, rho_nominal, governed = ROBOFISH_R(0);
#endif
    const robofish_real *ref_used = ref;
    int st = ROBOFISH_OK, initialised, i;

    if (!out) return ROBOFISH_ERR_NULL;
    initialised = (c != 0) && c->init_key == ROBOFISH_INIT_KEY;
    if (!c || !x || !ref) st |= ROBOFISH_ERR_NULL;
    else if (!initialised) st |= ROBOFISH_ERR_NOT_INIT;
    if (st) {
        robofish_safe_output(c, initialised, out, st);
        return st;
    }
    if (!robofish_all_finite(x, ROBOFISH_NX)) st |= ROBOFISH_ERR_X;
    if (!robofish_all_finite(ref, ROBOFISH_NREF)) st |= ROBOFISH_ERR_REF;
    if (!robofish_dt_ok(c->k, dt)) st |= ROBOFISH_ERR_DT; /* false for NaN, fails for +-inf */
    if (!robofish_all_finite(c->lam, ROBOFISH_NLAM)) st |= ROBOFISH_ERR_LAM;
#ifdef ROBOFISH_WITH_INTEGRAL
    if (!robofish_all_finite(c->xi, ROBOFISH_NXI)) st |= ROBOFISH_ERR_LAM;
    /* a corrupted law / governor field, or ki / gov that init did not check, must not reach the generated code */
    if (!(c->law == ROBOFISH_LAW_PAPER || c->law == ROBOFISH_LAW_INTEGRAL) || !(c->governor == 0 || c->governor == 1) ||
        (c->law == ROBOFISH_LAW_INTEGRAL && robofish_check_integral_gains(c->ki, 0) != ROBOFISH_OK) ||
        (c->governor && robofish_check_governor(c->gov, 0) != ROBOFISH_OK))
        st |= ROBOFISH_ERR_NOT_INIT;
#else
    /* built without the integral law: only the paper's law without governor is valid (a corrupted struct: NOT_INIT) */
    if (c->law != ROBOFISH_LAW_PAPER || c->governor) st |= ROBOFISH_ERR_NOT_INIT;
#endif
    /* the cached cfg is re-checked in full (a corrupted struct must not reach the generated code) */
    if (robofish_check_cfg(c->cfg, 0) != ROBOFISH_OK) st |= ROBOFISH_ERR_NOT_INIT;
    if (st) {
        robofish_safe_output(c, initialised && !(st & ROBOFISH_ERR_NOT_INIT), out, st);
        return st;
    }

    robofish_copy(cfg, c->cfg, ROBOFISH_NCFG);
    cfg[ROBOFISH_CFG_DT] = dt;
    for (i = 0; i < ROBOFISH_BUF_ARG; ++i) arg[i] = 0;
    for (i = 0; i < ROBOFISH_BUF_RES; ++i) res[i] = 0;
    for (i = 0; i < ROBOFISH_BUF_IW; ++i) iw[i] = 0;
#ifdef ROBOFISH_WITH_INTEGRAL
    if (c->governor) { /* reference_governor(x, ref, p, k, gov) -> ref_gov, g, rho, rho_nominal, governed */
        arg[0] = x;
        arg[1] = ref;
        arg[2] = c->p;
        arg[3] = c->k;
        arg[4] = c->gov;
        res[0] = ref_gov;
        res[1] = &g;
        res[2] = &rho;
        res[3] = &rho_nominal;
        res[4] = &governed;
        if (ROBOFISH_GOV(arg, res, iw, w, 0) != 0) st |= ROBOFISH_ERR_WORK;
        else if (!(robofish_all_finite(ref_gov, ROBOFISH_NREF) && ROBOFISH_ISFINITE(g))) st |= ROBOFISH_ERR_NUMERIC;
        if (st) {
            robofish_safe_output(c, 1, out, st);
            return st;
        }
        ref_used = ref_gov;
        for (i = 0; i < ROBOFISH_BUF_ARG; ++i) arg[i] = 0;
        for (i = 0; i < ROBOFISH_BUF_RES; ++i) res[i] = 0;
    }
    if (c->law == ROBOFISH_LAW_INTEGRAL) { /* controller_step_integral(x, lam, xi, ref, p, k, ki, cfg) */
        arg[0] = x;
        arg[1] = c->lam;
        arg[2] = c->xi;
        arg[3] = ref_used;
        arg[4] = c->p;
        arg[5] = c->k;
        arg[6] = c->ki;
        arg[7] = cfg;
        res[0] = out->tail;
        res[1] = out->u;
        res[2] = out->v;
        res[3] = out->lam_next;
        res[4] = out->xi_next;
        res[5] = flags;
        res[6] = &eta;
        if (ROBOFISH_INT(arg, res, iw, w, 0) != 0) st |= ROBOFISH_ERR_WORK;
    } else
#endif
    { /* controller_step(x, lam, ref, p, k, cfg) */
        arg[0] = x;
        arg[1] = c->lam;
        arg[2] = ref_used;
        arg[3] = c->p;
        arg[4] = c->k;
        arg[5] = cfg;
        res[0] = out->tail;
        res[1] = out->u;
        res[2] = out->v;
        res[3] = out->lam_next;
        res[4] = flags;
        res[5] = &eta;
        for (i = 0; i < ROBOFISH_NXI; ++i) out->xi_next[i] = ROBOFISH_R(0);
        if (ROBOFISH_GEN(arg, res, iw, w, 0) != 0) st |= ROBOFISH_ERR_WORK;
    }
    if (!st && !(robofish_all_finite(out->tail, ROBOFISH_NTAIL) && robofish_all_finite(out->u, ROBOFISH_NU) &&
                 robofish_all_finite(out->v, ROBOFISH_NU) && robofish_all_finite(out->lam_next, ROBOFISH_NLAM) &&
                 robofish_all_finite(out->xi_next, ROBOFISH_NXI) && ROBOFISH_ISFINITE(eta) &&
                 robofish_all_finite(flags, ROBOFISH_NFLAGS)))
        st |= ROBOFISH_ERR_NUMERIC;
    if (st) {
        robofish_safe_output(c, 1, out, st);
        return st;
    }
    out->eta = eta;
    out->g = g;
#ifdef ROBOFISH_WITH_INTEGRAL
    if (governed > ROBOFISH_R(0.5)) st |= ROBOFISH_GOVERNED;
#endif
    if (flags[ROBOFISH_FLAGS_SATURATED] > ROBOFISH_R(0.5)) st |= ROBOFISH_SATURATED;
    if (flags[ROBOFISH_FLAGS_REF_SLOW] > ROBOFISH_R(0.5)) st |= ROBOFISH_REF_SLOW;
    if (flags[ROBOFISH_FLAGS_ETA_SINGULAR] > ROBOFISH_R(0.5)) st |= ROBOFISH_ETA_SINGULAR;
    /* Defence in depth: the generated code already saturates; clip again so the limits hold by construction. */
    lo0 = c->cfg[ROBOFISH_CFG_ALPHA0_MIN];
    hi0 = c->cfg[ROBOFISH_CFG_ALPHA0_MAX];
    hia = c->cfg[ROBOFISH_CFG_ALPHA_A_MAX];
    a = robofish_clamp(out->tail[0], lo0, hi0);
    if (a != out->tail[0]) st |= ROBOFISH_SATURATED;
    out->tail[0] = a;
    a = robofish_clamp(out->tail[1], ROBOFISH_R(0), hia);
    if (a != out->tail[1]) st |= ROBOFISH_SATURATED;
    out->tail[1] = a;
    robofish_copy(c->lam, out->lam_next, ROBOFISH_NLAM);
    robofish_copy(c->xi, out->xi_next, ROBOFISH_NXI);
    out->status = st;
    return st;
}

int robofish_step(robofish_ctrl *c, const robofish_real x[ROBOFISH_NX], const robofish_real ref[ROBOFISH_NREF],
                  robofish_real dt, robofish_real tail[ROBOFISH_NTAIL])
{
    robofish_output out;
    int st;
    if (!tail) return ROBOFISH_ERR_NULL;
    st = robofish_step_full(c, x, ref, dt, &out);
    tail[0] = out.tail[0];
    tail[1] = out.tail[1];
    return st;
}

const char *robofish_status_str(int status)
{
#define ROBOFISH_STATUS_MESSAGE(bit, message) if (status & (bit)) return message;
    ROBOFISH_STATUS_MESSAGES(ROBOFISH_STATUS_MESSAGE)
#undef ROBOFISH_STATUS_MESSAGE
    return "ok";
}
