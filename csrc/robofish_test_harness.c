/* robofish_test_harness.c: hand-written (no generated content); `make generate` copies it into generated/c/test.
 *
 * Host test harness of robofish.h (test code: stdio allowed here, not in the API).
 *   robofish_test_harness GOLDEN.txt [--integral GOLDEN_INTEGRAL.txt] [--bench N]
 * 1. API unit checks (NULL pointers, uninitialised struct, invalid parameters/gains/cfg, reset).
 * 2. Golden vectors written by embedded/golden.py (Python runtime, double): for every case
 *    init(p, k, cfg) -> reset(lam) -> step_full(x, ref, dt) and compare. A case whose expected status has
 *    ERR_PARAM/ERR_GAIN/ERR_CFG expects init to reject with exactly those bits (then step: ERR_NOT_INIT, safe
 *    output); a case expecting ERR_LAM writes its non-finite lambda into the struct directly (reset refuses it).
 *    Metric per element (robofish_golden_check.h, tolerances from derivation/codegen/api_tables.py TOLERANCES, the one source):
 *    err = |c - e| / max(|e|, floor): relative, with an absolute floor.
 *    double:  tail and u/v/lam_next within the double tolerances of robofish_golden_check.h, status identical.
 *    float32: within the float32 tolerances; error bits identical; a saturated/ref_slow/eta_singular flag may
 *             differ only if the outputs still pass.
 *             Cases marked ill-conditioned by golden.py (0x10000: the double result at float32-rounded inputs
 *             already differs, e.g. at the sign decision of the eta guard) are checked for the invariants only.
 *    Always: outputs finite, tail inside the limits, status == out.status.
 * 3. --integral FILE (build with -DROBOFISH_WITH_INTEGRAL): the integral law's and the governor's golden vectors
 *    (embedded/golden_integral.py): init or init_integral(ki) -> set_governor(gov) if the case uses it ->
 *    reset(lam), xi written into the struct (no API sets xi) -> step_full; the same metric, tail with the tail
 *    tolerance, u/v/lam_next/xi_next/eta/g with the other one; setup rejections (ERR_GAIN/ERR_PARAM/ERR_CFG)
 *    must come from init_integral or set_governor with exactly those bits.
 *    Without the flag the API checks assert ERR_NOT_BUILT from init_integral / set_governor(gov).
 * 4. --bench N: N passes over the valid golden cases; prints ns per step (and over the integral cases).
 * With -DROBOFISH_HARNESS_LIB only the golden-file reader (gcase, load_file, inputs, split_file) is compiled, for
 * embedded/fuzz.c (which includes this file) - one parser for both.
 * Exit code 0 iff every check passed.
 */
#define _POSIX_C_SOURCE 199309L
#include "robofish.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "robofish_golden_check.h" /* tolerances, rel_err (shared with the test firmware) */

#define N_IN (ROBOFISH_NX + ROBOFISH_NLAM + ROBOFISH_NREF + ROBOFISH_NP + ROBOFISH_NK + ROBOFISH_NCFG)
#define N_OUT (ROBOFISH_NTAIL + 2 * ROBOFISH_NU + ROBOFISH_NLAM + ROBOFISH_NFLAGS)
/* the integral-law format (golden_integral.py): + xi, ki, gov in; + xi_next, eta, g out */
#define N_IN_INT (N_IN + ROBOFISH_NXI + ROBOFISH_NKI + ROBOFISH_NGOV)
#define N_OUT_INT (N_OUT + ROBOFISH_NXI + 2)
/* golden.py marks cases whose outputs are not determined to float32 precision (not a status bit) */
#define GV_ILL_CONDITIONED_F32 0x10000

typedef struct {
    char name[64];
    int status;
    double dt;
    int law, governor; /* integral format only (else 0, 0) */
    double in[N_IN_INT];
    double out[N_OUT_INT];
} gcase;

static void to_real(robofish_real *dst, const double *src, int n)
{
    int i;
    for (i = 0; i < n; ++i) dst[i] = (robofish_real)src[i];
}

/* Read every case of a golden file (grows the array: no silent limit). Returns the count, -1 on error.
 * integral: the format of golden_integral.py (law and governor after dt; N_IN_INT / N_OUT_INT numbers). */
