/* test_study.c: the jobs of a study (bike_study.h) against published
 * numbers and independent methods, and the properties that make a study
 * trustworthy: every map cell is the design at its own grid values, the
 * results do not depend on the number of threads, a front's winners obey
 * the level they were searched at, and the Pareto marks are right.
 *
 * Sources: Meijaard, Papadopoulos, Ruina & Schwab (2007), Proc. R. Soc. A
 * 463:1955-1982, Table 1 (the benchmark) and Table 2a: weave speed
 * v_w = 4.29238253634111 m/s, capsize speed v_c = 6.02426201538837 m/s.
 * Configs are parsed as designs/studies/test.json. */
#include "bike_test.h"

#include "bike_eig.h"
#include "bike_io_study.h"
#include "bike_model.h"
#include "bike_numeric.h"
#include "bike_params.h"
#include "bike_search.h"
#include "bike_study.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double V_WEAVE = 4.29238253634111;   /* MPRS07 Table 2a */
static const double V_CAPSIZE = 6.02426201538837; /* MPRS07 Table 2a */

static bike_study_file *load(const char *text)
{
    bike_study_file *f = malloc(sizeof(*f));
    bike_err err;

    assert_non_null(f);
    if (bike_io_parse_study(text, strlen(text), "designs/studies/test.json",
                            f, &err) != BIKE_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    return f;
}

static bike_study_result *run(const bike_study_file *f, size_t threads)
{
    bike_study_run_opts o = {threads, NULL, NULL, NULL};
    bike_study_result *r = NULL;
    bike_err err;

    if (bike_study_run(f, &o, &r, &err) != BIKE_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    assert_non_null(r);
    return r;
}

/* The benchmark's set is [v_w, v_c] with the kinds of its ends. */
static void test_benchmark(void **state)
{
    bike_params p;
    bike_study_set s;
    bike_study_cell c;

    (void)state;
    bike_params_benchmark(&p);
    bike_study_eval_params(&p, &s);
    assert_int_equal(s.status, BIKE_STUDY_STABLE);
    assert_int_equal(s.n, 1);
    assert_close(s.iv[0].lo, V_WEAVE, 1e-13, 0.0);
    assert_close(s.iv[0].hi, V_CAPSIZE, 1e-13, 0.0);
    assert_int_equal(s.iv[0].lo_kind, BIKE_BOUND_WEAVE);
    assert_int_equal(s.iv[0].hi_kind, BIKE_BOUND_CAPSIZE);
    bike_study_cell_of(&s, 10.0, &c);
    assert_int_equal(c.status, BIKE_STUDY_STABLE);
    assert_close(c.lowest, V_WEAVE, 1e-13, 0.0);
    assert_close(c.weave, V_WEAVE, 1e-13, 0.0);
    assert_close(c.capsize, V_CAPSIZE, 1e-13, 0.0);
    /* Stable only above vmax: none on a map. */
    bike_study_cell_of(&s, 4.0, &c);
    assert_int_equal(c.status, BIKE_STUDY_NONE);
    /* A design that cannot exist. */
    p.rF = -0.1;
    bike_study_eval_params(&p, &s);
    assert_int_equal(s.status, BIKE_STUDY_UNREAL);
}

/* The largest real part of the eigenvalues at v (dgeev). */
static double max_re(const bike_model *m, double v)
{
    bike_eig_ws *ws = bike_eig_ws_alloc();
    double r = nan("");

    assert_non_null(ws);
    assert_int_equal(bike_eig_max_real(ws, m, v, &r), BIKE_OK);
    bike_eig_ws_free(ws);
    return r;
}

/* A trail sweep through the benchmark's own trail (0.08 m at point 8):
 * there the set is MPRS07's; at every point the capsize end equals the
 * closed form of det(g K0 + v^2 K2) = 0, linear in v^2 because the first
 * column of K2 is zero (MPRS07 Appendix A: K2[0][0] = K2[1][0] = 0):
 *   v_c^2 = -g (K0_00 K0_11 - K0_01 K0_10) / (K0_00 K2_11 - K0_10 K2_01),
 * and the weave end is a Hopf crossing: the largest real part (dgeev) is
 * positive just below it and negative just above. */
static void test_sweep(void **state)
{
    bike_study_file *f = load(
        "{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
        "\"c\", \"range\": [0.0, 0.2], \"points\": 21}]}");
    bike_study_result *r = run(f, 2);
    bike_search_config *cfg = malloc(sizeof(*cfg));
    size_t i, nweave = 0;

    (void)state;
    assert_non_null(cfg);
    bike_io_study_grid_config(f, &f->sweep[0].x, 1, cfg);
    assert_close(r->sweep_base[0], 0.08, 0.0, 0.0);
    assert_close(r->sweep[0][8].iv[0].lo, V_WEAVE, 1e-13, 0.0);
    assert_close(r->sweep[0][8].iv[0].hi, V_CAPSIZE, 1e-13, 0.0);
    for (i = 0; i < f->sweep[0].x.points; i++) {
        const bike_study_set *s = &r->sweep[0][i];
        double x = bike_io_study_grid_value(&f->sweep[0].x, i);
        bike_params p;
        bike_model m;
        bike_stable_set full;
        double K0[4], K2[4], u, vw, vc;
        size_t k;
        bike_search_apply(cfg, &x, &p);
        assert_int_equal(bike_model_from_params(&p, &m, NULL), BIKE_OK);
        for (k = 0; k < 4; k++) {
            K0[k] = m.K0[k];
            K2[k] = m.K2[k];
        }
        assert_close(K2[0], 0.0, 0.0, 0.0);
        assert_close(K2[2], 0.0, 0.0, 0.0);
        u = -m.g * (K0[0] * K0[3] - K0[1] * K0[2]) /
            (K0[0] * K2[3] - K0[2] * K2[1]);
        bike_study_set_full(s, &full);
        vc = bike_eig_capsize_speed(&full);
        if (isfinite(vc)) {
            assert_close(vc, sqrt(u), 1e-12, 0.0);
        }
        vw = bike_eig_weave_speed(&full);
        if (isfinite(vw)) {
            nweave++;
            assert_true(max_re(&m, vw * (1.0 - 1e-6)) > 0.0);
            assert_true(max_re(&m, vw * (1.0 + 1e-6)) < 0.0);
        }
    }
    assert_true(nweave >= 15);
    free(cfg);
    bike_study_result_free(r);
    free(f);
}

/* Every map cell (i, j) is the design at x_i and y_j (not transposed: nx
 * and ny differ), and the cell at the benchmark's own values holds its
 * speeds. */
static void test_map_cells(void **state)
{
    bike_study_file *f = load(
        "{\"base\": \"../benchmark.json\", \"maps\": [{\"x\": {\"variable\": "
        "\"c\", \"range\": [0.04, 0.12], \"points\": 5}, \"y\": "
        "{\"variable\": \"mH\", \"range\": [2, 12], \"points\": 6}}]}");
    bike_study_result *r = run(f, 3);
    bike_search_config *cfg = malloc(sizeof(*cfg));
    const bike_study_map *m = &f->map[0];
    size_t i, j;

    (void)state;
    assert_non_null(cfg);
    {
        const bike_study_grid two[2] = {m->x, m->y};
        bike_io_study_grid_config(f, two, 2, cfg);
    }
    for (j = 0; j < m->y.points; j++) {
        for (i = 0; i < m->x.points; i++) {
            double x[2] = {bike_io_study_grid_value(&m->x, i),
                           bike_io_study_grid_value(&m->y, j)};
            const bike_study_cell *c = &r->map[0][j * m->x.points + i];
            bike_study_set s;
            bike_study_cell want;
            bike_study_eval(cfg, x, &s);
            bike_study_cell_of(&s, m->vmax, &want);
            assert_int_equal(c->status, want.status);
            assert_close(c->lowest, want.lowest, 0.0, 0.0);
            assert_close(c->capsize, want.capsize, 0.0, 0.0);
        }
    }
    /* c = 0.08 is x_2, mH = 4 is y_1. */
    assert_close(r->map[0][1 * 5 + 2].lowest, V_WEAVE, 1e-13, 0.0);
    assert_close(r->map[0][1 * 5 + 2].capsize, V_CAPSIZE, 1e-13, 0.0);
    assert_close(r->map_base[0][0], 0.08, 0.0, 0.0);
    assert_close(r->map_base[0][1], 4.0, 0.0, 0.0);
    free(cfg);
    bike_study_result_free(r);
    free(f);
}

/* A small search of the benchmark's wheelbase and trail, for fronts. */
#define SMALL_FRONTS                                                        \
    "\"fronts\": [{\"search\": \"../../tests/data/study_search.json\", "    \
    "\"goal\": \"cruise_speed\", \"range\": [4.5, 7.5], \"points\": 4}, "   \
    "{\"name\": \"mass\", \"search\": "                                     \
    "\"../../tests/data/study_search.json\", \"goal\": \"total_mass\", "    \
    "\"bound\": \"upper\", \"range\": [93.0, 96.0], \"points\": 3}]"

static void same_results(const bike_study_file *f,
                         const bike_study_result *a,
                         const bike_study_result *b)
{
    size_t k;

    for (k = 0; k < f->nsweeps; k++) {
        assert_memory_equal(a->sweep[k], b->sweep[k],
                            f->sweep[k].x.points * sizeof(bike_study_set));
    }
    for (k = 0; k < f->nmaps; k++) {
        assert_memory_equal(a->map[k], b->map[k],
                            f->map[k].x.points * f->map[k].y.points *
                                sizeof(bike_study_cell));
    }
    for (k = 0; k < f->nfronts; k++) {
        assert_memory_equal(a->front[k], b->front[k],
                            f->front[k].points * sizeof(bike_study_fpoint));
    }
}

/* The same records for 1 and 3 threads (fronts, a map, a sweep). */
static void test_threads(void **state)
{
    bike_study_file *f = load(
        "{\"base\": \"../benchmark.json\", \"sweeps\": [{\"variable\": "
        "\"lambda\", \"range\": [0.1, 0.6], \"points\": 150}], \"maps\": "
        "[{\"x\": {\"variable\": \"kF\", \"range\": [0.3, 1.0], \"points\": "
        "9}, \"y\": {\"variable\": \"hH\", \"range\": [0.4, 1.0], "
        "\"points\": 7}}], " SMALL_FRONTS "}");
    bike_study_result *a = run(f, 1), *b = run(f, 3);

    (void)state;
    assert_int_equal(a->njobs, bike_study_njobs(f));
    assert_int_equal(a->njobs, 4 + 3 + 7 + 3); /* 150 points: 3 chunks */
    same_results(f, a, b);
    bike_study_result_free(a);
    bike_study_result_free(b);
    free(f);
}

/* Each front winner is the search's at its level: feasible there (its
 * stable interval holds the cruise speed; its total mass within the
 * bound), its lowest speed the lower end of its exact set's interval; and
 * the lowest speed cannot fall as the cruise speed rises (a design that is
 * stable from lo up to a higher cruise speed is stable at a lower one
 * above lo), up to the search's own accuracy. */
static void test_front(void **state)
{
    bike_study_file *f = load("{" SMALL_FRONTS "}");
    bike_study_result *r = run(f, 2);
    const bike_study_fpoint *pt = r->front[0];
    size_t i, k;

    (void)state;
    for (i = 0; i < f->front[0].points; i++) {
        assert_int_equal(pt[i].status, BIKE_OK);
        assert_true(pt[i].feasible);
        assert_close(pt[i].level, 4.5 + (double)i, 1e-15, 0.0);
        assert_true(pt[i].ev.lowest <= pt[i].level);
        assert_true(pt[i].ev.upper >= pt[i].level);
        for (k = 0; k < pt[i].set.n; k++) {
            if (pt[i].set.iv[k].lo <= pt[i].level &&
                pt[i].level <= pt[i].set.iv[k].hi) {
                assert_close(pt[i].set.iv[k].lo, pt[i].ev.lowest, 1e-15,
                             0.0);
            }
        }
        if (i > 0) {
            assert_true(pt[i].ev.lowest >= pt[i - 1].ev.lowest - 1e-6);
        }
        assert_close(pt[i].achieved, pt[i].level, 0.0, 0.0);
    }
    pt = r->front[1];
    for (i = 0; i < f->front[1].points; i++) {
        assert_true(pt[i].feasible);
        assert_true(bike_params_total_mass(&pt[i].p) <= pt[i].level + 1e-9);
        assert_close(pt[i].achieved, bike_params_total_mass(&pt[i].p), 0.0,
                     0.0);
    }
    /* The base design's goal value: its total mass (94 kg, MPRS07 Table
     * 1); a number goal has none. */
    assert_close(r->front_base_achieved[1], 94.0, 1e-15, 0.0);
    assert_true(isnan(r->front_base_achieved[0]));
    bike_study_result_free(r);
    free(f);
}

/* Pareto marks on made-up points.  With a higher goal better: (6, 3.4)
 * dominates (5, 3.5) and (5, 3.6); (4, 3.0) has the lowest speed of the
 * feasible points; the infeasible (7, 3.0) is never on the front and
 * dominates nothing; two equal points do not dominate each other.  With
 * a lower goal better, (4, 3.0) dominates every other.  Values within a
 * tie (BIKE_STUDY_GOAL_TIE_RTOL, BIKE_STUDY_TIE_RTOL) are equal. */
static void test_pareto(void **state)
{
    static const struct {
        double achieved, lowest;
        int feasible, higher, lower;
    } c[] = {
        {4.0, 3.0, 1, 1, 1}, {5.0, 3.5, 1, 0, 0}, {5.0, 3.6, 1, 0, 0},
        {6.0, 3.4, 1, 1, 0}, {7.0, 3.0, 0, 0, 0}, {6.0, 3.4, 1, 1, 0},
    };
    bike_study_fpoint pt[6];
    size_t i, n = sizeof(c) / sizeof(c[0]);

    (void)state;
    memset(pt, 0, sizeof(pt));
    for (i = 0; i < n; i++) {
        pt[i].achieved = c[i].achieved;
        pt[i].ev.lowest = c[i].lowest;
        pt[i].feasible = c[i].feasible;
    }
    bike_study_pareto(pt, n, 1);
    for (i = 0; i < n; i++) {
        assert_int_equal(pt[i].pareto, c[i].higher);
    }
    bike_study_pareto(pt, n, -1);
    for (i = 0; i < n; i++) {
        assert_int_equal(pt[i].pareto, c[i].lower);
    }
    /* Ties: two searches that end on one design (results/handling_front:
     * lowest speeds 3.4703164 and 3.4703149 m/s, peak HQM 3.44657 and
     * 3.44656) dominate neither way; better by more than a tie does. */
    memset(pt, 0, 3 * sizeof(pt[0]));
    pt[0].achieved = 3.44657;
    pt[0].ev.lowest = 3.4703164;
    pt[1].achieved = 3.44656;
    pt[1].ev.lowest = 3.4703149;
    pt[2].achieved = 3.44657;
    pt[2].ev.lowest = 3.4703164 + 1e-3;
    for (i = 0; i < 3; i++) {
        pt[i].feasible = 1;
    }
    bike_study_pareto(pt, 3, -1);
    assert_true(pt[0].pareto && pt[1].pareto && !pt[2].pareto);
}

/* Names of the front files, and the processes without MPI. */
static void test_files_and_comm(void **state)
{
    bike_study_front f;
    bike_study_comm c;
    bike_err err;
    char buf[64], recv[4] = {0, 0, 0, 0};
    const char send[4] = {1, 2, 3, 4};

    (void)state;
    memset(&f, 0, sizeof(f));
    strcpy(f.name, "cruise");
    f.points = 20;
    bike_study_front_file(&f, 7, buf, sizeof(buf));
    assert_string_equal(buf, "fronts/cruise_07.json");
    f.points = 101;
    bike_study_front_file(&f, 7, buf, sizeof(buf));
    assert_string_equal(buf, "fronts/cruise_007.json");
    assert_int_equal(bike_study_comm_open(&c, &err), BIKE_OK);
    if (!bike_study_mpi_launched()) {
        assert_int_equal(c.rank, 0);
        assert_int_equal(c.size, 1);
        assert_int_equal(c.mpi, 0);
        assert_int_equal(bike_study_comm_all(&c, 1), 1);
        assert_int_equal(bike_study_comm_all(&c, 0), 0);
        assert_int_equal(bike_study_comm_gather(&c, send, 4, recv, NULL,
                                                &err),
                         BIKE_OK);
        assert_memory_equal(recv, send, 4);
    }
    bike_study_comm_close(&c);
}

/* An atlas of 40000 designs (three jobs, the last one short) of
 * tests/data/atlas_box.json, whose box holds designs of every kind (no
 * self-stable speed, self-stable, no such body), against a direct loop
 * over the same designs: point i + 1 of the Halton sequence coordinate by
 * coordinate (bike_num_halton), the design by bike_search_apply, its
 * check and model, its exact stable set by bike_eig_stable_exact, each
 * count by its definition in bike_study.h (the speeds by whether v_k lies
 * inside an interval); and the same counts on 1 and 3 threads. */
#define ATLAS_N 40000
#define ATLAS_BINS 24
#define ATLAS_VMAX 12.0
#define ATLAS_VB 4

static size_t direct_bin(double v)
{
    if (isnan(v)) {
        return ATLAS_BINS + 1;
    }
    if (v >= ATLAS_VMAX) {
        return ATLAS_BINS;
    }
    return (size_t)floor(v / ATLAS_VMAX * ATLAS_BINS);
}

static void test_atlas_direct(void **state)
{
    bike_study_file *f = load(
        "{\"atlases\": [{\"name\": \"box\", \"search\": "
        "\"../../tests/data/atlas_box.json\", \"designs\": 40000, "
        "\"vmax\": 12, \"bins\": 24, \"var_bins\": 4}]}");
    const bike_search_config *cfg = &f->atlas[0].search.cfg;
    bike_study_result *a = run(f, 1), *b = run(f, 3);
    bike_study_atlas_counts *c = a->atlas[0];
    bike_study_atlas_counts *e = bike_study_atlas_new(&f->atlas[0]);
    size_t h = ATLAS_BINS + 2, i, j, k;
    uint64_t *sp;

    (void)state;
    assert_non_null(e);
    assert_int_equal(cfg->nvars, 5);
    assert_int_equal(c->nwords, e->nwords);
    sp = bike_study_atlas_speeds(e);
    for (i = 0; i < ATLAS_N; i++) {
        double u[5], x[5], q[BIKE_ATLAS_NQ];
        bike_params p;
        bike_model m;
        bike_stable_set set;
        int status;
        for (j = 0; j < 5; j++) {
            u[j] = bike_num_halton((uint64_t)i + 1, j);
            x[j] = cfg->var[j].lo + u[j] * (cfg->var[j].hi - cfg->var[j].lo);
        }
        bike_search_apply(cfg, x, &p);
        if ((bike_params_check(&p, NULL) != BIKE_OK) ||
            (bike_model_from_params(&p, &m, NULL) != BIKE_OK)) {
            status = BIKE_ATLAS_UNREAL;
        } else if (bike_eig_stable_exact(&m, 0.0, HUGE_VAL, &set, NULL) !=
                   BIKE_OK) {
            status = BIKE_ATLAS_FAILED;
        } else {
            status = (set.n > 0) ? BIKE_ATLAS_STABLE : BIKE_ATLAS_NONE;
        }
        e->data[BIKE_ATLAS_DESIGNS]++;
        e->data[status]++;
        if (status == BIKE_ATLAS_STABLE) {
            q[BIKE_ATLAS_LOWEST] = set.iv[0].lo;
            q[BIKE_ATLAS_WEAVE] = bike_eig_weave_speed(&set);
            q[BIKE_ATLAS_CAPSIZE] = bike_eig_capsize_speed(&set);
            q[BIKE_ATLAS_WIDTH] = set.iv[0].hi - set.iv[0].lo;
            for (k = 0; k < BIKE_ATLAS_NQ; k++) {
                bike_study_atlas_hist(e, (int)k)[direct_bin(q[k])]++;
            }
            for (k = 0; k <= ATLAS_BINS; k++) {
                double v = ATLAS_VMAX * ((double)k / ATLAS_BINS);
                size_t n;
                for (n = 0; n < set.n; n++) {
                    if ((set.iv[n].lo < v) && (v < set.iv[n].hi)) {
                        sp[k]++;
                    }
                }
            }
        }
        for (j = 0; j < 5; j++) {
            uint64_t *w = bike_study_atlas_var(e, j,
                                               (size_t)floor(u[j] * ATLAS_VB));
            w[BIKE_ATLAS_VB_DESIGNS]++;
            w[BIKE_ATLAS_VB_REAL] += (status != BIKE_ATLAS_UNREAL);
            if (status == BIKE_ATLAS_STABLE) {
                w[BIKE_ATLAS_VB_STABLE]++;
                for (k = 0; k < BIKE_ATLAS_NQ; k++) {
                    w[BIKE_ATLAS_VB_HIST + k * h + direct_bin(q[k])]++;
                }
            }
        }
    }
    /* Every kind of design is there. */
    assert_true(e->data[BIKE_ATLAS_UNREAL] > 100);
    assert_true(e->data[BIKE_ATLAS_NONE] > 1000);
    assert_true(e->data[BIKE_ATLAS_STABLE] > 1000);
    assert_true(sp[ATLAS_BINS / 2] > 1000);
    for (i = 0; i < c->nwords; i++) {
        if (c->data[i] != e->data[i]) {
            print_error("word %zu: %llu, direct %llu\n", i,
                        (unsigned long long)c->data[i],
                        (unsigned long long)e->data[i]);
        }
    }
    assert_memory_equal(c->data, e->data, c->nwords * sizeof(uint64_t));
    assert_memory_equal(c->data, b->atlas[0]->data,
                        c->nwords * sizeof(uint64_t));
    /* The quantile reads the histogram: the median of the lowest speed
     * has half of the self-stable designs below it, to a bin. */
    {
        const uint64_t *lw = bike_study_atlas_hist(c, BIKE_ATLAS_LOWEST);
        double med = bike_study_atlas_quantile(c, lw, 0.5);
        uint64_t below = 0;
        size_t kb = (size_t)floor(med / ATLAS_VMAX * ATLAS_BINS);
        for (k = 0; k < kb; k++) {
            below += lw[k];
        }
        assert_true(2 * below <= c->data[BIKE_ATLAS_STABLE]);
        assert_true(2 * (below + lw[kb]) >= c->data[BIKE_ATLAS_STABLE]);
    }
    bike_study_atlas_free(e);
    bike_study_result_free(a);
    bike_study_result_free(b);
    free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_benchmark),
        cmocka_unit_test(test_sweep),
        cmocka_unit_test(test_map_cells),
        cmocka_unit_test(test_threads),
        cmocka_unit_test(test_front),
        cmocka_unit_test(test_pareto),
        cmocka_unit_test(test_files_and_comm),
        cmocka_unit_test(test_atlas_direct),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
