# GENERATED FILE - DO NOT EDIT.
# Rendered from templates/c/robofish.mk.jinja by derivation/codegen/c_api.py (robofish).
#
# Makefile fragment for firmware projects consuming this directory:
#   ROBOFISH_DIR := path/to/generated/c     (optional: defaults to this file's directory)
#   ROBOFISH_PRECISION := float32           (or double; default float32)
#   include $(ROBOFISH_DIR)/robofish.mk
#   CFLAGS += $(ROBOFISH_CFLAGS); sources += $(ROBOFISH_SRCS); link with $(ROBOFISH_LDLIBS)
# Every file (API and CasADi) compiles with -std=c99 -Wall -Wextra -Werror -pedantic: no per-file flags.
# ROBOFISH_DIR is fixed here, at include time (:=): $(MAKEFILE_LIST) changes with every later include.
ifndef ROBOFISH_DIR
ROBOFISH_DIR := $(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))
endif
ROBOFISH_PRECISION ?= float32
ifeq ($(ROBOFISH_PRECISION),float32)
ROBOFISH_GEN_SRC := $(ROBOFISH_DIR)/robofish_controller_step_f32.c
ROBOFISH_DEFS := -DROBOFISH_FLOAT32 -Wdouble-promotion
else ifeq ($(ROBOFISH_PRECISION),double)
ROBOFISH_GEN_SRC := $(ROBOFISH_DIR)/robofish_controller_step.c
ROBOFISH_DEFS :=
else
$(error ROBOFISH_PRECISION must be float32 or double, not $(ROBOFISH_PRECISION))
endif
ROBOFISH_API_SRC := $(ROBOFISH_DIR)/robofish.c
ROBOFISH_SRCS := $(ROBOFISH_API_SRC) $(ROBOFISH_GEN_SRC)
# -fno-math-errno lets sqrtf compile to vsqrt.f32; do not use -ffast-math (NaN/inf checks rely on IEEE 754).
ROBOFISH_CFLAGS := $(ROBOFISH_DEFS) -I$(ROBOFISH_DIR) -fno-math-errno
ROBOFISH_LDLIBS := -lm
# Cortex-M4F hard float, and the test-board (mps2-an386 / QEMU) startup and linker script.
ROBOFISH_M4F_FLAGS := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
ROBOFISH_FW_STARTUP := $(ROBOFISH_DIR)/robofish_startup.c
ROBOFISH_FW_LDSCRIPT := $(ROBOFISH_DIR)/robofish_mps2_an386.ld
