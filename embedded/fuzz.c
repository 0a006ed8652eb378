/* Fuzz driver of the generated robofish C API (host, built with ASan + UBSan by embedded/fuzz.py).
 * Not generated: support code. Usage: fuzz N SEED [GOLDEN.txt [GOLDEN_INTEGRAL.txt]]
 * Built with -DROBOFISH_WITH_INTEGRAL (fuzz.py): every iteration also picks the law (the paper's via robofish_init,
 * the integral law via robofish_init_integral with the "sampled_data" gains) and the governor (robofish_set_governor
 * with the default settings, or NULL), except class 9, which keeps the struct's; the integral law's xi is written
 * into the struct (typical, extreme, NaN/inf by class) and class 4 draws its seeds from the integral law's golden
 * vectors; class 8 also draws random ki (init_integral: ERR_GAIN exactly when the ki rules fail) and a random
 * governor (set_governor: ERR_CFG exactly when 0 < rho_min < 1, 0 < g_min <= 1 fails).
 *
 * Input classes (chosen per iteration; "typical" = the class keeps inputs of ordinary magnitude):
 *   0 typical random          (typical)        5 zero speed (fish and/or reference)   (typical)
 *   1 extreme magnitudes                       6 reference at rest                    (typical)
 *   2 zeros                   (typical)        7 special dt (0, tiny, > DT_MAX, NaN...) (typical x/ref)
 *   3 NaN/inf/huge injection                   8 random parameters/gains/cfg through init
 *   4 golden seeds perturbed by 1e-16..1e-3 (near-singular eta, saturation edges)   (typical)
 *   9 carried-over lambda (the previous step's lambda, also across a class-8 re-init)
 * Invariants checked on every call:
 *   - outputs (tail, u, v, lam_next, xi_next, eta, g) finite; tail inside [alpha0_min, alpha0_max] x [0, alpha_a_max];
 *     g in [g_min, 1] with the governor, g == 1 without; GOVERNED only with the governor and g < 1; xi_next == 0
 *     for the paper's law;
 *   - returned status == out.status; the input error bits say exactly which input was invalid
 *     (ERR_X, ERR_REF, ERR_DT incl. max(zeta) * dt > ZETA_DT_MAX, ERR_LAM); with valid inputs the only
 *     possible error is ERR_NUMERIC, and it is a failure in the typical classes 0, 2, 4, 5, 6, 7;
 *   - on error: the safe output in full (tail = (clip(0), 0), u = v = 0, lam_next[i] = lambda[i] if finite
 *     else 0, the same for xi_next from xi, eta = 0, g = 1) and lambda, xi in the struct unchanged; on success:
 *     lambda == lam_next, xi == xi_next;
 *   - reference at rest (class 6, and class 5 when the reference speed is zeroed): REF_SLOW on success;
 *   - init (class 8): ERR_CFG exactly when the cfg rules (or, with valid gains, the cross rule) fail.
 * Exit status 0 iff no invariant was violated (sanitizer reports abort the run).
 */
#define _POSIX_C_SOURCE 199309L
#define ROBOFISH_HARNESS_LIB /* only the golden-file reader of the rendered harness: one parser */
#include "robofish_test_harness.c"

#include <float.h>
#include <stdint.h>

typedef robofish_real real;
#ifdef ROBOFISH_FLOAT32
#define MAX_EXP10 38
#define RMAX FLT_MAX
#define RMIN FLT_MIN
#define RTRUE_MIN 1.40129846e-45f
#else
#define MAX_EXP10 307
#define RMAX DBL_MAX
#define RMIN DBL_MIN
#define RTRUE_MIN 4.9406564584124654e-324
#endif

#define TYPICAL_CLASSES ((1 << 0) | (1 << 2) | (1 << 4) | (1 << 5) | (1 << 6) | (1 << 7))

