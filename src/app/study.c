/* study.c: the jobs of a study and their runner (see bike_study.h).
 *
 * Every job writes its records into the result arrays of its own process:
 * a sweep chunk its points' sets, a map row its cells, a front point its
 * winner.  With several ranks each rank then packs the bytes of its jobs
 * in job order and rank 0 gathers them (bike_study_comm_gather) and puts
 * them in place by the same static assignment, so the arrays of rank 0
 * end up as those of a single process.  The records hold only numbers
 * (no pointers) and are copied as bytes: the ranks must share the binary
 * layout of double and int (one build on one kind of machine).
 */
#define _POSIX_C_SOURCE 200809L
#include "bike_study.h"

#include "bike_handling.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_quant.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The records fit what bike_io_study_memory counts for them. */
_Static_assert(sizeof(bike_study_set) <= 160, "BIKE_STUDY_SWEEP_POINT_BYTES");
_Static_assert(sizeof(bike_study_cell) <= 48, "BIKE_STUDY_MAP_POINT_BYTES");
_Static_assert(sizeof(bike_study_fpoint) <= 1024,
               "BIKE_STUDY_FRONT_POINT_BYTES");

/* ---- one design --------------------------------------------------------- */

void bike_study_eval_params(const bike_params *p, bike_study_set *s)
{
    bike_stable_set set;
    bike_model m;
    size_t i;

    memset(s, 0, sizeof(*s));
    if ((bike_params_check(p, NULL) != BIKE_OK) ||
        (bike_model_from_params(p, &m, NULL) != BIKE_OK)) {
        s->status = BIKE_STUDY_UNREAL;
        return;
    }
    if ((bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &set, NULL) != BIKE_OK) ||
        (set.n > BIKE_EXACT_MAX_INTERVALS)) {
        s->status = BIKE_STUDY_FAILED;
        return;
    }
    s->n = set.n;
    for (i = 0; i < set.n; i++) {
        s->iv[i] = set.iv[i];
    }
    s->status = (set.n > 0) ? BIKE_STUDY_STABLE : BIKE_STUDY_NONE;
}

void bike_study_eval(const bike_search_config *cfg, const double x[],
                     bike_study_set *s)
{
    bike_params p;

    bike_search_apply(cfg, x, &p);
    bike_study_eval_params(&p, s);
}

void bike_study_set_full(const bike_study_set *s, bike_stable_set *out)
{
    size_t i;

    memset(out, 0, sizeof(*out));
    out->n = s->n;
    for (i = 0; i < s->n; i++) {
        out->iv[i] = s->iv[i];
    }
}

void bike_study_cell_of(const bike_study_set *s, double vmax,
                        bike_study_cell *c)
{
    bike_stable_set full;

    bike_study_set_full(s, &full);
    c->lowest = bike_eig_lowest_stable(&full);
    c->upper = (s->n > 0) ? s->iv[0].hi : nan("");
    c->weave = bike_eig_weave_speed(&full);
    c->capsize = bike_eig_capsize_speed(&full);
    if ((s->status == BIKE_STUDY_STABLE) && !(c->lowest <= vmax)) {
        c->status = BIKE_STUDY_NONE;
    } else {
        c->status = s->status;
    }
}

/* ---- fronts ------------------------------------------------------------- */

/* The peak HQM of p at the config's handling speed (the max_hqm row's
 * handling_at: the same rider model and grid as the search's row); NAN
 * where the rider model has no gains or its loop is unstable (the row's
 * score is then a penalty, not an HQM). */
static double peak_hqm(const bike_search_config *cfg, const bike_params *p)
{
    bike_handling_plant pl;
    bike_handling_opts o;
    bike_handling_point pt;
    bike_model m;
    double score;

    if (bike_model_from_params(p, &m, NULL) != BIKE_OK) {
        return nan("");
    }
    bike_handling_plant_of(&m, p, &pl);
    bike_handling_defaults(&o);
    if ((bike_handling_score_at(&pl, &o, cfg->handling_at, &pt, &score,
                                NULL) != BIKE_OK) ||
        !pt.g.found || !pt.stable) {
        return nan("");
    }
    return pt.peak;
}

double bike_study_achieved(const bike_study_front *f, const double x[],
                           const bike_params *p, const bike_search_eval *ev,
                           double level)
{
    if (f->kind == BIKE_GOAL_VARIABLE) {
        return x[f->var];
    }
    /* Range constraints on a quantity of the design: its value. */
    if (strcmp(f->param->key, "total_mass") == 0) {
        return bike_params_total_mass(p);
    }
    if (strcmp(f->param->key, "fork_offset") == 0) {
        return ev->fork_offset;
    }
    if (strcmp(f->param->key, "max_hqm") == 0) {
        return peak_hqm(&f->search.cfg, p);
    }
    return level;
}

