# SPDX-License-Identifier: MIT
# Samplers (radical inverse, sequences, patterns, spatial maps, qs):
# the CLI script test runs in make check; the exhaustive 2^32 float test
# is its own target (about 30 s of CPU).
CHECK_EXTRA += check-samplers-cli

.PHONY: check-samplers-cli check-exhaustive
check-samplers-cli: $(B)/qrt$(EXE)
	@QRT="$(TEST_WRAPPER) ./$(B)/qrt$(EXE)" sh tests/cli/samplers.sh

$(B)/slow/exhaustive_radical$(EXE): $(B)/tobj/tests/slow/exhaustive_radical.o $(B)/libqrt.a
	@mkdir -p $(@D)
	$(CC) $(QRT_LDFLAGS) $(LDFLAGS) -o $@ $< $(B)/libqrt.a $(TEST_LIBS) $(TEST_EXTRA_LIBS) $(PLATFORM_LIBS) -lm

check-exhaustive: $(B)/slow/exhaustive_radical$(EXE)
	$(TEST_WRAPPER) ./$(B)/slow/exhaustive_radical$(EXE)

# Sobol' against SciPy (Debian's python3 has scipy; the pyenv one does not)
DEB_PACKAGES += python3-scipy python3-numpy
CHECK_EXTRA += check-sobol-scipy
.PHONY: check-sobol-scipy
check-sobol-scipy: $(B)/qrt$(EXE)
	@/usr/bin/python3 tests/scipy/sobol_scipy.py $(TEST_WRAPPER) ./$(B)/qrt$(EXE)
