/* GENERATED FILE - DO NOT EDIT.
 * Rendered from templates/c/robofish_sim_loop.c.jinja by derivation/codegen/generate.py (robofish).
 *
 * robofish_sim_loop.c - the sampled-data closed loop of runtime/loop.py in C, for the built-in backstepping
 * controllers (the paper's law and the integral law, each with or without the desired-surge governor) on the
 * tail-beat-resolved plant (resolved_beat / resolved_beat_tip, 64 RK4 steps per beat) with the beat-mean or
 * the latest-sample estimate (host only, double; compiled into the Python backend's library).
 *
 * It performs the same operations in the same order as the Python loop with BacksteppingController and
 * ResolvedPlant (runtime/c_loop.py sets it up and assembles the Result; tests/test_c_loop.py checks that the two
 * give bit-identical series): per update k, the governor (always evaluated: its rho is a diagnostic), the
 * controller step, the finiteness and eta-sign checks, the plant over the hold, the divergence checks of
 * loop._check at every sub-step, the estimator update. Python passes every reference value (update times,
 * estimate times, sub-step positions) precomputed. Returns the number of updates done; *fail receives the
 * failure (FAIL_* code, its update, its sub-step) or FAIL_NONE.
 *
 * Besides the series it records the wall time of each controller step (governor + step, CLOCK_MONOTONIC), as
 * the Python loop records controller.step's (diagnostic "step_s"; not part of the bit-identical comparison).
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c99 */
#include <math.h>
#include <time.h>

#include "robofish_controller_step.h"
#include "robofish_controller_step_integral.h"
#include "robofish_reference_governor.h"
#include "robofish_resolved_beat.h"
#include "robofish_resolved_beat_tip.h"

#define SIM_FAIL_NONE 0
#define SIM_FAIL_COMMAND 1      /* non-finite control command (tail or u) */
#define SIM_FAIL_STATE_CTRL 2   /* non-finite nominal input v or controller state */
#define SIM_FAIL_ETA 3          /* eta changed sign more than the limit */
#define SIM_FAIL_NONFINITE 4    /* non-finite plant state at a sub-step */
#define SIM_FAIL_POSITION 5     /* position error above the limit */
#define SIM_FAIL_GROWTH 6       /* position error grew above its initial value + the limit */
#define SIM_FAIL_SPEED 7        /* speed above the limit */
#define SIM_FAIL_YAW 8          /* |omega_z| above the limit */
#define SIM_FAIL_WORK 9         /* a generated function returned an error */

#define SIM_MAX3(a, b, c) ((a) > (b) ? ((a) > (c) ? (a) : (c)) : ((b) > (c) ? (b) : (c)))
#define SIM_BUF(n) ((n) > 0 ? (n) : 1)
#define SIM_W SIM_BUF(SIM_MAX3(robofish_resolved_beat_SZ_W, robofish_resolved_beat_tip_SZ_W, SIM_MAX3(robofish_controller_step_SZ_W, robofish_controller_step_integral_SZ_W, robofish_reference_governor_SZ_W)))
#define SIM_ARG SIM_BUF(SIM_MAX3(robofish_resolved_beat_SZ_ARG, robofish_resolved_beat_tip_SZ_ARG, SIM_MAX3(robofish_controller_step_SZ_ARG, robofish_controller_step_integral_SZ_ARG, robofish_reference_governor_SZ_ARG)))
#define SIM_RES SIM_BUF(SIM_MAX3(robofish_resolved_beat_SZ_RES, robofish_resolved_beat_tip_SZ_RES, SIM_MAX3(robofish_controller_step_SZ_RES, robofish_controller_step_integral_SZ_RES, robofish_reference_governor_SZ_RES)))
#define SIM_IW SIM_BUF(SIM_MAX3(robofish_resolved_beat_SZ_IW, robofish_resolved_beat_tip_SZ_IW, SIM_MAX3(robofish_controller_step_SZ_IW, robofish_controller_step_integral_SZ_IW, robofish_reference_governor_SZ_IW)))
#define SIM_N_SUB 64

