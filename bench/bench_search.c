/* bench_search.c: evaluations per second of the exact scorer and the wall
 * time of the default search (designs/searches/lowspeed.json).
 *
 * `make bench` builds and runs it from the repository root, after
 * bench/bench.c.
 */
#define _POSIX_C_SOURCE 200809L
#include "bike_io_search.h"
#include "bike_search.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    const char *path = (argc > 1) ? argv[1] : "designs/searches/lowspeed.json";
    bike_search_file *f = malloc(sizeof(*f));
    bike_search_result *r = NULL;
    bike_search_run_opts o = {0, NULL, NULL, NULL, NULL};
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double x[BIKE_SEARCH_MAX_VARS], t0, t1, sink = 0.0;
    bike_err err;
    size_t i, j, n = 200000;

    if ((f == NULL) || (ws == NULL) ||
        (bike_io_load_search(path, f, &err) != BIKE_OK)) {
        fprintf(stderr, "bench_search: %s\n", err.msg);
        return 2;
    }
    t0 = now();
    for (i = 0; i < n; i++) {
        bike_search_eval ev;
        for (j = 0; j < f->cfg.nvars; j++) {
            double t = (double)((i * 7919 + j * 104729) % 1000) / 999.0;
            x[j] = f->cfg.var[j].lo + t * (f->cfg.var[j].hi - f->cfg.var[j].lo);
        }
        bike_search_score(&f->cfg, ws, x, &ev);
        sink += ev.score;
    }
    t1 = now();
    printf("scorer %s: %.0f evaluations/s on one thread (%.2f us each, "
           "checksum %.6g)\n",
           (f->cfg.scorer == BIKE_SCORER_EXACT) ? "exact" : "sweep",
           (double)n / (t1 - t0), 1e6 * (t1 - t0) / (double)n, sink);
    o.threads = f->threads;
    t0 = now();
    if (bike_search_run(&f->cfg, &o, &r, &err) != BIKE_OK) {
        fprintf(stderr, "bench_search: %s\n", err.msg);
        return 1;
    }
    t1 = now();
    printf("search %s: %zu evaluations in %.3f s wall on %zu threads "
           "(%.0f evaluations/s), lowest stable speed %.10g m/s\n",
           f->name, r->evaluations, t1 - t0, f->threads,
           (double)r->evaluations / (t1 - t0), r->top[0].ev.lowest);
    bike_search_result_free(r);
    bike_eig_ws_free(ws);
    free(f);
    return 0;
}
