# SPDX-License-Identifier: MIT
# qrt - one GNU Makefile for the library, the tools, the tests and the
# cross builds. `make help` lists the targets.
#
# Build variants go to their own directory, so they never mix objects:
#   make check                          host build in build/
#   make check CC=clang B=build/clang
#   make check ARCH=-m32 B=build/m32
#   make check SAN=address,undefined B=build/san

VERSION := 0.1.0

PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
LIBDIR     ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
MANDIR     ?= $(PREFIX)/share/man
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
DESTDIR    ?=

B        ?= build
CFLAGS   ?= -O2 -g
CPPFLAGS ?=
LDFLAGS  ?=
ARCH     ?=
SAN      ?=
PYTHON   ?= python3

# Flags the project insists on; CFLAGS stays the user's.
QRT_WARN   := -std=c99 -Wall -Wextra -Werror -pedantic
QRT_CFLAGS := $(QRT_WARN) -Ilib -fvisibility=hidden $(ARCH)
QRT_LDFLAGS := $(ARCH)
ifneq ($(SAN),)
QRT_CFLAGS  += -fsanitize=$(SAN) -fno-omit-frame-pointer -fno-sanitize-recover=all
QRT_LDFLAGS += -fsanitize=$(SAN)
endif
# Tools and tests are hosted programs; they may use POSIX.
TOOL_CFLAGS := $(QRT_CFLAGS) -D_POSIX_C_SOURCE=200809L

MACHINE := $(shell $(CC) $(ARCH) -dumpmachine 2>/dev/null)
# No compiler, no target: say so rather than guess (an empty MACHINE would
# quietly build a non-x86 backend set). `make deps` alone needs none, and
# `make deps X` re-reads this file after installing one (see "deps first").
ifeq ($(MACHINE),)
ifeq ($(filter deps clean help,$(MAKECMDGOALS)),)
$(error '$(CC) -dumpmachine' printed nothing: is a C compiler installed? 'make deps' installs one)
endif
endif
ifneq (,$(findstring mingw,$(MACHINE)))
OS_KIND := windows
EXE := .exe
SHARED :=
else
OS_KIND := linux
EXE :=
SHARED := $(B)/libqrt.so
endif

.DEFAULT_GOAL := all

