/* SPDX-License-Identifier: MIT */
/* Shared timing helpers for tests/bench/bench_*.c (hosted, POSIX). */
#ifndef QRT_BENCH_H
#define QRT_BENCH_H

#include <stdint.h>
#include <time.h>

/* Monotonic time in nanoseconds. */
static inline double bench_now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* Defeats dead-code elimination of a benchmark's result. */
static inline void bench_keep(uint64_t v)
{
	static volatile uint64_t sink;
	uint64_t old = sink; /* a read clang counts as a use (it warns on sink ^= v) */
	sink = old ^ v;
}

/* CPU time of the calling thread in nanoseconds: on a shared machine a wall
 * clock counts other processes' time slices, this one does not. */
static inline double bench_cpu_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* Runs body() `reps` times and returns the best (smallest) time per call in
 * ns: on a small, noisy machine the minimum is the repeatable statistic.
 * BENCH_BEST_NS times by the monotonic clock, CPU_BEST_NS by the thread's
 * CPU clock. */
#define BENCH_BEST_BY(clock, reps, body_stmt, out_ns)                          \
	do {                                                                   \
		int bench_r_;                                                  \
		double bench_best_ = 1e300;                                    \
		for (bench_r_ = 0; bench_r_ < (reps); bench_r_++) {             \
			double bench_t0_ = clock(), bench_dt_;                 \
			body_stmt;                                             \
			bench_dt_ = clock() - bench_t0_;                       \
			if (bench_dt_ < bench_best_)                           \
				bench_best_ = bench_dt_;                       \
		}                                                              \
		(out_ns) = bench_best_;                                        \
	} while (0)
#define BENCH_BEST_NS(reps, body_stmt, out_ns) BENCH_BEST_BY(bench_now_ns, reps, body_stmt, out_ns)
#define CPU_BEST_NS(reps, body_stmt, out_ns) BENCH_BEST_BY(bench_cpu_ns, reps, body_stmt, out_ns)

#endif
