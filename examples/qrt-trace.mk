# SPDX-License-Identifier: MIT
# qrt-trace, the distribution ray tracer (docs/tracer.md): built like every
# examples/NAME/ program, plus libpng, threads and the built-in scenes,
# which are compiled in from examples/qrt-trace/scenes/*.scene.
TRACE_DIR := examples/qrt-trace
TRACE_SCENE_NAMES := aa soft dof motion glossy all
TRACE_SCENES := $(patsubst %,$(TRACE_DIR)/scenes/%.scene,$(TRACE_SCENE_NAMES))
TRACE_GEN := $(B)/gen/qrt-trace/builtin_scenes.c
TRACE_GEN_OBJ := $(B)/tobj/gen/qrt-trace/builtin_scenes.o
TRACE_BIN := $(B)/qrt-trace$(EXE)

# libpng for -m32 comes from the i386 package; gnuplot draws the study.
DEB_PACKAGES += libpng-dev libpng-dev:i386 gnuplot-nox

ifeq ($(OS_KIND),windows)
# No libpng for mingw in Debian: that build writes PFM, and says so when
# asked for a PNG. Threads are Windows threads (thread.c).
TRACE_PNG_CFLAGS := -DTRACE_NO_PNG
TRACE_LIBS :=
else
TRACE_PNG_CFLAGS := $(shell pkg-config --cflags libpng 2>/dev/null)
TRACE_LIBS := $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng16 -lz) -pthread
endif

$(TRACE_GEN): $(TRACE_SCENES) $(TRACE_DIR)/scenes/embed.sh
	@mkdir -p $(@D)
	sh $(TRACE_DIR)/scenes/embed.sh $(TRACE_SCENES) > $@.tmp && mv $@.tmp $@

$(TRACE_GEN_OBJ): $(TRACE_GEN)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOL_CFLAGS) $(CFLAGS) -I$(TRACE_DIR) -c $< -o $@

$(TRACE_BIN): $(TRACE_GEN_OBJ)
$(TRACE_BIN): TOOL_LIBS += $(TRACE_LIBS)
$(B)/tobj/$(TRACE_DIR)/image.o: TOOL_CFLAGS += $(TRACE_PNG_CFLAGS)

# ---- tests (make check) -------------------------------------------------------
# tests/trace/test_trace.c links the tracer's objects (all but main.c).
TRACE_OBJS := $(patsubst %.c,$(B)/tobj/%.o,$(filter-out $(TRACE_DIR)/main.c,\
	$(wildcard $(TRACE_DIR)/*.c))) $(TRACE_GEN_OBJ)
TRACE_TEST := $(B)/tests/trace/test_trace$(EXE)

$(TRACE_TEST): $(B)/tobj/tests/trace/test_trace.o $(TRACE_OBJS) $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -o $@ $(filter %.o,$^) $(B)/libqrt.a $(TEST_LIBS) \
	  $(TRACE_LIBS) -lm

.PHONY: check-trace
check-trace: $(TRACE_TEST) $(TRACE_BIN)
	$(TEST_WRAPPER) ./$(TRACE_TEST)
	@TRACE="$(TEST_WRAPPER) ./$(TRACE_BIN)" B=$(B) sh tests/trace/cli.sh
CHECK_EXTRA += check-trace

# ---- references and the study (docs/tracer.md) ----------------------------------
#   make tracer-refs    each built-in scene at TRACER_SIZE, independent
#                       sampling at TRACER_REF_SPP, with its standard error
#                       (kept in $(B)/tracer/ref/, out of git; rerun only when
#                       missing)
#   make tracer-study   the sweep spp = 1 .. TRACER_MAX_SPP over every
#                       technique and scene, then tables and plots into docs/
#   make tracer-report  only the tables and plots, from the last sweep
# The defaults took about 15 minutes of CPU here (8 of them the references,
# run on TRACER_JOBS threads); 40 minutes of wall time on 2 shared cores.
TRACER_SIZE ?= 64x64
TRACER_REF_SPP ?= 65536
TRACER_MAX_SPP ?= 1024
TRACER_JOBS ?= 2
TRACER_DOCS ?= docs
TRACER_ENV = TRACE=./$(TRACE_BIN) OUT=$(B)/tracer SIZE=$(TRACER_SIZE) \
	REF_SPP=$(TRACER_REF_SPP) MAX_SPP=$(TRACER_MAX_SPP) REF_JOBS=$(TRACER_JOBS) \
	DOCS=$(TRACER_DOCS) STUDY_CMD="make tracer-study TRACER_SIZE=$(TRACER_SIZE) \
	TRACER_REF_SPP=$(TRACER_REF_SPP) TRACER_MAX_SPP=$(TRACER_MAX_SPP)"

.PHONY: tracer-refs tracer-study tracer-report
tracer-refs: $(TRACE_BIN)
	@$(TRACER_ENV) nice sh $(TRACE_DIR)/study.sh refs
tracer-study: tracer-refs
	@$(TRACER_ENV) nice sh $(TRACE_DIR)/study.sh sweep
	@$(TRACER_ENV) sh $(TRACE_DIR)/study.sh report
tracer-report:
	@$(TRACER_ENV) sh $(TRACE_DIR)/study.sh report