static int load_file(const char *path, gcase **out, int integral)
{
    FILE *f = fopen(path, "r");
    char line[16384];
    gcase *cases = 0;
    int n = 0, cap = 0;
    *out = 0;
    if (!f) {
        perror(path);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        char *s = line, *end;
        int i, used = 0;
        gcase *g;
        if (line[0] == '#' || line[0] == '\n') continue;
        if (strchr(line, '\n') == 0 && !feof(f)) {
            fprintf(stderr, "%s: line of case %d longer than %d characters\n", path, n + 1, (int)sizeof line);
            goto error;
        }
        if (n == cap) {
            gcase *bigger = (gcase *)realloc(cases, sizeof(gcase) * (size_t)(cap = cap ? 2 * cap : 256));
            if (!bigger) goto error;
            cases = bigger;
        }
        g = &cases[n];
        g->law = g->governor = 0;
        if (sscanf(s, "%63s %d%n", g->name, &g->status, &used) != 2) {
            fprintf(stderr, "%s: bad line %d\n", path, n + 1);
            goto error;
        }
        s += used;
        g->dt = strtod(s, &end);
        if (end == s) goto bad;
        s = end;
        if (integral) {
            if (sscanf(s, "%d %d%n", &g->law, &g->governor, &used) != 2) goto bad;
            s += used;
        }
        for (i = 0; i < (integral ? N_IN_INT + N_OUT_INT : N_IN + N_OUT); ++i) {
            double v = strtod(s, &end);
            int n_in = integral ? N_IN_INT : N_IN;
            if (end == s) goto bad;
            s = end;
            if (i < n_in) g->in[i] = v; else g->out[i - n_in] = v;
        }
        ++n;
        continue;
    bad:
        fprintf(stderr, "%s: case %s: too few numbers\n", path, g->name);
        goto error;
    }
    fclose(f);
    *out = cases;
    return n;
error:
    fclose(f);
    free(cases);
    return -1;
}


/* Split a case's inputs into the API's arrays (xi, ki, gov: 0 in the paper's format). */
typedef struct {
    robofish_real x[ROBOFISH_NX], lam[ROBOFISH_NLAM], ref[ROBOFISH_NREF], p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG];
    robofish_real xi[ROBOFISH_NXI], ki[ROBOFISH_NKI], gov[ROBOFISH_NGOV];
    robofish_real dt;
} inputs;

static void split_file(const gcase *g, inputs *in, int integral)
{
    const double *v = g->in;
    memset(in, 0, sizeof *in);
    to_real(in->x, v, ROBOFISH_NX); v += ROBOFISH_NX;
    to_real(in->lam, v, ROBOFISH_NLAM); v += ROBOFISH_NLAM;
    if (integral) { to_real(in->xi, v, ROBOFISH_NXI); v += ROBOFISH_NXI; }
    to_real(in->ref, v, ROBOFISH_NREF); v += ROBOFISH_NREF;
    to_real(in->p, v, ROBOFISH_NP); v += ROBOFISH_NP;
    to_real(in->k, v, ROBOFISH_NK); v += ROBOFISH_NK;
    if (integral) {
        to_real(in->ki, v, ROBOFISH_NKI); v += ROBOFISH_NKI;
        to_real(in->gov, v, ROBOFISH_NGOV); v += ROBOFISH_NGOV;
    }
    to_real(in->cfg, v, ROBOFISH_NCFG);
    in->dt = (robofish_real)g->dt;
}


#ifndef ROBOFISH_HARNESS_LIB
static int load(const char *path, gcase **out)
{
    return load_file(path, out, 0);
}

static void split(const gcase *g, inputs *in)
{
    split_file(g, in, 0);
}

static int n_fail = 0;

static void fail(const char *what, const char *name)
{
    ++n_fail;
    if (n_fail <= 50) fprintf(stderr, "FAIL %s: %s\n", name, what);
}

static void check_invariants(const robofish_ctrl *c, const robofish_output *o, int st, const char *name)
{
    int i;
    const robofish_real *all[4];
    int n[4];
    all[0] = o->tail; n[0] = ROBOFISH_NTAIL;
    all[1] = o->u; n[1] = ROBOFISH_NU;
    all[2] = o->v; n[2] = ROBOFISH_NU;
    all[3] = o->lam_next; n[3] = ROBOFISH_NLAM;
    for (i = 0; i < 4; ++i) {
        int j;
        for (j = 0; j < n[i]; ++j)
            if (!isfinite(all[i][j])) fail("non-finite output", name);
    }
    if (st != o->status) fail("return value != out.status", name);
    if (c->init_key == ROBOFISH_INIT_KEY) {
        if (!(o->tail[0] >= c->cfg[ROBOFISH_CFG_ALPHA0_MIN] && o->tail[0] <= c->cfg[ROBOFISH_CFG_ALPHA0_MAX]))
            fail("alpha_0 outside limits", name);
        if (!(o->tail[1] >= 0 && o->tail[1] <= c->cfg[ROBOFISH_CFG_ALPHA_A_MAX])) fail("alpha_a outside limits", name);
    }
}

static int n_ill = 0, n_init_rejected = 0;

