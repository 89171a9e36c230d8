/* bike_compare.h: several designs side by side (`bikedesign compare`):
 * for each one the speeds of interest within a range (bike_speeds.h), the
 * weave frequency at the lowest stable speed, the total mass and mass
 * centre, and (for the overlaid figure) the eigenvalues over a speed grid.
 *
 * Ownership: a bike_compare owns its designs and grids; free it with
 * bike_compare_free.  Nothing here writes files.
 */
#ifndef BIKE_COMPARE_H
#define BIKE_COMPARE_H

#include <stddef.h>

#include "bike_err.h"
#include "bike_io.h"
#include "bike_model.h"
#include "bike_speeds.h"

typedef struct bike_compare_item {
    char *path;          /* design file (owned copy) */
    bike_design d;
    bike_model m;
    bike_speeds sp;      /* within [from, to] */
    double weave_im;     /* |Im| of the weave pair at the lowest stable
                            speed [rad/s], 0 when real, NAN: no such speed */
    double mass;         /* total [kg] */
    double xT, zT;       /* total mass centre [m] (z down) */
    bike_speeds_grid grid; /* eigenvalues over [from, to] (points > 0) */
} bike_compare_item;

typedef struct bike_compare {
    double from, to;     /* [m/s] */
    size_t points;       /* speeds of the grids; 0: no grids */
    size_t n, cap;
    bike_compare_item *it;
} bike_compare;

/* An empty comparison over [from, to] with grids of points speeds (0:
 * none) and room for cap designs.  BIKE_ENOMEM. */
int bike_compare_init(bike_compare *c, double from, double to,
                      size_t points, size_t cap, bike_err *err);

/* Loads the design at path and builds its model; the message names the
 * file, the key and the rule (BIKE_EINVAL, BIKE_EIO, ...). */
int bike_compare_add(bike_compare *c, const char *path, bike_err *err);

/* Computes every design's readings (and grids); the message names the
 * file of a design that fails. */
int bike_compare_run(bike_compare *c, bike_err *err);

void bike_compare_free(bike_compare *c);

/* Whether parameter k of design i differs from the first design's. */
int bike_compare_differs(const bike_compare *c, size_t i, size_t k);

#endif
