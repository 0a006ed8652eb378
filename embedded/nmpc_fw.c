/* NMPC step: agreement and timing harness for the generated NMPC C (runtime/nmpc_c.py). Hand-written test code
 * (embedded/run_nmpc.py builds and runs it), not generated; printf allowed here.
 *
 * One step = disturbance_update (the model-error observer, when it ran at that update) + initial_stage (the
 * estimate moved forward by its lag) + the solver (robofish_nmpc_<solver>), as the Python controller does it. For every recorded case (nmpc_cases.c, written by run_nmpc.py from a
 * closed-loop run of the CasADi solver the C is generated from) it runs the step, compares the decision vector
 * with the CasADi result and measures the step:
 *   host (NMPC_HOST): wall time with clock_gettime(CLOCK_MONOTONIC), NMPC_REPS repetitions per case;
 *   embedded target (QEMU -icount shift=0): instructions with the counter of robofish_fw_port.h (Arm: SysTick,
 *     whose 24-bit wraps are counted by an interrupt through a RAM copy of the vector table; RISC-V: minstret),
 *     and the stack high-water mark of a step (painting).
 * Build: -DNMPC_HEADER='"robofish_nmpc_rti_N20.h"' -DNMPC_FN=robofish_nmpc_rti [-DNMPC_HOST] [-DNMPC_REPS=n].
 * Prints NMPC_* lines parsed by run_nmpc.py; exits 1 when a case fails (error above NMPC_TOL or a solver error).
 */
#include NMPC_HEADER
#include "nmpc_cases.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define SOLVER NMPC_FN
#define S_ARG CAT(NMPC_FN, _SZ_ARG)
#define S_RES CAT(NMPC_FN, _SZ_RES)
#define S_IW CAT(NMPC_FN, _SZ_IW)
#define S_W CAT(NMPC_FN, _SZ_W)
#define I_W robofish_nmpc_initial_stage_SZ_W
#define D_W robofish_nmpc_disturbance_update_SZ_W
#define MAX2(a, b) ((a) > (b) ? (a) : (b))
#define MAXW MAX2(S_W, MAX2(I_W, D_W))
#ifndef NMPC_REPS
#define NMPC_REPS 1
#endif
#ifndef NMPC_TOL
#define NMPC_TOL 1e-9
#endif
#define PAINT_BYTES 65536u
#define PAINT_WORD 0xA5A5A5A5u

/* Solver memory: static (no heap); these are the RAM figures run_nmpc.py reports. */
static casadi_real work[MAXW];
static casadi_int iwork[S_IW];
static const casadi_real *args[S_ARG];
static casadi_real *ress[S_RES];
/* Per-step I/O buffers */
static casadi_real w0[NC_NW], lbx[NC_NW], ubx[NC_NW], w_out[NC_NW], z0[NC_NZ], d[6], P[NC_NP];

/* One controller step; 0 on success. */
static int nmpc_step(int i)
{
    memset(args, 0, sizeof args);
    memset(ress, 0, sizeof ress);
    memcpy(d, nc_dprev[i], sizeof d);
    if (nc_obs_on[i] > 0) {
        args[0] = nc_xhat[i];
        args[1] = nc_xprev[i];
        args[2] = nc_abefore[i];
        args[3] = nc_aprev[i];
        args[4] = &nc_lagprev[i];
        args[5] = &nc_lag[i];
        args[6] = &nc_dt[i];
        args[7] = nc_pmodel;
        args[8] = nc_dprev[i];
        args[9] = &nc_gain;
        args[10] = nc_mask;
        ress[0] = d;
        if (robofish_nmpc_disturbance_update(args, ress, iwork, work, 0)) return 1;
        memset(args, 0, sizeof args);
    }
    args[0] = nc_xhat[i];
    args[1] = nc_aprev[i];
    args[2] = &nc_lag[i];
    args[3] = &nc_dt[i];
    args[4] = nc_pmodel;
    args[5] = d;
    ress[0] = z0;
    if (robofish_nmpc_initial_stage(args, ress, iwork, work, 0)) return 1;
    memcpy(P, nc_P[i], sizeof P);
    memcpy(P + NC_P_D, d, sizeof d);
    memcpy(w0, nc_w0[i], sizeof w0);
    memcpy(lbx, nc_lbx, sizeof lbx);
    memcpy(ubx, nc_ubx, sizeof ubx);
    memcpy(lbx, z0, sizeof z0);
    memcpy(ubx, z0, sizeof z0);
    memset(args, 0, sizeof args);
    memset(ress, 0, sizeof ress);
    args[0] = w0;       /* x0 */
    args[1] = P;        /* p, with the observer's d */
    args[2] = lbx;
    args[3] = ubx;
    args[4] = nc_zero_g; /* lbg */
    args[5] = nc_zero_g; /* ubg */
    ress[0] = w_out;    /* x: the plan; a_0 = w_out[NC_NZ], w_out[NC_NZ + 1] */
    return SOLVER(args, ress, iwork, work, 0);
}

static double max_abs_diff(const casadi_real *a, const casadi_real *b, int n)
{
    double m = 0;
    int k;
    for (k = 0; k < n; ++k) {
        double e = fabs((double)a[k] - (double)b[k]);
        if (!(e <= m)) m = e; /* NaN propagates */
    }
    return m;
}

