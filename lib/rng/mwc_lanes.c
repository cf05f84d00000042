/* SPDX-License-Identifier: MIT */
/* Multi-lane MWC batch fills: see qrt/mwc.h and qrt/mwcx.h. */
#include "qrt/mwc.h"
#include "qrt/mwcx.h"
#include "qrti_cpu.h"

#if (defined(__GNUC__) || defined(__clang__)) && \
	(defined(__i386__) || defined(__x86_64__)) && !defined(QRT_NO_SIMD)
#define HAVE_X86_SIMD 1
#include <immintrin.h>
#endif

#define MASK32 UINT64_C(0xffffffff)

/* Both generators share the kernels: qrt_mwc (multiplier QRT_MWC_A, output
 * x) and qrt_mwcx (QRT_MWCX_A, output x ^ c). */

/* One row: every lane steps once. The lane keeps z = c*2^32 + x, and
 * t = a*x + c is itself the next z, so one step is a*(z mod 2^32) + z/2^32. */
static inline void row_portable(uint64_t *z, uint32_t *out, uint32_t a, int mix)
{
	int l;
	for (l = 0; l < QRT_MWC_LANES; l++) {
		uint64_t t = (uint64_t)a * (z[l] & MASK32) + (z[l] >> 32);
		z[l] = t;
		out[l] = (uint32_t)(mix ? t ^ (t >> 32) : t);
	}
}

static inline void fill_portable(uint64_t *z, uint32_t *out, size_t rows, uint32_t a,
			  int mix)
{
	size_t r;
	for (r = 0; r < rows; r++)
		row_portable(z, out + r * QRT_MWC_LANES, a, mix);
}

#ifdef HAVE_X86_SIMD

/* The kernels name every state vector instead of indexing an array: with an
 * array GCC keeps the state on the stack and each row then waits on a
 * store-to-load round trip instead of the 4-cycle mul+add chain. Each kernel
 * comes twice: with ordinary stores, and with non-temporal (streaming) stores
 * for outputs too large to stay in cache (see qrt_mwc_lanes_fill). */

/* SSE2: 16 vectors of 2 lanes do not fit in 16 xmm registers with the
 * multiplier and temporaries, so the kernel makes two passes, lanes 0-15 and
 * then 16-31; on a 64-byte-aligned output they write disjoint cache lines. */
#define SSE2_STEP(s) s = _mm_add_epi64(_mm_mul_epu32(s, a), _mm_srli_epi64(s, 32))
#define SSE2_LO(s, t) _mm_castps_si128(_mm_shuffle_ps(_mm_castsi128_ps(s), \
	_mm_castsi128_ps(t), _MM_SHUFFLE(2, 0, 2, 0)))
