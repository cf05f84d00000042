# SPDX-License-Identifier: MIT
# make fresh: the README's two quick-start commands on a bare Debian root
# (mmdebstrap), as root in a chroot; see tests/fresh/fresh.sh. Needs root
# and network access to the Debian mirror; about 10 minutes. Run by .ci/run.
DEB_PACKAGES += mmdebstrap

.PHONY: fresh
fresh:
	@sh tests/fresh/fresh.sh
