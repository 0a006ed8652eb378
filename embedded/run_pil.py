"""``make pil [TARGET=m4f|m3|rv32|all] [PIL_TRIALS=2]``: the paper's line and circle with the controller on the target.

Two controllers (CONTROLLERS, with the study's settings): ``backstepping`` (the paper's law) and
``backstepping_integral`` (the integral law with its gain preset, the desired-surge governor and the reference at
the estimate's time). The PIL firmware runs whichever law the host's 'I' frame selects; the paper's law runs on a
firmware built without the integral law (the footprint of docs/embedded.md's paper-law table), the variant on one
built with -DROBOFISH_WITH_INTEGRAL. For each controller and trial (study seeds 2019, 2020, ...; resolved plant,
150 s, beat-mean estimator: ``Scenario`` defaults of the study) five closed loops run on the host plant
(runtime/loop.py ``simulate``):

- ``host``: the host-C loop users run (``BacksteppingController``: the generated controller_step, glibc libm);
- ``capi_glibc``: the stable C API (robofish.c) built for the host, glibc: must equal ``host`` bit for bit;
- ``capi_newlib``: the same with the targets' libm (newlib fdlibm, embedded/host_libm.py);
- ``pil_double`` / ``pil_float32``: the PIL firmware under QEMU (robofish.runtime.pil).

Checks (exit status 1 on any failure): pil_double bit-identical to capi_newlib (every recorded series); no PIL
trial fails that succeeds on the host; float32: |final error(pil_float32) - final error(host)| <= the bound derived
per trial by ``float32_bound`` (first order, below). Reported: the double PIL's distance from ``host`` (the libm
ulps), instructions and stack per step measured inside the loop. Writes build/embedded/pil_<target>.txt/.json.

float32 bound (first order): the float32 controller is the double one plus a per-step error of each output within
the golden float32 specification (derivation/codegen/api_tables.py TOLERANCES, checked on every target by ``make
embedded``): |d tail_i| <= tol * max(|tail_i|, floor_tail), |d lambda_i| <= tol * max(|lambda_i|, floor_other)
(and the same for xi_i of the integral law), inputs rounded to float32 included. To first order the final-error
change is sum_k g_k . d_k with the sensitivities g_k of the final error to the outputs of hold k. The host loop
measures, per output channel c (alpha_0, alpha_a, lambda_1..4, for the integral law also xi_x, xi_y) and per block b
of holds (BLOCKS equal blocks), the final-error change D(c, b, s)
when that channel is perturbed by s * its bound (s = +1, -1) over that block; the bound is
sum_{c,b} max_s |D(c, b, s)|: exact to first order when g_k keeps its sign within each block (an assumption,
not checked per hold), summed over channels and blocks with the triangle inequality.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import warnings

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import targets as T  # noqa: E402
from _common import (  # noqa: E402
    API, DEFAULT_BUILD, DEFAULT_GEN, INTEGRAL_DEFS, STRICT, TEST, VARIANTS, Timer, check_generated, includes, log,
    need_tool, run,
)

from robofish import generated as G  # noqa: E402
from robofish.derivation.codegen.c_api import TOLERANCES  # noqa: E402
from robofish.runtime import pil  # noqa: E402
from robofish.runtime.backstepping import BacksteppingController  # noqa: E402
from robofish.runtime.control import ControlOutput  # noqa: E402
from robofish.runtime.experiments import StudyConfig  # noqa: E402

OPT = "-O2"
BLOCKS = 4
# Largest |PIL double - host| accepted on a target whose double subtraction the probe found non-IEEE (the Arm ones:
# 1 ulp off at exponent difference 33); the trajectories' scale is 1-10 m, 1e-12 is ~1e4 ulps of it.
DOUBLE_NON_IEEE_TOL = 1e-12
CONTROLLERS = ("backstepping", "backstepping_integral")  # the paper's law; the integral law with its governor
SERIES = ("t", "x", "x_hat", "ref", "tail", "u", "v", "saturated", "ctrl_state", "t_fine", "x_fine", "ref_fine")


def build_firmware(tg: T.Target, precision: str, gen: pathlib.Path = DEFAULT_GEN, build: pathlib.Path | None = None,
                   opt: str = OPT, integral: bool = True) -> pathlib.Path:
    """Cross-compile robofish_pil_main.c + the C API for ``tg`` and ``precision`` (integral: with
    -DROBOFISH_WITH_INTEGRAL, both laws and the governor; else the paper's law only); return the ELF."""
    for tool, pkg in tg.tools():
        need_tool(tool, pkg)
    v = next(v for v in VARIANTS if v.name == precision)
    gen = pathlib.Path(gen).resolve()
    out = pathlib.Path(build or DEFAULT_BUILD).resolve() / f"pil_{tg.name}_{v.tag}{'_integral' if integral else ''}"
    out.mkdir(parents=True, exist_ok=True)
    flags = [*tg.arch, *STRICT, *v.defs, *(INTEGRAL_DEFS if integral else []), opt, "-ffunction-sections",
             "-fdata-sections", "-fno-math-errno", *includes(gen)]
    objs = []
    for src in (gen / API / "robofish.c", gen / v.casadi, *(gen / c for c in (v.integral_casadi if integral else ())),
                gen / TEST / "robofish_pil_main.c"):
        o = out / f"{src.stem}.o"
        run([tg.cc, *flags, "-c", src, "-o", o])
        objs.append(o)
    objs += tg.startup_objects(run, gen, out, opt, stdio=False)
    elf = out / f"robofish_pil_{v.tag}.elf"
    run([tg.cc, *tg.link_flags(gen, stdio=False), *objs, "-lm", "-o", elf])
    return elf


# Soft-double probe: 1.0 - b for 2000 pseudo-random b per exponent difference e = 1..63 (b in [2^-e, 2^(1-e))),
# hashed per e on the target and on the host (IEEE binary64 in hardware). Exit status 0; one line "e hash" per e.
PROBE_C = r"""
#include <stdio.h>
#include <string.h>
#include <stdint.h>
static uint64_t s = 88172645463325252ull;
static uint64_t rnd(void) { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return s; }
int main(void)
{
    int i, e;
    for (e = 1; e < 64; ++e) {
        uint64_t h = 1469598103934665603ull;
        for (i = 0; i < 2000; ++i) {
            uint64_t u = ((uint64_t)(1023 - e) << 52) | (rnd() & 0xFFFFFFFFFFFFFull), r;
            volatile double one = 1.0, b;
            double d;
            memcpy((void *)&b, &u, 8);
            d = one - b;
            memcpy(&r, &d, 8);
            h = (h ^ r) * 1099511628211ull;
        }
        printf("%d %08lx%08lx\n", e, (unsigned long)(h >> 32), (unsigned long)(h & 0xFFFFFFFFu));
    }
    return 0;
}
"""


def softdouble_probe(tg: T.Target, gen: pathlib.Path, build: pathlib.Path) -> list[int]:
    """Exponent differences e at which the target's double subtraction 1.0 - b differs from the host's (IEEE)."""
    want, got = probe_hashes(tg, gen, build)
    return sorted(int(e) for e in want if got[e] != want[e])


def softdouble_model(tg: T.Target, gen: pathlib.Path, build: pathlib.Path) -> dict:
    """The probe's operands through embedded/libgcc_dsub_model.c (libgcc's Arm __adddf3, transcribed, run on the host,
    no emulator): whether it reproduces the target's results at every exponent difference, where it differs from
    IEEE, and its result for the operand of the non-identical Arm PIL trial. Tells a fault of the routine from one of
    the emulator: QEMU executes the routine faithfully iff the model matches the target."""
    import shutil

    _, got = probe_hashes(tg, gen, build)
    out = pathlib.Path(build).resolve() / f"probe_{tg.name}"
    exe = out / "libgcc_dsub_model"
    run([shutil.which("gcc") or "cc", *STRICT, "-O2", pathlib.Path(__file__).resolve().parent / "libgcc_dsub_model.c",
         "-o", exe])
    model = dict(ln.split() for ln in run([exe]).stdout.splitlines())
    ieee = dict(ln.split() for ln in run([exe, "ieee"]).stdout.splitlines())
    return {"model_matches_target": all(model[e] == got[e] for e in got),
            "model_differs_from_ieee_at": sorted(int(e) for e in got if model[e] != ieee[e]),
            "pil_operand_result": f"0x{model['0']}"}


def probe_hashes(tg: T.Target, gen: pathlib.Path, build: pathlib.Path) -> tuple[dict, dict]:
    """({e: hash} on the host (IEEE binary64 in hardware), {e: hash} on the target) of the soft-double probe."""
    import shutil
    import subprocess

    out = pathlib.Path(build).resolve() / f"probe_{tg.name}"
    out.mkdir(parents=True, exist_ok=True)
    src = out / "probe_softdouble.c"
    src.write_text(PROBE_C)
    host = out / "probe_host"
    run([shutil.which("gcc") or "cc", "-O2", src, "-o", host])
    o = out / "probe.o"
    run([tg.cc, *tg.arch, "-O2", "-c", src, "-o", o])
    elf = out / "probe.elf"
    run([tg.cc, *tg.link_flags(gen, stdio=True), o, *tg.startup_objects(run, gen, out, "-O2", stdio=True), "-o", elf])
    want = dict(ln.split() for ln in run([host]).stdout.splitlines())
    p = subprocess.run(tg.qemu_cmd(elf), capture_output=True, text=True, timeout=60)
    got = dict(ln.split() for ln in (p.stdout + p.stderr).splitlines() if len(ln.split()) == 2)  # picolibc: stderr
    if p.returncode != 0 or set(got) != set(want):
        raise RuntimeError(
            f"soft-double probe on {tg.name} failed (status {p.returncode}): {p.stdout[-300:]}{p.stderr[-300:]}"
        )
    return want, got


def firmware_command(target: str, precision: str, build: pathlib.Path | None = None,
                     gen: pathlib.Path = DEFAULT_GEN) -> list[str]:
    tg = T.get(target)
    return tg.qemu_cmd(build_firmware(tg, precision, gen, build))


class PerturbedController:
    """Wraps a controller: over holds [k0, k1) adds ``sign`` times the float32 output bound to one channel
    (0: alpha_0, 1: alpha_a, 2..5: lambda_1..4, 6..7: xi_x, xi_y after the step). For ``float32_bound``; resolved
    plant (tail only)."""

    def __init__(self, inner, channel: int, sign: float, k0: int, k1: int) -> None:
        self.inner, self.channel, self.sign, self.k0, self.k1 = inner, channel, sign, k0, k1
        self.name, self.n = inner.name, 0
        self.ref_at_estimate_time = inner.ref_at_estimate_time
        t32 = TOLERANCES["float32"]
        self.tol, self.floor_tail, self.floor_other = t32["tail"], t32["floor_tail"], t32["floor_other"]

    def reset(self) -> None:
        self.inner.reset()
        self.n = 0

    def internal_state(self) -> np.ndarray:
        return self.inner.internal_state()

    def step(self, t, x_hat, ref, dt) -> ControlOutput:
        out = self.inner.step(t, x_hat, ref, dt)
        k, self.n = self.n, self.n + 1
        if not self.k0 <= k < self.k1:
            return out
        if self.channel < 2:
            tail = out.tail.copy()
            tail[self.channel] += self.sign * self.tol * max(abs(tail[self.channel]), self.floor_tail)
            return ControlOutput(tail=tail, u=out.u, v=out.v, saturated=out.saturated, info=out.info)
        state, i = (self.inner.lam, self.channel - 2) if self.channel < 6 else (self.inner.xi, self.channel - 6)
        state[i] += self.sign * self.tol * max(abs(state[i]), self.floor_other)
        return out


def final_error(res) -> float:
    return float(res.metrics()["final_error"]) if res.ok else float("nan")


def float32_bound(sc, host_res) -> dict:
    """First-order bound on |final error(float32 controller) - final error(double)| for scenario ``sc`` (module doc)."""
    e0 = final_error(host_res)
    n = host_res.tail.shape[1]
    edges = np.linspace(0, n, BLOCKS + 1).round().astype(int)
    total, worst = 0.0, {}
    labels = ["alpha_0", "alpha_a", "lambda_1", "lambda_2", "lambda_3", "lambda_4"]
    if host_res.ctrl_state.shape[0] > 4:  # the integral law: xi is controller state too
        labels += ["xi_x", "xi_y"]
    for ch, label in enumerate(labels):
        contrib = 0.0
        for b in range(BLOCKS):
            lo, hi = edges[b], edges[b + 1]
            d = max(
                abs(final_error(run_scenario(sc, lambda p, k, lim, ch=ch, s=s, lo=lo, hi=hi, **law: PerturbedController(
                    BacksteppingController(p, k, lim, **law), ch, s, lo, hi))) - e0)
                for s in (1.0, -1.0)
            )
            contrib += d
        worst[label] = contrib
        total += contrib
    return {"bound": total, "per_channel": worst, "blocks": BLOCKS}


def run_scenario(sc, make_controller=None):
    return sc.run(make_controller=make_controller)


def scenarios(trials: int, duration: float | None = None, controller: str = "backstepping"):
    """(trajectory, trial, Scenario) of the study's cases of ``controller`` (a backstepping controller with the
    study's settings), first ``trials`` seeds."""
    cfg = StudyConfig(controllers=(controller,), n_trials=trials, ahead_trials=0)
    if duration is not None:
        cfg.duration = duration
    for _case, tr, _, i, sc in cfg.scenarios():
        yield tr, i, sc


def compare(a, b) -> dict:
    """Bit-identity and max |a - b| over the recorded series of two Results."""
    ident, dmax = a.status == b.status, 0.0
    for s in SERIES:
        x, y = np.asarray(getattr(a, s)), np.asarray(getattr(b, s))
        if x.shape != y.shape:
            return {"identical": False, "max_abs_diff": float("inf"), "differs": s}
        if x.dtype == bool:
            same = bool(np.array_equal(x, y))
        else:
            same = x.tobytes() == y.tobytes()
            if x.size:
                dmax = max(dmax, float(np.nanmax(np.abs(x - y))))
        ident &= same
    return {"identical": bool(ident), "max_abs_diff": dmax}


# Host-side results of a scenario (the host loop, the host C API loops, the float32 bound): the same for every target,
# so `make pil TARGET=all` and the tests compute them once per process. Keyed by the scenario and the C API libraries.
_HOST_CACHE: dict[str, tuple] = {}


def _host_side(sc, host_capi: dict) -> tuple:
    """(host Result, its seconds, {libm: host C API Result}, float32 bound or None) of ``sc``, cached."""
    key = json.dumps([sc.to_dict(), sorted((lm, str(api.lib._name)) for lm, api in host_capi.items())], sort_keys=True,
                     default=str)
    if key not in _HOST_CACHE:
        with Timer() as t_host:
            host = run_scenario(sc)
        ref = {lm: run_scenario(sc, lambda p, k, lim, api=api, **law: pil.CApiController(api, p, k, lim, **law,
                                                                                           name="C API (host)"))
               for lm, api in host_capi.items()}
        _HOST_CACHE[key] = (host, t_host.s, ref, float32_bound(sc, host) if host.ok else None)
    return _HOST_CACHE[key]


def _trial(tg: T.Target, elfs: dict, host_capi: dict, sc, tr: str, i: int, timeout: float) -> tuple[dict, dict]:
    """One trial: the host loop, the host C API (glibc, newlib libm), PIL double and float32, and the float32 bound.
    Returns (row, instructions and stack per precision)."""
    row = {"trajectory": tr, "trial": i, "seed": sc.seed}
    host, host_s, ref, bound = _host_side(sc, host_capi)
    row["host"] = {"status": host.status, "final_error": final_error(host), "seconds": round(host_s, 2)}
    row["capi_glibc_vs_host"] = compare(ref["glibc"], host)
    row["capi_newlib_vs_host"] = compare(ref["newlib"], host)
    meas = {}
    for prec, elf in elfs.items():
        with Timer() as t_pil, pil.PILLink(tg.qemu_cmd(elf), timeout=timeout) as link:
            ctrl_box: list[pil.CApiController] = []

            def make(p, k, lim, link=link, box=ctrl_box, prec=prec, **law):
                c = pil.CApiController(link, p, k, lim, **law, name=f"{sc.controller} (PIL {tg.name} {prec})")
                box.append(c)
                return c

            res = run_scenario(sc, make)
        c = ctrl_box[0]
        ins = np.array(c.instructions, dtype=float)
        meas[prec] = (c.instructions, max(c.stack, default=0))
        r = {"status": res.status, "fail_cause": res.fail_cause, "final_error": final_error(res),
             "seconds": round(t_pil.s, 2), "steps": len(c.instructions),
             "instructions_mean": float(ins.mean()) if ins.size else None,
             "instructions_max": int(ins.max()) if ins.size else None,
             "vs_host": compare(res, host)}
        if prec == "double":
            r["vs_capi_newlib"] = compare(res, ref["newlib"])
        else:
            r["final_error_diff"] = abs(r["final_error"] - row["host"]["final_error"])
        row[f"pil_{prec}"] = r
    if bound is not None:
        row["float32_bound"] = bound
    log(f"  {sc.controller} {tr} trial {i}: host e_f {row['host']['final_error'] * 100:.4f} cm; PIL double "
        f"{'bit-identical' if row['pil_double']['vs_capi_newlib']['identical'] else 'DIFFERS'} to the newlib-libm host "
        f"C loop (max |d| to the glibc host loop {row['pil_double']['vs_host']['max_abs_diff']:.2g}); float32 |d e_f| "
        f"{row['pil_float32'].get('final_error_diff', float('nan')):.3g} m, bound "
        f"{row.get('float32_bound', {}).get('bound', float('nan')):.3g} m")
    return row, meas


def _checks(controller: str, rows: list[dict], probe: list[int]) -> dict:
    checks = {}
    for row in rows:
        key = f"{controller} {row['trajectory']} trial {row['trial']}"
        checks[f"{key}: host C API (glibc) == host loop, bit for bit"] = (row["capi_glibc_vs_host"]["identical"], "")
        ident, dmax = (
            row["pil_double"]["vs_capi_newlib"]["identical"],
            row["pil_double"]["vs_capi_newlib"]["max_abs_diff"],
        )
        if not probe:  # the target's double arithmetic is IEEE on the probe: nothing but bit identity is acceptable
            checks[f"{key}: PIL double == host C loop with the targets' libm (newlib), bit for bit"] = (
                ident, f"max |d| {dmax:.3g}")
        else:  # the probe found non-IEEE subtractions on the target: identical, or as close as a few ulps allow
            checks[
                f"{key}: PIL double == host C loop with the targets' libm, bit for bit or within "
                f"{DOUBLE_NON_IEEE_TOL:g} (target's soft double differs from IEEE at exponent difference {probe})"
            ] = (ident or dmax <= DOUBLE_NON_IEEE_TOL, "identical" if ident else f"max |d| {dmax:.3g}")
        for prec in ("double", "float32"):
            p_ok, h_ok = row[f"pil_{prec}"]["status"] == "ok", row["host"]["status"] == "ok"
            checks[f"{key}: PIL {prec} does not fail where the host succeeds"] = (
                p_ok or not h_ok, f"host {row['host']['status']}, PIL {row[f'pil_{prec}']['status']} "
                                  f"{row[f'pil_{prec}']['fail_cause'] or ''}")
        if "float32_bound" in row:
            d, b = row["pil_float32"]["final_error_diff"], row["float32_bound"]["bound"]
            checks[f"{key}: float32 |final error - host| <= derived bound"] = (bool(d <= b), f"{d:.3g} <= {b:.3g} m")
    return checks


def run_target(tg: T.Target, gen: pathlib.Path, build: pathlib.Path, trials: int, duration: float | None = None,
               timeout: float = 120.0, controllers: tuple[str, ...] = CONTROLLERS) -> dict:
    """Every controller of ``controllers`` on the line and the circle, ``trials`` trials each (module doc)."""
    import host_libm

    probe = softdouble_probe(tg, gen, build)
    model = softdouble_model(tg, gen, build) if tg.arm else None
    host_capi = {lm: host_libm.HostCApi(lm, gen, build / "host_capi") for lm in ("glibc", "newlib")}
    out, checks = {}, {}
    for controller in controllers:
        elfs = {v.name: build_firmware(tg, v.name, gen, build, integral=controller != "backstepping") for v in VARIANTS}
        rows = []
        instr: dict[str, list[float]] = {"float32": [], "double": []}
        stack = {"float32": 0, "double": 0}
        for tr, i, sc in scenarios(trials, duration, controller):
            row, meas = _trial(tg, elfs, host_capi, sc, tr, i, timeout)
            rows.append(row)
            for prec, (ins, stk) in meas.items():
                instr[prec] += ins
                stack[prec] = max(stack[prec], stk)
        checks.update(_checks(controller, rows, probe))
        summary = {}
        for prec in ("float32", "double"):
            a = np.array(instr[prec], dtype=float)
            summary[prec] = {"instructions": {"mean": float(a.mean()) if a.size else None,
                                              "max": int(a.max()) if a.size else None, "steps": int(a.size)},
                             "stack_max_bytes": stack[prec]}
        out[controller] = {"trials": rows, "precisions": summary}
    return {"target": tg.name, "title": tg.title, "opt": OPT, "controllers": out, "checks": checks,
            "softdouble_probe_exponent_differences": probe, "softdouble_libgcc_model": model}


def report(rep: dict) -> str:
    pr = rep["softdouble_probe_exponent_differences"]
    L = [f"robofish PIL report: {rep['title']}, {rep['opt']}; controller on the target, resolved plant on the host",
         f"  soft-double probe (1.0 - b, 2000 b per exponent difference 1..63, vs the host's IEEE binary64): "
         f"{'identical' if not pr else f'differs at exponent difference {pr}'}"]
    m = rep.get("softdouble_libgcc_model")
    if m:
        L.append(
            f"  libgcc's Arm __adddf3 transcribed in C (embedded/libgcc_dsub_model.c), run on the host: "
            f"{'reproduces' if m['model_matches_target'] else 'does NOT reproduce'} the target's results at every "
            f"exponent difference; differs from IEEE at {m['model_differs_from_ieee_at']}; 1.0 - 0x3de58f5349ab9317 "
            f"-> {m['pil_operand_result']}"
        )
    for controller, ctl in rep["controllers"].items():
        L += ["", f"  [{controller}]"]
        for prec, s in ctl["precisions"].items():
            ins = s["instructions"]
            L.append(f"  {prec}: instructions per step inside the loop mean {ins['mean']:.0f} max {ins['max']} over "
                     f"{ins['steps']} steps; stack high-water {s['stack_max_bytes']} B")
        L.append("  trial | host e_f (cm) | PIL double vs newlib host C | PIL double max |d| vs glibc host | "
                 "float32 e_f (cm) | |d e_f| (m) | bound (m)")
        for r in ctl["trials"]:
            pd, pf = r["pil_double"], r["pil_float32"]
            L.append(
                f"  {r['trajectory']} {r['trial']} | {r['host']['final_error'] * 100:.4f} | "
                f"{'identical' if pd['vs_capi_newlib']['identical'] else 'DIFFERS'} | "
                f"{pd['vs_host']['max_abs_diff']:.3g} | "
                f"{pf['final_error'] * 100:.4f} | {pf.get('final_error_diff', float('nan')):.3g} | "
                f"{r.get('float32_bound', {}).get('bound', float('nan')):.3g}"
            )
    L.append("")
    for k, (ok, d) in rep["checks"].items():
        L.append(f"  {'PASS' if ok else 'FAIL'}  {k}{': ' + d if d else ''}")
    return "\n".join(L)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen", type=pathlib.Path, default=DEFAULT_GEN)
    ap.add_argument("--build", type=pathlib.Path, default=DEFAULT_BUILD)
    ap.add_argument("--target", default="m4f", help=f"one of {', '.join(T.TARGETS)}, or all")
    ap.add_argument("--trials", type=int, default=2, help="trials per trajectory (study seeds 2019, 2020, ...)")
    ap.add_argument("--duration", type=float, default=None, help="seconds per trial (default: the study's 150 s)")
    ap.add_argument(
        "--controllers", default=",".join(CONTROLLERS), help=f"comma-separated, of {', '.join(CONTROLLERS)}"
    )
    a = ap.parse_args(argv)
    if a.trials < 1:
        raise SystemExit("--trials must be >= 1")
    ctrls = tuple(c for c in a.controllers.split(",") if c)
    if not ctrls or not set(ctrls) <= set(CONTROLLERS):
        raise SystemExit(f"--controllers: expected some of {', '.join(CONTROLLERS)}, got {a.controllers!r}")
    gen, build = a.gen.resolve(), a.build.resolve()
    check_generated(gen)
    warnings.simplefilter("once", G.GainConditionWarning)  # the paper's gains violate K_2 K_Ze > 1/4: said once
    ok = True
    for name in (list(T.TARGETS) if a.target == "all" else [T.get(a.target).name]):
        with Timer() as t:
            rep = run_target(T.TARGETS[name], gen, build, a.trials, a.duration, controllers=ctrls)
        rep["seconds"] = round(t.s, 1)
        text = report(rep) + f"\n\nwall time {t.s:.1f} s"
        log(text)
        (build / f"pil_{name}.txt").write_text(text + "\n")
        (build / f"pil_{name}.json").write_text(json.dumps(rep, indent=1, sort_keys=True, default=str) + "\n")
        passed = all(ok_ for ok_, _ in rep["checks"].values())
        log(f"pil [{name}]: {'PASSED' if passed else 'FAILED'}")
        ok &= passed
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
