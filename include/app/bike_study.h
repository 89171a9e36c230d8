/* bike_study.h: the results of a study (bike_io_study.h: sweeps of one
 * variable, maps over two, Pareto fronts of constrained searches) and the
 * runner of its jobs on threads and MPI ranks.
 *
 * Jobs.  A study is cut into jobs: each front point (one search), each row
 * of a map, each BIKE_STUDY_SWEEP_CHUNK points of a sweep, numbered in
 * that order (fronts first: they cost the most).  Job j runs on rank
 * j mod size (static assignment by index), and each rank's jobs are taken
 * by its threads in order.  Every job is a pure function of the config:
 * its grid values, or its level and the search's seed (the search itself
 * is bit-for-bit the same whatever its thread count: bike_search.h), so
 * the results do not depend on how many ranks and threads ran them.  The
 * ranks' results are gathered to rank 0 in job order; only rank 0 holds
 * the whole result, and only it writes.
 *
 * MPI.  The plain build (libbike.a, `bikedesign`) has no MPI; the binary
 * bikedesign-mpi is linked with study_mpi.c compiled with BIKE_MPI and
 * OpenMPI.  Either calls MPI_Init only when bike_study_mpi_launched()
 * (mpirun's environment), so no other command and no plain run pays for
 * MPI.  MPI is used only in app/study_mpi.c.
 *
 * Nothing here writes or prints.
 */
#ifndef BIKE_STUDY_H
#define BIKE_STUDY_H

#include <stddef.h>
#include <stdint.h>

#include "bike_eig.h"
#include "bike_err.h"
#include "bike_io_study.h"
#include "bike_search.h"

/* Points of a sweep per job. */
#define BIKE_STUDY_SWEEP_CHUNK 64

/* What a design of a grid is. */
typedef enum bike_study_status {
    BIKE_STUDY_STABLE = 0, /* self-stable at some speed (on a map: at or
                              below vmax) */
    BIKE_STUDY_NONE = 1,   /* no self-stable speed (on a map: none up to
                              vmax) */
    BIKE_STUDY_UNREAL = 2, /* the design cannot exist (bike_params_check)
                              or has no model */
    BIKE_STUDY_FAILED = 3  /* the stable set could not be computed */
} bike_study_status;

/* The exact stable set of a design over [0, inf) (at most
 * BIKE_EXACT_MAX_INTERVALS intervals). */
typedef struct bike_study_set {
    int status;            /* BIKE_STUDY_* (STABLE when n > 0) */
    size_t n;
    bike_interval iv[BIKE_EXACT_MAX_INTERVALS];
} bike_study_set;

/* A point of a map. */
typedef struct bike_study_cell {
    double lowest;  /* lowest self-stable speed [m/s], NAN: none */
    double upper;   /* upper end of its interval [m/s] (INFINITY) */
    double weave;   /* weave speed [m/s] (bike_eig_weave_speed), NAN */
    double capsize; /* capsize speed [m/s], NAN */
    int status;     /* BIKE_STUDY_*: STABLE when lowest <= vmax */
} bike_study_cell;

/* A point of a front: the winner of the search at one level. */
typedef struct bike_study_fpoint {
    double level;        /* the goal held at this level */
    double achieved;     /* the goal's value at the winner (a variable,
                            the total mass, the fork offset, the peak
                            HQM; else the level) */
    int status;          /* BIKE_OK, or the search's error status */
    int feasible;        /* the winner meets objective and constraints */
    int pareto;          /* feasible and dominated by no other point */
    size_t evaluations;
    double x[BIKE_SEARCH_MAX_VARS]; /* the winner's variables */
    bike_params p;       /* the winner */
    bike_search_eval ev; /* its score (ev.lowest: lowest stable speed) */
    bike_study_set set;  /* its exact stable set over [0, inf) */
} bike_study_fpoint;