#define DEFINE_SSE2(name, STORE, FINISH, MULT, OUT)                                               \
__attribute__((target("sse2")))                                                \
static void name(uint64_t *z, uint32_t *out, size_t rows)                      \
{                                                                              \
	const __m128i a = _mm_set1_epi64x((long long)(MULT));                    \
	int h;                                                                 \
	for (h = 0; h < 2; h++) {                                              \
		uint64_t *zh = z + 16 * h;                                     \
		__m128i *o = (__m128i *)(void *)(out + 16 * h);                \
		__m128i s0 = _mm_loadu_si128((const __m128i *)(void *)zh);     \
		__m128i s1 = _mm_loadu_si128((const __m128i *)(void *)(zh + 2)); \
		__m128i s2 = _mm_loadu_si128((const __m128i *)(void *)(zh + 4)); \
		__m128i s3 = _mm_loadu_si128((const __m128i *)(void *)(zh + 6)); \
		__m128i s4 = _mm_loadu_si128((const __m128i *)(void *)(zh + 8)); \
		__m128i s5 = _mm_loadu_si128((const __m128i *)(void *)(zh + 10)); \
		__m128i s6 = _mm_loadu_si128((const __m128i *)(void *)(zh + 12)); \
		__m128i s7 = _mm_loadu_si128((const __m128i *)(void *)(zh + 14)); \
		size_t r;                                                      \
		for (r = 0; r < rows; r++, o += QRT_MWC_LANES / 4) {           \
			SSE2_STEP(s0); SSE2_STEP(s1); SSE2_STEP(s2); SSE2_STEP(s3); \
			SSE2_STEP(s4); SSE2_STEP(s5); SSE2_STEP(s6); SSE2_STEP(s7); \
			STORE(o, SSE2_LO(OUT(s0), OUT(s1)));                             \
			STORE(o + 1, SSE2_LO(OUT(s2), OUT(s3)));                         \
			STORE(o + 2, SSE2_LO(OUT(s4), OUT(s5)));                         \
			STORE(o + 3, SSE2_LO(OUT(s6), OUT(s7)));                         \
		}                                                              \
		_mm_storeu_si128((__m128i *)(void *)zh, s0);                   \
		_mm_storeu_si128((__m128i *)(void *)(zh + 2), s1);             \
		_mm_storeu_si128((__m128i *)(void *)(zh + 4), s2);             \
		_mm_storeu_si128((__m128i *)(void *)(zh + 6), s3);             \
		_mm_storeu_si128((__m128i *)(void *)(zh + 8), s4);             \
		_mm_storeu_si128((__m128i *)(void *)(zh + 10), s5);            \
		_mm_storeu_si128((__m128i *)(void *)(zh + 12), s6);            \
		_mm_storeu_si128((__m128i *)(void *)(zh + 14), s7);            \
	}                                                                      \
	FINISH;                                                                \
}
#define SSE2_STOREU(p, v) _mm_storeu_si128(p, v)
#define SSE2_STREAM(p, v) _mm_stream_si128(p, v)
#define SSE2_X(s) _mm_xor_si128(s, _mm_srli_epi64(s, 32))
#define SAME(s) (s)
DEFINE_SSE2(fill_sse2, SSE2_STOREU, (void)0, QRT_MWC_A, SAME)
DEFINE_SSE2(fill_sse2_nt, SSE2_STREAM, _mm_sfence(), QRT_MWC_A, SAME)
DEFINE_SSE2(fillx_sse2, SSE2_STOREU, (void)0, QRT_MWCX_A, SSE2_X)
DEFINE_SSE2(fillx_sse2_nt, SSE2_STREAM, _mm_sfence(), QRT_MWCX_A, SSE2_X)

#define AVX2_STEP(s) s = _mm256_add_epi64(_mm256_mul_epu32(s, a), _mm256_srli_epi64(s, 32))
/* low halves of two vectors: [a0 a1 b0 b1 | a2 a3 b2 b3], then the 64-bit
 * pairs put back in lane order */
#define AVX2_LO(s, t) _mm256_permute4x64_epi64(_mm256_castps_si256(              \
	_mm256_shuffle_ps(_mm256_castsi256_ps(s), _mm256_castsi256_ps(t),      \
			  _MM_SHUFFLE(2, 0, 2, 0))), _MM_SHUFFLE(3, 1, 2, 0))
