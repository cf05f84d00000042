# SPDX-License-Identifier: MIT
# tests/entropy.mk - checks of the entropy sources that are not plain cmocka
# binaries: the SciPy cross-check of the health-test cutoffs and the
# umockdev end-to-end USB/HID tests.

SYS_PYTHON ?= /usr/bin/python3

CHECK_EXTRA += entropy-cutoffs

$(B)/scipy/health_table$(EXE): $(B)/tobj/tests/scipy/health_table.o $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -o $@ $< $(B)/libqrt.a $(PLATFORM_LIBS) -lm

.PHONY: entropy-cutoffs
entropy-cutoffs: $(B)/scipy/health_table$(EXE)
	$(TEST_WRAPPER) ./$(B)/scipy/health_table$(EXE) | $(SYS_PYTHON) tests/scipy/health_cutoffs.py --check-header

# umockdev: the real libusb and hidapi against devices described in
# tests/umockdev/ (no hardware needed). One umockdev-run per scenario.
UMOCKDEV_RUN ?= umockdev-run
# Under SAN=address the umockdev preload library comes before the ASan
# runtime in the load order; ASan only warns about that order, so turn the
# check off (the tests still run fully instrumented).
UMOCKDEV_ENV := $(if $(findstring address,$(SAN)),ASAN_OPTIONS=verify_asan_link_order=0)
UMD := tests/umockdev
USB_SCENARIOS := usb-ok usb-unplug usb-stall usb-stuck usb-cooked
HID_SCENARIOS := hid-ok hid-stop hid-bad
CHECK_EXTRA += entropy-umockdev

.PHONY: entropy-umockdev
ifneq (,$(filter -m32,$(ARCH)))
# umockdev's LD_PRELOAD library is built for the host (x86-64) only, and the
# -m32 tests run under qemu-i386, which a preload cannot follow.
entropy-umockdev:
	@echo "entropy-umockdev: skipped for ARCH=-m32 (umockdev preload is 64-bit only)"
else
entropy-umockdev: $(B)/tests/test_usb$(EXE) $(B)/tests/test_hid$(EXE)
	@$(PYTHON) $(UMD)/make_recordings.py --check
	@for sc in $(USB_SCENARIOS); do \
	  echo "-- umockdev $$sc"; \
	  QRT_UMOCKDEV_SCENARIO=$$sc $(UMOCKDEV_ENV) $(UMOCKDEV_RUN) --device $(UMD)/chaoskey.umockdev \
	    --ioctl /dev/bus/usb/001/002=$(UMD)/$$sc.ioctl -- ./$(B)/tests/test_usb$(EXE) || exit 1; \
	done
	@echo "-- umockdev usb-absent"; \
	QRT_UMOCKDEV_SCENARIO=usb-absent $(UMOCKDEV_ENV) $(UMOCKDEV_RUN) --device $(UMD)/hid-rng.umockdev \
	  -- ./$(B)/tests/test_usb$(EXE)
	@for sc in $(HID_SCENARIOS); do \
	  echo "-- umockdev $$sc"; \
	  QRT_UMOCKDEV_SCENARIO=$$sc $(UMOCKDEV_ENV) $(UMOCKDEV_RUN) --device $(UMD)/hid-rng.umockdev \
	    --ioctl /dev/hidraw0=$(UMD)/hid-rng.ioctl --script /dev/hidraw0=$(UMD)/$$sc.script \
	    -- ./$(B)/tests/test_hid$(EXE) || exit 1; \
	done
endif

# The Windows backends' test (tests/win/test_entropy_win.c) runs in `make win`
# (tests/win/win.mk); `make entropy-win-test` is kept as a name for it.
.PHONY: entropy-win-test
entropy-win-test: win

CHECK_EXTRA += entropy-cli
.PHONY: entropy-cli
entropy-cli: $(B)/qrt$(EXE)
	@TEST_WRAPPER="$(TEST_WRAPPER)" sh tests/entropy_cli.sh ./$(B)/qrt$(EXE)

# What each source's claim rests on: 10^6-sample assessments of every
# present source (about 80 minutes here: the sleep-jitter source gives ~700
# samples/s). Writes the markdown table of docs/entropy.md, "Claims".
# CLAIM_REPS runs of the fast sources, CLAIM_SLOW_REPS of hwrng and jitter.
CLAIM_REPS ?= 10
CLAIM_SLOW_REPS ?= 1
.PHONY: entropy-claims
entropy-claims: $(B)/qrt-selftest$(EXE)
	@sh tests/entropy_claims.sh $(B) $(SYS_PYTHON) $(CLAIM_REPS) $(CLAIM_SLOW_REPS) | tee $(B)/entropy-claims.md
