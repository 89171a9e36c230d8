/* fuzz_import.c: libFuzzer harness for the importer of
 * BicycleParameters text files (bike_io_bp_read: parameter and raw
 * measurement files).  Any input must give BIKE_OK or an error whose
 * message names the file, never a crash or undefined behaviour; what loads
 * must round-trip exactly, values and standard deviations, through
 * bike_io_bp_text_sigma. */
#include "bike_io_bp.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* The parser requires text[len] == 0. */
    char *text = malloc(size + 1);
    bike_io_bp_result *r = malloc(sizeof(*r)), *q = malloc(sizeof(*q));
    bike_err err;
    char *back;
    size_t i;
    int st;

    if ((text == NULL) || (r == NULL) || (q == NULL)) {
        free(text);
        free(r);
        free(q);
        return 0;
    }
    memcpy(text, data, size);
    text[size] = '\0';
    err.msg[0] = '\0';
    st = bike_io_bp_read(text, size, "fuzz.txt", NULL, r, &err);
    free(text);
    if (st != BIKE_OK) {
        if (strncmp(err.msg, "fuzz.txt", 8) != 0) {
            abort(); /* every message names the file */
        }
        free(r);
        free(q);
        return 0;
    }
    back = bike_io_bp_text_sigma(&r->p, r->sigma, r->has_sigma,
                                 "round trip");
    if (back == NULL) {
        abort();
    }
    st = bike_io_bp_read(back, strlen(back), "round.txt", NULL, q, &err);
    free(back);
    if (st != BIKE_OK) {
        abort();
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        if ((bike_params_get(&r->p, i) != bike_params_get(&q->p, i)) ||
            (r->sigma[i] != q->sigma[i]) ||
            (r->has_sigma[i] != q->has_sigma[i])) {
            abort();
        }
    }
    free(r);
    free(q);
    return 0;
}
