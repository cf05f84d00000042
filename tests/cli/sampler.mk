# SPDX-License-Identifier: MIT
# Script checks of `qrt sampler` (tests/cli/sampler.sh) in make check.
CHECK_EXTRA += check-sampler-cli
.PHONY: check-sampler-cli
check-sampler-cli: $(B)/qrt$(EXE)
	@QRT="$(TEST_WRAPPER) ./$(B)/qrt$(EXE)" sh tests/cli/sampler.sh

# The usage example of docs/sampler.md compiles, links and runs.
CHECK_EXTRA += check-sampler-doc
.PHONY: check-sampler-doc
check-sampler-doc: $(B)/libqrt.a
	@mkdir -p $(B)/doc
	@awk '/^```c$$/ { f = 1; next } /^```$$/ { f = 0 } f' docs/sampler.md > $(B)/doc/sampler_example.c
	@$(CC) $(CPPFLAGS) $(QRT_CFLAGS) $(CFLAGS) -o $(B)/doc/sampler_example$(EXE) \
	  $(B)/doc/sampler_example.c $(B)/libqrt.a $(PLATFORM_LIBS) -lm
	@$(TEST_WRAPPER) ./$(B)/doc/sampler_example$(EXE) | grep -q '^mean 0\.[45]' \
	  || { echo "docs/sampler.md: the usage example does not print a mean near 0.5"; exit 1; }
	@echo "docs/sampler.md: the usage example builds and runs"
