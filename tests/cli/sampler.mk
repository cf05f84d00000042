# SPDX-License-Identifier: MIT
# Script checks of `qrt sampler` (tests/cli/sampler.sh) in make check.
CHECK_EXTRA += check-sampler-cli
.PHONY: check-sampler-cli
check-sampler-cli: $(B)/qrt$(EXE)
	@QRT="$(TEST_WRAPPER) ./$(B)/qrt$(EXE)" sh tests/cli/sampler.sh
