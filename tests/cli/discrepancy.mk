# SPDX-License-Identifier: MIT
# Script checks of `qrt discrepancy` / `qrt optimize` (exit codes, messages).
CHECK_EXTRA += discrepancy-cli
.PHONY: discrepancy-cli
discrepancy-cli: $(B)/qrt$(EXE)
	sh tests/cli/discrepancy_cli.sh "$(TEST_WRAPPER) $(B)/qrt$(EXE)"