/* ---- atlases ------------------------------------------------------------
 *
 * An atlas (bike_io_study.h) evaluates designs 0 .. N-1: design i is point
 * i + 1 of the Halton sequence (bike_num_halton_point) mapped onto the box
 * of its search config's variables (x_j = lo_j + u_j (hi_j - lo_j)) and
 * bike_search_apply'd to its base; its exact stable set over [0, inf)
 * (bike_study_eval).  Of each design only counts are kept, in 64-bit
 * integers, so that merging the counts of threads and ranks is a sum whose
 * result does not depend on their number or order.  Jobs are
 * BIKE_STUDY_ATLAS_CHUNK designs each, job j on rank j mod size.
 *
 * The quantities of a self-stable design: the lowest stable speed, the
 * weave speed and the capsize speed (bike_eig_weave_speed,
 * bike_eig_capsize_speed: NAN when no such end), and the width of the
 * stable band that starts at the lowest speed (hi - lo of the first
 * interval; INFINITY when unbounded).  Each has a histogram of bins + 2
 * cells: bin k holds [k, k + 1) vmax / bins, cell bins holds vmax and above
 * (infinity too), cell bins + 1 holds "none" (NAN).  The speeds of the
 * fraction stable at each speed are v_k = vmax k / bins, k = 0 .. bins; a
 * design is counted at v_k when lo < v_k < hi for one of its intervals.
 */
#define BIKE_STUDY_ATLAS_CHUNK 16384

enum {
    BIKE_ATLAS_LOWEST = 0,
    BIKE_ATLAS_WEAVE = 1,
    BIKE_ATLAS_CAPSIZE = 2,
    BIKE_ATLAS_WIDTH = 3,
    BIKE_ATLAS_NQ = 4
};

/* Totals of an atlas (index into bike_study_atlas_counts.data). */
enum {
    BIKE_ATLAS_DESIGNS = 0, /* designs evaluated */
    BIKE_ATLAS_UNREAL = 1,  /* cannot exist (bike_params_check, model) */
    BIKE_ATLAS_FAILED = 2,  /* the stable set could not be computed */
    BIKE_ATLAS_NONE = 3,    /* buildable, self-stable at no speed */
    BIKE_ATLAS_STABLE = 4,  /* buildable, self-stable at some speed */
    BIKE_ATLAS_NTOTALS = 5
};

/* Per bin of a variable: designs, buildable, stable, then the four
 * histograms. */
enum { BIKE_ATLAS_VB_DESIGNS = 0, BIKE_ATLAS_VB_REAL = 1,
       BIKE_ATLAS_VB_STABLE = 2, BIKE_ATLAS_VB_HIST = 3 };

typedef struct bike_study_atlas_counts {
    size_t bins, nvars, var_bins; /* the shape (from the atlas) */
    double vmax;
    size_t nwords;                /* of data */
    /* totals [BIKE_ATLAS_NTOTALS], histograms [BIKE_ATLAS_NQ][bins + 2],
     * speeds [bins + 2] (after bike_study_atlas_finish: the designs stable
     * at v_k, k <= bins; before: their differences), variable bins
     * [nvars][var_bins][3 + BIKE_ATLAS_NQ (bins + 2)]. */
    uint64_t *data;
} bike_study_atlas_counts;

/* Zeroed counts of the shape of atlas a; NULL when out of memory. */
bike_study_atlas_counts *bike_study_atlas_new(const bike_study_atlas *a);
void bike_study_atlas_free(bike_study_atlas_counts *c);

/* Histogram q (BIKE_ATLAS_*), [bins + 2]. */
uint64_t *bike_study_atlas_hist(const bike_study_atlas_counts *c, int q);

/* The designs stable at v_k, [bins + 1] (after finish). */
uint64_t *bike_study_atlas_speeds(const bike_study_atlas_counts *c);

