/* bike_report_analyze.h: the data of `bikedesign analyze` and its
 * report.md (report module, src/report_analyze.c).
 *
 * The command fills a bike_analysis (numbers only: speeds of interest,
 * eigenvalues and eigenvector readings at the simulated speeds, gains) and
 * bike_report_analyze_md turns it into Markdown that ties the figures
 * together.  Nothing here computes dynamics.
 */
#ifndef BIKE_REPORT_ANALYZE_H
#define BIKE_REPORT_ANALYZE_H

#include <stddef.h>

#include "bike_eig.h"
#include "bike_err.h"
#include "bike_io.h"

/* One eigenvalue with what its eigenvector says about roll and steer. */
typedef struct bike_analyze_mode {
    double re, im;       /* eigenvalue [1/s, rad/s] */
    bike_mode mode;      /* weave, capsize, caster, other */
    double steer_roll;   /* |delta| / |phi| of the eigenvector [-] */
    double phase_deg;    /* arg(delta / phi) in (-180, 180] [deg]: > 0 when
                            steer leads roll */
} bike_analyze_mode;

/* What a simulation showed, read off its roll angle. */
typedef struct bike_analyze_measured {
    int have;            /* 1 when a simulation ran */
    int failed;          /* 1 when it stopped early (blow-up) */
    double rate;         /* fitted growth (> 0) or decay (< 0) rate of the
                            roll envelope [1/s], NAN if not measurable */
    double freq_hz;      /* roll oscillation frequency from the envelope
                            peaks [Hz]; 0 when roll does not oscillate,
                            NAN if not measurable */
    double final_phi, final_delta; /* [rad] at the last row */
    double t_end;        /* time of the last row [s] */
    double t_fall;       /* first time |phi| > 90 deg [s], NAN if never */
} bike_analyze_measured;

#define BIKE_ANALYZE_MAX_REGIMES 4

typedef struct bike_analyze_regime {
    char label[64];      /* e.g. "below the weave speed" */
    char slug[32];       /* for file names, e.g. "below_weave" */
    char why[160];       /* how the speed was chosen */
    double v;            /* [m/s] */
    bike_analyze_mode m[4]; /* ordered as bike_eig_sort */
    char plot[64];       /* figure base name ("" when not drawn) */
    bike_analyze_measured sim;
} bike_analyze_regime;

/* A feedback gain from the root locus, in plain numbers. */
typedef struct bike_analyze_gain {
    char feedback[32];   /* "roll-rate" / "roll-angle" */
    char unit[32];       /* of k */
    double v;            /* [m/s] */
    int chosen;          /* 0: no gain (see outcome) */
    char outcome[160];   /* sentence when no gain was chosen */
    double k;            /* chosen gain */
    double cl_re[4], cl_im[4]; /* closed-loop eigenvalues */
    char stabilizing[256];     /* the stabilizing gain set as text */
    char sign_meaning[256];
    char locus_plot[64]; /* figure base names ("" when not drawn) */
    char sim_plot[64];
    bike_analyze_measured sim;
} bike_analyze_gain;

typedef struct bike_analysis {
    const bike_design *d;
    const char *path;        /* design file */
    double from, to;         /* speed range [m/s] */
    bike_stable_set set;     /* exact, intervals meeting [from, to] */
    double onset;            /* weave pair turns complex [m/s] (NAN) */
    double weave, capsize, lowest; /* [m/s] (NAN) */
    double sim_duration;     /* [s] */
    double x0[4];            /* initial state [rad, rad/s] */
    size_t nreg;
    bike_analyze_regime reg[BIKE_ANALYZE_MAX_REGIMES];
    size_t ngain;
    bike_analyze_gain gain[2];
    char eig_plot[64];       /* "" when not drawn */
    char geom_plot[64];
    char missing[512];       /* what could not be done, "" when nothing */
} bike_analysis;

/* Reads eigenvalue j of A and its eigenvector (as bike_eig_vectors gives
 * them: column j of vre + i vim) into *m. */
void bike_report_analyze_mode(const double re[4], const double im[4],
                              const bike_mode mode[4], const double vre[16],
                              const double vim[16], size_t j,
                              bike_analyze_mode *m);

/* Reads a time response (rows t[i], x[4 i + 0..3], i < n) into *s: the
 * envelope rate and oscillation frequency of the roll angle by the core's
 * measurement, bike_num_rate_measure (bike_numeric.h: the same numbers
 * the search's verification reports for the same run), the final state
 * and the time roll passes 90 deg.  failed marks a run that stopped
 * early. */
void bike_report_analyze_measure(const double *t, const double *x, size_t n,
                                 int failed, bike_analyze_measured *s);

/* report.md text; the caller frees it.  NULL when out of memory. */
char *bike_report_analyze_md(const bike_analysis *a);

#endif
