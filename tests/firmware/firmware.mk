# SPDX-License-Identifier: MIT
# make firmware: the core (lib/*.c, lib/*/*.c) cross-built for a Cortex-M3 with
# -ffreestanding, linked with the portable runner (tests/portable/) and run
# under qemu's mps2-an385 board with semihosting. See docs/cross.md.
#
# Per-target settings, in the spirit of BearSSL's conf/*.mk: override any
# of these on the command line, with a build directory of its own (objects
# do not depend on flags), e.g.
#   make firmware FW_CPU=cortex-m4 FW_MACHINE=mps2-an386 FW_B=build/fw-m4

FW_B       ?= build/firmware
FW_CROSS   ?= arm-none-eabi-
FW_CPU     ?= cortex-m3
FW_MACHINE ?= mps2-an385
# mps2-an386 (Cortex-M4) and mps2-an500 (Cortex-M7) share this memory map.
FW_LDSCRIPT ?= tests/firmware/mps2-an385.ld
# Empty: soft float (the M3 has no FPU). E.g. for mps2-an386:
# FW_FLOAT="-mfloat-abi=hard -mfpu=fpv4-sp-d16".
FW_FLOAT   ?=
# qemu runs the whole runner in a few seconds; the limit catches a hang.
FW_TIMEOUT ?= 300
FW_OPT     ?= -Os
# Outputs per path in the bit-identity runs (the hosted default is 10^6).
FW_IDENTITY_N ?= 1000000

FW_CC   := $(FW_CROSS)gcc
FW_AR   := $(FW_CROSS)ar
FW_SIZE := $(FW_CROSS)size
FW_ARCH := -mcpu=$(FW_CPU) -mthumb $(FW_FLOAT)
# The core is freestanding; the runner and start-up use newlib (printf via
# semihosting), so they are compiled hosted.
FW_CORE_CFLAGS := $(QRT_WARN) $(FW_ARCH) -ffreestanding $(FW_OPT) -g -Ilib
FW_TEST_CFLAGS := $(QRT_WARN) $(FW_ARCH) $(FW_OPT) -g -Ilib -Itests \
	-DPRT_IDENTITY_N=$(FW_IDENTITY_N)L
FW_LDFLAGS := $(FW_ARCH) --specs=rdimon.specs -nostartfiles -T $(FW_LDSCRIPT) \
	-Wl,--gc-sections -Wl,-Map,$(FW_B)/qrt-portable.map

FW_CORE_OBJS := $(patsubst lib/%.c,$(FW_B)/core/%.o,$(LIB_SRCS))
FW_PORTABLE_SRCS := $(sort $(wildcard tests/portable/*.c))
FW_TEST_OBJS := $(patsubst tests/%.c,$(FW_B)/tests/%.o,$(FW_PORTABLE_SRCS) tests/firmware/startup.c)
FW_LIB := $(FW_B)/libqrt-fw.a
FW_ELF := $(FW_B)/qrt-portable.elf

$(FW_B)/core/%.o: lib/%.c
	@mkdir -p $(@D)
	$(FW_CC) $(FW_CORE_CFLAGS) -MMD -MP -c $< -o $@

$(FW_B)/tests/%.o: tests/%.c
	@mkdir -p $(@D)
	$(FW_CC) $(FW_TEST_CFLAGS) -MMD -MP -c $< -o $@

$(FW_LIB): $(FW_CORE_OBJS)
	rm -f $@
	$(FW_AR) rcs $@ $^

$(FW_ELF): $(FW_TEST_OBJS) $(FW_LIB) $(FW_LDSCRIPT)
	$(FW_CC) $(FW_LDFLAGS) -o $@ $(FW_TEST_OBJS) $(FW_LIB) -lm

.PHONY: firmware firmware-build firmware-size
firmware-build: $(FW_LIB) $(FW_ELF)

# The core's size: every lib/*.c object as compiled for the target
# (Berkeley format: text includes read-only data such as error strings).
firmware-size: $(FW_LIB)
	@echo "== core size for $(FW_CPU) $(FW_OPT) ($(FW_SIZE) $(FW_CORE_OBJS))"
	@$(FW_SIZE) -t $(FW_CORE_OBJS)
	@$(FW_SIZE) -A $(FW_CORE_OBJS) | awk '$$1 ~ /^\.text/ { t += $$2 } \
	  $$1 ~ /^\.rodata/ { r += $$2 } \
	  END { printf "core: .text %d bytes of code, .rodata %d bytes (strings, tables)\n", t, r }'
	@sh tests/firmware/core-check.sh $(FW_CROSS)nm $(FW_SIZE) \
	  "$$($(FW_CC) $(FW_ARCH) -print-file-name=libm.a)" $(FW_CORE_OBJS)

firmware: firmware-build firmware-size
	@echo "== qemu-system-arm -M $(FW_MACHINE): $(FW_ELF)"
	@timeout $(FW_TIMEOUT) qemu-system-arm -M $(FW_MACHINE) -nographic -monitor none \
	  -semihosting-config enable=on,target=native -kernel $(FW_ELF) \
	  > $(FW_B)/run.log 2>&1; rc=$$?; \
	tr -d '\r' < $(FW_B)/run.log | tee $(FW_B)/run.txt; \
	if [ $$rc -eq 124 ]; then echo "firmware: qemu timed out after $(FW_TIMEOUT) s"; fi; \
	sh tests/portable/verdict.sh $(FW_B)/run.txt $$rc

# Header dependencies of the firmware objects (also when FW_B is outside B).
-include $(wildcard $(FW_B)/core/*.d $(FW_B)/tests/*/*.d)
