# SPDX-License-Identifier: MIT
# make battery: statistical test suites (long; not part of check or CI).
# tests/battery/run.sh does the running; this builds the TestU01 harness
# when TestU01 is installed (Debian non-free libtestu01-0-dev). TestU01 is
# optional, so it is not in DEB_PACKAGES (that would need non-free enabled).
TESTU01_INC ?= /usr/include/testu01
ifneq ($(wildcard $(TESTU01_INC)/bbattery.h),)
TESTU01_HARNESS := $(B)/battery/testu01_mwc$(EXE)
battery: $(TESTU01_HARNESS)
endif

# TestU01's headers are not -pedantic clean, so the harness gets the warning
# flags without -Werror/-pedantic.
$(B)/battery/testu01_mwc$(EXE): tests/battery/testu01_mwc.c $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -std=c99 -Wall -Wextra -D_POSIX_C_SOURCE=200809L $(ARCH) \
	  $(CFLAGS) -Ilib -I$(TESTU01_INC) -o $@ $< $(B)/libqrt.a \
	  -ltestu01 -ltestu01probdist -ltestu01mylib -lm
