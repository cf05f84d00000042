/* SPDX-License-Identifier: MIT */
/* qrt-trace: threads and a mutex, on POSIX threads or Windows threads (see
 * trace.h). The renderer needs only "run n workers and wait" and one lock.
 * Worker 0 runs on the calling thread. When a thread cannot be created the
 * workers already running finish the image (rows come from a shared
 * counter) and the call returns -1, so the caller reports the failure. */
#include <stdlib.h>

#include "trace.h"

#ifdef _WIN32
#include <windows.h>

struct trace_mutex {
	CRITICAL_SECTION cs;
};

struct job {
	void (*fn)(void *);
	void *arg;
};

static DWORD WINAPI trampoline(LPVOID p)
{
	struct job *j = p;
	j->fn(j->arg);
	return 0;
}

int trace_threads_run(int n, void (*fn)(void *), void **arg)
{
	HANDLE *h = calloc((size_t)n, sizeof *h);
	struct job *j = calloc((size_t)n, sizeof *j);
	int k, started = 0, r = 0;
	if (!h || !j) {
		free(h);
		free(j);
		return -1;
	}
	/* worker 0 runs on the calling thread */
	for (k = 1; k < n; k++) {
		j[k].fn = fn;
		j[k].arg = arg[k];
		h[k] = CreateThread(NULL, 0, trampoline, &j[k], 0, NULL);
		if (!h[k]) {
			r = -1;
			break;
		}
		started = k;
	}
	fn(arg[0]);
	for (k = 1; k <= started; k++) {
		WaitForSingleObject(h[k], INFINITE);
		CloseHandle(h[k]);
	}
	free(h);
	free(j);
	return r;
}

trace_mutex *trace_mutex_new(void)
{
	trace_mutex *m = malloc(sizeof *m);
	if (m)
		InitializeCriticalSection(&m->cs);
	return m;
}
void trace_mutex_lock(trace_mutex *m) { EnterCriticalSection(&m->cs); }
void trace_mutex_unlock(trace_mutex *m) { LeaveCriticalSection(&m->cs); }
void trace_mutex_free(trace_mutex *m)
{
	if (m) {
		DeleteCriticalSection(&m->cs);
		free(m);
	}
}

#else
#include <pthread.h>

struct trace_mutex {
	pthread_mutex_t mu;
};

struct job {
	void (*fn)(void *);
	void *arg;
};

static void *trampoline(void *p)
{
	struct job *j = p;
	j->fn(j->arg);
	return NULL;
}

int trace_threads_run(int n, void (*fn)(void *), void **arg)
{
	pthread_t *t = calloc((size_t)n, sizeof *t);
	struct job *j = calloc((size_t)n, sizeof *j);
	int k, started = 0, r = 0;
	if (!t || !j) {
		free(t);
		free(j);
		return -1;
	}
	/* worker 0 runs on the calling thread */
	for (k = 1; k < n; k++) {
		j[k].fn = fn;
		j[k].arg = arg[k];
		if (pthread_create(&t[k], NULL, trampoline, &j[k]) != 0) {
			r = -1;
			break;
		}
		started = k;
	}
	fn(arg[0]);
	for (k = 1; k <= started; k++)
		pthread_join(t[k], NULL);
	free(t);
	free(j);
	return r;
}

trace_mutex *trace_mutex_new(void)
{
	trace_mutex *m = malloc(sizeof *m);
	if (m && pthread_mutex_init(&m->mu, NULL) != 0) {
		free(m);
		m = NULL;
	}
	return m;
}
void trace_mutex_lock(trace_mutex *m) { pthread_mutex_lock(&m->mu); }
void trace_mutex_unlock(trace_mutex *m) { pthread_mutex_unlock(&m->mu); }
void trace_mutex_free(trace_mutex *m)
{
	if (m) {
		pthread_mutex_destroy(&m->mu);
		free(m);
	}
}
#endif