/* The diagnostics written per update (the order of robofish_sim_loop's diag rows, runtime/c_loop.py DIAG). */
#define SIM_D_G 0
#define SIM_D_GOVERNED 1
#define SIM_D_RHO 2
#define SIM_D_XI_X 3
#define SIM_D_XI_Y 4
#define SIM_D_REF_SLOW 5
#define SIM_D_ETA_SINGULAR 6
#define SIM_D_ETA 7
#define SIM_D_STEP_S 8
#define SIM_N_DIAG 9

typedef struct {
    long n;                 /* updates (holds) */
    int law;                /* 0: the paper's law, 1: the integral law */
    int use_governor;       /* 1: the jet passes the governor before the step */
    int tip;                /* 1: resolved_beat_tip (Lighthill tip force only), 0: resolved_beat */
    int beat_mean;          /* 1: the estimate is the last beat's mean, 0: the latest sample */
    int beats_per_hold;
    double t_beat;          /* s */
    double hold;            /* s */
    const double *x0;       /* [6] */
    const double *p, *k, *ki, *gov, *cfg;  /* the controller's [16] [10] [5] [2] [4]; cfg[0] = hold */
    const double *p_plant;  /* [16] the plant's parameters (a model mismatch when they differ from p) */
    const double *t_grid;   /* [n + 1] update times */
    const double *ref;      /* [n + 1][11] the reference at the update times */
    const double *ref_ctrl; /* [n][11] the reference the controller sees (at the estimate's time) */
    const double *pos;      /* [n][m][2] the reference position at every sub-step (m = beats_per_hold * SIM_N_SUB) */
    double err0;            /* initial position error (m) */
    double max_position_error, max_error_growth, max_speed, max_yaw_rate;
    int max_eta_sign_changes;
} robofish_sim_setup;

typedef struct {
    double *x;              /* [n + 1][6] plant state at the update times (row 0 = x0) */
    double *x_hat;          /* [n][6] */
    double *tail, *u, *v;   /* [n][2] */
    unsigned char *saturated;  /* [n] */
    double *ctrl_state;     /* [n + 1][q] lambda (q = 4) or lambda, xi (q = 6) before the first and after each update */
    double *diag;           /* [n][SIM_N_DIAG] */
    double *x_sub;          /* [n][m][6] every sub-step state */
    long fail_update;       /* the update of the failure (or n) */
    long fail_sub;          /* sub-step of a divergence failure (or -1) */
    int fail;               /* SIM_FAIL_* */
    int eta_changes;
} robofish_sim_out;

/* hypot(a, b) > lim, the same decision as the Python loop's np.hypot(a, b) > lim: a sum |a| + |b| clearly below
 * lim settles it without hypot (hypot <= |a| + |b|; the factor covers both roundings), else hypot decides. */
static int sim_norm_above(double a, double b, double lim)
{
    const double s = fabs(a) + fabs(b);
    if (s + s * 1e-15 < lim) return 0;
    return hypot(a, b) > lim;
}

static int sim_finite(const double *v, int n)
{
    int i, ok = 1;
    for (i = 0; i < n; ++i) ok &= isfinite(v[i]) ? 1 : 0;
    return ok;
}