#define AVX2_LOAD(i) _mm256_loadu_si256((const __m256i *)(void *)(z + 4 * (i)))
#define AVX2_SAVE(i, s) _mm256_storeu_si256((__m256i *)(void *)(z + 4 * (i)), s)
#define DEFINE_AVX2(name, STORE, FINISH, MULT, OUT)                                               \
__attribute__((target("avx2")))                                                \
static void name(uint64_t *z, uint32_t *out, size_t rows)                      \
{                                                                              \
	const __m256i a = _mm256_set1_epi64x((long long)(MULT));              \
	__m256i s0 = AVX2_LOAD(0), s1 = AVX2_LOAD(1), s2 = AVX2_LOAD(2);       \
	__m256i s3 = AVX2_LOAD(3), s4 = AVX2_LOAD(4), s5 = AVX2_LOAD(5);       \
	__m256i s6 = AVX2_LOAD(6), s7 = AVX2_LOAD(7);                          \
	__m256i *o = (__m256i *)(void *)out;                                   \
	size_t r;                                                              \
	for (r = 0; r < rows; r++, o += QRT_MWC_LANES / 8) {                   \
		AVX2_STEP(s0); AVX2_STEP(s1); AVX2_STEP(s2); AVX2_STEP(s3);    \
		AVX2_STEP(s4); AVX2_STEP(s5); AVX2_STEP(s6); AVX2_STEP(s7);    \
		STORE(o, AVX2_LO(OUT(s0), OUT(s1)));                                     \
		STORE(o + 1, AVX2_LO(OUT(s2), OUT(s3)));                                 \
		STORE(o + 2, AVX2_LO(OUT(s4), OUT(s5)));                                 \
		STORE(o + 3, AVX2_LO(OUT(s6), OUT(s7)));                                 \
	}                                                                      \
	AVX2_SAVE(0, s0); AVX2_SAVE(1, s1); AVX2_SAVE(2, s2); AVX2_SAVE(3, s3); \
	AVX2_SAVE(4, s4); AVX2_SAVE(5, s5); AVX2_SAVE(6, s6); AVX2_SAVE(7, s7); \
	FINISH;                                                                \
}
#define AVX2_STOREU(p, v) _mm256_storeu_si256(p, v)
#define AVX2_STREAM(p, v) _mm256_stream_si256(p, v)
#define AVX2_X(s) _mm256_xor_si256(s, _mm256_srli_epi64(s, 32))
DEFINE_AVX2(fill_avx2, AVX2_STOREU, (void)0, QRT_MWC_A, SAME)
DEFINE_AVX2(fill_avx2_nt, AVX2_STREAM, _mm_sfence(), QRT_MWC_A, SAME)
DEFINE_AVX2(fillx_avx2, AVX2_STOREU, (void)0, QRT_MWCX_A, AVX2_X)
DEFINE_AVX2(fillx_avx2_nt, AVX2_STREAM, _mm_sfence(), QRT_MWCX_A, AVX2_X)

#define AVX512_STEP(s) s = _mm512_add_epi64(_mm512_mul_epu32(s, a), _mm512_srli_epi64(s, 32))
#define DEFINE_AVX512(name, STORE, FINISH, MULT, OUT)                                             \
__attribute__((target("avx512f")))                                             \
static void name(uint64_t *z, uint32_t *out, size_t rows)                      \
{                                                                              \
	const __m512i a = _mm512_set1_epi64((long long)(MULT));                \
	const __m512i even = _mm512_set_epi32(30, 28, 26, 24, 22, 20, 18, 16,  \
					      14, 12, 10, 8, 6, 4, 2, 0);      \
	__m512i s0 = _mm512_loadu_si512((const void *)z);                      \
	__m512i s1 = _mm512_loadu_si512((const void *)(z + 8));                \
	__m512i s2 = _mm512_loadu_si512((const void *)(z + 16));               \
	__m512i s3 = _mm512_loadu_si512((const void *)(z + 24));               \
	__m512i *o = (__m512i *)(void *)out;                                   \
	size_t r;                                                              \
	for (r = 0; r < rows; r++, o += QRT_MWC_LANES / 16) {                  \
		AVX512_STEP(s0); AVX512_STEP(s1);                              \
		AVX512_STEP(s2); AVX512_STEP(s3);                              \
		STORE(o, _mm512_permutex2var_epi32(OUT(s0), even, OUT(s1)));             \
		STORE(o + 1, _mm512_permutex2var_epi32(OUT(s2), even, OUT(s3)));         \
	}                                                                      \
	_mm512_storeu_si512((void *)z, s0);                                    \
	_mm512_storeu_si512((void *)(z + 8), s1);                              \
	_mm512_storeu_si512((void *)(z + 16), s2);                             \
	_mm512_storeu_si512((void *)(z + 24), s3);                             \
	FINISH;                                                                \
}
#define AVX512_STOREU(p, v) _mm512_storeu_si512((void *)(p), v)
#define AVX512_STREAM(p, v) _mm512_stream_si512(p, v)
#define AVX512_X(s) _mm512_xor_si512(s, _mm512_srli_epi64(s, 32))
DEFINE_AVX512(fill_avx512, AVX512_STOREU, (void)0, QRT_MWC_A, SAME)
DEFINE_AVX512(fill_avx512_nt, AVX512_STREAM, _mm_sfence(), QRT_MWC_A, SAME)
DEFINE_AVX512(fillx_avx512, AVX512_STOREU, (void)0, QRT_MWCX_A, AVX512_X)
DEFINE_AVX512(fillx_avx512_nt, AVX512_STREAM, _mm_sfence(), QRT_MWCX_A, AVX512_X)

