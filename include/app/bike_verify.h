/* bike_verify.h: the verification of a search winner and its verdict
 * (`bikedesign search`).
 *
 * The plan (the config's "verify", bike_io_search.h): time responses from
 * the seed lab's x0 = [5 deg, -2 deg, 0, 0] with no control, inside the
 * winner's stable range (the middle of [lowest stable speed, min(upper
 * end, cruise speed)]) and just below it (BIKE_VERIFY_BELOW_FACTOR times
 * the lowest stable speed, where the weave grows), or at the speeds of
 * verify.sim_speeds; and the gains of verify.gains, each chosen only at a
 * speed outside the stable set (inside it the winner needs no control).
 *
 * The verdict is made of checks, each with its own outcome and, when it
 * fails, a reason (a clause such as "the response at 2.25 m/s (just below
 * the lowest stable speed) decays although the stable set says unstable"):
 *  - BIKE_CHECK_RANGE: the winner has a self-stable speed range to verify
 *    (or listed speeds);
 *  - BIKE_CHECK_LINEAR: a time response does what the exact stable set
 *    says (decays exactly where it says stable);
 *  - BIKE_CHECK_GAIN: a gain that is needed exists within the bandwidth
 *    and its closed loop decays.
 * passed is the AND of every check.  The kinds are kept apart so that a
 * later verdict can weigh them differently (a gain the design cannot have
 * is a property of the design, not a failed verification) and so that
 * other checks (a nonlinear model) can be added as kinds of their own.
 *
 * bike_verify_run runs everything and writes nothing; the report layer
 * writes the files (bike_report_search.h).  Ownership: a bike_verify owns
 * its responses and root loci; free it with bike_verify_free, also after
 * an error.
 */
#ifndef BIKE_VERIFY_H
#define BIKE_VERIFY_H

#include <stddef.h>

#include "bike_eig.h"
#include "bike_err.h"
#include "bike_gain.h"
#include "bike_io_search.h"
#include "bike_model.h"
#include "bike_response.h"
#include "bike_search.h"

/* "Just below" the lowest stable speed. */
#define BIKE_VERIFY_BELOW_FACTOR 0.9
/* Inside speed when the stable range does not reach the cruise speed and
 * is unbounded: this factor times its lower end. */
#define BIKE_VERIFY_INSIDE_UNBOUNDED_FACTOR 1.5

#define BIKE_VERIFY_MAX BIKE_IO_SEARCH_MAX_VERIFY

typedef enum bike_check_kind {
    BIKE_CHECK_RANGE,  /* something self-stable to verify */
    BIKE_CHECK_LINEAR, /* a linear response agrees with the stable set */
    BIKE_CHECK_GAIN,   /* a needed gain exists and its loop decays */
    BIKE_CHECK_NKINDS
} bike_check_kind;

/* One part of the verdict. */
typedef struct bike_check {
    bike_check_kind kind;
    int passed;
    char reason[256]; /* why it failed ("" when it passed) */
} bike_check;

/* A time response without control. */
typedef struct bike_verify_sim {
    char name[64];      /* file base name: sim_inside, sim_below, sim_<v>ms */
    const char *role;   /* what the speed is ("inside the stable range") */
    int expect_stable;  /* the exact stable set contains the speed */
    int agrees;         /* decays (and did not blow up) == expect_stable */
    bike_response r;    /* the run (owned) */
    bike_check check;   /* BIKE_CHECK_LINEAR */
} bike_verify_sim;

/* A gain of the plan. */
typedef struct bike_verify_gain {
    char name[64];      /* file prefix: gains_rollrate_2ms, ... */
    bike_rlocus_feedback fb;
    double speed;       /* [m/s] */
    int self_stable;    /* inside the stable set: no gain needed, not run */
    int ok;             /* self-stable, or a gain whose closed loop decays */
    bike_gain g;        /* the root locus and closed loop (owned; valid
                           unless self_stable) */
    bike_check check;   /* BIKE_CHECK_GAIN */
} bike_verify_gain;

typedef struct bike_verify {
    int have_range;     /* the winner has a stable interval */
    double lo, hi;      /* the interval verified [m/s] */
    bike_check range;   /* BIKE_CHECK_RANGE */
    size_t nsim;
    bike_verify_sim sim[BIKE_VERIFY_MAX];
    size_t ngain;
    bike_verify_gain gain[BIKE_VERIFY_MAX];
    int passed;         /* every check passed */
} bike_verify;

/* Verifies the winner (model m, its exact stable set over [0, inf), the
 * search's evaluation ev of it) with the plan of sf into *v. */
int bike_verify_run(const bike_search_file *sf, const bike_search_eval *ev,
                    const bike_model *m, const bike_stable_set *set,
                    bike_verify *v, bike_err *err);

void bike_verify_free(bike_verify *v);

/* Whether every check of kind k passed (1 when there is none). */
int bike_verify_kind_passed(const bike_verify *v, bike_check_kind k);

/* The failed checks in order (range, then responses, then gains): calls
 * fn(ctx, check) for each. */
void bike_verify_failures(const bike_verify *v,
                          void (*fn)(void *ctx, const bike_check *c),
                          void *ctx);

#endif