/* j at least as good as i in both, better in one: better by more than
 * what the searches resolve (the tie tolerances of the values: two
 * searches that end on one design differ there, and neither is better). */
static int dominates(const bike_study_fpoint *j, const bike_study_fpoint *i,
                     int better)
{
    double dg = (double)better * (j->achieved - i->achieved);
    double dv = i->ev.lowest - j->ev.lowest;
    double tg = BIKE_STUDY_GOAL_TIE_RTOL * fmax(fabs(i->achieved),
                                                fabs(j->achieved));
    double tv = BIKE_STUDY_TIE_RTOL * fmax(fabs(i->ev.lowest),
                                           fabs(j->ev.lowest));

    if (fabs(dg) <= tg) {
        dg = 0.0;
    }
    if (fabs(dv) <= tv) {
        dv = 0.0;
    }
    return (dg >= 0.0) && (dv >= 0.0) && ((dg > 0.0) || (dv > 0.0));
}

void bike_study_pareto(bike_study_fpoint *pt, size_t n, int better)
{
    size_t i, j;

    for (i = 0; i < n; i++) {
        pt[i].pareto = pt[i].feasible && isfinite(pt[i].ev.lowest);
        for (j = 0; (j < n) && pt[i].pareto; j++) {
            if ((j != i) && pt[j].feasible && isfinite(pt[j].ev.lowest) &&
                dominates(&pt[j], &pt[i], better)) {
                pt[i].pareto = 0;
            }
        }
    }
}

static int digits(size_t n)
{
    int d = 1;

    while (n >= 10) {
        n /= 10;
        d++;
    }
    return (d < 2) ? 2 : d;
}

void bike_study_front_file(const bike_study_front *f, size_t k, char *buf,
                           size_t cap)
{
    (void)snprintf(buf, cap, "fronts/%s_%0*zu.json", f->name,
                   digits(f->points - 1), k);
}

void bike_study_front_design(const bike_study_file *sf, const char *cfg_path,
                             size_t i, size_t k, const bike_study_fpoint *pt,
                             bike_design *d)
{
    const bike_study_front *f = &sf->front[i];
    const char *unit = bike_params_unit_text(
        (f->kind == BIKE_GOAL_VARIABLE)
            ? bike_search_var_unit(&f->search.cfg.var[f->var])
            : f->param->unit);

    memset(d, 0, sizeof(*d));
    d->p = pt->p;
    (void)snprintf(d->name, sizeof(d->name), "%.60s_%.48s_%0*zu", sf->name,
                   f->name, digits(f->points - 1), k);
    (void)snprintf(d->description, sizeof(d->description),
                   "Study %.60s, front %.48s, point %zu of %zu: the lowest "
                   "self-stable speed with %s %s %.6g%s%s (search %.200s)",
                   sf->name, f->name, k + 1, f->points, f->goal,
                   (f->kind == BIKE_GOAL_PARAM &&
                    f->param->kind == BIKE_SPARAM_NUMBER)
                       ? "="
                       : ((f->bound == 0) ? ">=" : "<="),
                   pt->level, (unit[0] != '\0') ? " " : "", unit,
                   f->search.name);
    (void)snprintf(d->source, sizeof(d->source),
                   "bikedesign study %.300s, seed %lu", cfg_path,
                   f->search.cfg.seed);
}