/* Bin b of variable v: [3 + BIKE_ATLAS_NQ (bins + 2)] (BIKE_ATLAS_VB_*;
 * histogram q at BIKE_ATLAS_VB_HIST + q (bins + 2)). */
uint64_t *bike_study_atlas_var(const bike_study_atlas_counts *c, size_t v,
                               size_t b);

/* The cell of a speed (see above). */
size_t bike_study_atlas_bin(const bike_study_atlas_counts *c, double v);

/* Design i of atlas a: its unit point u (nvars coordinates in [0, 1)) and
 * its variables x. */
void bike_study_atlas_point(const bike_study_atlas *a, size_t i, double u[],
                            double x[]);

/* Counts one design with unit point u and stable set s. */
void bike_study_atlas_add(bike_study_atlas_counts *c, const double u[],
                          const bike_study_set *s);

/* Designs first .. first + n - 1 of atlas a, evaluated and counted. */
void bike_study_atlas_run_range(const bike_study_atlas *a, size_t first,
                                size_t n, bike_study_atlas_counts *c);

/* c += d (the same shape). */
void bike_study_atlas_merge(bike_study_atlas_counts *c,
                            const bike_study_atlas_counts *d);

/* The speeds' differences into counts (once, after every merge). */
void bike_study_atlas_finish(bike_study_atlas_counts *c);

/* The value below which a fraction p of histogram h (bins + 2 cells, of
 * counts c) lies, by linear interpolation inside its bin; INFINITY when it
 * is in the cell at or above vmax, NAN when h holds nothing but "none". */
double bike_study_atlas_quantile(const bike_study_atlas_counts *c,
                                 const uint64_t *h, double p);

typedef struct bike_study_result {
    const bike_study_file *sf;       /* not owned */
    size_t njobs;
    bike_study_set *sweep[BIKE_STUDY_MAX_ITEMS];   /* [points] */
    bike_study_cell *map[BIKE_STUDY_MAX_ITEMS];    /* [y.points][x.points]:
                                                      (i, j) at j nx + i */
    bike_study_fpoint *front[BIKE_STUDY_MAX_ITEMS]; /* [points] */
    /* The base designs: the sweeps' and maps' (with its values of their
     * variables), and each front's search's base. */
    bike_study_set base_set;
    double sweep_base[BIKE_STUDY_MAX_ITEMS];
    double map_base[BIKE_STUDY_MAX_ITEMS][2];
    bike_study_set front_base_set[BIKE_STUDY_MAX_ITEMS];
    double front_base_achieved[BIKE_STUDY_MAX_ITEMS]; /* NAN: the goal is
                                                         a number */
    bike_study_atlas_counts *atlas[BIKE_STUDY_MAX_ITEMS];
    bike_study_set atlas_base_set[BIKE_STUDY_MAX_ITEMS]; /* its base */
} bike_study_result;

/* ---- one design --------------------------------------------------------- */

/* The exact stable set of the candidate x of cfg (bike_search_apply). */
void bike_study_eval(const bike_search_config *cfg, const double x[],
                     bike_study_set *s);

/* The same for a design. */
void bike_study_eval_params(const bike_params *p, bike_study_set *s);

/* A map's cell from a set: status STABLE when the lowest stable speed is
 * at most vmax. */
void bike_study_cell_of(const bike_study_set *s, double vmax,
                        bike_study_cell *c);

/* The set as a bike_stable_set (for bike_eig_weave_speed and the
 * reports). */
void bike_study_set_full(const bike_study_set *s, bike_stable_set *out);

/* ---- fronts ------------------------------------------------------------- */

/* The goal's value at a design found at level (see achieved above). */
double bike_study_achieved(const bike_study_front *f, const double x[],
                           const bike_params *p, const bike_search_eval *ev,
                           double level);

/* Two values of a front closer than this, relative, are a tie: searches
 * that end on one design differ by ~1e-6 in its lowest speed (flat at
 * the optimum) and by ~1e-5 in a goal that is not optimized (their
 * variables agree to ~1e-5). */
