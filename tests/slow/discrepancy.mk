# SPDX-License-Identifier: MIT
# Large-N checks of the O(N^2) edge sweep, the 3D slab sweep and the
# threshold-accepting lower bound (tests/slow/discrepancy_big.c): about two
# minutes, so not part of make check.
.PHONY: check-discrepancy-big
$(B)/slow/discrepancy_big$(EXE): $(B)/tobj/tests/slow/discrepancy_big.o $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -o $@ $< $(B)/libqrt.a $(PLATFORM_LIBS) -lm

check-discrepancy-big: $(B)/slow/discrepancy_big$(EXE)
	$(TEST_WRAPPER) ./$(B)/slow/discrepancy_big$(EXE)
