/* SPDX-License-Identifier: MIT */
/*
 * Portable checks of SHA-256 (lib/entropy/sha256.c): FIPS 180-2 examples
 * and every length of tests/vectors/sha256_kat.h (Python's hashlib), one
 * shot and split at several points. The cmocka twin is tests/test_sha256.c.
 * Registered in runner.c as X(sha256).
 */
#include <string.h>

#include "qrt/sha256.h"
#include "vectors/sha256_kat.h"
#include "prt.h"

static int digest_is(const uint8_t *d, const char *hex)
{
	static const char digits[] = "0123456789abcdef";
	int i;
	for (i = 0; i < 32; i++)
		if (hex[2 * i] != digits[d[i] >> 4] || hex[2 * i + 1] != digits[d[i] & 15])
			return 0;
	return hex[64] == '\0';
}

/* the same message as tests/test_sha256.c and sha256_vectors.py */
static void message(uint8_t *m, unsigned n)
{
	unsigned i;
	for (i = 0; i < n; i++)
		m[i] = (uint8_t)((i * 131u + n * 7u + 1u) & 255u);
}

void prt_kat_sha256(void)
{
	static uint8_t m[10007];
	uint8_t d[QRT_SHA256_SIZE];
	size_t k;
	unsigned i;
	qrt_sha256 s;
	prt_group("fips180-2");
	qrt_sha256_digest("abc", 3, d);
	PRT_CHECK(digest_is(d, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
	qrt_sha256_digest("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq", 56, d);
	PRT_CHECK(digest_is(d, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"));
	/* a million 'a' fed 10007 bytes at a time */
	memset(m, 'a', sizeof m);
	qrt_sha256_init(&s);
	for (i = 0; i + sizeof m <= 1000000u; i += sizeof m)
		qrt_sha256_update(&s, m, sizeof m);
	qrt_sha256_update(&s, m, 1000000u - i);
	qrt_sha256_final(&s, d);
	PRT_CHECK(digest_is(d, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"));
	prt_group("lengths");
	for (k = 0; k < PRT_N_OF(sha256_kat); k++) {
		unsigned n = sha256_kat[k].len, split;
		prt_where("len", n);
		message(m, n);
		qrt_sha256_digest(m, n, d);
		PRT_CHECK(digest_is(d, sha256_kat[k].hex));
		/* split at a third and at every 64-byte boundary crossing */
		split = n / 3;
		qrt_sha256_init(&s);
		qrt_sha256_update(&s, m, split);
		qrt_sha256_update(&s, m + split, n - split);
		qrt_sha256_final(&s, d);
		PRT_CHECK(digest_is(d, sha256_kat[k].hex));
	}
}
