# SPDX-License-Identifier: MIT
# Optimized patterns (examples/optimize-patterns): regenerate the shipped
# tables (about 35 minutes of CPU at OPT_SCALE=1), and plot the edge
# discrepancy reached against optimizer time for N = 256, 1024, 4096
# (about 20 minutes at OPT_COST_SCALE=1, most of it for N = 4096 and the
# 100-seed references). Both run under nice.
OPT_SCALE ?= 1
# sizes kept as shipped: the talk's Nelder-Mead patterns (docs/discrepancy.md)
OPT_KEEP ?= 4,8,16,64
OPT_COST_SCALE ?= 1
DEB_PACKAGES += gnuplot-nox

.PHONY: optimized-tables optimize-cost
optimized-tables: $(B)/optimize-patterns$(EXE)
	nice $(B)/optimize-patterns$(EXE) tables lib/sampling/optimized_tables.c $(OPT_SCALE) $(OPT_KEEP) | tee $(B)/optimized-tables.md

optimize-cost: $(B)/optimize-patterns$(EXE)
	@mkdir -p docs/img
	nice $(B)/optimize-patterns$(EXE) cost $(B)/optimize-cost.dat $(OPT_COST_SCALE) | tee $(B)/optimize-cost.md
	gnuplot -e "data='$(B)/optimize-cost.dat'; out='docs/img/optimize-cost.png'" examples/optimize-patterns/cost.gp

# The comparison table of every 2D sampler (star, edge, L2-star at
# N = 16 .. 4096) and the margins of the optimized patterns against the best
# of 100 seeds of the others: docs/discrepancy-compare.md. About 5 minutes.
.PHONY: compare
compare: $(B)/discrepancy-compare$(EXE)
	@{ echo "# Discrepancy of the 2D samplers"; echo; \
	   $(B)/discrepancy-compare$(EXE); } > docs/discrepancy-compare.md.tmp
	mv docs/discrepancy-compare.md.tmp docs/discrepancy-compare.md
	@cat docs/discrepancy-compare.md
