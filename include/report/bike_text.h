/* bike_text.h: a growable string, and the wording of the numbers that
 * every report, summary and command prints the same way (speed sets, gain
 * sets).
 *
 * A bike_text starts as {0} (or BIKE_TEXT_INIT) and grows as text is
 * added; nothing is ever cut.  When memory runs out the text is marked
 * (oom) and further adds do nothing; bike_text_take then returns NULL so
 * that the caller reports it.  The caller frees s (bike_text_free).
 */
#ifndef BIKE_TEXT_H
#define BIKE_TEXT_H

#include <stddef.h>

#include "bike_doc.h"
#include "bike_eig.h"
#include "bike_io.h"
#include "bike_rlocus.h"
#include "bike_search.h"

typedef struct bike_text {
    char *s;     /* NUL-terminated (NULL until the first add) */
    size_t len;  /* bytes before the NUL */
    size_t cap;  /* bytes allocated */
    int oom;     /* an add ran out of memory */
} bike_text;

#define BIKE_TEXT_INIT {NULL, 0, 0, 0}

/* Appends printf-style text. */
void bike_text_add(bike_text *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Appends n bytes of s. */
void bike_text_addn(bike_text *b, const char *s, size_t n);

/* The string ("" when nothing was added); NULL after an allocation failure
 * (the buffer is then freed).  Ownership passes to the caller. */
char *bike_text_take(bike_text *b);

/* The string so far ("" when empty or after a failure); b keeps it. */
const char *bike_text_str(const bike_text *b);

void bike_text_free(bike_text *b);

/* x, but +0 for -0: nothing prints "-0" (x + 0.0 is +0 for x = -0 and x
 * otherwise, in IEEE round-to-nearest; compilers keep it without
 * -ffast-math).  For the CSV tables and the commands' text. */
static inline double bike_text_nz(double x)
{
    return x + 0.0;
}

/* Drops the sign of a printed number whose digits are all zero ("-0",
 * "-0.000", "-0e+00"), in place; returns s. */
char *bike_text_unsign_zero(char *s);

/* x with the printf format fmt (one double), or the word none when x is
 * not finite ("n/a", "none"), into buf; returns buf.  A negative number
 * that prints as zero prints without its sign. */
const char *bike_text_num(char *buf, size_t cap, const char *fmt, double x,
                          const char *none);

/* Appends path as a reader wants it: lexically normalized, "." parts and
 * repeated '/' dropped and "DIR/.." removed
 * ("designs/searches/../benchmark.json" is "designs/benchmark.json"); a
 * leading ".." stays, "/.." is "/", an empty result is ".".  (A symbolic
 * link DIR could make the two name different files; the reports name
 * files the user gave, relative to the folder they were run in.) */
void bike_text_path(bike_text *b, const char *path);

/* A count as people read it, thousands set apart by commas
 * ("1,000,000,000"), into buf (27 bytes hold any 64-bit count); returns
 * buf. */
const char *bike_text_count(char *buf, size_t cap, unsigned long long n);

/* x to 3 significant digits as people write it: "%.3g", but without an
 * exponent from 1000 to 1e6 ("2100", not "2.1e+03"); into buf. */
const char *bike_text_sig3(char *buf, size_t cap, double x);

/* A number at the level of rounding (an energy drift, a constraint
 * residual): "%.2g" from 1e-9 up, and below that the power of ten above
 * it ("< 1e-12"), whose digits do not change with the machine's libm or
 * BLAS kernel (those change the last bits, and so the digits, of 9.5e-13);
 * into buf. */
const char *bike_text_roundoff(char *buf, size_t cap, double x);

/* Appends text wrapped at width columns: the words (split at spaces)
 * follow on the current line, which is at column at, and go on on lines
 * indented by indent; ends with a newline.  For --help-like texts. */
void bike_text_wrap(bike_text *b, const char *text, size_t indent,
                    size_t at, size_t width);

/* A search's optimizer in words: "Halton screen of N points, then "
 * (with a screen) and "NLopt GLOBAL then LOCAL" ("NLopt GLOBAL" without
 * a local stage, "NLopt LOCAL" without a global one). */
void bike_text_optimizer(bike_text *b, const bike_search_config *c);

/* A quantity's unit as the reports write it: nothing ("") for a quantity
 * without one (NULL, "", the core tables' "1"), else the unit; a table's
 * unit cell is then empty, a number in prose has nothing after it. */
const char *bike_text_unit(const char *unit);
/* The unit after a number, " m/s", into buf (cap bytes): "" without one. */
const char *bike_text_unit_after(char *buf, size_t cap, const char *unit);
/* The unit of a heading, an axis or a label, " [m/s]", into buf: ""
 * without one. */
const char *bike_text_unit_bracket(char *buf, size_t cap, const char *unit);

/* A stable speed set: "[lo, hi]" or "[lo, inf)" with prec decimals,
 * unit (e.g. " m/s", or NULL) after each interval, joined by sep; "none"
 * when empty. */
void bike_text_speed_set(bike_text *b, const bike_stable_set *s, int prec,
                         const char *sep, const char *unit);
/* The same for n intervals of any set (a sweep's bike_stable_list). */
void bike_text_speed_intervals(bike_text *b, const bike_interval *iv,
                               size_t n, int prec, const char *sep,
                               const char *unit);

/* A gain set: "[lo, hi]", "(-inf, hi]", "[lo, inf)" with prec significant
 * digits (%.*g), joined by sep; "none" when empty. */
void bike_text_gain_set(bike_text *b, const bike_rlocus_set *s, int prec,
                        const char *sep);

/* A table cell holding a speed set (bike_text_speed_set with prec
 * decimals, " " between intervals) or one speed ("%.3f", "none" when not
 * finite). */
void bike_text_cell_speed_set(bike_doc_table *t, const bike_stable_set *s,
                              int prec);
void bike_text_cell_speed(bike_doc_table *t, double v);

/* What design d says of its rider, the one wording every command and
 * report uses: "with rider Jason (83.5 kg)", "without rider (rider Jason,
 * 83.5 kg, described apart)", "rider lumped into B", "rider lumped into B
 * (mB = 85 kg >= 25 kg)" and "without rider (mB = 9.86 kg < 25 kg)" (the
 * last two by the rule on mB for a design without "rider",
 * BIKE_RIDER_LUMPED_MB). */
void bike_text_rider(bike_text *b, const bike_design *d);

/* The same in a table's few words: "Jason (83.5 kg)", "none (Jason,
 * 83.5 kg, apart)", "lumped into B", "lumped into B (mB rule)", "none (mB
 * rule)". */
void bike_text_rider_short(bike_text *b, const bike_design *d);

#endif