static int run_golden(const gcase *cases, int n, double *max_err_tail, double *max_err_other, int *n_flag_diff)
{
    int ic;
    *max_err_tail = 0;
    *max_err_other = 0;
    *n_flag_diff = 0;
    for (ic = 0; ic < n; ++ic) {
        const gcase *g = &cases[ic];
        inputs in;
        robofish_ctrl c;
        robofish_output o;
        const robofish_real *outs[4];
        int sizes[4], i, j, st, k = 0;
        double worst_tail = 0, worst_other = 0;
        split(g, &in);
        st = robofish_init(&c, in.p, in.k, in.cfg);
        if (g->status & INIT_ERRORS) { /* expected rejection by init; then step must refuse the struct */
            ++n_init_rejected;
            if (st != (g->status & INIT_ERRORS)) {
                char msg[128];
                sprintf(msg, "init status 0x%x, expected 0x%x", (unsigned)st, (unsigned)(g->status & INIT_ERRORS));
                fail(msg, g->name);
            }
            st = robofish_step_full(&c, in.x, in.ref, in.dt, &o);
            if (st != ROBOFISH_ERR_NOT_INIT || o.tail[0] != 0 || o.tail[1] != 0) fail("step after rejected init", g->name);
            continue;
        }
        if (st != ROBOFISH_OK) {
            fail("init rejected the golden parameters", g->name);
            continue;
        }
        st = robofish_reset(&c, in.lam);
        if (st == ROBOFISH_ERR_LAM && (g->status & ROBOFISH_ERR_LAM)) {
            memcpy(c.lam, in.lam, sizeof c.lam); /* non-finite lambda in the struct (corrupted state) */
        } else if (st != ROBOFISH_OK) {
            fail("reset rejected lambda", g->name);
            continue;
        }
        memset(&o, 0, sizeof o);
        st = robofish_step_full(&c, in.x, in.ref, in.dt, &o);
        check_invariants(&c, &o, st, g->name);
        if ((st & ROBOFISH_ERR_MASK) != (g->status & ROBOFISH_ERR_MASK)) {
            char msg[128];
            sprintf(msg, "status 0x%x, expected 0x%x", (unsigned)st, (unsigned)g->status);
            fail(msg, g->name);
        }
#ifdef ROBOFISH_FLOAT32
        if (g->status & GV_ILL_CONDITIONED_F32) {
            ++n_ill; /* invariants and error bits checked above; values not determined to float32 precision */
            continue;
        }
#endif
        outs[0] = o.tail; sizes[0] = ROBOFISH_NTAIL;
        outs[1] = o.u; sizes[1] = ROBOFISH_NU;
        outs[2] = o.v; sizes[2] = ROBOFISH_NU;
        outs[3] = o.lam_next; sizes[3] = ROBOFISH_NLAM;
        for (i = 0; i < 4; ++i)
            for (j = 0; j < sizes[i]; ++j, ++k) {
                double e = rel_err((double)outs[i][j], g->out[k], i == 0 ? FLOOR_TAIL : FLOOR_OTHER);
                if (i == 0) { if (e > worst_tail) worst_tail = e; }
                else if (e > worst_other) worst_other = e;
            }
        if (worst_tail > *max_err_tail) *max_err_tail = worst_tail;
        if (worst_other > *max_err_other) *max_err_other = worst_other;
        if (getenv("ROBOFISH_HARNESS_VERBOSE")) printf("case %s err tail %.3g other %.3g\n", g->name, worst_tail, worst_other);
        if (worst_tail > ROBOFISH_TOL_TAIL || worst_other > ROBOFISH_TOL) {
            char msg[160];
            sprintf(msg, "err tail %.3g (tol %.1g), other %.3g (tol %.1g), status 0x%x", worst_tail,
                    (double)ROBOFISH_TOL_TAIL, worst_other, (double)ROBOFISH_TOL, (unsigned)st);
            fail(msg, g->name);
        }
        if ((st & ROBOFISH_FLAG_MASK) != (g->status & ROBOFISH_FLAG_MASK)) {
#ifdef ROBOFISH_FLOAT32
            ++*n_flag_diff;
#else
            char msg[128];
            sprintf(msg, "flags 0x%x, expected 0x%x", (unsigned)(st & ROBOFISH_FLAG_MASK), (unsigned)(g->status & ROBOFISH_FLAG_MASK));
            fail(msg, g->name);
#endif
        }
    }
    return n_fail;
}

#ifdef ROBOFISH_WITH_INTEGRAL
static int n_ill_int = 0, n_setup_rejected_int = 0, n_governed_int = 0;

