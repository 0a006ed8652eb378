# GENERATED FILE - DO NOT EDIT.
# Rendered from templates/c/robofish.mk.jinja by derivation/codegen/c_api.py (robofish).
#
# Makefile fragment for firmware projects consuming this directory:
#   ROBOFISH_DIR := path/to/generated/c     (optional: defaults to this file's directory)
#   ROBOFISH_PRECISION := float32           (or double; default float32)
#   ROBOFISH_INTEGRAL := 1                  (0: the paper's law only, smallest code; default 1)
#   include $(ROBOFISH_DIR)/robofish.mk
#   CFLAGS += $(ROBOFISH_CFLAGS); sources += $(ROBOFISH_SRCS); link with $(ROBOFISH_LDLIBS)
# ROBOFISH_GEN_SRC is the paper's law's generated file, ROBOFISH_INTEGRAL_SRC those of the integral law and the
# governor (empty with ROBOFISH_INTEGRAL = 0); ROBOFISH_SRCS lists them all with the API.
# Layout of ROBOFISH_DIR: api/ (the API: robofish.h, robofish.c, robofish_config.h), kernels/ (the
# generated controller functions, both precisions), test/ (robofish's test-board startup, linker script and
# firmware mains); sim/ holds host-only code a firmware does not need. Sources include each other by file name:
# ROBOFISH_CFLAGS carries the -I of api and kernels.
# Three flag sets:
#   ROBOFISH_CFLAGS      what every file that includes robofish.h needs (defines, include path): safe to add to
#                        the whole build; no warning flags, so -Werror in your own code stays your choice;
#   ROBOFISH_SRC_CFLAGS  optional, for the ROBOFISH_SRCS objects only: -std=c99 (they are C99; any later
#                        standard also compiles them) and -fno-math-errno (sqrtf becomes one instruction);
#   ROBOFISH_WARN_CFLAGS robofish's own strictness for its sources (its tests and the example firmware use it):
#                        -Wall -Wextra -Werror -pedantic, plus -Wdouble-promotion in float32 (proves the
#                        float32 code has no double arithmetic). Not for your code: a plain printf("%g", tail[0])
#                        promotes a float.
# ROBOFISH_DIR is fixed here, at include time (:=): $(MAKEFILE_LIST) changes with every later include.
ifndef ROBOFISH_DIR
ROBOFISH_DIR := $(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))
endif
ROBOFISH_PRECISION ?= float32
ROBOFISH_INTEGRAL ?= 1
ifeq ($(ROBOFISH_PRECISION),float32)
ROBOFISH_GEN_SRC := $(ROBOFISH_DIR)/kernels/robofish_controller_step_f32.c
ROBOFISH_DEFS := -DROBOFISH_FLOAT32
ROBOFISH_WARN_CFLAGS := -Wall -Wextra -Werror -pedantic -Wdouble-promotion
ROBOFISH_INTEGRAL_SRC := $(ROBOFISH_DIR)/kernels/robofish_controller_step_integral_f32.c $(ROBOFISH_DIR)/kernels/robofish_reference_governor_f32.c
else ifeq ($(ROBOFISH_PRECISION),double)
ROBOFISH_GEN_SRC := $(ROBOFISH_DIR)/kernels/robofish_controller_step.c
ROBOFISH_DEFS :=
ROBOFISH_WARN_CFLAGS := -Wall -Wextra -Werror -pedantic
ROBOFISH_INTEGRAL_SRC := $(ROBOFISH_DIR)/kernels/robofish_controller_step_integral.c $(ROBOFISH_DIR)/kernels/robofish_reference_governor.c
else
$(error ROBOFISH_PRECISION must be float32 or double, not $(ROBOFISH_PRECISION))
endif
ifeq ($(ROBOFISH_INTEGRAL),1)
ROBOFISH_DEFS += -DROBOFISH_WITH_INTEGRAL
else ifeq ($(ROBOFISH_INTEGRAL),0)
ROBOFISH_INTEGRAL_SRC :=
else
$(error ROBOFISH_INTEGRAL must be 0 or 1, not $(ROBOFISH_INTEGRAL))
endif
ROBOFISH_API_SRC := $(ROBOFISH_DIR)/api/robofish.c
ROBOFISH_SRCS := $(ROBOFISH_API_SRC) $(ROBOFISH_GEN_SRC) $(ROBOFISH_INTEGRAL_SRC)
ROBOFISH_CFLAGS := $(ROBOFISH_DEFS) -I$(ROBOFISH_DIR)/api -I$(ROBOFISH_DIR)/kernels
# -fno-math-errno lets sqrtf compile to vsqrt.f32; do not use -ffast-math (NaN/inf checks rely on IEEE 754).
ROBOFISH_SRC_CFLAGS := -std=c99 -fno-math-errno
ROBOFISH_LDLIBS := -lm
# Cortex-M4F hard float, and the test-board (mps2-an386 / QEMU) startup and linker script.
ROBOFISH_M4F_FLAGS := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
ROBOFISH_FW_STARTUP := $(ROBOFISH_DIR)/test/robofish_startup.c
ROBOFISH_FW_LDSCRIPT := $(ROBOFISH_DIR)/test/robofish_mps2_an386.ld
