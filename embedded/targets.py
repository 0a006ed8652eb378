"""The embedded targets: compiler, flags, C library, link recipes and QEMU machine of each. Build-time only.

| name | core | QEMU machine | float | C library |
|---|---|---|---|---|
| m4f | Cortex-M4F | mps2-an386 | float32 in hardware (FPv4-SP), double in software | newlib 3.3 (Debian) |
| m3 | Cortex-M3 | mps2-an385 | software float32 and double (no FPU) | newlib 3.3 |
| rv32 | RISC-V rv32imafc | virt | float32 in hardware (F), double in software | picolibc 1.8 (Debian) |

Every target runs the test and PIL firmware under ``-icount shift=0`` with semihosting (exit status, stdio, the
PIL link). Instruction counters: SysTick on the Cortex-M boards, minstret on RISC-V
(generated/c/test/robofish_fw_port.h).
"""

from __future__ import annotations

import pathlib
import re
from dataclasses import dataclass, field

ARM_SOFT_DOUBLE = re.compile(r"^__aeabi_(d\w+|\w+2d)$")  # __aeabi_dadd, __aeabi_i2d, __aeabi_f2d, __aeabi_d2f, ...
# libgcc's software double: __adddf3, __ltdf2, __extendsfdf2, __truncdfsf2, __floatsidf, __fixdfsi, __fixunsdfdi, ...
RISCV_SOFT_DOUBLE = re.compile(r"^__(\w+df[23]|float(un)?[sdt]idf|fix(uns)?df[sdt]i|truncdfsf2)$")
HEAP_SYMBOLS = frozenset({"_sbrk", "_sbrk_r", "sbrk", "malloc", "_malloc_r", "__malloc_sbrk_base"})
# picolibc's default linker script places FLASH and RAM where the defsyms say (QEMU virt: DRAM at 0x80000000).
RV_MEMORY = ["-Wl,--defsym=__flash=0x80000000", "-Wl,--defsym=__flash_size=0x400000",
             "-Wl,--defsym=__ram=0x80400000", "-Wl,--defsym=__ram_size=0x400000", "-Wl,--defsym=__stack_size=0x10000"]
SEMIHOSTING = ["-nographic", "-monitor", "none", "-serial", "none", "-semihosting-config", "enable=on,target=native",
               "-icount", "shift=0"]


@dataclass(frozen=True)
class Target:
    """One embedded target (see the module table)."""

    name: str
    title: str
    prefix: str  # tool prefix, e.g. arm-none-eabi-
    arch: tuple[str, ...]  # compile and link flags selecting the core / ABI (and the C library on RISC-V)
    qemu: tuple[str, ...]  # qemu binary and machine options (without -kernel)
    packages: str  # Debian packages providing the tools
    soft_double: re.Pattern = field(repr=False, default=ARM_SOFT_DOUBLE)
    has_fpu: bool = True  # hardware float32
    limits: dict = field(default_factory=dict)  # performance targets (run_embedded.check_targets)

    @property
    def cc(self) -> str:
        return self.prefix + "gcc"

    @property
    def nm(self) -> str:
        return self.prefix + "nm"

    @property
    def size(self) -> str:
        return self.prefix + "size"

    @property
    def arm(self) -> bool:
        return self.prefix.startswith("arm-")

    def tools(self) -> list[tuple[str, str]]:
        """(executable, Debian packages) pairs needed to build and run."""
        return [(self.cc, self.packages), (self.qemu[0], self.packages)]

    def qemu_cmd(self, elf: pathlib.Path) -> list[str]:
        return [*self.qemu, "-kernel", str(elf)]

    def startup_objects(
        self, run, gen: pathlib.Path, out: pathlib.Path, opt: str, *, stdio: bool
    ) -> list[pathlib.Path]:
        """Startup object(s) to link: the generated Cortex-M startup (Arm; ``gen``/test/, gen = generated/c), none
        on RISC-V (picolibc's crt0)."""
        if not self.arm:
            return []
        o = out / ("startup_crt0.o" if stdio else "startup.o")
        run([self.cc, *self.arch, "-std=c99", "-Wall", "-Wextra", "-Werror", opt, "-ffunction-sections",
             *(["-DROBOFISH_FW_NEWLIB_CRT0"] if stdio else []), "-c", gen / "test" / "robofish_startup.c", "-o", o])
        return [o]

    def link_flags(self, gen: pathlib.Path, *, stdio: bool) -> list[str]:
        """Link flags: ``stdio`` = printf over semihosting (test firmware); else no stdio (example, PIL)."""
        if self.arm:
            specs = ["--specs=rdimon.specs"] if stdio else ["--specs=nano.specs", "--specs=nosys.specs"]
            return [*self.arch, "-T", str(gen / "test" / "robofish_mps2_an386.ld"), *specs, "-Wl,--gc-sections"]
        # picolibc: crt0-semihost exits through semihosting with main's return value (QEMU's exit status)
        return [*self.arch, "--oslib=semihost", "--crt0=semihost", *RV_MEMORY, "-Wl,--gc-sections"]


M4F_FLAGS = ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16")
ARM_PACKAGES = "gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm"

TARGETS: dict[str, Target] = {
    "m4f": Target("m4f", "Cortex-M4F (mps2-an386, hard float32)", "arm-none-eabi-", M4F_FLAGS,
                  ("qemu-system-arm", "-M", "mps2-an386", *SEMIHOSTING), ARM_PACKAGES,
                  limits={"f32_instr_per_step": 8000, "controller_text_bytes": 8192, "stack_bytes": 1024}),
    "m3": Target("m3", "Cortex-M3 (mps2-an385, software float)", "arm-none-eabi-",
                 ("-mcpu=cortex-m3", "-mthumb", "-mfloat-abi=soft"),
                 ("qemu-system-arm", "-M", "mps2-an385", *SEMIHOSTING), ARM_PACKAGES, has_fpu=False,
                 limits={"stack_bytes": 1024, "budget_cycles": 480_000}),  # 10 ms at 48 MHz
    "rv32": Target("rv32", "RISC-V rv32imafc (QEMU virt, hard float32)", "riscv64-unknown-elf-",
                   ("-march=rv32imafc", "-mabi=ilp32f", "-mcmodel=medany", "--specs=picolibc.specs"),
                   ("qemu-system-riscv32", "-M", "virt", "-bios", "none", *SEMIHOSTING),
                   "gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf qemu-system-misc",
                   soft_double=RISCV_SOFT_DOUBLE, limits={"stack_bytes": 1024}),
}


def get(name: str) -> Target:
    try:
        return TARGETS[name]
    except KeyError:
        raise SystemExit(f"unknown target {name!r}; expected one of {', '.join(TARGETS)}") from None
