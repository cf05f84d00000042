# SPDX-License-Identifier: MIT
# Bad input, write errors, hangs and allocations of the tools (issue #13):
# tests/cli/hardening.sh. A few seconds.
CHECK_EXTRA += cli-hardening
.PHONY: cli-hardening
cli-hardening: tools
	@TEST_WRAPPER="$(TEST_WRAPPER)" sh tests/cli/hardening.sh $(B)