/* The integral law's golden vectors (format of golden_integral.py): same metric and rules as run_golden. */
static int run_golden_integral(const gcase *cases, int n, double *max_err_tail, double *max_err_other, int *n_flag_diff)
{
    int ic;
    *max_err_tail = 0;
    *max_err_other = 0;
    *n_flag_diff = 0;
    for (ic = 0; ic < n; ++ic) {
        const gcase *g = &cases[ic];
        inputs in;
        robofish_ctrl c;
        robofish_output o;
        const robofish_real *outs[7];
        int sizes[7], i, j, st, k = 0;
        double worst_tail = 0, worst_other = 0;
        split_file(g, &in, 1);
        st = g->law ? robofish_init_integral(&c, in.p, in.k, in.ki, in.cfg) : robofish_init(&c, in.p, in.k, in.cfg);
        if (st == ROBOFISH_OK && g->governor) {
            st = robofish_set_governor(&c, in.gov);
            if (st != ROBOFISH_OK && (g->status & INIT_ERRORS)) { /* rejected governor: the struct stays usable */
                ++n_setup_rejected_int;
                if (st != (g->status & INIT_ERRORS)) fail("set_governor status differs", g->name);
                if (c.governor != 0 || (robofish_step_full(&c, in.x, in.ref, in.dt, &o) & ROBOFISH_ERR_MASK))
                    fail("a rejected governor changed the controller", g->name);
                continue;
            }
        }
        if (g->status & INIT_ERRORS) {
            ++n_setup_rejected_int;
            if (st != (g->status & INIT_ERRORS)) {
                char msg[128];
                sprintf(msg, "init status 0x%x, expected 0x%x", (unsigned)st, (unsigned)(g->status & INIT_ERRORS));
                fail(msg, g->name);
            }
            st = robofish_step_full(&c, in.x, in.ref, in.dt, &o);
            if (st != ROBOFISH_ERR_NOT_INIT || o.tail[0] != 0 || o.tail[1] != 0 || o.g != 1) fail("step after rejected init", g->name);
            continue;
        }
        if (st != ROBOFISH_OK) {
            fail("init / set_governor rejected the golden inputs", g->name);
            continue;
        }
        st = robofish_reset(&c, in.lam);
        if (st == ROBOFISH_ERR_LAM && (g->status & ROBOFISH_ERR_LAM)) {
            memcpy(c.lam, in.lam, sizeof c.lam); /* non-finite lambda in the struct (corrupted state) */
        } else if (st != ROBOFISH_OK) {
            fail("reset rejected lambda", g->name);
            continue;
        }
        memcpy(c.xi, in.xi, sizeof c.xi); /* the case's integral state (reset zeroes it; no API sets it) */
        memset(&o, 0, sizeof o);
        st = robofish_step_full(&c, in.x, in.ref, in.dt, &o);
        check_invariants(&c, &o, st, g->name);
        for (i = 0; i < ROBOFISH_NXI; ++i)
            if (!isfinite(o.xi_next[i])) fail("non-finite xi_next", g->name);
        if (!isfinite(o.eta) || !(o.g > 0 && o.g <= 1)) fail("eta non-finite or g outside (0, 1]", g->name);
        if (st & ROBOFISH_GOVERNED) ++n_governed_int;
        if ((st & ROBOFISH_ERR_MASK) != (g->status & ROBOFISH_ERR_MASK)) {
            char msg[128];
            sprintf(msg, "status 0x%x, expected 0x%x", (unsigned)st, (unsigned)g->status);
            fail(msg, g->name);
        }
#ifdef ROBOFISH_FLOAT32
        if (g->status & GV_ILL_CONDITIONED_F32) {
            ++n_ill_int;
            continue;
        }
#endif
        outs[0] = o.tail; sizes[0] = ROBOFISH_NTAIL;
        outs[1] = o.u; sizes[1] = ROBOFISH_NU;
        outs[2] = o.v; sizes[2] = ROBOFISH_NU;
        outs[3] = o.lam_next; sizes[3] = ROBOFISH_NLAM;
        outs[4] = o.xi_next; sizes[4] = ROBOFISH_NXI;
        outs[5] = &o.eta; sizes[5] = 1;
        outs[6] = &o.g; sizes[6] = 1;
        for (i = 0; i < 7; ++i)
            for (j = 0; j < sizes[i]; ++j, ++k) {
                double e = rel_err((double)outs[i][j], g->out[k], i == 0 ? FLOOR_TAIL : FLOOR_OTHER);
                if (i == 0) { if (e > worst_tail) worst_tail = e; }
                else if (e > worst_other) worst_other = e;
            }
        if (worst_tail > *max_err_tail) *max_err_tail = worst_tail;
        if (worst_other > *max_err_other) *max_err_other = worst_other;
        if (getenv("ROBOFISH_HARNESS_VERBOSE")) printf("case %s err tail %.3g other %.3g\n", g->name, worst_tail, worst_other);
        if (worst_tail > ROBOFISH_TOL_TAIL || worst_other > ROBOFISH_TOL) {
            char msg[160];
            sprintf(msg, "err tail %.3g (tol %.1g), other %.3g (tol %.1g), status 0x%x", worst_tail,
                    (double)ROBOFISH_TOL_TAIL, worst_other, (double)ROBOFISH_TOL, (unsigned)st);
            fail(msg, g->name);
        }
        if ((st & ROBOFISH_FLAG_MASK) != (g->status & ROBOFISH_FLAG_MASK)) {
#ifdef ROBOFISH_FLOAT32
            ++*n_flag_diff;
#else
            char msg[128];
            sprintf(msg, "flags 0x%x, expected 0x%x", (unsigned)(st & ROBOFISH_FLAG_MASK), (unsigned)(g->status & ROBOFISH_FLAG_MASK));
            fail(msg, g->name);
#endif
        }
    }
    return n_fail;
}
#endif

#define EXPECT(cond, what) do { if (!(cond)) fail(what, "api"); } while (0)

