# SPDX-License-Identifier: MIT
# qrt mwc --raw byte-stream checks (run by make check).
CHECK_EXTRA += mwc-raw-check
.PHONY: mwc-raw-check
mwc-raw-check: tools
	@B=$(B) PYTHON=$(PYTHON) TEST_WRAPPER="$(TEST_WRAPPER)" sh tests/mwc_raw_check.sh