/* The search of front f at level k; its winner into pt. */
static int run_front_point(const bike_study_front *f, size_t k,
                           bike_study_fpoint *pt, bike_err *err)
{
    bike_search_config *cfg = malloc(sizeof(*cfg));
    bike_search_run_opts ro;
    bike_search_result *r = NULL;
    int st;

    memset(pt, 0, sizeof(*pt));
    pt->level = bike_io_study_front_level(f, k);
    pt->ev.lowest = nan("");
    pt->achieved = nan("");
    if (cfg == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    memset(&ro, 0, sizeof(ro));
    ro.threads = 1; /* the study's threads run the points */
    st = bike_io_study_front_config(f, pt->level, cfg, err);
    if (st == BIKE_OK) {
        st = bike_search_run(cfg, &ro, &r, err);
    }
    if (st == BIKE_OK) {
        const bike_search_candidate *w = &r->top[0];
        memcpy(pt->x, w->x, sizeof(pt->x));
        pt->p = w->p;
        pt->ev = w->ev;
        pt->feasible = w->ev.feasible;
        pt->evaluations = r->evaluations;
        bike_study_eval_params(&pt->p, &pt->set);
        pt->achieved = bike_study_achieved(f, pt->x, &pt->p, &pt->ev,
                                           pt->level);
    }
    pt->status = st;
    bike_search_result_free(r);
    free(cfg);
    /* A failed search is a result of this point, unless memory ran out. */
    return (st == BIKE_ENOMEM) ? st : BIKE_OK;
}

/* ---- jobs ----------------------------------------------------------------- */

typedef enum job_kind { JOB_FRONT, JOB_MAP, JOB_SWEEP } job_kind;

typedef struct job {
    job_kind kind;
    size_t item;  /* which front, map or sweep */
    size_t first; /* front point, map row, first sweep point */
    size_t count; /* records: 1 point, a row's cells, a chunk's points */
} job;

/* Visits every job in order; returns their number. */
static size_t plan(const bike_study_file *sf, job *jobs)
{
    size_t n = 0, i, k;

    for (i = 0; i < sf->nfronts; i++) {
        for (k = 0; k < sf->front[i].points; k++, n++) {
            if (jobs != NULL) {
                jobs[n] = (job){JOB_FRONT, i, k, 1};
            }
        }
    }
    for (i = 0; i < sf->nmaps; i++) {
        for (k = 0; k < sf->map[i].y.points; k++, n++) {
            if (jobs != NULL) {
                jobs[n] = (job){JOB_MAP, i, k, sf->map[i].x.points};
            }
        }
    }
    for (i = 0; i < sf->nsweeps; i++) {
        size_t np = sf->sweep[i].x.points;
        for (k = 0; k < np; k += BIKE_STUDY_SWEEP_CHUNK, n++) {
            if (jobs != NULL) {
                size_t c = np - k;
                jobs[n] = (job){JOB_SWEEP, i, k,
                                (c < BIKE_STUDY_SWEEP_CHUNK)
                                    ? c
                                    : BIKE_STUDY_SWEEP_CHUNK};
            }
        }
    }
    return n;
}

size_t bike_study_njobs(const bike_study_file *sf)
{
    return plan(sf, NULL);
}

/* Where a job's records live, and their size in bytes. */
static void *job_data(const bike_study_result *r, const job *j,
                      size_t *bytes)
{
    switch (j->kind) {
    case JOB_FRONT:
        *bytes = sizeof(bike_study_fpoint);
        return &r->front[j->item][j->first];
    case JOB_MAP:
        *bytes = j->count * sizeof(bike_study_cell);
        return &r->map[j->item][j->first * j->count];
    case JOB_SWEEP:
        *bytes = j->count * sizeof(bike_study_set);
        return &r->sweep[j->item][j->first];
    }
    *bytes = 0;
    return NULL;
}

/* The search configs of the sweeps and maps, built once. */
typedef struct grids {
    bike_search_config sweep[BIKE_STUDY_MAX_ITEMS];
    bike_search_config map[BIKE_STUDY_MAX_ITEMS];
} grids;

static int run_job(const bike_study_file *sf, const grids *g,
                   bike_study_result *r, const job *j, bike_err *err)
{
    double x[2];
    size_t i;

    switch (j->kind) {
    case JOB_FRONT:
        return run_front_point(&sf->front[j->item], j->first,
                               &r->front[j->item][j->first], err);
    case JOB_MAP: {
        const bike_study_map *m = &sf->map[j->item];
        bike_study_cell *row = &r->map[j->item][j->first * j->count];
        x[1] = bike_io_study_grid_value(&m->y, j->first);
        for (i = 0; i < j->count; i++) {
            bike_study_set s;
            x[0] = bike_io_study_grid_value(&m->x, i);
            bike_study_eval(&g->map[j->item], x, &s);
            bike_study_cell_of(&s, m->vmax, &row[i]);
        }
        return BIKE_OK;
    }
    case JOB_SWEEP: {
        const bike_study_sweep *w = &sf->sweep[j->item];
        for (i = j->first; i < j->first + j->count; i++) {
            x[0] = bike_io_study_grid_value(&w->x, i);
            bike_study_eval(&g->sweep[j->item], x, &r->sweep[j->item][i]);
        }
        return BIKE_OK;
    }
    }
    return BIKE_OK;
}

/* ---- atlases -------------------------------------------------------------- */

/* Words before the variable bins, and of one variable bin. */
static size_t atlas_head(size_t bins)
{
    return BIKE_ATLAS_NTOTALS + (size_t)(BIKE_ATLAS_NQ + 1) * (bins + 2);
}

static size_t atlas_vb_words(size_t bins)
{
    return BIKE_ATLAS_VB_HIST + (size_t)BIKE_ATLAS_NQ * (bins + 2);
}

bike_study_atlas_counts *bike_study_atlas_new(const bike_study_atlas *a)
{
    bike_study_atlas_counts *c = calloc(1, sizeof(*c));

    if (c == NULL) {
        return NULL;
    }
    c->bins = a->bins;
    c->nvars = a->search.cfg.nvars;
    c->var_bins = a->var_bins;
    c->vmax = a->vmax;
    c->nwords = atlas_head(c->bins) +
                c->nvars * c->var_bins * atlas_vb_words(c->bins);
    c->data = calloc(c->nwords, sizeof(uint64_t));
    if (c->data == NULL) {
        free(c);
        return NULL;
    }
    return c;
}

void bike_study_atlas_free(bike_study_atlas_counts *c)
{
    if (c != NULL) {
        free(c->data);
        free(c);
    }
}

uint64_t *bike_study_atlas_hist(const bike_study_atlas_counts *c, int q)
{
    return c->data + BIKE_ATLAS_NTOTALS + (size_t)q * (c->bins + 2);
}

uint64_t *bike_study_atlas_speeds(const bike_study_atlas_counts *c)
{
    return c->data + BIKE_ATLAS_NTOTALS +
           (size_t)BIKE_ATLAS_NQ * (c->bins + 2);
}

uint64_t *bike_study_atlas_var(const bike_study_atlas_counts *c, size_t v,
                               size_t b)
{
    return c->data + atlas_head(c->bins) +
           (v * c->var_bins + b) * atlas_vb_words(c->bins);
}

size_t bike_study_atlas_bin(const bike_study_atlas_counts *c, double v)
{
    double k;

    if (isnan(v)) {
        return c->bins + 1;
    }
    if (!(v < c->vmax)) {
        return c->bins;
    }
    k = floor(v / c->vmax * (double)c->bins);
    if (!(k >= 0.0)) {
        return 0;
    }
    return (k >= (double)c->bins) ? c->bins - 1 : (size_t)k;
}

/* Speed k of the fraction stable at each speed. */
static double atlas_speed(const bike_study_atlas_counts *c, size_t k)
{
    return c->vmax * ((double)k / (double)c->bins);
}

/* The first k <= bins with v_k > v (strict) or v_k >= v; bins + 1 when
 * none. */
static size_t atlas_first(const bike_study_atlas_counts *c, double v,
                          int strict)
{
    size_t k;
    double g;

    if (!(v <= c->vmax)) {
        return c->bins + 1;
    }
    g = floor(v / c->vmax * (double)c->bins);
    k = (g <= 0.0) ? 0 : (size_t)g;
    if (k > c->bins) {
        k = c->bins;
    }
    while ((k > 0) && (strict ? (atlas_speed(c, k - 1) > v)
                              : (atlas_speed(c, k - 1) >= v))) {
        k--;
    }
    while ((k <= c->bins) && !(strict ? (atlas_speed(c, k) > v)
                                      : (atlas_speed(c, k) >= v))) {
        k++;
    }
    return k;
}

void bike_study_atlas_point(const bike_study_atlas *a, size_t i, double u[],
                            double x[])
{
    const bike_search_config *cfg = &a->search.cfg;
    size_t j;

    bike_num_halton_point((uint64_t)i + 1, cfg->nvars, u);
    for (j = 0; j < cfg->nvars; j++) {
        x[j] = cfg->var[j].lo + u[j] * (cfg->var[j].hi - cfg->var[j].lo);
    }
}

void bike_study_atlas_add(bike_study_atlas_counts *c, const double u[],
                          const bike_study_set *s)
{
    size_t h = c->bins + 2, q, j, k, b[BIKE_ATLAS_NQ];
    uint64_t *sp = bike_study_atlas_speeds(c);
    int real = (s->status != BIKE_STUDY_UNREAL);
    int stable = (s->status == BIKE_STUDY_STABLE);

    c->data[BIKE_ATLAS_DESIGNS]++;
    switch (s->status) {
    case BIKE_STUDY_STABLE:
        c->data[BIKE_ATLAS_STABLE]++;
        break;
    case BIKE_STUDY_NONE:
        c->data[BIKE_ATLAS_NONE]++;
        break;
    case BIKE_STUDY_UNREAL:
        c->data[BIKE_ATLAS_UNREAL]++;
        break;
    default:
        c->data[BIKE_ATLAS_FAILED]++;
        break;
    }
    if (stable) {
        bike_stable_set full;
        bike_study_set_full(s, &full);
        b[BIKE_ATLAS_LOWEST] = bike_study_atlas_bin(c, s->iv[0].lo);
        b[BIKE_ATLAS_WEAVE] = bike_study_atlas_bin(c,
                                                   bike_eig_weave_speed(&full));
        b[BIKE_ATLAS_CAPSIZE] =
            bike_study_atlas_bin(c, bike_eig_capsize_speed(&full));
        b[BIKE_ATLAS_WIDTH] =
            bike_study_atlas_bin(c, s->iv[0].hi - s->iv[0].lo);
        for (q = 0; q < BIKE_ATLAS_NQ; q++) {
            bike_study_atlas_hist(c, (int)q)[b[q]]++;
        }
        /* The speeds inside each interval, as differences (wrapping
         * unsigned arithmetic: the sums come out right). */
        for (k = 0; k < s->n; k++) {
            sp[atlas_first(c, s->iv[k].lo, 1)]++;
            sp[atlas_first(c, s->iv[k].hi, 0)]--;
        }
    }
    for (j = 0; j < c->nvars; j++) {
        double g = floor(u[j] * (double)c->var_bins);
        size_t vb = (g <= 0.0) ? 0
                    : (g >= (double)c->var_bins) ? c->var_bins - 1
                                                 : (size_t)g;
        uint64_t *w = bike_study_atlas_var(c, j, vb);
        w[BIKE_ATLAS_VB_DESIGNS]++;
        w[BIKE_ATLAS_VB_REAL] += (uint64_t)real;
        if (stable) {
            w[BIKE_ATLAS_VB_STABLE]++;
            for (q = 0; q < BIKE_ATLAS_NQ; q++) {
                w[BIKE_ATLAS_VB_HIST + q * h + b[q]]++;
            }
        }
    }
}

void bike_study_atlas_run_range(const bike_study_atlas *a, size_t first,
                                size_t n, bike_study_atlas_counts *c)
{
    double u[BIKE_NUM_HALTON_MAX_DIM], x[BIKE_SEARCH_MAX_VARS];
    size_t i;

    for (i = first; i < first + n; i++) {
        bike_study_set s;
        bike_study_atlas_point(a, i, u, x);
        bike_study_eval(&a->search.cfg, x, &s);
        bike_study_atlas_add(c, u, &s);
    }
}

void bike_study_atlas_merge(bike_study_atlas_counts *c,
                            const bike_study_atlas_counts *d)
{
    size_t i;

    for (i = 0; i < c->nwords; i++) {
        c->data[i] += d->data[i];
    }
}

void bike_study_atlas_finish(bike_study_atlas_counts *c)
{
    uint64_t *sp = bike_study_atlas_speeds(c), run = 0;
    size_t k;

    for (k = 0; k <= c->bins; k++) {
        run += sp[k];
        sp[k] = run;
    }
    sp[c->bins + 1] = 0;
}

double bike_study_atlas_quantile(const bike_study_atlas_counts *c,
                                 const uint64_t *h, double p)
{
    uint64_t total = 0, run = 0;
    double target, w = c->vmax / (double)c->bins;
    size_t k;

    for (k = 0; k <= c->bins; k++) {
        total += h[k];
    }
    if (total == 0) {
        return nan("");
    }
    target = p * (double)total;
    for (k = 0; k < c->bins; k++) {
        if ((double)(run + h[k]) >= target && (h[k] > 0)) {
            return w * ((double)k + (target - (double)run) / (double)h[k]);
        }
        run += h[k];
    }
    return HUGE_VAL;
}

/* The chunks of one atlas on the threads of this rank: job j (designs
 * j CHUNK ..) runs here when j mod size = rank; each thread counts into
 * its own counts, summed at the end. */
typedef struct atlas_pool {
    const bike_study_atlas *a;
    size_t rank, size, njobs;  /* njobs: of the whole atlas */
    size_t next;               /* this rank's k-th job: rank + k size */
    pthread_mutex_t lock;
    const bike_study_run_opts *o;
    size_t done, done0, total; /* progress */
} atlas_pool;

typedef struct atlas_worker {
    atlas_pool *p;
    bike_study_atlas_counts *c;
} atlas_worker;

static void *atlas_work(void *arg)
{
    atlas_worker *w = arg;
    atlas_pool *p = w->p;

    for (;;) {
        size_t j, first, n;
        pthread_mutex_lock(&p->lock);
        j = p->rank + p->next * p->size;
        p->next++;
        pthread_mutex_unlock(&p->lock);
        if (j >= p->njobs) {
            break;
        }
        first = j * BIKE_STUDY_ATLAS_CHUNK;
        n = p->a->designs - first;
        if (n > BIKE_STUDY_ATLAS_CHUNK) {
            n = BIKE_STUDY_ATLAS_CHUNK;
        }
        bike_study_atlas_run_range(p->a, first, n, w->c);
        pthread_mutex_lock(&p->lock);
        p->done++;
        if (p->o->progress != NULL) {
            p->o->progress(p->o->progress_ctx, p->done0 + p->done, p->total);
        }
        pthread_mutex_unlock(&p->lock);
    }
    return NULL;
}

static size_t atlas_njobs(const bike_study_atlas *a)
{
    return (a->designs + BIKE_STUDY_ATLAS_CHUNK - 1) / BIKE_STUDY_ATLAS_CHUNK;
}

/* This rank's jobs of every atlas. */
static size_t atlas_mine(const bike_study_file *sf, const bike_study_comm *c)
{
    size_t n = 0, i, j;

    for (i = 0; i < sf->natlases; i++) {
        size_t nj = atlas_njobs(&sf->atlas[i]);
        j = (size_t)c->rank;
        n += (nj > j) ? (nj - j + (size_t)c->size - 1) / (size_t)c->size : 0;
    }
    return n;
}

/* Atlas i on this rank's threads into *out (this rank's counts). */
static int atlas_rank(const bike_study_atlas *a, const bike_study_comm *cm,
                      const bike_study_run_opts *o, size_t *done0,
                      size_t total, bike_study_atlas_counts **out)
{
    pthread_t tid[BIKE_STUDY_MAX_THREADS];
    atlas_worker w[BIKE_STUDY_MAX_THREADS];
    atlas_pool p;
    size_t n = (o->threads > 0) ? o->threads : 1, started = 0, t;
    int st = BIKE_OK;

    if (n > BIKE_STUDY_MAX_THREADS) {
        n = BIKE_STUDY_MAX_THREADS;
    }
    memset(&p, 0, sizeof(p));
    p.a = a;
    p.rank = (size_t)cm->rank;
    p.size = (size_t)cm->size;
    p.njobs = atlas_njobs(a);
    p.o = o;
    p.done0 = *done0;
    p.total = total;
    *out = NULL;
    for (t = 0; t < n; t++) {
        w[t].p = &p;
        w[t].c = bike_study_atlas_new(a);
        if (w[t].c == NULL) {
            st = BIKE_ENOMEM;
        }
    }
    if (st == BIKE_OK) {
        pthread_mutex_init(&p.lock, NULL);
        for (t = 0; t < n; t++) {
            if (pthread_create(&tid[t], NULL, atlas_work, &w[t]) != 0) {
                break;
            }
            started++;
        }
        if (started == 0) {
            atlas_work(&w[0]);
        }
        for (t = 0; t < started; t++) {
            pthread_join(tid[t], NULL);
        }
        pthread_mutex_destroy(&p.lock);
        for (t = 1; t < n; t++) {
            bike_study_atlas_merge(w[0].c, w[t].c);
        }
        *out = w[0].c;
        w[0].c = NULL;
    }
    for (t = 0; t < n; t++) {
        bike_study_atlas_free(w[t].c);
    }
    *done0 += p.done;
    return st;
}

/* Several ranks: rank 0 sums every rank's counts into c. */
static int atlas_gather(const bike_study_comm *cm, bike_study_atlas_counts *c,
                        bike_err *err)
{
    size_t bytes = c->nwords * sizeof(uint64_t), r, i;
    size_t *counts = NULL;
    uint64_t *recv = NULL;
    int st;

    if (cm->rank == 0) {
        counts = calloc((size_t)cm->size, sizeof(*counts));
        recv = malloc((size_t)cm->size * bytes + 1);
        for (r = 0; (counts != NULL) && (r < (size_t)cm->size); r++) {
            counts[r] = bytes;
        }
    }
    st = bike_study_comm_all(cm, (cm->rank != 0) ||
                                     ((counts != NULL) && (recv != NULL)))
             ? BIKE_OK
             : bike_err_set(err, BIKE_ENOMEM, "out of memory");
    if (st == BIKE_OK) {
        st = bike_study_comm_gather(cm, c->data, bytes, recv, counts, err);
    }
    if ((st == BIKE_OK) && (cm->rank == 0)) {
        /* Rank 0's own counts are recv's first block: start from zero. */
        memset(c->data, 0, bytes);
        for (r = 0; r < (size_t)cm->size; r++) {
            const uint64_t *d = recv + r * c->nwords;
            for (i = 0; i < c->nwords; i++) {
                c->data[i] += d[i];
            }
        }
    }
    free(counts);
    free(recv);
    return st;
}

/* Every atlas: this rank's share, then the sum on rank 0 (r NULL on the
 * other ranks). */
static int run_atlases(const bike_study_file *sf, const bike_study_comm *cm,
                       const bike_study_run_opts *o, size_t done0,
                       size_t total, bike_study_result *r, bike_err *err)
{
    size_t i;
    int st = BIKE_OK;

    for (i = 0; i < sf->natlases; i++) {
        bike_study_atlas_counts *c = NULL;
        st = atlas_rank(&sf->atlas[i], cm, o, &done0, total, &c);
        if (!bike_study_comm_all(cm, st == BIKE_OK)) {
            bike_study_atlas_free(c);
            return (st != BIKE_OK)
                       ? bike_err_set(err, BIKE_ENOMEM, "out of memory")
                       : bike_err_set(err, BIKE_EFAIL, "another rank failed");
        }
        if (cm->size > 1) {
            st = atlas_gather(cm, c, err);
        }
        if ((st == BIKE_OK) && (cm->rank == 0)) {
            bike_study_atlas_finish(c);
            r->atlas[i] = c;
            c = NULL;
        }
        bike_study_atlas_free(c);
        if (st != BIKE_OK) {
            return st;
        }
    }
    return st;
}

/* ---- the thread pool of one rank ----------------------------------------- */

typedef struct pool {
    const bike_study_file *sf;
    const grids *g;
    bike_study_result *r;
    const job *jobs;
    const size_t *mine; /* [nmine] indices into jobs */
    size_t nmine;
    const bike_study_run_opts *o;
    pthread_mutex_t lock;
    size_t next, done;
    size_t total;       /* progress: these jobs and the atlases' */
    int status;         /* the first failure (in the order seen) */
    bike_err err;
} pool;

static void *worker(void *arg)
{
    pool *p = arg;

    for (;;) {
        size_t k;
        bike_err e;
        int st;
        pthread_mutex_lock(&p->lock);
        k = (p->status == BIKE_OK) ? p->next++ : p->nmine;
        pthread_mutex_unlock(&p->lock);
        if (k >= p->nmine) {
            break;
        }
        st = run_job(p->sf, p->g, p->r, &p->jobs[p->mine[k]], &e);
        pthread_mutex_lock(&p->lock);
        if ((st != BIKE_OK) && (p->status == BIKE_OK)) {
            p->status = st;
            p->err = e;
        }
        p->done++;
        if (p->o->progress != NULL) {
            p->o->progress(p->o->progress_ctx, p->done, p->total);
        }
        pthread_mutex_unlock(&p->lock);
    }
    return NULL;
}

static int run_pool(pool *p, size_t threads, bike_err *err)
{
    pthread_t tid[BIKE_STUDY_MAX_THREADS];
    size_t n = (threads < p->nmine) ? threads : p->nmine, started = 0, i;

    if (n > BIKE_STUDY_MAX_THREADS) {
        n = BIKE_STUDY_MAX_THREADS;
    }
    pthread_mutex_init(&p->lock, NULL);
    for (i = 0; i < n; i++) {
        if (pthread_create(&tid[i], NULL, worker, p) != 0) {
            break;
        }
        started++;
    }
    if ((started == 0) && (p->nmine > 0)) {
        worker(p); /* no thread could start: this one works */
    }
    for (i = 0; i < started; i++) {
        pthread_join(tid[i], NULL);
    }
    pthread_mutex_destroy(&p->lock);
    if (p->status != BIKE_OK) {
        *err = p->err;
    }
    return p->status;
}

/* ---- the result ---------------------------------------------------------- */

void bike_study_result_free(bike_study_result *res)
{
    size_t i;

    if (res == NULL) {
        return;
    }
    for (i = 0; i < BIKE_STUDY_MAX_ITEMS; i++) {
        free(res->sweep[i]);
        free(res->map[i]);
        free(res->front[i]);
        bike_study_atlas_free(res->atlas[i]);
    }
    free(res);
}

static bike_study_result *result_alloc(const bike_study_file *sf)
{
    bike_study_result *r = calloc(1, sizeof(*r));
    size_t i;
    int bad = (r == NULL);

    for (i = 0; !bad && (i < sf->nsweeps); i++) {
        r->sweep[i] = calloc(sf->sweep[i].x.points, sizeof(bike_study_set));
        bad = (r->sweep[i] == NULL);
    }
    for (i = 0; !bad && (i < sf->nmaps); i++) {
        r->map[i] = calloc(sf->map[i].x.points * sf->map[i].y.points,
                           sizeof(bike_study_cell));
        bad = (r->map[i] == NULL);
    }
    for (i = 0; !bad && (i < sf->nfronts); i++) {
        r->front[i] = calloc(sf->front[i].points, sizeof(bike_study_fpoint));
        bad = (r->front[i] == NULL);
    }
    if (bad) {
        bike_study_result_free(r);
        return NULL;
    }
    r->sf = sf;
    return r;
}

/* Rank 0: the base designs and the fronts' Pareto marks. */
static void finish(const bike_study_file *sf, const grids *g,
                   bike_study_result *r)
{
    size_t i;

    if (sf->has_base) {
        bike_study_eval_params(&sf->base.p, &r->base_set);
    }
    for (i = 0; i < sf->nsweeps; i++) {
        bike_search_base_values(&g->sweep[i], &r->sweep_base[i]);
    }
    for (i = 0; i < sf->nmaps; i++) {
        bike_search_base_values(&g->map[i], r->map_base[i]);
    }
    for (i = 0; i < sf->nfronts; i++) {
        const bike_study_front *f = &sf->front[i];
        const bike_search_config *c = &f->search.cfg;
        double x[BIKE_SEARCH_MAX_VARS];
        bike_search_eval ev;
        bike_study_eval_params(&c->base, &r->front_base_set[i]);
        bike_search_base_values(c, x);
        memset(&ev, 0, sizeof(ev));
        ev.fork_offset = bike_quant_value(&c->base, BIKE_QUANT_FORK_OFFSET);
        r->front_base_achieved[i] =
            bike_study_achieved(f, x, &c->base, &ev, nan(""));
        bike_study_pareto(r->front[i], f->points, f->better);
    }
    for (i = 0; i < sf->natlases; i++) {
        bike_study_eval_params(&sf->atlas[i].search.cfg.base,
                               &r->atlas_base_set[i]);
    }
}

/* Several ranks: rank 0 gathers the records of every job. */
static int gather(const bike_study_comm *c, bike_study_result *r,
                  const job *jobs, size_t njobs, bike_err *err)
{
    size_t *counts = NULL, total = 0, nsend = 0, i, bytes, off;
    unsigned char *send = NULL, *recv = NULL;
    int rank, st;

    for (i = (size_t)c->rank; i < njobs; i += (size_t)c->size) {
        (void)job_data(r, &jobs[i], &bytes);
        nsend += bytes;
    }
    send = malloc(nsend + 1);
    if (c->rank == 0) {
        counts = calloc((size_t)c->size, sizeof(*counts));
        for (i = 0; (counts != NULL) && (i < njobs); i++) {
            (void)job_data(r, &jobs[i], &bytes);
            counts[i % (size_t)c->size] += bytes;
            total += bytes;
        }
        recv = malloc(total + 1);
    }
    st = bike_study_comm_all(c, (send != NULL) &&
                                    ((c->rank != 0) ||
                                     ((counts != NULL) && (recv != NULL))))
             ? BIKE_OK
             : bike_err_set(err, BIKE_ENOMEM, "out of memory");
    if (st == BIKE_OK) {
        for (off = 0, i = (size_t)c->rank; i < njobs; i += (size_t)c->size) {
            const void *d = job_data(r, &jobs[i], &bytes);
            memcpy(send + off, d, bytes);
            off += bytes;
        }
        st = bike_study_comm_gather(c, send, nsend, recv, counts, err);
    }
    if ((st == BIKE_OK) && (c->rank == 0)) {
        /* Rank by rank, each rank's jobs in order. */
        for (off = 0, rank = 0; rank < c->size; rank++) {
            for (i = (size_t)rank; i < njobs; i += (size_t)c->size) {
                void *d = job_data(r, &jobs[i], &bytes);
                memcpy(d, recv + off, bytes);
                off += bytes;
            }
        }
    }
    free(send);
    free(recv);
    free(counts);
    return st;
}

int bike_study_run(const bike_study_file *sf, const bike_study_run_opts *o,
                   bike_study_result **out, bike_err *err)
{
    static const bike_study_comm alone = {0, 1, 0};
    const bike_study_comm *c = ((o != NULL) && (o->comm != NULL)) ? o->comm
                                                                  : &alone;
    bike_study_result *r = result_alloc(sf);
    size_t njobs = plan(sf, NULL), nmine = 0, i;
    job *jobs = calloc(njobs + 1, sizeof(*jobs));
    size_t *mine = calloc(njobs + 1, sizeof(*mine));
    grids *g = malloc(sizeof(*g));
    static const bike_study_run_opts none = {1, NULL, NULL, NULL};
    pool p;
    int st = BIKE_OK;

    *out = NULL;
    if (!bike_study_comm_all(c, (r != NULL) && (jobs != NULL) &&
                                    (mine != NULL) && (g != NULL))) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
        goto done;
    }
    r->njobs = plan(sf, jobs);
    for (i = 0; i < sf->nsweeps; i++) {
        bike_io_study_grid_config(sf, &sf->sweep[i].x, 1, &g->sweep[i]);
    }
    for (i = 0; i < sf->nmaps; i++) {
        const bike_study_grid two[2] = {sf->map[i].x, sf->map[i].y};
        bike_io_study_grid_config(sf, two, 2, &g->map[i]);
    }
    for (i = (size_t)c->rank; i < njobs; i += (size_t)c->size) {
        mine[nmine++] = i;
    }
    memset(&p, 0, sizeof(p));
    p.sf = sf;
    p.g = g;
    p.r = r;
    p.jobs = jobs;
    p.mine = mine;
    p.nmine = nmine;
    p.total = nmine + atlas_mine(sf, c);
    p.o = (o != NULL) ? o : &none;
    p.status = BIKE_OK;
    st = run_pool(&p, (p.o->threads > 0) ? p.o->threads : 1, err);
    /* Every rank learns whether all ranks finished. */
    if (!bike_study_comm_all(c, st == BIKE_OK)) {
        if (st == BIKE_OK) {
            st = bike_err_set(err, BIKE_EFAIL, "another rank failed");
        }
        goto done;
    }
    if (c->size > 1) {
        st = gather(c, r, jobs, njobs, err);
        if (st != BIKE_OK) {
            goto done;
        }
    }
    st = run_atlases(sf, c, p.o, nmine, p.total, r, err);
    if (st != BIKE_OK) {
        goto done;
    }
    if (c->rank == 0) {
        finish(sf, g, r);
        *out = r;
        r = NULL;
    }
done:
    bike_study_result_free(r);
    free(jobs);
    free(mine);
    free(g);
    return st;
}