# ---- sources -------------------------------------------------------------
LIB_SRCS := $(sort $(wildcard lib/*.c lib/*/*.c))
# platform/platform.mk chooses the backend files for $(OS_KIND) and sets
# PLATFORM_SRCS, PLATFORM_LIBS (and PLATFORM_PC_PRIVATE for qrt.pc).
PLATFORM_SRCS :=
PLATFORM_LIBS :=
PLATFORM_CFLAGS :=
PLATFORM_PC_PRIVATE :=
TEST_EXTRA_LIBS :=
TOOL_LIBS :=
NOT_TOOLS :=
CHECK_EXTRA :=
BENCH_EXTRA :=
# Each area keeps its own make fragment (NAME.mk): platform backends, cross
# builds, batteries. Fragments add to the variables above and to
# DEB_PACKAGES, and may define targets of their own.
FRAGMENTS := $(sort $(wildcard platform/*.mk lib/*.mk tests/*.mk tests/*/*.mk examples/*.mk))

# ---- Debian packages (make deps) -------------------------------------------
DEB_PACKAGES := build-essential pkg-config python3 libcmocka-dev clang \
	gcc-multilib libcmocka-dev:i386 \
	gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm \
	gcc-mingw-w64-x86-64 wine wine64 \
	dieharder

include $(FRAGMENTS)

LIB_OBJS := $(patsubst %.c,$(B)/obj/%.o,$(LIB_SRCS) $(PLATFORM_SRCS))
PIC_OBJS := $(patsubst %.c,$(B)/pic/%.o,$(LIB_SRCS) $(PLATFORM_SRCS))

# Every directory examples/NAME/ is one program, built from its .c files,
# plus examples/common/*.c, which every program links (common/tool.h);
# folders of code only some programs share are left out by their fragment
# (NOT_TOOLS), which adds their objects as prerequisites.
TOOLS := $(filter-out common $(NOT_TOOLS),$(notdir $(patsubst %/,%,$(sort $(dir $(wildcard examples/*/*.c))))))
TOOL_COMMON_OBJS := $(patsubst %.c,$(B)/tobj/%.o,$(wildcard examples/common/*.c))
TOOL_BINS := $(addprefix $(B)/,$(addsuffix $(EXE),$(TOOLS)))
# Installed tools (the others are experiments run from the tree).
INSTALL_TOOLS := qrt $(filter qrt-selftest,$(TOOLS))

TEST_SRCS := $(sort $(wildcard tests/test_*.c))
TEST_BINS := $(patsubst tests/%.c,$(B)/tests/%$(EXE),$(TEST_SRCS))
TEST_COMMON := $(sort $(wildcard tests/common/*.c))
TEST_LIBS := -lcmocka

BENCH_SRCS := $(sort $(wildcard tests/bench/bench_*.c))
BENCH_BINS := $(patsubst tests/bench/%.c,$(B)/bench/%$(EXE),$(BENCH_SRCS))

MANPAGES := $(sort $(wildcard docs/man/*.1))


.PHONY: all lib tools check test bench battery install uninstall deps demo \
	firmware win clean help vectors

all: lib tools $(B)/qrt.pc

lib: $(B)/libqrt.a $(SHARED)

tools: $(TOOL_BINS)

help:
	@echo "targets: all check bench battery install uninstall deps demo firmware win vectors clean"
	@echo "variables: CC ARCH SAN B CFLAGS PREFIX DESTDIR LIBDIR INCLUDEDIR"

# ---- compile --------------------------------------------------------------
$(B)/obj/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(QRT_CFLAGS) $(PLATFORM_CFLAGS) $(CFLAGS) -MMD -MP -c $< -o $@

$(B)/pic/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(QRT_CFLAGS) $(PLATFORM_CFLAGS) $(CFLAGS) -fPIC -MMD -MP -c $< -o $@

$(B)/libqrt.a: $(LIB_OBJS)
	@mkdir -p $(@D)
	rm -f $@
	$(AR) rcs $@ $^

$(B)/libqrt.so: $(PIC_OBJS)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -shared -Wl,-soname,libqrt.so.0 -Wl,--no-undefined -o $@ $^ $(PLATFORM_LIBS) -lm

# Tools: examples/NAME/*.c -> $(B)/NAME
define tool_rule
$(B)/$(1)$(EXE): $(patsubst %.c,$(B)/tobj/%.o,$(wildcard examples/$(1)/*.c)) $(TOOL_COMMON_OBJS) $(B)/libqrt.a
	$$(CC) $$(QRT_LDFLAGS) $$(LDFLAGS) -o $$@ $$(filter %.o,$$^) $(B)/libqrt.a $$(PLATFORM_LIBS) $$(TOOL_LIBS) -lm
endef
$(foreach t,$(TOOLS),$(eval $(call tool_rule,$(t))))

$(B)/tobj/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOL_CFLAGS) $(CFLAGS) -Iexamples -Itests -MMD -MP -c $< -o $@

# Tests: tests/test_NAME.c (+ tests/common/*.c, + any objects a fragment
# adds as prerequisites) -> $(B)/tests/test_NAME
TEST_COMMON_OBJS := $(patsubst %.c,$(B)/tobj/%.o,$(TEST_COMMON))
$(B)/tests/%$(EXE): $(B)/tobj/tests/%.o $(TEST_COMMON_OBJS) $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -o $@ $(filter %.o,$^) $(B)/libqrt.a $(TEST_LIBS) $(TEST_EXTRA_LIBS) $(PLATFORM_LIBS) -lm

$(B)/bench/%$(EXE): $(B)/tobj/tests/bench/%.o $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -o $@ $< $(B)/libqrt.a $(PLATFORM_LIBS) -lm

# Regenerated on every run but rewritten only when it changes, so a new
# PREFIX or LIBDIR on the command line always reaches the installed file.
$(B)/qrt.pc: lib/qrt.pc.in FORCE
	@mkdir -p $(@D)
	@sed -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(LIBDIR)|' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|' -e 's|@VERSION@|$(VERSION)|' \
	    -e 's|@LIBS_PRIVATE@|$(PLATFORM_PC_PRIVATE)|' $< > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; echo "wrote $@"; fi

.PHONY: FORCE
FORCE:

# ---- check ------------------------------------------------------------------
# Runs every test binary even after a failure, then fails if any failed.
check: $(TEST_BINS) tools
	@fail=0; for t in $(TEST_BINS); do \
	  echo "== $$t"; \
	  $(TEST_WRAPPER) ./$$t || { echo "FAILED: $$t"; fail=1; }; \
	done; \
	for c in $(CHECK_EXTRA); do \
	  echo "== $$c"; $(MAKE) --no-print-directory $$c || { echo "FAILED: $$c"; fail=1; }; \
	done; \
	if [ -z "$(NO_VECTOR_CHECK)" ]; then \
	  echo "== test vectors regenerate identically"; \
	  $(MAKE) --no-print-directory vectors-check || fail=1; \
	fi; \
	if [ $$fail -ne 0 ]; then echo "make check: FAILURES"; exit 1; fi; \
	echo "make check: all test programs passed"

test: check

# The vectors in tests/vectors/ come from independent Python big-integer
# scripts; this regenerates them and fails if anything differs.
VECTOR_SCRIPTS := $(sort $(wildcard tests/vectors/*.py))
.PHONY: vectors-check
vectors-check:
	@for s in $(VECTOR_SCRIPTS); do \
	  $(PYTHON) $$s --check || exit 1; \
	done; echo "vectors: $(words $(VECTOR_SCRIPTS)) script(s) agree"

vectors:
	@for s in $(VECTOR_SCRIPTS); do $(PYTHON) $$s --write || exit 1; done

# ---- bench ------------------------------------------------------------------
bench: $(BENCH_BINS)
	@mkdir -p $(B)/bench
	@for b in $(BENCH_BINS); do \
	  echo "== $$b"; ./$$b | tee $$b.txt || exit 1; \
	done
	@for x in $(BENCH_EXTRA); do $(MAKE) --no-print-directory $$x || exit 1; done

# ---- battery (statistical test suites; long, not part of check) ------------
battery: tools
	@B=$(B) sh tests/battery/run.sh

# ---- demo -------------------------------------------------------------------
demo: all
	@B=$(B) sh examples/demo.sh

# ---- install ----------------------------------------------------------------
install: all
	install -d $(DESTDIR)$(INCLUDEDIR)/qrt $(DESTDIR)$(LIBDIR) \
	  $(DESTDIR)$(PKGCONFIGDIR) $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1
	install -m 644 lib/qrt/*.h $(DESTDIR)$(INCLUDEDIR)/qrt/
	install -m 644 $(B)/libqrt.a $(DESTDIR)$(LIBDIR)/
ifneq ($(SHARED),)
	install -m 755 $(B)/libqrt.so $(DESTDIR)$(LIBDIR)/libqrt.so.$(VERSION)
	ln -sf libqrt.so.$(VERSION) $(DESTDIR)$(LIBDIR)/libqrt.so.0
	ln -sf libqrt.so.0 $(DESTDIR)$(LIBDIR)/libqrt.so
endif
	install -m 644 $(B)/qrt.pc $(DESTDIR)$(PKGCONFIGDIR)/
	for t in $(INSTALL_TOOLS); do install -m 755 $(B)/$$t$(EXE) $(DESTDIR)$(BINDIR)/; done
	for m in $(MANPAGES); do install -m 644 $$m $(DESTDIR)$(MANDIR)/man1/; done

uninstall:
	rm -rf $(DESTDIR)$(INCLUDEDIR)/qrt
	rm -f $(DESTDIR)$(LIBDIR)/libqrt.a $(DESTDIR)$(LIBDIR)/libqrt.so* \
	  $(DESTDIR)$(PKGCONFIGDIR)/qrt.pc
	for t in $(INSTALL_TOOLS); do rm -f $(DESTDIR)$(BINDIR)/$$t$(EXE); done
	for m in $(MANPAGES); do rm -f $(DESTDIR)$(MANDIR)/man1/$$(basename $$m); done

# ---- deps: Debian packages ----------------------------------------------------
# Idempotent: installs only what is missing; apt-get update runs first when
# anything is. Uses sudo when not root.
deps:
	@sh tests/deps.sh $(sort $(DEB_PACKAGES))

# deps first: this file reads installed state while it is parsed ($(CC)
# -dumpmachine above, pkg-config in platform/platform.mk, the -m32 probe in
# tests/m32/m32.mk), before any recipe runs. So `make deps demo` on a bare
# machine installs the packages as the remaking of an included makefile;
# GNU make then re-reads every makefile (MAKE_RESTARTS is set, and not passed
# to sub-makes) and builds the other goals with what is installed now. The
# deps goal itself then runs again and finds nothing missing.
ifneq ($(filter deps,$(MAKECMDGOALS)),)
ifneq ($(filter-out deps,$(MAKECMDGOALS)),)
ifeq ($(MAKE_RESTARTS),)
include $(B)/.deps-installed.mk
$(B)/.deps-installed.mk: FORCE
	@sh tests/deps.sh $(sort $(DEB_PACKAGES))
	@mkdir -p $(@D) && echo '# make deps ran; make re-reads its makefiles after this' > $@
endif
endif
endif

clean:
	rm -rf build

.SECONDARY:

-include $(shell find $(B) -name '*.d' 2>/dev/null)
