# SPDX-License-Identifier: MIT
# make win: the library, the portable runner, the qrt CLI and the ray
# tracer cross-built with mingw-w64 and run under Wine. See docs/cross.md.
#
# The Windows build is the ordinary build run again with the cross compiler
# (make CC=x86_64-w64-mingw32-gcc B=build/win): OS_KIND becomes windows, so
# platform/platform.mk picks the Windows backends into PLATFORM_SRCS, and
# every tests/portable/*.c is in the runner, with nothing to add here.

WIN_B      ?= build/win
WIN_CROSS  ?= x86_64-w64-mingw32-
# Wine wants an absolute prefix; it lives in build/ so make clean removes it.
WIN_PREFIX ?= $(CURDIR)/build/wine
WIN_TIMEOUT ?= 300
# WIN_CLI=0 leaves the qrt CLI out (e.g. if a subcommand needs POSIX);
# WIN_TRACE=0 leaves qrt-trace out.
WIN_CLI    ?= 1
WIN_TRACE  ?= 1
WINE       ?= wine

# Headless and quiet: no X display, no debug channels, and no offer to
# install Mono or Gecko on the first run (which would wait for a click).
WIN_ENV := env -u DISPLAY WINEPREFIX=$(WIN_PREFIX) WINEARCH=win64 WINEDEBUG=-all \
	WINEDLLOVERRIDES="mscoree,mshtml="
WIN_RUN := timeout $(WIN_TIMEOUT) $(WIN_ENV) $(WINE)
WIN_SUBMAKE := $(MAKE) --no-print-directory CC=$(WIN_CROSS)gcc AR=$(WIN_CROSS)ar \
	B=$(WIN_B) ARCH= SAN=
WIN_CLI_CMP := tests/win/cli-compare.sh
WIN_TRACE_CMP := tests/win/trace-compare.sh

# First run: create the prefix non-interactively, then wait for the
# wineserver to write the registry and exit (nothing stays running).
$(WIN_PREFIX)/system.reg:
	@echo "== wineboot -i ($(WIN_PREFIX))"
	@rm -rf $(WIN_PREFIX)
	@timeout $(WIN_TIMEOUT) $(WIN_ENV) wineboot -i > $(CURDIR)/build/wineboot.log 2>&1 || \
	  { echo "win: wineboot failed or timed out:"; cat $(CURDIR)/build/wineboot.log; \
	    rm -rf $(WIN_PREFIX); exit 1; }
	@timeout 60 $(WIN_ENV) wineserver -w
	@test -f $@ || { echo "win: wineboot left no registry in $(WIN_PREFIX)"; exit 1; }

.PHONY: win win-build
win-build:
	$(WIN_SUBMAKE) $(WIN_B)/libqrt.a $(WIN_B)/portable/qrt-portable.exe \
	  $(if $(filter 1,$(WIN_CLI)),$(WIN_B)/qrt.exe) \
	  $(if $(filter 1,$(WIN_TRACE)),$(WIN_B)/qrt-trace.exe)

# The entropy backends' own Windows test: QueryPerformanceCounter around
# Sleep(1), the busy-loop timer, BCryptGenRandom and RDRAND really run
# under Wine, plus fake-clock faults. Prints ok/not ok lines; exit status
# is the number of failures.
WIN_ENTROPY_TEST := $(WIN_B)/test_entropy_win.exe
$(WIN_ENTROPY_TEST): tests/win/test_entropy_win.c win-build
	$(WIN_CROSS)gcc -std=c99 -Wall -Wextra -Werror -pedantic -Ilib -O2 \
	  -o $@ $< $(WIN_B)/libqrt.a -lbcrypt

win: win-build $(WIN_ENTROPY_TEST) $(WIN_PREFIX)/system.reg $(if $(filter 1,$(WIN_CLI)),$(B)/qrt$(EXE)) \
	$(if $(filter 1,$(WIN_TRACE)),$(B)/qrt-trace$(EXE))
	@echo "== wine $(WIN_B)/portable/qrt-portable.exe"
	@fail=0; \
	$(WIN_SUBMAKE) PORTABLE_WRAPPER='$(WIN_RUN)' portable-check || fail=1; \
	echo "== wine $(WIN_ENTROPY_TEST)"; \
	$(WIN_RUN) $(WIN_ENTROPY_TEST) || { echo "win: entropy backends test FAILED"; fail=1; }; \
	if [ "$(WIN_CLI)" = 1 ]; then \
	  echo "== wine $(WIN_B)/qrt.exe against the host's $(B)/qrt$(EXE)"; \
	  sh $(WIN_CLI_CMP) "$(WIN_RUN)" $(WIN_B)/qrt.exe $(B)/qrt$(EXE) $(WIN_B) || fail=1; \
	fi; \
	if [ "$(WIN_TRACE)" = 1 ]; then \
	  echo "== wine $(WIN_B)/qrt-trace.exe against the host's $(B)/qrt-trace$(EXE)"; \
	  sh $(WIN_TRACE_CMP) "$(WIN_RUN)" $(WIN_B)/qrt-trace.exe $(B)/qrt-trace$(EXE) $(WIN_B) || fail=1; \
	fi; \
	timeout 60 $(WIN_ENV) wineserver -w; \
	if [ $$fail -ne 0 ]; then echo "make win: FAILED"; exit 1; fi; \
	echo "make win: passed"
