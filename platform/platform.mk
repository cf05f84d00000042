# SPDX-License-Identifier: MIT
# platform/platform.mk - entropy backends compiled into libqrt for $(OS_KIND).
# One file per backend; registry_*.c lists the ones this target has.

X86 := $(if $(filter x86_64% i386% i486% i586% i686%,$(MACHINE)),yes)

ifeq ($(OS_KIND),linux)
PLATFORM_SRCS += platform/registry_linux.c platform/hwrng_linux.c \
	platform/jitter_posix.c platform/os_linux.c \
	platform/usb_libusb.c platform/hid_hidapi.c
ifeq ($(X86),yes)
PLATFORM_SRCS += platform/rdrand.c platform/rdseed.c
else
PLATFORM_SRCS += platform/x86_absent.c
endif
# libusb and hidapi (hidraw backend) from pkg-config; -m32 builds use the
# i386 development packages when present.
USB_PKGS := libusb-1.0 hidapi-hidraw
PLATFORM_CFLAGS += $(shell pkg-config --cflags $(USB_PKGS) 2>/dev/null)
PLATFORM_LIBS += $(shell pkg-config --libs $(USB_PKGS) 2>/dev/null || echo -lusb-1.0 -lhidapi-hidraw)
PLATFORM_PC_PRIVATE += -lusb-1.0 -lhidapi-hidraw
DEB_PACKAGES += libusb-1.0-0-dev libhidapi-dev libusb-1.0-0-dev:i386 libhidapi-dev:i386 \
	umockdev libumockdev-dev \
	python3-scipy
endif

ifeq ($(OS_KIND),windows)
PLATFORM_SRCS += platform/registry_win.c platform/jitter_win.c platform/os_win.c \
	platform/rdrand.c platform/rdseed.c
PLATFORM_LIBS += -lbcrypt
PLATFORM_PC_PRIVATE += -lbcrypt
endif
