# SPDX-License-Identifier: MIT
# The -m32 variant (make check ARCH=-m32 B=build/m32) on a machine whose
# kernel cannot execute i386 programs (some VMs are built without, or boot
# with ia32_emulation off: every i386 binary fails with "Exec format
# error"). Then the test programs run under qemu's user-mode emulator,
# and make says so. An explicit TEST_WRAPPER=... always wins; the probe
# runs only when ARCH has -m32.
DEB_PACKAGES += qemu-user

ifneq ($(filter -m32,$(ARCH)),)
ifeq ($(origin TEST_WRAPPER),undefined)
QRT_M32_RUNS := $(shell d=$$(mktemp -d) && \
	printf 'int main(void) { return 0; }\n' > $$d/p.c && \
	$(CC) -m32 $$d/p.c -o $$d/p >/dev/null 2>&1 && \
	{ $$d/p >/dev/null 2>&1 && echo native || echo no; }; rm -rf $$d)
ifeq ($(QRT_M32_RUNS),no)
TEST_WRAPPER := qemu-i386
$(info note: this kernel does not run i386 programs; -m32 tests run under qemu-i386)
endif
endif
endif
