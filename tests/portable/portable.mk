# SPDX-License-Identifier: MIT
# tests/portable/: the portable check runner (no cmocka, only printf).
# Built and run on the host by `make check` (every variant: clang, -m32,
# sanitizers), under Wine by `make win`, under qemu by `make firmware`.
# See docs/cross.md. Adding a module = tests/portable/kat_NAME.c plus one
# line in the PRT_MODULES list of tests/portable/runner.c.

PORTABLE_SRCS := $(sort $(wildcard tests/portable/*.c))
PORTABLE_OBJS := $(patsubst %.c,$(B)/tobj/%.o,$(PORTABLE_SRCS))
PORTABLE_BIN  := $(B)/portable/qrt-portable$(EXE)
# Runs the binary: wine for the Windows build, else TEST_WRAPPER (e.g.
# qemu-i386 for -m32 on a kernel without i386 support; see tests/m32/m32.mk).
PORTABLE_WRAPPER ?= $(TEST_WRAPPER)

CHECK_EXTRA += portable-check

$(PORTABLE_BIN): $(PORTABLE_OBJS) $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -o $@ $(PORTABLE_OBJS) $(B)/libqrt.a $(PLATFORM_LIBS) -lm

# Passes only if the runner exits 0 AND its last line says "N passed, 0
# failed" with N > 0 (a runner that dies early prints no such line).
.PHONY: portable-check
portable-check: $(PORTABLE_BIN)
	@for f in tests/portable/kat_*.c; do \
	  m=$$(basename $$f .c | sed 's/^kat_//'); \
	  grep -q "X($$m)" tests/portable/runner.c || \
	    { echo "portable: $$f is not registered in runner.c's PRT_MODULES"; exit 1; }; \
	done
	@$(PORTABLE_WRAPPER) ./$(PORTABLE_BIN) > $(PORTABLE_BIN).log 2>&1; rc=$$?; \
	tr -d '\r' < $(PORTABLE_BIN).log | tee $(PORTABLE_BIN).txt; \
	sh tests/portable/verdict.sh $(PORTABLE_BIN).txt $$rc
