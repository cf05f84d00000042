# SPDX-License-Identifier: MIT
# The talk's two rendering experiments (docs/experiments.md):
#   make experiments        256x256; tables in $(B)/experiments/*.txt,
#                           images in $(B)/experiments/*.pgm
#   make experiments-small  64x64, one timing run, no images (smoke run of
#                           make check, and the demo step)
# The zone plate runs twice: at 2x Nyquist (the scale whose random-sampling
# RMS matches the talk's, with timing and images) and at 1x Nyquist (the
# scale chosen before looking, errors only).
EXP_OUT := $(B)/experiments
EXP_BINS := $(B)/zoneplate$(EXE) $(B)/spinfan$(EXE)

# examples/scenes/ is the code both programs and tests/test_experiments.c
# share (scenes, references, per-pixel samplers, reports): not a program.
NOT_TOOLS += scenes
SCENE_OBJS := $(patsubst %.c,$(B)/tobj/%.o,$(sort $(wildcard examples/scenes/*.c)))
$(EXP_BINS) $(B)/tests/test_experiments$(EXE): $(SCENE_OBJS)

.PHONY: experiments experiments-small
experiments: $(EXP_BINS)
	@mkdir -p $(EXP_OUT)
	./$(B)/zoneplate$(EXE) --nyq 2 --out $(EXP_OUT) > $(EXP_OUT)/zoneplate.txt
	@cat $(EXP_OUT)/zoneplate.txt
	./$(B)/zoneplate$(EXE) --nyq 1 --no-timing --no-images > $(EXP_OUT)/zoneplate_nyq1.txt
	@cat $(EXP_OUT)/zoneplate_nyq1.txt
	./$(B)/spinfan$(EXE) --out $(EXP_OUT) > $(EXP_OUT)/spinfan.txt
	@cat $(EXP_OUT)/spinfan.txt

experiments-small: $(EXP_BINS)
	$(TEST_WRAPPER) ./$(B)/zoneplate$(EXE) --size 64 --reps 1 --no-images
	$(TEST_WRAPPER) ./$(B)/spinfan$(EXE) --size 64 --reps 1 --no-images

CHECK_EXTRA += experiments-small
BENCH_EXTRA += experiments

# The Fresnel known answers of tests/test_experiments.c, re-derived by SciPy
# (Debian's python3 has it; the pyenv one on PATH does not).
.PHONY: experiments-scipy-check
experiments-scipy-check:
	@/usr/bin/python3 tests/scipy/experiments_fresnel.py
CHECK_EXTRA += experiments-scipy-check
DEB_PACKAGES += python3-scipy
