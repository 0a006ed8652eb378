# Copy-paste example: a bare-metal Cortex-M4F firmware consuming robofish's generated/c.
#   make                      # float32 (default), builds robofish_example.elf
#   make PRECISION=double
#   make run                  # runs it under QEMU (mps2-an386); exit status 0 = ok
# In your project: point ROBOFISH_DIR at a copy of generated/c, include robofish.mk, add
# $(ROBOFISH_SRCS) to your sources and $(ROBOFISH_CFLAGS) to your CFLAGS. Use your own startup and
# linker script instead of the generated mps2-an386 ones.

ROBOFISH_DIR ?= ../../generated/c
PRECISION ?= float32
ROBOFISH_PRECISION := $(PRECISION)
include $(ROBOFISH_DIR)/robofish.mk

CC := arm-none-eabi-gcc
SIZE := arm-none-eabi-size
CFLAGS := $(ROBOFISH_M4F_FLAGS) -std=c99 -Wall -Wextra -Werror -pedantic -O2 -ffunction-sections -fdata-sections $(ROBOFISH_CFLAGS)
# header dependencies (robofish.h, the CasADi header): -MMD writes build-*/X.d, -MP adds phony targets
DEPFLAGS := -MMD -MP
LDFLAGS := $(ROBOFISH_M4F_FLAGS) -T $(ROBOFISH_FW_LDSCRIPT) --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections
BUILD := build-$(PRECISION)
OBJS := $(BUILD)/main.o $(BUILD)/startup.o $(BUILD)/robofish.o $(BUILD)/robofish_gen.o

all: $(BUILD)/robofish_example.elf

$(BUILD)/robofish_example.elf: $(OBJS)
	$(CC) $(LDFLAGS) $^ $(ROBOFISH_LDLIBS) -o $@
	$(SIZE) $@

$(BUILD)/main.o: main.c | $(BUILD)
	$(CC) $(CFLAGS) $(DEPFLAGS) -c $< -o $@
$(BUILD)/startup.o: $(ROBOFISH_FW_STARTUP) | $(BUILD)
	$(CC) $(CFLAGS) $(DEPFLAGS) -c $< -o $@
$(BUILD)/robofish.o: $(ROBOFISH_API_SRC) | $(BUILD)
	$(CC) $(CFLAGS) $(DEPFLAGS) -c $< -o $@
$(BUILD)/robofish_gen.o: $(ROBOFISH_GEN_SRC) | $(BUILD)
	$(CC) $(CFLAGS) $(DEPFLAGS) -c $< -o $@
$(BUILD):
	mkdir -p $@

run: $(BUILD)/robofish_example.elf
	qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
	  -semihosting-config enable=on,target=native -kernel $<

clean:
	rm -rf build-float32 build-double

.PHONY: all run clean

-include $(OBJS:.o=.d)