long robofish_sim_loop(const robofish_sim_setup *s, robofish_sim_out *o)
{
    const double *arg[SIM_ARG];
    double *res[SIM_RES];
    casadi_int iw[SIM_IW];
    double w[SIM_W];
    double x[6], x_hat[6], lam[4], xi[2], ref_gov[11], g, rho, rho_nominal, governed, eta, flags[3];
    double lam_next[4], xi_next[2], x_end[6], x_mean[6], x_sub[6 * SIM_N_SUB], t0, eta_sign = 0.0;
    const int q = s->law ? 6 : 4;
    const long m = (long)s->beats_per_hold * SIM_N_SUB;
    long kk, i;
    int j, b;

    o->fail = SIM_FAIL_NONE;
    o->fail_update = s->n;
    o->fail_sub = -1;
    o->eta_changes = 0;
    for (j = 0; j < 6; ++j) x[j] = x_hat[j] = o->x[j] = s->x0[j];
    for (j = 0; j < 4; ++j) lam[j] = 0.0;
    for (j = 0; j < 2; ++j) xi[j] = 0.0;
    for (j = 0; j < q; ++j) o->ctrl_state[j] = 0.0;
    for (j = 0; j < SIM_ARG; ++j) arg[j] = 0;
    for (j = 0; j < SIM_RES; ++j) res[j] = 0;
    for (j = 0; j < SIM_IW; ++j) iw[j] = 0;

    for (kk = 0; kk < s->n; ++kk) {
        const double t = s->t_grid[kk];
        const double *ref_k = s->ref_ctrl + 11 * kk, *ref_used = ref_k;
        double *diag = o->diag + SIM_N_DIAG * kk, *tail = o->tail + 2 * kk, *u = o->u + 2 * kk, *v = o->v + 2 * kk;
        const double *gov_settings = s->gov;
        int sat;
        struct timespec step_start, step_end;

        clock_gettime(CLOCK_MONOTONIC, &step_start);
        /* governor (BacksteppingController.step: always evaluated; applied when on) */
        arg[0] = x_hat; arg[1] = ref_k; arg[2] = s->p; arg[3] = s->k; arg[4] = gov_settings;
        res[0] = ref_gov; res[1] = &g; res[2] = &rho; res[3] = &rho_nominal; res[4] = &governed;
        if (robofish_reference_governor(arg, res, iw, w, 0) != 0) { o->fail = SIM_FAIL_WORK; o->fail_update = kk; return kk; }
        for (j = 0; j < 5; ++j) { arg[j] = 0; res[j] = 0; }
        if (s->use_governor) {
            ref_used = ref_gov;
            diag[SIM_D_G] = g; diag[SIM_D_GOVERNED] = governed; diag[SIM_D_RHO] = rho;
        } else {
            diag[SIM_D_G] = 1.0; diag[SIM_D_GOVERNED] = 0.0; diag[SIM_D_RHO] = rho_nominal;
        }
        /* the controller step */
        if (s->law) {
            arg[0] = x_hat; arg[1] = lam; arg[2] = xi; arg[3] = ref_used; arg[4] = s->p; arg[5] = s->k; arg[6] = s->ki; arg[7] = s->cfg;
            res[0] = tail; res[1] = u; res[2] = v; res[3] = lam_next; res[4] = xi_next; res[5] = flags; res[6] = &eta;
            if (robofish_controller_step_integral(arg, res, iw, w, 0) != 0) { o->fail = SIM_FAIL_WORK; o->fail_update = kk; return kk; }
            for (j = 0; j < 8; ++j) arg[j] = 0;
            for (j = 0; j < 7; ++j) res[j] = 0;
            for (j = 0; j < 2; ++j) xi[j] = xi_next[j];
            diag[SIM_D_XI_X] = xi_next[0]; diag[SIM_D_XI_Y] = xi_next[1];
        } else {
            arg[0] = x_hat; arg[1] = lam; arg[2] = ref_used; arg[3] = s->p; arg[4] = s->k; arg[5] = s->cfg;
            res[0] = tail; res[1] = u; res[2] = v; res[3] = lam_next; res[4] = flags; res[5] = &eta;
            if (robofish_controller_step(arg, res, iw, w, 0) != 0) { o->fail = SIM_FAIL_WORK; o->fail_update = kk; return kk; }
            for (j = 0; j < 6; ++j) { arg[j] = 0; res[j] = 0; }
            diag[SIM_D_XI_X] = diag[SIM_D_XI_Y] = NAN;
        }
        for (j = 0; j < 4; ++j) lam[j] = lam_next[j];
        clock_gettime(CLOCK_MONOTONIC, &step_end);
        diag[SIM_D_STEP_S] = (double)(step_end.tv_sec - step_start.tv_sec) + 1e-9 * (double)(step_end.tv_nsec - step_start.tv_nsec);
        diag[SIM_D_REF_SLOW] = flags[1]; diag[SIM_D_ETA_SINGULAR] = flags[2]; diag[SIM_D_ETA] = eta;
        sat = flags[0] > 0.5;
        /* the loop's checks of the command and the controller state (loop.simulate, same order) */
        if (!(sim_finite(tail, 2) && sim_finite(u, 2))) { o->fail = SIM_FAIL_COMMAND; o->fail_update = kk; return kk; }
        if (!(sim_finite(v, 2) && sim_finite(lam, 4) && (!s->law || sim_finite(xi, 2)))) {
            o->fail = SIM_FAIL_STATE_CTRL; o->fail_update = kk; return kk;
        }
        if (isfinite(eta) && eta != 0.0) {
            if (eta_sign != 0.0 && copysign(1.0, eta) != eta_sign) o->eta_changes++;
            eta_sign = copysign(1.0, eta);
            if (o->eta_changes > s->max_eta_sign_changes) { o->fail = SIM_FAIL_ETA; o->fail_update = kk; return kk; }
        }
        /* the plant over the hold (ResolvedPlant.advance: whole beats from t0 = t + b t_beat) */
        for (b = 0; b < s->beats_per_hold; ++b) {
            t0 = t + b * s->t_beat;
            arg[0] = x; arg[1] = &t0; arg[2] = tail; arg[3] = s->p_plant;
            res[0] = x_end; res[1] = x_sub; res[2] = x_mean;
            if ((s->tip ? robofish_resolved_beat_tip(arg, res, iw, w, 0) : robofish_resolved_beat(arg, res, iw, w, 0)) != 0) {
                o->fail = SIM_FAIL_WORK; o->fail_update = kk; return kk;
            }
            for (j = 0; j < 4; ++j) { arg[j] = 0; res[j] = 0; }
            for (i = 0; i < 6 * SIM_N_SUB; ++i) o->x_sub[6 * (m * kk + (long)b * SIM_N_SUB) + i] = x_sub[i];
            for (j = 0; j < 6; ++j) x[j] = x_sub[6 * (SIM_N_SUB - 1) + j];
        }
        /* recorded series of this update */
        for (j = 0; j < 6; ++j) o->x_hat[6 * kk + j] = x_hat[j];
        o->saturated[kk] = (unsigned char)sat;
        for (j = 0; j < 4; ++j) o->ctrl_state[q * (kk + 1) + j] = lam[j];
        if (s->law) for (j = 0; j < 2; ++j) o->ctrl_state[q * (kk + 1) + 4 + j] = xi[j];
        /* divergence checks at every sub-step (loop._check: the first test in this order that fails anywhere,
         * at its first sub-step) */
        {
            const double *xs = o->x_sub + 6 * m * kk, *pr = s->pos + 2 * m * kk;
            long first[5] = {-1, -1, -1, -1, -1};
            int test;
            for (i = 0; i < m; ++i) {
                const double *xi_ = xs + 6 * i;
                const double ex = xi_[0] - pr[2 * i], ey = xi_[1] - pr[2 * i + 1];
                if (first[0] < 0 && !sim_finite(xi_, 6)) first[0] = i;
                if (first[1] < 0 && sim_norm_above(ex, ey, s->max_position_error)) first[1] = i;
                if (first[2] < 0 && sim_norm_above(ex, ey, s->err0 + s->max_error_growth)) first[2] = i;
                if (first[3] < 0 && sim_norm_above(xi_[3], xi_[4], s->max_speed)) first[3] = i;
                if (first[4] < 0 && fabs(xi_[5]) > s->max_yaw_rate) first[4] = i;
            }
            for (test = 0; test < 5; ++test)
                if (first[test] >= 0) {
                    o->fail = SIM_FAIL_NONFINITE + test;
                    o->fail_update = kk;
                    o->fail_sub = first[test];
                    return kk + 1;
                }
        }
        for (j = 0; j < 6; ++j) o->x[6 * (kk + 1) + j] = x[j];
        for (j = 0; j < 6; ++j) x_hat[j] = s->beat_mean ? x_mean[j] : x[j];
    }
    return s->n;
}
