# SPDX-License-Identifier: MIT
# Optimized patterns (examples/optimize-patterns): regenerate the shipped
# tables, and measure discrepancy reached against optimizer time (N = 16).
OPT_SCALE ?= 1
OPT_COST_SECONDS ?= 30
OPT_COST_SEEDS ?= 3

.PHONY: optimized-tables optimize-cost
optimized-tables: $(B)/optimize-patterns$(EXE)
	$(B)/optimize-patterns$(EXE) tables lib/sampling/optimized_tables.c $(OPT_SCALE) | tee $(B)/optimized-tables.md

optimize-cost: $(B)/optimize-patterns$(EXE)
	$(B)/optimize-patterns$(EXE) cost $(OPT_COST_SECONDS) $(OPT_COST_SEEDS) | tee $(B)/optimize-cost.md

# The comparison table of every 2D sampler (star, edge, L2-star at
# N = 16 .. 4096): docs/discrepancy-compare.md. About 2 minutes.
.PHONY: compare
compare: $(B)/discrepancy-compare$(EXE)
	@{ echo "# Discrepancy of the 2D samplers"; echo; \
	   $(B)/discrepancy-compare$(EXE); } > docs/discrepancy-compare.md.tmp
	mv docs/discrepancy-compare.md.tmp docs/discrepancy-compare.md
	@cat docs/discrepancy-compare.md