static void api_checks(void)
{
    robofish_real p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG], x[ROBOFISH_NX], ref[ROBOFISH_NREF], tail[2], lam[ROBOFISH_NLAM];
    robofish_ctrl c;
    robofish_output o;
    int i, bad, st;
    robofish_default_params(p);
    robofish_default_gains(k);
    robofish_default_cfg(cfg);
    memset(x, 0, sizeof x);
    memset(ref, 0, sizeof ref);
    memset(lam, 0, sizeof lam);
    memset(&c, 0, sizeof c);
    EXPECT(robofish_check_params(p, &bad) == ROBOFISH_OK && bad == -1, "default params valid");
    EXPECT(robofish_check_gains(k, &bad) == ROBOFISH_OK && bad == -1, "default gains valid");
    EXPECT(robofish_check_cfg(cfg, &bad) == ROBOFISH_OK && bad == -1, "default cfg valid");
    printf("gain conditions violated by the default gains: 0x%x\n", (unsigned)robofish_check_gain_conditions(k));
    EXPECT(robofish_check_gain_conditions(0) == -1, "gain conditions NULL");
    { robofish_real q[ROBOFISH_NK]; memcpy(q, k, sizeof q); for (i = 0; i < ROBOFISH_NK; ++i) q[i] = -q[i];
      EXPECT(robofish_check_gain_conditions(q) != 0, "negated gains violate a gain condition"); }
    /* uninitialised struct */
    st = robofish_step(&c, x, ref, cfg[0], tail);
    EXPECT(st == ROBOFISH_ERR_NOT_INIT && tail[0] == 0 && tail[1] == 0, "step before init");
    EXPECT(robofish_reset(&c, 0) == ROBOFISH_ERR_NOT_INIT, "reset before init");
    /* NULL pointers */
    EXPECT(robofish_init(0, p, k, cfg) == ROBOFISH_ERR_NULL, "init NULL ctrl");
    EXPECT(robofish_init(&c, 0, k, cfg) == ROBOFISH_ERR_NULL, "init NULL p");
    EXPECT(robofish_init(&c, p, k, 0) == ROBOFISH_ERR_NULL, "init NULL cfg");
    EXPECT(robofish_init(&c, p, k, cfg) == ROBOFISH_OK, "init defaults");
    EXPECT(robofish_step(0, x, ref, cfg[0], tail) == ROBOFISH_ERR_NULL, "step NULL ctrl");
    EXPECT(robofish_step(&c, 0, ref, cfg[0], tail) == ROBOFISH_ERR_NULL, "step NULL x");
    EXPECT(robofish_step(&c, x, 0, cfg[0], tail) == ROBOFISH_ERR_NULL, "step NULL ref");
    EXPECT(robofish_step(&c, x, ref, cfg[0], 0) == ROBOFISH_ERR_NULL, "step NULL tail");
    EXPECT(robofish_step_full(&c, x, ref, cfg[0], 0) == ROBOFISH_ERR_NULL, "step_full NULL out");
    /* every parameter rule: non-finite always rejected, with the index */
    for (i = 0; i < ROBOFISH_NP; ++i) {
        robofish_real q[ROBOFISH_NP];
        memcpy(q, p, sizeof q);
        q[i] = (robofish_real)NAN;
        EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == i, "NaN parameter rejected with index");
        EXPECT(robofish_init(&c, q, k, cfg) == ROBOFISH_ERR_PARAM && c.init_key != ROBOFISH_INIT_KEY, "init with NaN parameter");
    }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_M_B] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_M_B, "m_b must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_J_BZ] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_J_BZ, "J_bz must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_RHO] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_RHO, "rho must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_S] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_S, "S must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_C_D] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_C_D, "C_D must be nonnegative"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_C_L] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_C_L, "C_L must be nonnegative"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_K_D] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_K_D, "K_D must be nonnegative"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_L] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_L, "L must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_D] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_D, "d must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_C] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_C, "c must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_K_F] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_K_F, "K_f must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_K_M] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_K_M, "K_m must be positive"); }
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_OMEGA_A] = -1;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad == ROBOFISH_P_OMEGA_A, "omega_a must be positive"); }
#if defined(ROBOFISH_P_M_AX) && defined(ROBOFISH_P_M_B)
    { robofish_real q[ROBOFISH_NP]; memcpy(q, p, sizeof q); q[ROBOFISH_P_M_AX] = q[ROBOFISH_P_M_B] * 2;
      EXPECT(robofish_check_params(q, &bad) == ROBOFISH_ERR_PARAM && bad >= ROBOFISH_NP, "m_b - m_ax > 0 enforced"); }