static uint64_t rng_state;
static uint64_t rnd(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static double u01(void) { return (double)(rnd() >> 11) * (1.0 / 9007199254740992.0); }
static int coin(double p) { return u01() < p; }
static real sym(double scale) { return (real)((2.0 * u01() - 1.0) * scale); }

static real special(void)
{
    switch (rnd() % 12) {
    case 0: return (real)0;
    case 1: return -(real)0;
    case 2: return (real)NAN;
    case 3: return (real)INFINITY;
    case 4: return -(real)INFINITY;
    case 5: return (real)RMAX;
    case 6: return -(real)RMAX;
    case 7: return (real)RMIN;
    case 8: return (real)RTRUE_MIN;
    case 9: return (real)1;
    case 10: return (real)-1;
    default: return (real)1e-30f;
    }
}
static real extreme(void)
{
    double e = (2.0 * u01() - 1.0) * MAX_EXP10;
    double v = pow(10.0, e);
    return (real)(coin(0.5) ? v : -v);
}
static int nonfinite_in(const real *v, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(v[i])) return 1;
    return 0;
}
static real clampr(real v, real lo, real hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* The documented rules, written out independently of robofish.c. */
static int cfg_rules_ok(const real *cfg)
{
    real dt = cfg[ROBOFISH_CFG_DT], lo = cfg[ROBOFISH_CFG_ALPHA0_MIN], hi = cfg[ROBOFISH_CFG_ALPHA0_MAX];
    real am = cfg[ROBOFISH_CFG_ALPHA_A_MAX];
    return dt > 0 && dt <= ROBOFISH_DT_MAX && -ROBOFISH_HALF_PI <= lo && lo < hi && hi <= ROBOFISH_HALF_PI && am > 0 &&
           am <= ROBOFISH_HALF_PI;
}
static int zeta_dt_ok(const real *k, real dt)
{
    real m = k[ROBOFISH_K_ZETA_1];
    if (k[ROBOFISH_K_ZETA_2] > m) m = k[ROBOFISH_K_ZETA_2];
    if (k[ROBOFISH_K_ZETA_3] > m) m = k[ROBOFISH_K_ZETA_3];
    if (k[ROBOFISH_K_ZETA_4] > m) m = k[ROBOFISH_K_ZETA_4];
    return m * dt <= ROBOFISH_ZETA_DT_MAX;
}

/* Valid golden cases (the reader of robofish_test_harness.c), the seeds of class 4. */
static inputs *seeds = 0;
static int n_seeds = 0;

static inputs *seeds_int = 0;
static int n_seeds_int = 0;

/* Valid cases of a golden file (integral: the integral law's file, cases of the integral law only). */
static int load_seeds(const char *path, int integral, inputs **out)
{
    gcase *cases = 0;
    int n = load_file(path, &cases, integral), i, m = 0;
    *out = 0;
    if (n <= 0) return 0;
    *out = (inputs *)malloc(sizeof(inputs) * (size_t)n);
    if (!*out) { free(cases); return 0; }
    for (i = 0; i < n; ++i)
        if (!(cases[i].status & ROBOFISH_ERR_MASK) && (!integral || cases[i].law)) split_file(&cases[i], &(*out)[m++], integral);
    free(cases);
    return m;
}

#ifdef ROBOFISH_WITH_INTEGRAL
/* The documented ki and governor rules, written out independently of robofish.c. */
static int ki_rules_ok(const real *ki)
{
    int i;
    for (i = 0; i < ROBOFISH_NKI; ++i)
        if (!(isfinite(ki[i]) && ki[i] > 0)) return 0;
    return 1;
}
static int gov_rules_ok(const real *gov)
{
    return gov[ROBOFISH_GOV_RHO_MIN] > 0 && gov[ROBOFISH_GOV_RHO_MIN] < 1 && gov[ROBOFISH_GOV_G_MIN] > 0 &&
           gov[ROBOFISH_GOV_G_MIN] <= 1;
}
#endif

static long counts[16];
static long numeric_by_mode[10];
static long n_fail = 0, n_calls = 0, n_init_rejected = 0, n_rest_checked = 0, n_carried = 0;
static long n_integral = 0, n_governor = 0, n_ki_rejected = 0, n_gov_rejected = 0;

static void fail(const char *what, long it, int st)
{
    ++n_fail;
    if (n_fail <= 10) fprintf(stderr, "FUZZ FAIL iteration %ld: %s (status 0x%x %s)\n", it, what, (unsigned)st, robofish_status_str(st));
}

int main(int argc, char **argv)
{
    long n = argc > 1 ? atol(argv[1]) : 1000000L, it;
    uint64_t seed0 = argc > 2 ? (uint64_t)strtoull(argv[2], 0, 0) : 1ull;
    real p0[ROBOFISH_NP], k0[ROBOFISH_NK], cfg0[ROBOFISH_NCFG], lam_carry[ROBOFISH_NLAM], xi_carry[ROBOFISH_NXI];
    real k_int[ROBOFISH_NK], ki0[ROBOFISH_NKI], gov0[ROBOFISH_NGOV];
    robofish_ctrl c;
    struct timespec t0, t1;
    int i, custom = 0;
    rng_state = seed0;
    if (argc > 3) n_seeds = load_seeds(argv[3], 0, &seeds);
    if (argc > 4) n_seeds_int = load_seeds(argv[4], 1, &seeds_int);
    robofish_default_params(p0);
    robofish_default_gains(k0);
    robofish_default_cfg(cfg0);
    robofish_sampled_data_gains(k_int);
    robofish_default_integral_gains(ki0);
    robofish_default_governor(gov0);
    memset(xi_carry, 0, sizeof xi_carry);
    if (robofish_init(&c, p0, k0, cfg0) != ROBOFISH_OK) {
        fprintf(stderr, "default init failed\n");
        return 1;
    }
    memset(lam_carry, 0, sizeof lam_carry);
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (it = 0; it < n; ++it) {
        real x[ROBOFISH_NX], lam[ROBOFISH_NLAM], ref[ROBOFISH_NREF], dt, lam_before[ROBOFISH_NLAM];
        real xi[ROBOFISH_NXI], xi_before[ROBOFISH_NXI];
        robofish_output o;
        int mode = (int)(rnd() % 10), st, expect = 0, initialised, at_rest = 0;
#ifdef ROBOFISH_WITH_INTEGRAL
        /* law and governor of this iteration (class 9 keeps the struct's, whose state it carries over) */
        int want_law = mode == 9 ? c.law : (int)(rnd() % 2), want_gov = mode == 9 ? c.governor : (int)(rnd() % 2);
#else
        int want_law = ROBOFISH_LAW_PAPER, want_gov = 0;
#endif
        /* typical values */
        x[0] = sym(2); x[1] = sym(2); x[2] = sym(7); x[3] = sym(0.2); x[4] = sym(0.05); x[5] = sym(1.5);
        for (i = 0; i < ROBOFISH_NLAM; ++i) lam[i] = sym(0.3);
        for (i = 0; i < ROBOFISH_NXI; ++i) xi[i] = sym(2.5);
        for (i = 0; i < ROBOFISH_NREF; ++i) ref[i] = sym(i == 0 || i == 4 ? 2.0 : 0.1);
        dt = (real)(0.01 + 2.0 * u01());
        /* every class except 8 (random parameters) runs with the default parameters; class 9 keeps the
         * carried-over lambda across that re-init */
        if (mode != 8 && (c.init_key != ROBOFISH_INIT_KEY || custom || c.law != want_law)) {
            st = want_law == ROBOFISH_LAW_PAPER ? robofish_init(&c, p0, k0, cfg0) : robofish_init_integral(&c, p0, k_int, ki0, cfg0);
            if (st != ROBOFISH_OK) fail("default re-init failed", it, st);
            custom = 0;
            if (mode == 9) { /* restore the carried state (a corrupted one is written back as it was) */
                if (nonfinite_in(lam_carry, ROBOFISH_NLAM)) memcpy(c.lam, lam_carry, sizeof lam_carry);
                else if (robofish_reset(&c, lam_carry) != ROBOFISH_OK) fail("reset of the carried lambda failed", it, 0);
                memcpy(c.xi, xi_carry, sizeof xi_carry);
            }
        }
        if (mode != 8 && c.init_key == ROBOFISH_INIT_KEY && c.governor != want_gov) {
            st = robofish_set_governor(&c, want_gov ? gov0 : 0);
            if (st != ROBOFISH_OK || c.governor != want_gov) fail("set_governor (defaults / NULL) failed", it, st);
        }
        if (mode == 8) custom = 1;
        switch (mode) {
        case 1: /* extreme magnitudes */
            for (i = 0; i < ROBOFISH_NX; ++i) if (coin(0.3)) x[i] = extreme();
            for (i = 0; i < ROBOFISH_NREF; ++i) if (coin(0.3)) ref[i] = extreme();
            for (i = 0; i < ROBOFISH_NLAM; ++i) if (coin(0.2)) lam[i] = extreme();
            if (coin(0.2)) dt = (real)fabs((double)extreme());
            break;
        case 2: /* zeros */
            for (i = 0; i < ROBOFISH_NX; ++i) if (coin(0.7)) x[i] = 0;
            for (i = 0; i < ROBOFISH_NREF; ++i) if (coin(0.7)) ref[i] = 0;
            for (i = 0; i < ROBOFISH_NLAM; ++i) if (coin(0.7)) lam[i] = 0;
            break;
        case 3: { /* NaN / inf / specials */
            int m = 1 + (int)(rnd() % 3), j;
            for (j = 0; j < m; ++j) {
                int w = (int)(rnd() % 4);
                if (w == 0) x[rnd() % ROBOFISH_NX] = special();
                else if (w == 1) ref[rnd() % ROBOFISH_NREF] = special();
                else if (w == 2) lam[rnd() % ROBOFISH_NLAM] = special();
                else dt = special();
            }
            break;
        }
        case 4: /* golden seed, perturbed */
            if (n_seeds > 0) {
                const inputs *sd = &seeds[rnd() % (uint64_t)n_seeds];
                double rel = pow(10.0, -16.0 + 13.0 * u01());
                for (i = 0; i < ROBOFISH_NX; ++i) x[i] = (real)((double)sd->x[i] * (1.0 + rel * (2.0 * u01() - 1.0)) + (coin(0.3) ? rel * (2.0 * u01() - 1.0) : 0.0));
                for (i = 0; i < ROBOFISH_NLAM; ++i) lam[i] = sd->lam[i];
                for (i = 0; i < ROBOFISH_NREF; ++i) ref[i] = (real)((double)sd->ref[i] * (1.0 + rel * (2.0 * u01() - 1.0)));
                dt = sd->dt;
            }
            break;
        case 5: /* zero speed (fish and/or reference) */
            if (coin(0.5)) { x[3] = 0; x[4] = 0; x[5] = 0; }
            if (coin(0.7)) {
                ref[1] = 0; ref[5] = 0; ref[8] = 0; at_rest = 1;
                if (coin(0.5)) { ref[1] = sym(1e-9); ref[5] = sym(1e-9); }
            }
            break;
        case 6: /* reference at rest */
            for (i = 0; i < ROBOFISH_NREF; ++i) if (i != 0 && i != 4) ref[i] = 0;
            at_rest = 1;
            break;
        case 7: { /* dt specials */
            static const double dts[] = {0.0, -0.0, 1e-300, 1e-45, 1e-12, 5.0, 5.0001, 1e3, 1e30, -0.5, -1e-300};
            dt = (real)dts[rnd() % (sizeof dts / sizeof dts[0])];
            if (coin(0.2)) dt = special();
            break;
        }
        case 8: { /* random parameters / gains / cfg through init */
            real p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG];
            int cfg_bad;
            memcpy(p, p0, sizeof p); memcpy(k, k0, sizeof k); memcpy(cfg, cfg0, sizeof cfg);
            for (i = 0; i < ROBOFISH_NP; ++i) if (coin(0.1)) p[i] = coin(0.5) ? (real)(p[i] * (real)pow(10.0, 4.0 * u01() - 2.0)) : (coin(0.5) ? -p[i] : special());
            for (i = 0; i < ROBOFISH_NK; ++i) if (coin(0.1)) k[i] = coin(0.5) ? (real)(k[i] * (real)pow(10.0, 4.0 * u01() - 2.0)) : (coin(0.5) ? -k[i] : special());
            for (i = 0; i < ROBOFISH_NCFG; ++i) if (coin(0.1)) cfg[i] = coin(0.5) ? sym(3) : special();
#ifdef ROBOFISH_WITH_INTEGRAL
            if (want_law == ROBOFISH_LAW_INTEGRAL) {
                real ki[ROBOFISH_NKI];
                int ki_bad;
                memcpy(ki, ki0, sizeof ki);
                for (i = 0; i < ROBOFISH_NKI; ++i) if (coin(0.1)) ki[i] = coin(0.5) ? (real)(ki[i] * (real)pow(10.0, 4.0 * u01() - 2.0)) : (coin(0.5) ? -ki[i] : special());
                st = robofish_init_integral(&c, p, k, ki, cfg);
                ki_bad = !ki_rules_ok(ki);
                n_ki_rejected += ki_bad;
                if (ki_bad && !(st & ROBOFISH_ERR_GAIN)) fail("init_integral accepted invalid ki", it, st);
                if (!ki_bad && (st & ROBOFISH_ERR_GAIN) && robofish_check_gains(k, 0) == ROBOFISH_OK) fail("init_integral rejected valid ki", it, st);
            } else
#endif
            st = robofish_init(&c, p, k, cfg);
            cfg_bad = !cfg_rules_ok(cfg) || (robofish_check_gains(k, 0) == ROBOFISH_OK && !zeta_dt_ok(k, cfg[ROBOFISH_CFG_DT]));
            if (cfg_bad != ((st & ROBOFISH_ERR_CFG) != 0)) fail("init ERR_CFG does not match the cfg rules", it, st);
#ifdef ROBOFISH_WITH_INTEGRAL
            if (st == ROBOFISH_OK && want_gov) {
                real gov[ROBOFISH_NGOV];
                int s2, gov_bad;
                memcpy(gov, gov0, sizeof gov);
                for (i = 0; i < ROBOFISH_NGOV; ++i) if (coin(0.3)) gov[i] = coin(0.5) ? (real)(1.2 * u01()) : special();
                s2 = robofish_set_governor(&c, gov);
                gov_bad = !gov_rules_ok(gov);
                n_gov_rejected += gov_bad;
                if (gov_bad != (s2 == ROBOFISH_ERR_CFG) || (!gov_bad && s2 != ROBOFISH_OK)) fail("set_governor vs the governor rules", it, s2);
                if (c.governor != !gov_bad) fail("set_governor state", it, s2);
            }
#endif
            if (st != ROBOFISH_OK) {
                ++n_init_rejected;
                if (!(st & (ROBOFISH_ERR_PARAM | ROBOFISH_ERR_GAIN | ROBOFISH_ERR_CFG))) fail("init rejected without saying why", it, st);
                if (c.init_key == ROBOFISH_INIT_KEY) fail("rejected init left the struct initialised", it, st);
            }
            break;
        }
        default:
            break;
        }
        /* the integral law's xi by class (written into the struct: no API sets it) */
        if (mode == 1) for (i = 0; i < ROBOFISH_NXI; ++i) if (coin(0.3)) xi[i] = extreme();
        if (mode == 2) for (i = 0; i < ROBOFISH_NXI; ++i) if (coin(0.7)) xi[i] = 0;
        if (mode == 3 && coin(0.25)) xi[rnd() % ROBOFISH_NXI] = special();
        if (mode == 4 && c.law == ROBOFISH_LAW_INTEGRAL && n_seeds_int > 0) { /* an integral-law golden seed instead */
            const inputs *sd = &seeds_int[rnd() % (uint64_t)n_seeds_int];
            double rel = pow(10.0, -16.0 + 13.0 * u01());
            for (i = 0; i < ROBOFISH_NX; ++i) x[i] = (real)((double)sd->x[i] * (1.0 + rel * (2.0 * u01() - 1.0)));
            memcpy(lam, sd->lam, sizeof lam);
            memcpy(xi, sd->xi, sizeof xi);
            for (i = 0; i < ROBOFISH_NREF; ++i) ref[i] = (real)((double)sd->ref[i] * (1.0 + rel * (2.0 * u01() - 1.0)));
            dt = sd->dt;
        }
        /* lambda: through reset (class 9: carried over from the previous step), sometimes corrupted directly */
        if (mode != 9 && c.init_key == ROBOFISH_INIT_KEY) {
            st = robofish_reset(&c, lam);
            if (nonfinite_in(lam, ROBOFISH_NLAM) != (st == ROBOFISH_ERR_LAM)) fail("reset status vs lambda finiteness", it, st);
            if (st == ROBOFISH_ERR_LAM && coin(0.5)) memcpy(c.lam, lam, sizeof lam); /* corrupt the struct directly */
            if (c.law == ROBOFISH_LAW_INTEGRAL) memcpy(c.xi, xi, sizeof xi);
        }
        if (mode == 9 && c.init_key == ROBOFISH_INIT_KEY) {
            ++n_carried;
            if (memcmp(c.lam, lam_carry, sizeof lam_carry) != 0) fail("class 9: lambda not carried over", it, 0);
            if (memcmp(c.xi, xi_carry, sizeof xi_carry) != 0) fail("class 9: xi not carried over", it, 0);
        }
        initialised = c.init_key == ROBOFISH_INIT_KEY;
        memcpy(lam_before, c.lam, sizeof lam_before);
        memcpy(xi_before, c.xi, sizeof xi_before);
        if (initialised) {
            n_integral += c.law == ROBOFISH_LAW_INTEGRAL;
            n_governor += c.governor;
        }
        if (!initialised) expect = ROBOFISH_ERR_NOT_INIT;
        else {
            if (nonfinite_in(x, ROBOFISH_NX)) expect |= ROBOFISH_ERR_X;
            if (nonfinite_in(ref, ROBOFISH_NREF)) expect |= ROBOFISH_ERR_REF;
            if (!(isfinite(dt) && dt > 0 && dt <= ROBOFISH_DT_MAX && zeta_dt_ok(c.k, dt))) expect |= ROBOFISH_ERR_DT;
            if (nonfinite_in(c.lam, ROBOFISH_NLAM) || nonfinite_in(c.xi, ROBOFISH_NXI)) expect |= ROBOFISH_ERR_LAM;
        }
        memset(&o, 0xA5, sizeof o);
        st = robofish_step_full(&c, x, ref, dt, &o);
        ++n_calls;
        for (i = 0; i < 16; ++i) if (st & (1 << i)) ++counts[i];
        if (st & ROBOFISH_ERR_NUMERIC) {
            ++numeric_by_mode[mode];
            if (TYPICAL_CLASSES & (1 << mode)) fail("ERR_NUMERIC in a class of typical inputs", it, st);
        }
        if (st != o.status) fail("return != out.status", it, st);
        if ((st & (ROBOFISH_ERR_MASK & ~ROBOFISH_ERR_NUMERIC)) != expect) fail("error bits do not match the invalid inputs", it, st);
        if (nonfinite_in(o.tail, ROBOFISH_NTAIL) || nonfinite_in(o.u, ROBOFISH_NU) || nonfinite_in(o.v, ROBOFISH_NU) ||
            nonfinite_in(o.lam_next, ROBOFISH_NLAM) || nonfinite_in(o.xi_next, ROBOFISH_NXI) || !isfinite(o.eta) ||
            !isfinite(o.g))
            fail("non-finite output", it, st);
        if (initialised) {
            if (!(o.tail[0] >= c.cfg[ROBOFISH_CFG_ALPHA0_MIN] && o.tail[0] <= c.cfg[ROBOFISH_CFG_ALPHA0_MAX] && o.tail[1] >= 0 &&
                  o.tail[1] <= c.cfg[ROBOFISH_CFG_ALPHA_A_MAX]))
                fail("tail outside the limits", it, st);
        } else if (!(o.tail[0] == 0 && o.tail[1] == 0)) fail("uninitialised: tail not (0, 0)", it, st);
        if (st & ROBOFISH_ERR_MASK) { /* the documented safe output, in full */
            real a0 = initialised ? clampr(0, c.cfg[ROBOFISH_CFG_ALPHA0_MIN], c.cfg[ROBOFISH_CFG_ALPHA0_MAX]) : 0;
            if (o.tail[0] != a0 || o.tail[1] != 0) fail("error: tail is not the safe output", it, st);
            for (i = 0; i < ROBOFISH_NU; ++i)
                if (o.u[i] != 0 || o.v[i] != 0) fail("error: u/v not zero", it, st);
            for (i = 0; i < ROBOFISH_NLAM; ++i)
                if (o.lam_next[i] != ((initialised && isfinite(lam_before[i])) ? lam_before[i] : 0)) fail("error: lam_next rule", it, st);
            for (i = 0; i < ROBOFISH_NXI; ++i)
                if (o.xi_next[i] != ((initialised && isfinite(xi_before[i])) ? xi_before[i] : 0)) fail("error: xi_next rule", it, st);
            if (o.eta != 0 || o.g != 1) fail("error: eta != 0 or g != 1", it, st);
            if (st & ROBOFISH_FLAG_MASK) fail("error: flag bits reported", it, st);
            if (memcmp(lam_before, c.lam, sizeof lam_before) != 0) fail("error modified lambda", it, st);
            if (memcmp(xi_before, c.xi, sizeof xi_before) != 0) fail("error modified xi", it, st);
        } else {
            if (memcmp(c.lam, o.lam_next, sizeof c.lam) != 0) fail("lambda != lam_next after success", it, st);
            if (memcmp(c.xi, o.xi_next, sizeof c.xi) != 0) fail("xi != xi_next after success", it, st);
            if (c.law == ROBOFISH_LAW_PAPER && (o.xi_next[0] != 0 || o.xi_next[1] != 0)) fail("paper's law: xi_next != 0", it, st);
            if (c.governor ? !(o.g >= c.gov[ROBOFISH_GOV_G_MIN] && o.g <= 1) : o.g != 1) fail("g outside [g_min, 1] (1 without governor)", it, st);
            if ((st & ROBOFISH_GOVERNED) && !(c.governor && o.g < 1)) fail("GOVERNED without the governor acting", it, st);
            if (at_rest) {
                ++n_rest_checked;
                if (!(st & ROBOFISH_REF_SLOW)) fail("reference at rest without REF_SLOW", it, st);
            }
        }
        if (initialised) {
            memcpy(lam_carry, c.lam, sizeof lam_carry);
            memcpy(xi_carry, c.xi, sizeof xi_carry);
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("FUZZ precision=%s calls=%ld seconds=%.2f failures=%ld init_rejected=%ld seeds=%d rest_checked=%ld carried=%ld "
           "integral_calls=%ld governor_calls=%ld seeds_integral=%d ki_rejected=%ld gov_rejected=%ld",
           ROBOFISH_PRECISION, n_calls, (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec), n_fail,
           n_init_rejected, n_seeds, n_rest_checked, n_carried, n_integral, n_governor, n_seeds_int, n_ki_rejected,
           n_gov_rejected);
    {
        static const char *names[16] = {"saturated", "ref_slow", "eta_singular", "governed", "err_null", "err_x", "err_ref",
                                        "err_dt", "err_lam", "err_not_init", "err_param", "err_gain", "err_cfg", "err_work",
                                        "err_numeric", "bit15"};
        for (i = 0; i < 16; ++i)
            if (counts[i]) printf(" %s=%ld", names[i], counts[i]);
    }
    printf(" numeric_by_class=");
    for (i = 0; i < 10; ++i) printf("%s%ld", i ? "," : "", numeric_by_mode[i]);
    printf("\n");
    free(seeds);
    free(seeds_int);
    return n_fail ? 1 : 0;
}