#ifdef NMPC_HOST
#include <time.h>
static uint64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000u + (uint64_t)ts.tv_nsec;
}
#else
#include "robofish_fw_port.h"
#if defined(__arm__)
/* SysTick wraps every 2^24 ticks: count the wraps in an interrupt (vector table copied to RAM, VTOR moved). */
extern const uintptr_t robofish_vectors[16];
static volatile uint32_t systick_wraps;
static __attribute__((aligned(128))) uintptr_t ram_vectors[16];
static void systick_isr(void) { ++systick_wraps; }
static void counter_start(void)
{
    int k;
    for (k = 0; k < 16; ++k) ram_vectors[k] = robofish_vectors[k];
    ram_vectors[15] = (uintptr_t)systick_isr;
    *(volatile uint32_t *)0xE000ED08u = (uint32_t)(uintptr_t)ram_vectors; /* VTOR */
    __asm__ volatile("dsb\n\tisb" : : : "memory");
    FW_SYST_RVR = 0xFFFFFFu;
    FW_SYST_CVR = 0u;
    systick_wraps = 0;
    FW_SYST_CSR = 0x7u; /* enable, processor clock, interrupt */
}
static uint64_t ticks64(void)
{
    uint32_t w1, w2, v;
    do {
        w1 = systick_wraps;
        v = FW_SYST_CVR;
        w2 = systick_wraps;
    } while (w1 != w2);
    return (uint64_t)w1 * 0x1000000u + (uint64_t)((0xFFFFFFu - v) & 0xFFFFFFu);
}
#else
static void counter_start(void) {}
static uint64_t ticks64(void) { return fw_ticks(); } /* minstret: 32 bit, enough below 4e9 instructions */
#endif
/* Stack bytes used below this function's SP by one step (painted region, high-water mark). */
static __attribute__((noinline)) uint32_t stack_probe(int i, int *status)
{
    uint32_t sp = fw_sp();
    volatile uint32_t *p;
    for (p = (volatile uint32_t *)(sp - PAINT_BYTES); p < (volatile uint32_t *)sp; ++p) *p = PAINT_WORD;
    *status = nmpc_step(i);
    for (p = (volatile uint32_t *)(sp - PAINT_BYTES); p < (volatile uint32_t *)sp && *p == PAINT_WORD; ++p) {
    }
    return sp - (uint32_t)(uintptr_t)p;
}
#endif

int main(void)
{
    int i, n_fail = 0, st;
    double err_w, err_a, err_d, max_w = 0, max_a = 0, max_d = 0;
#ifdef NMPC_HOST
    uint64_t t0, t1;
    int r;
    for (i = 0; i < NC_N; ++i) {
        st = 0;
        for (r = 0; r < NMPC_REPS; ++r) {
            t0 = now_ns();
            st |= nmpc_step(i);
            t1 = now_ns();
            printf("NMPC_TIME case=%d rep=%d ns=%llu\n", i, r, (unsigned long long)(t1 - t0));
        }
#else
    fw_calibration cal;
    uint32_t stack_max = 0;
    double ipt;
    fw_calibrate(&cal); /* instructions per tick (SysTick / minstret), from a loop of known length */
    ipt = (double)cal.num / (double)cal.den;
    counter_start();
    for (i = 0; i < NC_N; ++i) {
        uint64_t t0, t1;
        uint32_t s = stack_probe(i, &st);
        if (s > stack_max) stack_max = s;
        t0 = ticks64();
        st |= nmpc_step(i);
        t1 = ticks64();
        printf("NMPC_INSTR case=%d instr=%.0f\n", i, ipt * (double)(t1 - t0));
#endif
        err_d = max_abs_diff(d, nc_d[i], 6);
        if (!(err_d <= max_d)) max_d = err_d;
        err_w = max_abs_diff(w_out, nc_w_expected[i], NC_NW);
        err_a = max_abs_diff(w_out + NC_NZ, nc_w_expected[i] + NC_NZ, 2);
        if (!(err_w <= max_w)) max_w = err_w;
        if (!(err_a <= max_a)) max_a = err_a;
        if (st || !(err_a <= NMPC_TOL)) {
            ++n_fail;
            printf("FAIL case %d: status %d, max error a_0 %.3g, plan %.3g\n", i, st, err_a, err_w);
        }
    }
    printf("NMPC_AGREE cases=%d failures=%d max_err_tail=%.3g max_err_plan=%.3g max_err_d=%.3g tol_tail=%.1g "
           "real_bytes=%d\n", NC_N, n_fail, max_a, max_w, max_d, (double)NMPC_TOL, (int)sizeof(casadi_real));
    printf("NMPC_MEMORY work_bytes=%lu iwork_bytes=%lu ptr_bytes=%lu io_bytes=%lu\n", (unsigned long)sizeof work,
           (unsigned long)sizeof iwork, (unsigned long)(sizeof args + sizeof ress),
           (unsigned long)(sizeof w0 + sizeof lbx + sizeof ubx + sizeof w_out + sizeof z0 + sizeof d + sizeof P));
#ifndef NMPC_HOST
    printf("NMPC_STACK max_bytes=%lu counter=%s instr_per_tick=%.4f\n", (unsigned long)stack_max, FW_COUNTER, ipt);
#endif
    printf("NMPC_RESULT %s\n", n_fail ? "FAIL" : "PASS");
    return n_fail ? 1 : 0;
}