#endif
    for (i = 0; i < ROBOFISH_NK; ++i) {
        robofish_real q[ROBOFISH_NK];
        memcpy(q, k, sizeof q);
        q[i] = 0;
        EXPECT(robofish_check_gains(q, &bad) == ROBOFISH_ERR_GAIN && bad == i, "zero gain rejected");
        q[i] = (robofish_real)INFINITY;
        EXPECT(robofish_init(&c, p, q, cfg) == ROBOFISH_ERR_GAIN, "init with inf gain");
    }
    { robofish_real q[ROBOFISH_NCFG], kz[ROBOFISH_NK];
#define CFG_REJECT(idx, val, what) do { memcpy(q, cfg, sizeof q); q[idx] = (robofish_real)(val); \
        EXPECT(robofish_check_cfg(q, &bad) == ROBOFISH_ERR_CFG && bad == (idx), what); \
        EXPECT(robofish_init(&c, p, k, q) == ROBOFISH_ERR_CFG && c.init_key != ROBOFISH_INIT_KEY, what); } while (0)
      CFG_REJECT(ROBOFISH_CFG_DT, 0, "cfg dt = 0 rejected");
      CFG_REJECT(ROBOFISH_CFG_DT, NAN, "cfg dt = NaN rejected");
      CFG_REJECT(ROBOFISH_CFG_DT, ROBOFISH_DT_MAX * ROBOFISH_R(1.001), "cfg dt > DT_MAX rejected");
      CFG_REJECT(ROBOFISH_CFG_ALPHA0_MIN, -ROBOFISH_HALF_PI * ROBOFISH_R(1.001), "cfg alpha0_min < -pi/2 rejected");
      CFG_REJECT(ROBOFISH_CFG_ALPHA0_MIN, -INFINITY, "cfg alpha0_min = -inf rejected");
      CFG_REJECT(ROBOFISH_CFG_ALPHA0_MAX, ROBOFISH_HALF_PI * ROBOFISH_R(1.001), "cfg alpha0_max > pi/2 rejected");
      CFG_REJECT(ROBOFISH_CFG_ALPHA0_MAX, cfg[ROBOFISH_CFG_ALPHA0_MIN], "cfg alpha0_min == alpha0_max rejected (strict)");
      CFG_REJECT(ROBOFISH_CFG_ALPHA0_MAX, cfg[ROBOFISH_CFG_ALPHA0_MIN] - 1, "cfg alpha0_min > alpha0_max rejected");
      CFG_REJECT(ROBOFISH_CFG_ALPHA_A_MAX, 0, "cfg alpha_a_max = 0 rejected");
      CFG_REJECT(ROBOFISH_CFG_ALPHA_A_MAX, ROBOFISH_HALF_PI * ROBOFISH_R(1.001), "cfg alpha_a_max > pi/2 rejected");
      memcpy(q, cfg, sizeof q); q[ROBOFISH_CFG_ALPHA0_MIN] = -ROBOFISH_HALF_PI; q[ROBOFISH_CFG_ALPHA0_MAX] = ROBOFISH_HALF_PI;
      q[ROBOFISH_CFG_ALPHA_A_MAX] = ROBOFISH_HALF_PI; q[ROBOFISH_CFG_DT] = ROBOFISH_DT_MAX;
      EXPECT(robofish_check_cfg(q, &bad) == ROBOFISH_OK && bad == -1, "cfg at the closed bounds accepted");
      /* cross rule max(zeta) * dt <= ZETA_DT_MAX: init (cfg dt) -> ERR_CFG, step (its dt) -> ERR_DT */
      memcpy(kz, k, sizeof kz); kz[ROBOFISH_K_ZETA_3] = ROBOFISH_ZETA_DT_MAX / cfg[ROBOFISH_CFG_DT] * ROBOFISH_R(1.01);
      EXPECT(robofish_check_gains(kz, &bad) == ROBOFISH_OK, "large zeta is a valid gain");
      EXPECT(robofish_init(&c, p, kz, cfg) == ROBOFISH_ERR_CFG && c.init_key != ROBOFISH_INIT_KEY, "init: max(zeta) * cfg dt > ZETA_DT_MAX rejected");
      memcpy(q, cfg, sizeof q); q[ROBOFISH_CFG_DT] = cfg[ROBOFISH_CFG_DT] * ROBOFISH_R(0.5);
      EXPECT(robofish_init(&c, p, kz, q) == ROBOFISH_OK, "init: shorter cfg dt accepted with the large zeta");
      st = robofish_step_full(&c, x, ref, cfg[ROBOFISH_CFG_DT], &o);
      EXPECT(st == ROBOFISH_ERR_DT && o.tail[1] == 0 && c.lam[0] == 0, "step: max(zeta) * dt > ZETA_DT_MAX rejected (ERR_DT)");
      st = robofish_step_full(&c, x, ref, q[ROBOFISH_CFG_DT], &o);
      EXPECT(!(st & ROBOFISH_ERR_MASK), "step: max(zeta) * dt inside the bound accepted");
      st = robofish_step_full(&c, x, ref, ROBOFISH_DT_MAX * ROBOFISH_R(1.001), &o);
      EXPECT(st & ROBOFISH_ERR_DT, "step: dt > DT_MAX rejected");
      /* a corrupted cached cfg (passes the finiteness test, fails the rules) is refused by step */
      EXPECT(robofish_init(&c, p, k, cfg) == ROBOFISH_OK, "init defaults (cfg corruption)");
      c.cfg[ROBOFISH_CFG_ALPHA0_MAX] = c.cfg[ROBOFISH_CFG_ALPHA0_MIN] - 1;
      st = robofish_step_full(&c, x, ref, cfg[ROBOFISH_CFG_DT], &o);
      EXPECT(st == ROBOFISH_ERR_NOT_INIT && o.tail[0] == 0 && o.tail[1] == 0, "step re-checks the cached cfg in full");