/* AVX needs OS support as well as CPUID: qrti_cpu_features() checks both. */
static int cpu_has(int kernel)
{
	uint32_t f = qrti_cpu_features();
	if (kernel == QRT_MWC_KERNEL_SSE2)
		return (f & QRTI_CPU_SSE2) != 0;
	if (kernel == QRT_MWC_KERNEL_AVX2)
		return (f & QRTI_CPU_AVX2) != 0;
	if (kernel == QRT_MWC_KERNEL_AVX512)
		return (f & QRTI_CPU_AVX512F) != 0;
	return 0;
}
#endif /* HAVE_X86_SIMD */

int qrt_mwc_kernel_supported(int kernel)
{
	switch (kernel) {
	case QRT_MWC_KERNEL_AUTO:
	case QRT_MWC_KERNEL_PORTABLE:
		return 1;
#ifdef HAVE_X86_SIMD
	case QRT_MWC_KERNEL_SSE2:
	case QRT_MWC_KERNEL_AVX2:
	case QRT_MWC_KERNEL_AVX512:
		return cpu_has(kernel);
#endif
	default:
		return 0;
	}
}

const char *qrt_mwc_kernel_name(int kernel)
{
	switch (kernel) {
	case QRT_MWC_KERNEL_AUTO: return "auto";
	case QRT_MWC_KERNEL_PORTABLE: return "portable";
	case QRT_MWC_KERNEL_SSE2: return "sse2";
	case QRT_MWC_KERNEL_AVX2: return "avx2";
	case QRT_MWC_KERNEL_AVX512: return "avx512";
	default: return "unknown";
	}
}

/* Resolves AUTO to the fastest kernel the CPU has; 0 or a QRT_E code. */
static int pick_kernel(int *kernel)
{
	if (*kernel < QRT_MWC_KERNEL_AUTO || *kernel > QRT_MWC_KERNEL_AVX512)
		return QRT_EINVAL;
	if (*kernel == QRT_MWC_KERNEL_AUTO) {
		*kernel = QRT_MWC_KERNEL_PORTABLE;
		if (qrt_mwc_kernel_supported(QRT_MWC_KERNEL_AVX512))
			*kernel = QRT_MWC_KERNEL_AVX512;
		else if (qrt_mwc_kernel_supported(QRT_MWC_KERNEL_AVX2))
			*kernel = QRT_MWC_KERNEL_AVX2;
		else if (qrt_mwc_kernel_supported(QRT_MWC_KERNEL_SSE2))
			*kernel = QRT_MWC_KERNEL_SSE2;
	} else if (!qrt_mwc_kernel_supported(*kernel)) {
		return QRT_ENOTSUP;
	}
	return 0;
}

int qrt_mwc_lanes_init(qrt_mwc_lanes *L, const qrt_mwc *seed, int kernel)
{
	/* a^(2^56) mod p: one lane's head start over the previous lane */
	uint64_t step, z;
	int l, rc;
	if (!L || !seed)
		return QRT_EINVAL;
	rc = pick_kernel(&kernel);
	if (rc)
		return rc;
	step = qrt_mwc_powmod(QRT_MWC_A, UINT64_C(1) << QRT_MWC_LANE_LOG2_SPACING);
	z = ((uint64_t)seed->c << 32) | seed->x;
	for (l = 0; l < QRT_MWC_LANES; l++) {
		L->z[l] = z;
		z = qrt_mwc_mulmod(z, step);
	}
	L->kernel = kernel;
	return 0;
}

