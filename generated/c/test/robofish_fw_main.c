/* COPIED by `make generate` from csrc/robofish_fw_main.c (hand-written; edit that file, not this copy). */
/* robofish_fw_main.c: hand-written (no generated content); `make generate` copies it into generated/c/test.
 *
 * Test firmware for the embedded targets (QEMU with semihosting: Cortex-M4F mps2-an386, Cortex-M3 mps2-an385,
 * RISC-V rv32 virt; test code: printf allowed here). Checks the golden vectors compiled in (golden_vectors.c
 * from embedded/golden.py) with the same metric, tolerances and expected init rejections / corrupted-lambda
 * cases as the host harness, measures instructions per step (SysTick on Arm, minstret on RISC-V: robofish_fw_port.h;
 * run QEMU with -icount shift=0; calibrated against a loop of known length) and the stack high-water mark of a
 * step (stack painting). Prints FW_* lines parsed by embedded/run_embedded.py; exits non-zero on failure.
 * Built with -DROBOFISH_WITH_INTEGRAL it also runs the integral law's golden vectors (golden_integral_vectors.c
 * from embedded/golden_integral.py: init_integral / set_governor, xi written into the struct, outputs incl. xi_next,
 * eta, g; FW_GOLDEN_INTEGRAL, FW_STEP_INTEGRAL = the integral law with the governor, FW_STACK_INTEGRAL); without it,
 * it checks that init_integral and set_governor(gov) return ERR_NOT_BUILT (FW_NOT_BUILT).
 */
#include "robofish.h"
#include "robofish_fw_port.h"

#ifdef ROBOFISH_FLOAT32
#define GV_FLOAT32 1
#endif
#include "golden_vectors.h"
#ifdef ROBOFISH_WITH_INTEGRAL
#include "golden_integral_vectors.h"
#endif

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "robofish_golden_check.h" /* tolerances, rel_err (shared with the host harness) */

#define PAINT_BYTES 8192u
#define PAINT_WORD 0xDEADBEEFu
#define REPEAT 3

typedef robofish_real real;

static void split(const gv_case *g, real *x, real *lam, real *ref, real *p, real *k, real *cfg)
{
    int i = 0, j;
    for (j = 0; j < ROBOFISH_NX; ++j) x[j] = g->in[i++];
    for (j = 0; j < ROBOFISH_NLAM; ++j) lam[j] = g->in[i++];
    for (j = 0; j < ROBOFISH_NREF; ++j) ref[j] = g->in[i++];
    for (j = 0; j < ROBOFISH_NP; ++j) p[j] = g->in[i++];
    for (j = 0; j < ROBOFISH_NK; ++j) k[j] = g->in[i++];
    for (j = 0; j < ROBOFISH_NCFG; ++j) cfg[j] = g->in[i++];
}

/* lambda of a case: through reset; a case expecting ERR_LAM writes its non-finite lambda into the struct. */
static void set_lambda(robofish_ctrl *c, const real *lam, int status)
{
    int j;
    if (robofish_reset(c, lam) == ROBOFISH_ERR_LAM && (status & ROBOFISH_ERR_LAM))
        for (j = 0; j < ROBOFISH_NLAM; ++j) c->lam[j] = lam[j];
}

/* Stack bytes used below this function's SP by one step_full call (painted region, high-water mark). */
static __attribute__((noinline)) uint32_t stack_probe(robofish_ctrl *c, const real *x, const real *ref, real dt,
                                                      robofish_output *o)
{
    uint32_t sp = fw_sp();
    volatile uint32_t *w;
    for (w = (volatile uint32_t *)(sp - PAINT_BYTES); w < (volatile uint32_t *)sp; ++w) *w = PAINT_WORD;
    (void)robofish_step_full(c, x, ref, dt, o);
    for (w = (volatile uint32_t *)(sp - PAINT_BYTES); w < (volatile uint32_t *)sp && *w == PAINT_WORD; ++w) {
    }
    return sp - (uint32_t)(uintptr_t)w;
}