#undef CFG_REJECT
      memcpy(q, cfg, sizeof q); q[ROBOFISH_CFG_ALPHA0_MIN] = ROBOFISH_R(0.1); q[ROBOFISH_CFG_ALPHA0_MAX] = ROBOFISH_R(0.2);
      EXPECT(robofish_init(&c, p, k, q) == ROBOFISH_OK, "cfg with positive alpha0 range accepted");
      x[0] = (robofish_real)NAN;
      st = robofish_step_full(&c, x, ref, cfg[0], &o);
      EXPECT(st == ROBOFISH_ERR_X && o.tail[0] == q[ROBOFISH_CFG_ALPHA0_MIN] && o.tail[1] == 0, "safe alpha_0 clipped into limits");
      x[0] = 0; }
    /* reset */
    EXPECT(robofish_init(&c, p, k, cfg) == ROBOFISH_OK, "init defaults again");
    lam[2] = (robofish_real)0.25;
    EXPECT(robofish_reset(&c, lam) == ROBOFISH_OK && c.lam[2] == lam[2], "reset sets lambda");
    lam[1] = (robofish_real)NAN;
    EXPECT(robofish_reset(&c, lam) == ROBOFISH_ERR_LAM && c.lam[2] == (robofish_real)0.25, "reset rejects NaN, keeps lambda");
    EXPECT(robofish_reset(&c, 0) == ROBOFISH_OK && c.lam[2] == 0, "reset NULL -> zeros");
    /* corrupted lambda in the struct: rejected, lambda untouched, safe output */
    c.lam[0] = (robofish_real)INFINITY;
    st = robofish_step_full(&c, x, ref, cfg[0], &o);
    EXPECT(st == ROBOFISH_ERR_LAM && o.lam_next[0] == 0 && o.tail[1] == 0, "non-finite lambda rejected");
    EXPECT(strcmp(robofish_status_str(0), "ok") == 0 && strcmp(robofish_status_str(st), "ok") != 0, "status_str");
    { robofish_real ki[ROBOFISH_NKI], gov[ROBOFISH_NGOV];
      robofish_default_integral_gains(ki);
      robofish_default_governor(gov);
      memset(&c, 0, sizeof c);
      EXPECT(robofish_set_governor(&c, gov) == ROBOFISH_ERR_NOT_INIT, "set_governor before init");
      EXPECT(robofish_set_governor(0, gov) == ROBOFISH_ERR_NULL, "set_governor NULL ctrl");
#ifdef ROBOFISH_WITH_INTEGRAL
      EXPECT(robofish_init_integral(&c, p, k, 0, cfg) == ROBOFISH_ERR_NULL, "init_integral NULL ki");
      EXPECT(robofish_init_integral(&c, p, k, ki, cfg) == ROBOFISH_OK && c.law == ROBOFISH_LAW_INTEGRAL, "init_integral defaults");
      EXPECT(robofish_set_governor(&c, gov) == ROBOFISH_OK && c.governor == 1, "set_governor defaults");
      EXPECT(robofish_set_governor(&c, 0) == ROBOFISH_OK && c.governor == 0, "set_governor NULL switches it off");
      c.law = 7; /* a corrupted law field must not reach the generated code */
      st = robofish_step_full(&c, x, ref, cfg[0], &o);
      EXPECT(st == ROBOFISH_ERR_NOT_INIT && o.tail[1] == 0 && o.g == 1, "corrupted law field refused");
#else
      EXPECT(robofish_init_integral(&c, p, k, ki, cfg) == ROBOFISH_ERR_NOT_BUILT && c.init_key != ROBOFISH_INIT_KEY,
             "init_integral without -DROBOFISH_WITH_INTEGRAL: ERR_NOT_BUILT");
      EXPECT(robofish_init(&c, p, k, cfg) == ROBOFISH_OK, "init defaults (not built)");
      EXPECT(robofish_set_governor(&c, gov) == ROBOFISH_ERR_NOT_BUILT && c.governor == 0, "set_governor(gov) not built");
      EXPECT(robofish_set_governor(&c, 0) == ROBOFISH_OK, "set_governor(NULL) without the integral law");
#endif
    }
}