int qrt_mwcx_lanes_init(qrt_mwcx_lanes *L, const qrt_mwcx *seed, int kernel)
{
	qrt_mwcx g;
	int l, rc;
	if (!L || !seed)
		return QRT_EINVAL;
	g = *seed;
	rc = pick_kernel(&kernel);
	if (rc)
		return rc;
	for (l = 0; l < QRT_MWC_LANES; l++) {
		L->z[l] = ((uint64_t)g.c << 32) | g.x;
		qrt_mwcx_jump(&g, UINT64_C(1) << QRT_MWCX_LANE_LOG2_SPACING);
	}
	L->kernel = kernel;
	return 0;
}

#ifdef HAVE_X86_SIMD
/* Non-temporal stores bypass the cache: a win once the output cannot stay
 * cached anyway (no read-for-ownership of lines about to be overwritten),
 * a loss when the caller reads a small buffer right back. They need the
 * vector width's alignment, so an unaligned output keeps ordinary stores. */
static int use_stream(const uint32_t *out, size_t rows, uintptr_t align)
{
	return rows * QRT_MWC_LANES * 4 >= QRT_MWC_LANES_STREAM_BYTES &&
	       ((uintptr_t)(const void *)out & (align - 1)) == 0;
}
#endif

static void fill_rows(uint64_t *z, int kernel, int mix, uint32_t *out,
		      size_t rows)
{
#ifdef HAVE_X86_SIMD
	typedef void (*kfn)(uint64_t *, uint32_t *, size_t);
	/* [mix][streaming] */
	static const kfn sse2[2][2] = { { fill_sse2, fill_sse2_nt },
					{ fillx_sse2, fillx_sse2_nt } };
	static const kfn avx2[2][2] = { { fill_avx2, fill_avx2_nt },
					{ fillx_avx2, fillx_avx2_nt } };
	static const kfn avx512[2][2] = { { fill_avx512, fill_avx512_nt },
					  { fillx_avx512, fillx_avx512_nt } };
	switch (kernel) {
	case QRT_MWC_KERNEL_SSE2:
		sse2[mix][use_stream(out, rows, 16)](z, out, rows);
		return;
	case QRT_MWC_KERNEL_AVX2:
		avx2[mix][use_stream(out, rows, 32)](z, out, rows);
		return;
	case QRT_MWC_KERNEL_AVX512:
		avx512[mix][use_stream(out, rows, 64)](z, out, rows);
		return;
	default:
		break;
	}
#else
	(void)kernel;
#endif
	/* two calls with constant arguments, so each gets its own loop */
	if (mix)
		fill_portable(z, out, rows, QRT_MWCX_A, 1);
	else
		fill_portable(z, out, rows, QRT_MWC_A, 0);
}

static void fill_any(uint64_t *z, int kernel, int mix, uint32_t *out, size_t n)
{
	size_t rows = n / QRT_MWC_LANES, tail = n % QRT_MWC_LANES, i;
	if (rows)
		fill_rows(z, kernel, mix, out, rows);
	if (tail) {
		uint32_t last[QRT_MWC_LANES];
		row_portable(z, last, mix ? QRT_MWCX_A : QRT_MWC_A, mix);
		for (i = 0; i < tail; i++)
			out[rows * QRT_MWC_LANES + i] = last[i];
	}
}

void qrt_mwc_lanes_fill(qrt_mwc_lanes *L, uint32_t *out, size_t n)
{
	fill_any(L->z, L->kernel, 0, out, n);
}

void qrt_mwcx_lanes_fill(qrt_mwcx_lanes *L, uint32_t *out, size_t n)
{
	fill_any(L->z, L->kernel, 1, out, n);
}

int qrt_mwc_lanes_get(const qrt_mwc_lanes *L, unsigned l, qrt_mwc *g)
{
	if (!L || !g || l >= QRT_MWC_LANES)
		return QRT_EINVAL;
	g->x = (uint32_t)(L->z[l] & MASK32);
	g->c = (uint32_t)(L->z[l] >> 32);
	return 0;
}

int qrt_mwcx_lanes_get(const qrt_mwcx_lanes *L, unsigned l, qrt_mwcx *g)
{
	if (!L || !g || l >= QRT_MWC_LANES)
		return QRT_EINVAL;
	g->x = (uint32_t)(L->z[l] & MASK32);
	g->c = (uint32_t)(L->z[l] >> 32);
	return 0;
}
