/* Minimal firmware using the generated robofish controller (copy-paste example).
 *
 * One call of robofish_step per control period. Sensors and actuators are stubs here: replace
 * read_state()/read_reference()/apply_tail() with your board's code. Built by ./Makefile; also linked by
 * `make embedded` to measure the real footprint (--gc-sections) and run under QEMU (exit code 0 = ok).
 * No heap, no stdio: the controller is a plain struct. Constants go through ROBOFISH_R() so that the float32
 * build stays float32 (no double multiply, no __aeabi_d* helper: checked by `make embedded`).
 * Built with -DROBOFISH_WITH_INTEGRAL (robofish.mk's ROBOFISH_INTEGRAL = 1, the default) it runs the integral law
 * with its gain preset and the desired-surge governor (docs/embedded.md); with ROBOFISH_INTEGRAL = 0 the paper's law.
 */
#include "robofish.h"

#define N_PERIODS 20

static robofish_ctrl ctrl; /* caller-owned controller state (may also live on the stack) */

/* Stand-ins for the board support code. */
static void read_state(robofish_real x[ROBOFISH_NX], int n)
{
    int i;
    for (i = 0; i < ROBOFISH_NX; ++i) x[i] = 0;
    x[ROBOFISH_X_X] = ROBOFISH_R(0.01) * (robofish_real)n; /* float math in the float32 build */
    x[ROBOFISH_X_Y] = ROBOFISH_R(-0.1);
    x[ROBOFISH_X_V_CX] = ROBOFISH_R(0.03);
}

static void read_reference(robofish_real ref[ROBOFISH_NREF], int n)
{
    int i;
    for (i = 0; i < ROBOFISH_NREF; ++i) ref[i] = 0;
    ref[ROBOFISH_REF_X_R] = ROBOFISH_R(0.033) * (robofish_real)n; /* straight line, 0.05 m/s, period 0.66 s */
    ref[ROBOFISH_REF_X_R1] = ROBOFISH_R(0.05);
    ref[ROBOFISH_REF_U_R] = ROBOFISH_R(0.05);
}

static volatile robofish_real actuator[2];
static void apply_tail(const robofish_real tail[ROBOFISH_NTAIL])
{
    actuator[0] = tail[0]; /* alpha_0 bias, rad */
    actuator[1] = tail[1]; /* alpha_a amplitude, rad */
}

int main(void)
{
    robofish_real p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG];
    robofish_real x[ROBOFISH_NX], ref[ROBOFISH_NREF], tail[ROBOFISH_NTAIL];
    int n, errors = 0;

    robofish_default_params(p); /* or your identified parameters */
    robofish_default_cfg(cfg);
#ifdef ROBOFISH_WITH_INTEGRAL
    {
        robofish_real ki[ROBOFISH_NKI], gov[ROBOFISH_NGOV];
        robofish_sampled_data_gains(k); /* the integral law's gain preset */
        robofish_default_integral_gains(ki);
        robofish_default_governor(gov);
        if (robofish_init_integral(&ctrl, p, k, ki, cfg) != ROBOFISH_OK) return 1;
        if (robofish_set_governor(&ctrl, gov) != ROBOFISH_OK) return 1;
    }
#else
    robofish_default_gains(k);
    if (robofish_init(&ctrl, p, k, cfg) != ROBOFISH_OK) return 1;
#endif

    for (n = 0; n < N_PERIODS; ++n) { /* in a real firmware: once per timer tick of cfg[ROBOFISH_CFG_DT] s */
        int st;
        read_state(x, n);
        read_reference(ref, n);
        st = robofish_step(&ctrl, x, ref, cfg[ROBOFISH_CFG_DT], tail);
        if (st & ROBOFISH_ERR_MASK) ++errors; /* tail holds the safe output (no thrust) */
        apply_tail(tail);
    }
    return errors ? 2 : 0;
}
