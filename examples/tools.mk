# SPDX-License-Identifier: MIT
# Link settings for the programs in examples/. They time themselves with
# clock_gettime, which MinGW provides in winpthreads; it is linked
# statically so qrt.exe runs without an extra DLL beside it.
ifeq ($(OS_KIND),windows)
TOOL_LIBS += -Wl,-Bstatic -lwinpthread -Wl,-Bdynamic
endif
