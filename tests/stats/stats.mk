# SPDX-License-Identifier: MIT
# Statistical batteries (lib/stats/*.c, qrt-selftest): comparison with
# rngtest (rng-tools5) and ent on fixed files, SciPy reference values, bench.
DEB_PACKAGES += rng-tools5 ent python3-scipy python3-mpmath hyperfine

CHECK_EXTRA += stats-compare stats-selftest stats-scipy
BENCH_EXTRA += stats-bench

.PHONY: stats-compare stats-selftest stats-scipy stats-bench
stats-selftest: $(B)/qrt-selftest$(EXE) $(B)/qrt$(EXE)
	@TEST_WRAPPER="$(TEST_WRAPPER)" sh tests/stats/selftest_check.sh $(B) $(PYTHON)

stats-compare: $(B)/qrt-selftest$(EXE)
	@TEST_WRAPPER="$(TEST_WRAPPER)" sh tests/stats/compare.sh $(B) $(PYTHON)

# SciPy is only in Debian's python (the pyenv one on PATH has none).
stats-scipy:
	@/usr/bin/python3 tests/scipy/stats_vectors.py --check

stats-bench: $(B)/qrt-selftest$(EXE) $(B)/qrt$(EXE)
	@sh tests/stats/bench.sh $(B)
