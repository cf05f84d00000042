# SPDX-License-Identifier: MIT
# The talk's two rendering experiments (docs/experiments.md):
#   make experiments        256x256; tables in $(B)/experiments/*.txt,
#                           images in $(B)/experiments/*.pgm
#   make experiments-small  32x32, no images: every row, a timed run of a few,
#                           and the rows that cannot reach 256 samples per
#                           pixel saying so (a smoke run in make check)
#   make plots              the figures of docs/experiments.md and
#                           docs/samplers.md, PNG in docs/img/ (gnuplot, libpng)
# The zone plate runs twice: at 2x Nyquist (the scale whose random-sampling
# RMS matches the talk's, with timing and images) and at 1x Nyquist (the
# scale chosen before looking, errors only). The fan runs as the talk's
# (derived in docs/experiments.md), as the first version's smaller fan, and
# turning 1 degree, where an edge moves about a pixel in the shutter and the
# spatial map matters.
EXP_OUT := $(B)/experiments
EXP_BINS := $(B)/zoneplate$(EXE) $(B)/spinfan$(EXE)

# examples/scenes/ is the code both programs and tests/test_experiments.c
# share (scenes, references, per-pixel samplers, measures, tables): not a
# program.
NOT_TOOLS += scenes
SCENE_OBJS := $(patsubst %.c,$(B)/tobj/%.o,$(sort $(wildcard examples/scenes/*.c)))
$(EXP_BINS) $(B)/tests/test_experiments$(EXE): $(SCENE_OBJS)
# the scene code reports through examples/common/tool.c, which the programs
# link anyway and the test needs as well
$(B)/tests/test_experiments$(EXE): $(patsubst %.c,$(B)/tobj/%.o,$(wildcard examples/common/*.c))

.PHONY: experiments experiments-small
experiments: $(EXP_BINS)
	@mkdir -p $(EXP_OUT)
	./$(B)/zoneplate$(EXE) --nyq 2 --out $(EXP_OUT) > $(EXP_OUT)/zoneplate.txt
	@cat $(EXP_OUT)/zoneplate.txt
	./$(B)/zoneplate$(EXE) --nyq 1 --no-timing --no-images > $(EXP_OUT)/zoneplate_nyq1.txt
	@cat $(EXP_OUT)/zoneplate_nyq1.txt
	./$(B)/spinfan$(EXE) --out $(EXP_OUT) > $(EXP_OUT)/spinfan.txt
	@cat $(EXP_OUT)/spinfan.txt
	./$(B)/spinfan$(EXE) --fan small --no-timing --no-images > $(EXP_OUT)/spinfan_small.txt
	@cat $(EXP_OUT)/spinfan_small.txt
	./$(B)/spinfan$(EXE) --turn 1 --no-timing --out $(EXP_OUT)/slow > $(EXP_OUT)/spinfan_turn1.txt
	@cat $(EXP_OUT)/spinfan_turn1.txt

# Every row of both programs at 32x32 without timing (the tables at 64x64
# are pinned by tests/test_experiments.c), the timed path on a few rows, and
# a count one row cannot reach. Under qemu-i386 (-m32) x87 arithmetic is
# emulated, so this stays small.
experiments-small: $(EXP_BINS)
	$(TEST_WRAPPER) ./$(B)/zoneplate$(EXE) --size 32 --nyq 2 --no-timing --no-images
	$(TEST_WRAPPER) ./$(B)/spinfan$(EXE) --size 32 --no-timing --no-images
	$(TEST_WRAPPER) ./$(B)/zoneplate$(EXE) --size 32 --nyq 2 --reps 1 --no-images --rows random,jittered,optimized
	$(TEST_WRAPPER) ./$(B)/spinfan$(EXE) --size 32 --reps 1 --no-images --rows random-time,qs-hilbert
	@out=$$($(TEST_WRAPPER) ./$(B)/zoneplate$(EXE) --size 8 --spp 256 --no-timing --no-images \
	    --rows random,poisson-torus,jittered,optimized) || { echo "zoneplate --spp 256 failed"; exit 1; }; \
	  echo "$$out" | grep -q "^poisson-torus  *cannot reach 256 points" && \
	  echo "$$out" | grep -q "^optimized  *[0-9]" && echo "$$out" | grep -q "^jittered  *[0-9]" || \
	  { echo "$$out"; echo "zoneplate --spp 256: a row that cannot reach the count must say so and the others run"; exit 1; }; \
	  echo "zoneplate --spp 256: poisson-torus says it cannot reach 256 points, the others run"

CHECK_EXTRA += experiments-small
BENCH_EXTRA += experiments

# make plots: the figures (PNG in docs/img/; examples/plots/plots.sh says
# what each is made from). pgm2png is built here, with libpng, only for the
# plots, so that no other build needs libpng.
NOT_TOOLS += plots
.PHONY: plots
$(B)/plots/pgm2png$(EXE): examples/plots/pgm2png.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOL_CFLAGS) $(CFLAGS) $$(pkg-config --cflags libpng) -o $@ $< $$(pkg-config --libs libpng)
plots: $(EXP_BINS) $(B)/qrt$(EXE) $(B)/plots/pgm2png$(EXE)
	@B=$(B) sh examples/plots/plots.sh
DEB_PACKAGES += gnuplot-nox libpng-dev

# The Fresnel known answers of tests/test_experiments.c, re-derived by
# mpmath and SciPy (Debian's python3 has them; the pyenv one on PATH does not).
.PHONY: experiments-scipy-check
experiments-scipy-check:
	@/usr/bin/python3 tests/scipy/experiments_fresnel.py
CHECK_EXTRA += experiments-scipy-check
DEB_PACKAGES += python3-scipy python3-mpmath