#ifdef ROBOFISH_WITH_INTEGRAL
/* The integral law's golden vectors: same metric, rules and counters as the paper's in main(). Returns failures. */
static int run_integral(double ipt, uint32_t overhead)
{
    static robofish_ctrl c;
    real x[ROBOFISH_NX], lam[ROBOFISH_NLAM], xi[ROBOFISH_NXI], ref[ROBOFISH_NREF], p[ROBOFISH_NP],
        k[ROBOFISH_NK], ki[ROBOFISH_NKI], gov[ROBOFISH_NGOV], cfg[ROBOFISH_NCFG];
    real *parts[9];
    static const int part_n[9] = { ROBOFISH_NX, ROBOFISH_NLAM, ROBOFISH_NXI, ROBOFISH_NREF, ROBOFISH_NP,
                                   ROBOFISH_NK, ROBOFISH_NKI, ROBOFISH_NGOV, ROBOFISH_NCFG };
    robofish_output o;
    int ic, r, n_fail = 0, n_flag = 0, n_ill = 0, n_valid = 0, n_gov_steps = 0, n_setup = 0, n_governed = 0;
    double max_tail = 0, max_other = 0;
    uint64_t sum_gov = 0;
    uint32_t min_gov = 0xFFFFFFFFu, max_gov = 0, stack_max = 0;
    parts[0] = x; parts[1] = lam; parts[2] = xi; parts[3] = ref; parts[4] = p; parts[5] = k; parts[6] = ki; parts[7] = gov;
    parts[8] = cfg;
    for (ic = 0; ic < GVI_N_CASES; ++ic) {
        const gvi_case *g = &gvi_cases[ic];
        int st, i, j, kk = 0, bad = 0, q = 0, timed = g->law && g->governor && !(g->status & ROBOFISH_ERR_MASK);
        double et = 0, eo = 0, worst = -1, worst_c = 0;
        int worst_k = 0;
        const real *outs[7];
        int sizes[7];
        for (i = 0; i < 9; ++i)
            for (j = 0; j < part_n[i]; ++j) parts[i][j] = g->in[q++];
        st = g->law ? robofish_init_integral(&c, p, k, ki, cfg) : robofish_init(&c, p, k, cfg);
        if (st == ROBOFISH_OK && g->governor) st = robofish_set_governor(&c, gov);
        if (g->status & INIT_ERRORS) { /* expected rejection by init_integral or set_governor */
            int st2 = robofish_step_full(&c, x, ref, g->dt, &o);
            int init_ok = c.init_key == ROBOFISH_INIT_KEY;
            ++n_setup;
            if (st != (g->status & INIT_ERRORS) || (init_ok ? (st2 & ROBOFISH_ERR_MASK) != 0 || c.governor != 0
                                                            : st2 != ROBOFISH_ERR_NOT_INIT || o.tail[1] != 0)) {
                printf("FAIL %s: setup 0x%x (expected 0x%x), step 0x%x\n", g->name, (unsigned)st,
                       (unsigned)(g->status & INIT_ERRORS), (unsigned)st2);
                ++n_fail;
            }
            continue;
        }
        if (st != ROBOFISH_OK) {
            printf("FAIL %s: init / set_governor 0x%x\n", g->name, (unsigned)st);
            ++n_fail;
            continue;
        }
        for (r = 0; r < REPEAT; ++r) {
            uint32_t t0, t1, e;
            set_lambda(&c, lam, g->status);
            for (j = 0; j < ROBOFISH_NXI; ++j) c.xi[j] = xi[j]; /* the case's integral state (no API sets it) */
            t0 = fw_ticks();
            st = robofish_step_full(&c, x, ref, g->dt, &o);
            t1 = fw_ticks();
            e = fw_elapsed(t0, t1);
            e = e > overhead ? e - overhead : 0u;
            if (timed) {
                sum_gov += e;
                if (e < min_gov) min_gov = e;
                if (e > max_gov) max_gov = e;
            }
        }
        if (!(g->status & ROBOFISH_ERR_MASK)) ++n_valid;
        if (timed) ++n_gov_steps;
        set_lambda(&c, lam, g->status);
        for (j = 0; j < ROBOFISH_NXI; ++j) c.xi[j] = xi[j];
        {
            uint32_t s = stack_probe(&c, x, ref, g->dt, &o);
            if (s > stack_max) stack_max = s;
        }
        st = o.status;
        if (st & ROBOFISH_GOVERNED) ++n_governed;
        outs[0] = o.tail; sizes[0] = ROBOFISH_NTAIL;
        outs[1] = o.u; sizes[1] = ROBOFISH_NU;
        outs[2] = o.v; sizes[2] = ROBOFISH_NU;
        outs[3] = o.lam_next; sizes[3] = ROBOFISH_NLAM;
        outs[4] = o.xi_next; sizes[4] = ROBOFISH_NXI;
        outs[5] = &o.eta; sizes[5] = 1;
        outs[6] = &o.g; sizes[6] = 1;
        for (i = 0; i < 7; ++i)
            for (j = 0; j < sizes[i]; ++j)
                if (!(outs[i][j] - outs[i][j] == 0)) bad = 1; /* finite */
        if (!(o.g > 0 && o.g <= 1)) bad = 1;
#ifdef ROBOFISH_FLOAT32
        if (g->status & GV_ILL_CONDITIONED_F32) { /* invariants only (see golden.py) */
            ++n_ill;
            for (i = 0; i < 7; ++i) sizes[i] = 0;
        }
#endif
        for (i = 0; i < 7; ++i)
            for (j = 0; j < sizes[i]; ++j, ++kk) {
                double e = rel_err((double)outs[i][j], g->out[kk], i == 0 ? FLOOR_TAIL : FLOOR_OTHER);
                if (e > worst) { worst = e; worst_k = kk; worst_c = (double)outs[i][j]; }
                if (i == 0) { if (e > et) et = e; }
                else if (e > eo) eo = e;
            }
        if (!(o.tail[0] >= c.cfg[ROBOFISH_CFG_ALPHA0_MIN] && o.tail[0] <= c.cfg[ROBOFISH_CFG_ALPHA0_MAX] &&
              o.tail[1] >= 0 && o.tail[1] <= c.cfg[ROBOFISH_CFG_ALPHA_A_MAX]))
            bad = 1;
        if (et > max_tail) max_tail = et;
        if (eo > max_other) max_other = eo;
        if ((st & ROBOFISH_ERR_MASK) != (g->status & ROBOFISH_ERR_MASK)) bad = 1;
        if ((st & ROBOFISH_FLAG_MASK) != (g->status & ROBOFISH_FLAG_MASK)) {
#ifdef ROBOFISH_FLOAT32
            ++n_flag;
#else
            bad = 1;
#endif
        }
        if (et > (double)ROBOFISH_TOL_TAIL || eo > (double)ROBOFISH_TOL) bad = 1;
        if (bad) {
            ++n_fail;
            if (n_fail <= 20)
                printf("FAIL %s: status 0x%x (expected 0x%x) err tail %.3g other %.3g (worst: output element %d = %.17g, "
                       "expected %.17g)\n", g->name, (unsigned)st, (unsigned)g->status, (double)et, (double)eo, worst_k,
                       (double)worst_c, (double)g->out[worst_k]);
        }
    }
    if (n_gov_steps == 0) {
        printf("FAIL no valid integral-law case with the governor\n");
        ++n_fail;
    }
    printf("FW_GOLDEN_INTEGRAL precision=%s cases=%d valid=%d setup_rejected=%d failures=%d max_err_tail=%.3g "
           "max_err_other=%.3g flag_diff=%d ill_conditioned_skipped=%d governed=%d\n", ROBOFISH_PRECISION, GVI_N_CASES,
           n_valid, n_setup, n_fail, (double)max_tail, (double)max_other, n_flag, n_ill, n_governed);
    if (n_gov_steps > 0)
        printf("FW_STEP_INTEGRAL calls=%d mean_instr=%.0f min_instr=%.0f max_instr=%.0f\n", n_gov_steps * REPEAT,
               ipt * (double)sum_gov / (double)(n_gov_steps * REPEAT), ipt * (double)min_gov, ipt * (double)max_gov);
    printf("FW_STACK_INTEGRAL step_full_max_bytes=%lu\n", (unsigned long)stack_max);
    return n_fail;
}
#endif

