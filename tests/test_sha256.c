/* SPDX-License-Identifier: MIT */
/* SHA-256 (lib/entropy/sha256.c) against FIPS 180-2 Appendix B and hashlib vectors
 * (tests/vectors/sha256_vectors.py), plus qrt_wipe(). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "qrt/qrt.h"
#include "vectors/sha256_kat.h"

static void hex(const uint8_t *d, char out[65])
{
	int i;
	for (i = 0; i < 32; i++)
		sprintf(out + 2 * i, "%02x", d[i]);
}

static void check(const void *m, size_t n, const char *want)
{
	uint8_t d[32];
	char h[65];
	qrt_sha256_digest(m, n, d);
	hex(d, h);
	assert_string_equal(h, want);
}

/* FIPS 180-2 (2002), Appendix B.1, B.2 and B.3. */
static void fips_180_2(void **state)
{
	static uint8_t a[1000000];
	(void)state;
	check("abc", 3, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
	check("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq", 56,
	      "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
	memset(a, 'a', sizeof a);
	check(a, sizeof a, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

static void message(uint8_t *m, unsigned n)
{
	unsigned i;
	for (i = 0; i < n; i++)
		m[i] = (uint8_t)((i * 131u + n * 7u + 1u) & 255u);
}

/* Every length 0..130 (all padding cases) and a few long ones. */
static void padding_boundaries(void **state)
{
	static uint8_t m[10007];
	size_t k;
	(void)state;
	for (k = 0; k < sizeof sha256_kat / sizeof sha256_kat[0]; k++) {
		message(m, sha256_kat[k].len);
		check(m, sha256_kat[k].len, sha256_kat[k].hex);
	}
}

/* Incremental updates at every split point give the one-shot digest. */
static void split_updates(void **state)
{
	uint8_t m[200], d1[32], d2[32];
	unsigned split, n = 200;
	(void)state;
	message(m, n);
	qrt_sha256_digest(m, n, d1);
	for (split = 0; split <= n; split++) {
		qrt_sha256 s;
		qrt_sha256_init(&s);
		qrt_sha256_update(&s, m, split);
		qrt_sha256_update(&s, NULL, 0);
		qrt_sha256_update(&s, m + split, n - split);
		qrt_sha256_final(&s, d2);
		assert_memory_equal(d1, d2, 32);
		/* final wipes the state */
		assert_int_equal(s.fill, 0);
		assert_int_equal(s.h[0], 0);
	}
}

static void wipe_zeroes(void **state)
{
	uint8_t b[37];
	size_t i;
	(void)state;
	memset(b, 0xA5, sizeof b);
	qrt_wipe(b + 1, 35);
	assert_int_equal(b[0], 0xA5);
	assert_int_equal(b[36], 0xA5);
	for (i = 1; i < 36; i++)
		assert_int_equal(b[i], 0);
	qrt_wipe(b, 0);
	assert_int_equal(b[0], 0xA5);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(fips_180_2),
		cmocka_unit_test(padding_boundaries),
		cmocka_unit_test(split_updates),
		cmocka_unit_test(wipe_zeroes),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