int main(int argc, char **argv)
{
    gcase *cases = 0;
    int n, bench = 0, n_flag_diff, i;
    double et, eo;
    const char *integral_path = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: %s GOLDEN.txt [--integral GOLDEN_INTEGRAL.txt] [--bench N]\n", argv[0]);
        return 2;
    }
    for (i = 2; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--bench") == 0) bench = atoi(argv[i + 1]);
        else if (strcmp(argv[i], "--integral") == 0) integral_path = argv[i + 1];
        else {
            fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
#ifndef ROBOFISH_WITH_INTEGRAL
    if (integral_path) {
        fprintf(stderr, "--integral needs a build with -DROBOFISH_WITH_INTEGRAL\n");
        return 2;
    }
#endif
    api_checks();
    printf("api checks: %s\n", n_fail ? "FAIL" : "ok");
    n = load(argv[1], &cases);
    if (n <= 0) {
        fprintf(stderr, "no golden cases loaded\n");
        free(cases);
        return 1;
    }
    run_golden(cases, n, &et, &eo, &n_flag_diff);
    printf("golden [%s]: %d cases, max err tail %.3g (tol %.1g, floor %.1g), u/v/lam_next %.3g (tol %.1g, floor %.1g), "
           "flag differences %d, failures %d, ill-conditioned skipped %d, init rejections %d\n",
           ROBOFISH_PRECISION, n, et, (double)ROBOFISH_TOL_TAIL, (double)FLOOR_TAIL, eo, (double)ROBOFISH_TOL,
           (double)FLOOR_OTHER, n_flag_diff, n_fail, n_ill, n_init_rejected);
#ifdef ROBOFISH_WITH_INTEGRAL
    if (integral_path) {
        gcase *icases = 0;
        int ni = load_file(integral_path, &icases, 1), fails_before = n_fail;
        if (ni <= 0) {
            fprintf(stderr, "no integral golden cases loaded\n");
            free(icases);
            free(cases);
            return 1;
        }
        run_golden_integral(icases, ni, &et, &eo, &n_flag_diff);
        printf("golden integral [%s]: %d cases, max err tail %.3g (tol %.1g, floor %.1g), u/v/lam_next/xi_next/eta/g %.3g "
               "(tol %.1g, floor %.1g), flag differences %d, failures %d, ill-conditioned skipped %d, setup rejections %d, "
               "governed %d\n", ROBOFISH_PRECISION, ni, et, (double)ROBOFISH_TOL_TAIL, (double)FLOOR_TAIL, eo,
               (double)ROBOFISH_TOL, (double)FLOOR_OTHER, n_flag_diff, n_fail - fails_before, n_ill_int,
               n_setup_rejected_int, n_governed_int);
        if (bench > 0) { /* every valid integral-law case with the governor, init per case (cases differ in p/k/ki) */
            struct timespec t0, t1;
            long n_steps = 0;
            volatile double sink = 0;
            int r;
            clock_gettime(CLOCK_MONOTONIC, &t0);
            for (r = 0; r < bench; ++r)
                for (i = 0; i < ni; ++i) {
                    inputs in;
                    robofish_ctrl c;
                    robofish_real tail[2];
                    if ((icases[i].status & ROBOFISH_ERR_MASK) || !icases[i].law || !icases[i].governor) continue;
                    split_file(&icases[i], &in, 1);
                    if (robofish_init_integral(&c, in.p, in.k, in.ki, in.cfg) || robofish_set_governor(&c, in.gov)) continue;
                    robofish_reset(&c, in.lam);
                    robofish_step(&c, in.x, in.ref, in.dt, tail);
                    sink += (double)tail[0];
                    ++n_steps;
                }
            clock_gettime(CLOCK_MONOTONIC, &t1);
            printf("bench integral [%s]: %ld steps, %.1f ns/step (incl. init_integral, set_governor, reset)\n",
                   ROBOFISH_PRECISION, n_steps,
                   ((double)(t1.tv_sec - t0.tv_sec) * 1e9 + (double)(t1.tv_nsec - t0.tv_nsec)) / (double)(n_steps ? n_steps : 1));
            (void)sink;
        }
        free(icases);
    }
#endif
    if (bench > 0) {
        robofish_ctrl c;
        inputs *in = (inputs *)malloc(sizeof(inputs) * (size_t)n);
        struct timespec t0, t1;
        long n_steps = 0;
        volatile double sink = 0;
        int m = 0, r;
        if (!in) return 1;
        /* valid cases with the default-case p/k/cfg of the first valid case (all cases are valid for it) */
        for (i = 0; i < n; ++i)
            if (!(cases[i].status & ROBOFISH_ERR_MASK)) split(&cases[i], &in[m++]);
        if (m == 0 || robofish_init(&c, in[0].p, in[0].k, in[0].cfg) != ROBOFISH_OK) {
            fprintf(stderr, "bench: no valid golden case\n");
            free(in);
            free(cases);
            return 1;
        }
        clock_gettime(CLOCK_MONOTONIC, &t0);
        for (r = 0; r < bench; ++r)
            for (i = 0; i < m; ++i) {
                robofish_real tail[2];
                robofish_reset(&c, in[i].lam);
                robofish_step(&c, in[i].x, in[i].ref, in[i].dt, tail);
                sink += (double)tail[0];
                ++n_steps;
            }
        clock_gettime(CLOCK_MONOTONIC, &t1);
        printf("bench [%s]: %ld steps, %.1f ns/step (incl. reset)\n", ROBOFISH_PRECISION, n_steps,
               ((double)(t1.tv_sec - t0.tv_sec) * 1e9 + (double)(t1.tv_nsec - t0.tv_nsec)) / (double)n_steps);
        free(in);
        (void)sink;
    }
    free(cases);
    printf("%s\n", n_fail ? "FAILED" : "PASSED");
    return n_fail ? 1 : 0;
}
#endif /* ROBOFISH_HARNESS_LIB */
