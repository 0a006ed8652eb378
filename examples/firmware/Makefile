# Copy-paste example: a bare-metal firmware consuming robofish's generated/c, for one of three cores.
#   make                      # Cortex-M4F (default), float32: build-m4f-float32/robofish_example.elf
#   make TARGET=m3            # Cortex-M3, no FPU (software float)
#   make TARGET=rv32          # RISC-V rv32imafc (picolibc)
#   make PRECISION=double     # any target
#   make run                  # runs it under QEMU (m4f: mps2-an386, m3: mps2-an385, rv32: virt); exit status 0 = ok
# In your project: point ROBOFISH_DIR at a copy of generated/c (its api/ and kernels/ are all a firmware needs;
# test/ holds the test-board startup and linker script used here), include robofish.mk, add
# $(ROBOFISH_SRCS) to your sources and $(ROBOFISH_CFLAGS) to your CFLAGS (robofish.mk: ROBOFISH_SRC_CFLAGS
# and robofish's own ROBOFISH_WARN_CFLAGS go to its objects only, as below). Use your own startup and linker
# script instead of the test-board ones used here.

ROBOFISH_DIR ?= ../../generated/c
PRECISION ?= float32
TARGET ?= m4f
ROBOFISH_PRECISION := $(PRECISION)
include $(ROBOFISH_DIR)/robofish.mk

QEMU_OPTS := -nographic -monitor none -serial none -semihosting-config enable=on,target=native
ifeq ($(TARGET),m4f)
CROSS := arm-none-eabi-
ARCH := $(ROBOFISH_M4F_FLAGS)
QEMU := qemu-system-arm -M mps2-an386
else ifeq ($(TARGET),m3)
CROSS := arm-none-eabi-
ARCH := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
QEMU := qemu-system-arm -M mps2-an385
else ifeq ($(TARGET),rv32)
CROSS := riscv64-unknown-elf-
ARCH := -march=rv32imafc -mabi=ilp32f -mcmodel=medany --specs=picolibc.specs
QEMU := qemu-system-riscv32 -M virt -bios none
else
$(error TARGET must be m4f, m3 or rv32, not $(TARGET))
endif

CC := $(CROSS)gcc
SIZE := $(CROSS)size
CFLAGS := $(ARCH) -std=c99 -Wall -Wextra -Werror -pedantic -O2 -ffunction-sections -fdata-sections $(ROBOFISH_CFLAGS)
# header dependencies (robofish.h, the CasADi header): -MMD writes build-*/X.d, -MP adds phony targets
DEPFLAGS := -MMD -MP
BUILD := build-$(TARGET)-$(PRECISION)
# one object per source of robofish.mk's ROBOFISH_SRCS (the API and the generated functions it calls)
ROBOFISH_OBJS := $(patsubst %.c,$(BUILD)/%.o,$(notdir $(ROBOFISH_SRCS)))
OBJS := $(BUILD)/main.o $(ROBOFISH_OBJS)
ifeq ($(CROSS),arm-none-eabi-)
# Cortex-M: the generated startup (vector table, FPU enable when compiled for one) and mps2 linker script
OBJS += $(BUILD)/startup.o
LDFLAGS := $(ARCH) -T $(ROBOFISH_FW_LDSCRIPT) --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections
else
# RISC-V: picolibc's crt0 (semihosting exit) and linker script, placed in QEMU virt's RAM
LDFLAGS := $(ARCH) --oslib=semihost --crt0=semihost -Wl,--defsym=__flash=0x80000000 -Wl,--defsym=__flash_size=0x400000 \
  -Wl,--defsym=__ram=0x80400000 -Wl,--defsym=__ram_size=0x400000 -Wl,--defsym=__stack_size=0x10000 -Wl,--gc-sections
endif

all: $(BUILD)/robofish_example.elf

$(BUILD)/robofish_example.elf: $(OBJS)
	$(CC) $(LDFLAGS) $^ $(ROBOFISH_LDLIBS) -o $@
	$(SIZE) $@

$(BUILD)/main.o: main.c | $(BUILD)
	$(CC) $(CFLAGS) $(DEPFLAGS) -c $< -o $@
$(BUILD)/startup.o: $(ROBOFISH_FW_STARTUP) | $(BUILD)
	$(CC) $(CFLAGS) $(DEPFLAGS) -c $< -o $@
# ROBOFISH_SRCS live in $(ROBOFISH_DIR)/api and /kernels: make finds each by its file name
vpath %.c $(sort $(dir $(ROBOFISH_SRCS)))
$(BUILD)/%.o: %.c | $(BUILD)
	$(CC) $(CFLAGS) $(ROBOFISH_SRC_CFLAGS) $(ROBOFISH_WARN_CFLAGS) $(DEPFLAGS) -c $< -o $@
$(BUILD):
	mkdir -p $@

run: $(BUILD)/robofish_example.elf
	$(QEMU) $(QEMU_OPTS) -kernel $<

clean:
	rm -rf build-*-float32 build-*-double

.PHONY: all run clean

-include $(OBJS:.o=.d)
