# SPDX-License-Identifier: MIT
# libFuzzer harnesses (tests/fuzz/fuzz_NAME.c), built with clang's
# -fsanitize=fuzzer,address,undefined against a library compiled with the
# same sanitizers (and fuzzer coverage) in $(FUZZ_B). See docs/fuzzing.md.
#
#   make fuzz                      every harness FUZZ_SECONDS (default 10) s
#   make fuzz FUZZ_SECONDS=600 FUZZ_ONLY=points
#
# Each harness reads its committed seeds, tests/fuzz/corpus/NAME/, and
# writes what it finds to $(FUZZ_B)/corpus/NAME/ (out of git; copy what is
# worth keeping back by hand). A harness that needs sources
# beyond lib/ lists them in FUZZ_EXTRA_NAME (see fuzz_points below): the
# tracer's scene parser gets tests/fuzz/fuzz_scene.c and one such line.
DEB_PACKAGES += clang libclang-rt-14-dev

FUZZ_CC      ?= clang
FUZZ_B       ?= build/fuzz
FUZZ_SECONDS ?= 10
FUZZ_ONLY    ?=
FUZZ_SAN     := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
FUZZ_CFLAGS  := -std=c99 -Wall -Wextra -Werror -O1 -g -Ilib -Itests -Iexamples $(FUZZ_SAN)

FUZZ_NAMES := $(patsubst tests/fuzz/fuzz_%.c,%,$(sort $(wildcard tests/fuzz/fuzz_*.c)))
FUZZ_BINS  := $(addprefix $(FUZZ_B)/fuzz_,$(FUZZ_NAMES))
FUZZ_RUN   := $(if $(FUZZ_ONLY),$(FUZZ_ONLY),$(FUZZ_NAMES))
# the core only (no platform backends): harnesses need no devices
FUZZ_LIB_OBJS := $(patsubst %.c,$(FUZZ_B)/obj/%.o,$(LIB_SRCS))

FUZZ_EXTRA_points := examples/qrt/points_in.c

$(FUZZ_B)/obj/%.o: %.c
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -D_POSIX_C_SOURCE=200809L -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_B)/libqrt-fuzz.a: $(FUZZ_LIB_OBJS)
	rm -f $@
	$(AR) rcs $@ $^

define fuzz_rule
$(FUZZ_B)/fuzz_$(1): tests/fuzz/fuzz_$(1).c $(patsubst %.c,$(FUZZ_B)/obj/%.o,$(FUZZ_EXTRA_$(1))) $(FUZZ_B)/libqrt-fuzz.a
	$$(FUZZ_CC) $$(FUZZ_CFLAGS) -D_POSIX_C_SOURCE=200809L -fsanitize=fuzzer -o $$@ $$(filter %.c %.o,$$^) $(FUZZ_B)/libqrt-fuzz.a -lm
endef
$(foreach f,$(FUZZ_NAMES),$(eval $(call fuzz_rule,$(f))))

.PHONY: fuzz fuzz-build fuzz-seeds
fuzz-build: $(FUZZ_BINS)

# Replays the committed seeds only (fast: a regression check, no search).
fuzz-seeds: fuzz-build
	@for f in $(FUZZ_RUN); do \
	  echo "== fuzz_$$f: seeds"; \
	  $(FUZZ_B)/fuzz_$$f -runs=0 tests/fuzz/corpus/$$f 2>&1 | tail -2 || exit 1; \
	done

fuzz: fuzz-build
	@for f in $(FUZZ_RUN); do \
	  mkdir -p $(FUZZ_B)/corpus/$$f $(FUZZ_B)/artifacts; \
	  echo "== fuzz_$$f: $(FUZZ_SECONDS) s"; \
	  $(FUZZ_B)/fuzz_$$f -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -timeout=10 \
	    -close_fd_mask=3 -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_B)/artifacts/$$f- \
	    $(FUZZ_B)/corpus/$$f tests/fuzz/corpus/$$f > $(FUZZ_B)/fuzz_$$f.log 2>&1; \
	  rc=$$?; grep -E "^stat::number_of_executed_units|^stat::peak_rss|Done [0-9]+ runs" $(FUZZ_B)/fuzz_$$f.log; \
	  if [ $$rc -ne 0 ]; then tail -40 $(FUZZ_B)/fuzz_$$f.log; echo "fuzz_$$f: FAILED (log $(FUZZ_B)/fuzz_$$f.log)"; exit 1; fi; \
	done; echo "fuzz: $(words $(FUZZ_RUN)) harness(es), no finding"