#define BIKE_STUDY_TIE_RTOL 1e-6
#define BIKE_STUDY_GOAL_TIE_RTOL 1e-4

/* Marks pt[i].pareto: feasible, and no feasible pt[j] at least as good in
 * both the goal (achieved, in the direction better: +1 higher, -1 lower)
 * and the lowest stable speed (lower), and better in one by more than a
 * tie (BIKE_STUDY_GOAL_TIE_RTOL, BIKE_STUDY_TIE_RTOL). */
void bike_study_pareto(bike_study_fpoint *pt, size_t n, int better);

/* The winner of point k of front i as a design file: name STUDY_FRONT_NN,
 * a description with the goal's level, the source (config and seed). */
void bike_study_front_design(const bike_study_file *sf, const char *cfg_path,
                             size_t i, size_t k, const bike_study_fpoint *pt,
                             bike_design *d);

/* Its file in the result folder: "fronts/NAME_NN.json", NN the point's
 * number with at least 2 digits (as many as the last point needs). */
void bike_study_front_file(const bike_study_front *f, size_t k, char *buf,
                           size_t cap);

/* ---- processes ---------------------------------------------------------- */

typedef struct bike_study_comm {
    int rank, size;  /* 0 and 1 without MPI */
    int mpi;         /* MPI_Init was called (MPI_Finalize at close) */
} bike_study_comm;

/* 1 when the process was started by an MPI launcher (OMPI_COMM_WORLD_SIZE,
 * PMIX_RANK or PMI_RANK in the environment). */
int bike_study_mpi_launched(void);

/* 1 in the MPI build (bikedesign-mpi). */
int bike_study_mpi_built(void);

/* The rank the launcher gave this process, from the environment (0 when
 * not launched), for who speaks before bike_study_comm_open. */
int bike_study_mpi_env_rank(void);

/* Joins the other ranks: MPI_Init_thread (funneled) when built with MPI
 * and launched, else rank 0 of 1.  BIKE_EFAIL when MPI cannot start. */
int bike_study_comm_open(bike_study_comm *c, bike_err *err);

/* 1 when ok is nonzero on every rank (a collective: every rank calls it
 * the same number of times). */
int bike_study_comm_all(const bike_study_comm *c, int ok);

/* Rank 0 receives counts[r] bytes from each rank r, in rank order, into
 * recv (the others pass recv and counts NULL); each rank sends nsend
 * bytes.  BIKE_EFAIL when MPI fails or a count exceeds what MPI counts. */
int bike_study_comm_gather(const bike_study_comm *c, const void *send,
                           size_t nsend, void *recv, const size_t *counts,
                           bike_err *err);

/* MPI_Finalize when open had called MPI_Init. */
void bike_study_comm_close(bike_study_comm *c);

/* ---- running ------------------------------------------------------------ */

/* Progress: called from worker threads, serialized (never concurrently),
 * after each job of this rank. */
typedef void (*bike_study_progress_fn)(void *ctx, size_t done, size_t total);

typedef struct bike_study_run_opts {
    size_t threads;                 /* >= 1 */
    const bike_study_comm *comm;    /* NULL: this process alone */
    bike_study_progress_fn progress; /* may be NULL */
    void *progress_ctx;
} bike_study_run_opts;

/* The number of jobs of a study. */
size_t bike_study_njobs(const bike_study_file *sf);

/* Runs every job (this rank's share) and gathers the results.  On rank 0
 * *res is the whole result (free with bike_study_result_free); on the
 * other ranks *res is NULL.  A search that fails at one front point is
 * recorded there (status) and is not an error; running out of memory is.
 * A collective under MPI: every rank calls it. */
int bike_study_run(const bike_study_file *sf, const bike_study_run_opts *o,
                   bike_study_result **res, bike_err *err);

void bike_study_result_free(bike_study_result *res);

#endif