int main(void)
{
    static robofish_ctrl c;
    real x[ROBOFISH_NX], lam[ROBOFISH_NLAM], ref[ROBOFISH_NREF], p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG];
    robofish_output o;
    int ic, r, n_fail = 0, n_flag = 0, n_ill = 0, n_valid = 0, n_err_cases = 0, n_init_rej = 0;
    double max_tail = 0, max_other = 0;
    uint32_t t0, t1, overhead, stack_max = 0, stack_err = 0;
    fw_calibration cal;
    uint64_t sum_valid = 0, sum_err = 0;
    uint32_t min_valid = 0xFFFFFFFFu, max_valid = 0, max_err_path = 0;
    double ipt;

    /* calibration: a loop of 2 instructions per iteration, two lengths (call overhead cancels) */
    fw_calibrate(&cal);
    ipt = (double)cal.num / (double)cal.den;
    overhead = cal.read_overhead;

    for (ic = 0; ic < GV_N_CASES; ++ic) {
        const gv_case *g = &gv_cases[ic];
        int st, i, j, kk = 0, bad = 0, is_err = (g->status & ROBOFISH_ERR_MASK) != 0;
        double et = 0, eo = 0, worst = -1, worst_c = 0;
        int worst_k = 0;
        const real *outs[4];
        int sizes[4];
        split(g, x, lam, ref, p, k, cfg);
        st = robofish_init(&c, p, k, cfg);
        if (g->status & INIT_ERRORS) { /* expected init rejection; step must then refuse the struct */
            int st2 = robofish_step_full(&c, x, ref, g->dt, &o);
            ++n_init_rej;
            if (st != (g->status & INIT_ERRORS) || st2 != ROBOFISH_ERR_NOT_INIT || o.tail[0] != 0 || o.tail[1] != 0) {
                printf("FAIL %s: init 0x%x (expected 0x%x), step 0x%x\n", g->name, (unsigned)st,
                       (unsigned)(g->status & INIT_ERRORS), (unsigned)st2);
                ++n_fail;
            }
            continue;
        }
        if (st != ROBOFISH_OK) {
            printf("FAIL %s: init\n", g->name);
            ++n_fail;
            continue;
        }
        for (r = 0; r < REPEAT; ++r) {
            uint32_t e;
            set_lambda(&c, lam, g->status);
            t0 = fw_ticks();
            st = robofish_step_full(&c, x, ref, g->dt, &o);
            t1 = fw_ticks();
            e = fw_elapsed(t0, t1);
            e = e > overhead ? e - overhead : 0u;
            if (is_err) {
                sum_err += e;
                if (e > max_err_path) max_err_path = e;
            } else {
                sum_valid += e;
                if (e < min_valid) min_valid = e;
                if (e > max_valid) max_valid = e;
            }
        }
        if (is_err) ++n_err_cases; else ++n_valid;
        set_lambda(&c, lam, g->status);
        {
            uint32_t s = stack_probe(&c, x, ref, g->dt, &o);
            if (s > stack_max) stack_max = s;
            if (is_err && s > stack_err) stack_err = s;
        }
        st = o.status;
#ifdef ROBOFISH_FLOAT32
        if (g->status & GV_ILL_CONDITIONED_F32) { /* invariants only (see golden.py) */
            ++n_ill;
            sizes[0] = sizes[1] = sizes[2] = sizes[3] = 0;
        } else
#endif
        {
        outs[0] = o.tail; sizes[0] = ROBOFISH_NTAIL;
        outs[1] = o.u; sizes[1] = ROBOFISH_NU;
        outs[2] = o.v; sizes[2] = ROBOFISH_NU;
        outs[3] = o.lam_next; sizes[3] = ROBOFISH_NLAM;
        }
        for (i = 0; i < 4; ++i)
            for (j = 0; j < sizes[i]; ++j, ++kk) {
                double e = rel_err((double)outs[i][j], g->out[kk], i == 0 ? FLOOR_TAIL : FLOOR_OTHER);
                if (e > worst) { worst = e; worst_k = kk; worst_c = (double)outs[i][j]; }
                if (i == 0) { if (e > et) et = e; }
                else if (e > eo) eo = e;
            }
        for (j = 0; j < ROBOFISH_NTAIL; ++j) if (!(o.tail[j] - o.tail[j] == 0)) bad = 1;
        for (j = 0; j < ROBOFISH_NU; ++j) if (!(o.u[j] - o.u[j] == 0 && o.v[j] - o.v[j] == 0)) bad = 1;
        for (j = 0; j < ROBOFISH_NLAM; ++j) if (!(o.lam_next[j] - o.lam_next[j] == 0)) bad = 1;
        if (!(o.tail[0] >= c.cfg[ROBOFISH_CFG_ALPHA0_MIN] && o.tail[0] <= c.cfg[ROBOFISH_CFG_ALPHA0_MAX] &&
              o.tail[1] >= 0 && o.tail[1] <= c.cfg[ROBOFISH_CFG_ALPHA_A_MAX]))
            bad = 1;
        if (et > max_tail) max_tail = et;
        if (eo > max_other) max_other = eo;
        if ((st & ROBOFISH_ERR_MASK) != (g->status & ROBOFISH_ERR_MASK)) bad = 1;
        if ((st & ROBOFISH_FLAG_MASK) != (g->status & ROBOFISH_FLAG_MASK)) {
#ifdef ROBOFISH_FLOAT32
            ++n_flag; /* allowed only when the values still pass (checked below) */
#else
            bad = 1;
#endif
        }
        if (et > (double)ROBOFISH_TOL_TAIL || eo > (double)ROBOFISH_TOL) bad = 1;
        if (bad) {
            ++n_fail;
            if (n_fail <= 20)
                printf("FAIL %s: status 0x%x (expected 0x%x) err tail %.3g other %.3g (worst: output element %d = %.17g, "
                       "expected %.17g)\n", g->name, (unsigned)st, (unsigned)g->status, (double)et, (double)eo, worst_k,
                       (double)worst_c, (double)g->out[worst_k]);
        }
    }
    if (n_valid == 0) { /* no instruction count without a valid case: a failure, not a silent 0 */
        printf("FAIL no valid golden case\n");
        ++n_fail;
    }
    printf("FW_GOLDEN precision=%s cases=%d valid=%d rejected=%d failures=%d max_err_tail=%.3g max_err_other=%.3g "
           "flag_diff=%d ill_conditioned_skipped=%d init_rejected=%d tol_tail=%.1g tol=%.1g floor_tail=%.1g floor=%.1g\n",
           ROBOFISH_PRECISION, GV_N_CASES, n_valid, n_err_cases, n_fail, (double)max_tail, (double)max_other, n_flag, n_ill,
           n_init_rej, (double)ROBOFISH_TOL_TAIL, (double)ROBOFISH_TOL, (double)FLOOR_TAIL, (double)FLOOR_OTHER);
    printf("FW_CAL counter=%s ticks_20000=%lu ticks_120000=%lu instr_per_tick=%.4f read_overhead_ticks=%lu\n", FW_COUNTER,
           (unsigned long)cal.ticks_short, (unsigned long)cal.ticks_long, ipt, (unsigned long)overhead);
    if (n_valid > 0)
        printf("FW_STEP calls=%d mean_instr=%.0f min_instr=%.0f max_instr=%.0f\n", n_valid * REPEAT,
               ipt * (double)sum_valid / (double)(n_valid * REPEAT), ipt * (double)min_valid, ipt * (double)max_valid);
    if (n_err_cases > 0)
        printf("FW_STEP_REJECT calls=%d mean_instr=%.0f max_instr=%.0f\n", n_err_cases * REPEAT,
               ipt * (double)sum_err / (double)(n_err_cases * REPEAT), ipt * (double)max_err_path);
    printf("FW_STACK step_full_max_bytes=%lu reject_path_bytes=%lu\n", (unsigned long)stack_max, (unsigned long)stack_err);
#ifdef ROBOFISH_WITH_INTEGRAL
    n_fail += run_integral(ipt, overhead);
#else
    { /* built without the integral law: its entry points say so */
        real ki[ROBOFISH_NKI], gov[ROBOFISH_NGOV];
        int s1, s2;
        robofish_default_integral_gains(ki);
        robofish_default_governor(gov);
        robofish_default_params(p);
        robofish_default_gains(k);
        robofish_default_cfg(cfg);
        s1 = robofish_init_integral(&c, p, k, ki, cfg);
        (void)robofish_init(&c, p, k, cfg);
        s2 = robofish_set_governor(&c, gov);
        printf("FW_NOT_BUILT init_integral=0x%x set_governor=0x%x\n", (unsigned)s1, (unsigned)s2);
        if (s1 != ROBOFISH_ERR_NOT_BUILT || s2 != ROBOFISH_ERR_NOT_BUILT) ++n_fail;
    }
#endif
    printf("FW_RESULT %s\n", n_fail ? "FAIL" : "PASS");
    return n_fail ? 1 : 0;
}
