# SPDX-License-Identifier: MIT
# SciPy comparison of the L2 discrepancies (tests/scipy/compare_discrepancy.py).
# Needs Debian's python with SciPy, not the pyenv python3 on PATH.
SCIPY_PYTHON ?= /usr/bin/python3
DEB_PACKAGES += python3-scipy python3-numpy
CHECK_EXTRA += scipy-compare

.PHONY: scipy-compare
scipy-compare: $(B)/qrt$(EXE)
	$(SCIPY_PYTHON) tests/scipy/compare_discrepancy.py --qrt "$(TEST_WRAPPER) $(B)/qrt$(EXE)"
