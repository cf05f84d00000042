/* SPDX-License-Identifier: MIT */
/* Timing, PGM output and option parsing for the experiments; see scenes/report.h. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "common/tool.h"
#include "scenes/report.h"
#ifdef _WIN32
#include <direct.h>
#define REPORT_MKDIR(p) _mkdir(p)
#else
#define REPORT_MKDIR(p) mkdir((p), 0777)
#endif

/* Monotonic time in nanoseconds. */
double report_now_ns(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

/* Writes a binary PGM; v[i] mapped by (v - lo) / (hi - lo) to 0..255. */
int report_write_pgm(const char *path, const double *v, uint32_t w, uint32_t h,
		     double lo, double hi)
{
	FILE *f = fopen(path, "wb");
	uint32_t x, y;
	int err = 0;
	if (!f) {
		fprintf(stderr, "%s: cannot write %s: %s\n", tool_prog(), path, strerror(errno));
		return -1;
	}
	if (fprintf(f, "P5\n%u %u\n255\n", (unsigned)w, (unsigned)h) < 0)
		err = errno;
	/* row 0 of the file is the top of the image: scene y grows upwards */
	for (y = h; y-- > 0 && !err;)
		for (x = 0; x < w; x++) {
			double q = (v[(size_t)y * w + x] - lo) / (hi - lo) * 255.0 + 0.5;
			int c = q != q ? 0 : q < 0.0 ? 0 : q > 255.0 ? 255 : (int)q;
			if (fputc(c, f) == EOF) {
				err = errno;
				break;
			}
		}
	return tool_fclose(f, path, err);
}

int report_mkdir_p(const char *dir)
{
	char buf[1024];
	size_t i, n = strlen(dir);
	if (n == 0 || n >= sizeof buf)
		return -1;
	memcpy(buf, dir, n + 1);
	for (i = 1; i <= n; i++)
		if (buf[i] == '/' || buf[i] == '\0') {
			char c = buf[i];
			buf[i] = '\0';
			if (REPORT_MKDIR(buf) != 0 && errno != EEXIST) {
				fprintf(stderr, "cannot create %s: %s\n", buf, strerror(errno));
				return -1;
			}
			buf[i] = c;
		}
	return 0;
}

/* Parses an unsigned decimal in [lo, hi]; -1 and a message otherwise. */
int report_parse_u32(const char *opt, const char *s, uint32_t lo, uint32_t hi,
		     uint32_t *out)
{
	uint64_t v;
	if (!s || !*s) {
		fprintf(stderr, "%s: expected a number\n", opt);
		return -1;
	}
	if (tool_parse_u64(s, TOOL_DEC, &v) || v < lo || v > hi) {
		fprintf(stderr, "%s: '%s' is not in %lu..%lu\n", opt, s, (unsigned long)lo,
			(unsigned long)hi);
		return -1;
	}
	*out = (uint32_t)v;
	return 0;
}

int report_parse_double(const char *opt, const char *s, double lo, double hi,
			double *out)
{
	double v;
	if (!s || !*s) {
		fprintf(stderr, "%s: expected a number\n", opt);
		return -1;
	}
	if (tool_parse_double(s, &v) || !(v >= lo && v <= hi)) {
		fprintf(stderr, "%s: '%s' is not in [%g, %g]\n", opt, s, lo, hi);
		return -1;
	}
	*out = v;
	return 0;
}

void report_beside_header(const char *base)
{
	printf("%-14s %8s %8s | %-20s %8s %8s | %7s  %s\n", "talk row", "RMS", "/base",
	       "qrt row", "RMS", "/base", "qrt/talk", "within +-25%");
	printf("(base: the talk's %s row and qrt's; qrt/talk is the ratio of the two /base "
	       "columns)\n", base);
}

int report_beside_row(const char *talk, double talk_rms, double talk_base, const char *name,
		      double rms, double base)
{
	double tr = talk_rms / talk_base, qr = rms / base, q = qr / tr;
	int ok = q >= 0.75 && q <= 1.25;
	printf("%-14s %8.4f %8.3f | %-20s %8.4f %8.3f | %7.3f  %s\n", talk, talk_rms, tr, name,
	       rms, qr, q, ok ? "yes" : "NO");
	return ok;
}

