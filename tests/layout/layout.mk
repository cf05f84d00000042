# SPDX-License-Identifier: MIT
# The layout rules of lib/ (docs/design.md): areas, includes, SPDX lines.
CHECK_EXTRA += layout-check
.PHONY: layout-check
layout-check:
	@$(PYTHON) tests/layout/layout_check.py --selftest
