/* io_rows.c: a long table file written with its rows formatted on
 * several threads (bike_out_rows, bike_io.h).
 *
 * Why: a simulation at a fine output step or an eigenvalue sweep at many
 * speeds is a CSV of up to millions of numbers, so the table can cost
 * more than the figures and the computation together.  A number is
 * printed as the shortest text that reads back to it (bike_io_dtoa:
 * about 60 ns; glibc's "%.17g" through strfromd took 0.2 us, fprintf to
 * a memory stream twice that) into a plain buffer; the rows are
 * independent, so blocks of them are formatted on worker threads and
 * written in order by a writer thread: the file is the same bytes for
 * any number of threads.  At most WINDOW blocks per worker wait in
 * memory ahead of the writer, so memory stays bounded however long the
 * table is.
 */
#define _POSIX_C_SOURCE 200809L
#include "bike_io.h"
#include "bike_io_dtoa.h"

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Rows per block, blocks in memory per worker ahead of the writer, and
 * the most workers. */
enum { BLOCK_ROWS = 256, WINDOW = 4, MAX_WORKERS = 8 };

typedef struct rows_job {
    pthread_mutex_t mu;
    pthread_cond_t cv;
    size_t n, nblock;
    size_t next;    /* the next block to format */
    size_t written; /* blocks written so far */
    size_t window;  /* blocks formatted at most ahead of written */
    char **buf;     /* [nblock] formatted text, or NULL */
    size_t *len;
    unsigned char *state; /* 0 waiting, 1 formatted, 2 failed */
    int stop;             /* a block failed or the writer gave up */
    bike_out_row_fn row;
    void *ctx;
} rows_job;

/* Room for n more bytes in l (doubling): 0, or -1 (out of memory,
 * recorded in l->failed). */
static int line_room(bike_out_line *l, size_t n)
{
    size_t cap;
    char *p;

    if (l->failed) {
        return -1;
    }
    if (l->cap - l->len >= n) {
        return 0;
    }
    cap = (l->cap > 0) ? l->cap : 4096;
    while (cap - l->len < n) {
        cap *= 2;
    }
    p = realloc(l->p, cap);
    if (p == NULL) {
        l->failed = 1;
        return -1;
    }
    l->p = p;
    l->cap = cap;
    return 0;
}

void bike_out_line_num(bike_out_line *l, double x)
{
    if (line_room(l, BIKE_IO_DTOA_MAX) == 0) {
        l->len += bike_io_dtoa(x, l->p + l->len);
    }
}

void bike_out_line_nums(bike_out_line *l, const double *x, size_t n,
                        int lead)
{
    size_t k;
    char *p;

    if (n == 0) {
        return;
    }
    if (n > SIZE_MAX / (BIKE_IO_DTOA_MAX + 1)) {
        l->failed = 1;
        return;
    }
    if (line_room(l, n * (BIKE_IO_DTOA_MAX + 1)) != 0) {
        return;
    }
    p = l->p + l->len;
    for (k = 0; k < n; k++) {
        if ((k > 0) || lead) {
            *p++ = ',';
        }
        p += bike_io_dtoa(x[k], p);
    }
    l->len = (size_t)(p - l->p);
}

void bike_out_line_str(bike_out_line *l, const char *s)
{
    size_t n = strlen(s);

    if (line_room(l, n + 1) == 0) {
        memcpy(l->p + l->len, s, n + 1);
        l->len += n;
    }
}

/* Formats rows [a, b) into l (appended); 0, or -1 (the row function or
 * the memory failed). */
static int format_rows(bike_out_line *l, size_t a, size_t b,
                       bike_out_row_fn row, void *ctx)
{
    size_t i;

    for (i = a; i < b; i++) {
        if (row(l, i, ctx) != 0) {
            return -1;
        }
    }
    return l->failed ? -1 : 0;
}

/* Formats block k into memory: 0, or -1 (out of memory, or the row
 * function failed). */
static int format_block(rows_job *j, size_t k)
{
    size_t a = k * BLOCK_ROWS, b = a + BLOCK_ROWS;
    bike_out_line l = {NULL, 0, 0, 0};
    int st;

    if (b > j->n) {
        b = j->n;
    }
    st = format_rows(&l, a, b, j->row, j->ctx);
    j->buf[k] = l.p;
    j->len[k] = l.len;
    return st;
}

/* The rows straight into f, a block at a time through one buffer: 0, -1
 * (a row or the memory failed) or -2 (a write failed). */
static int serial_rows(FILE *f, size_t n, bike_out_row_fn row, void *ctx)
{
    bike_out_line l = {NULL, 0, 0, 0};
    size_t a;
    int st = 0;

    for (a = 0; (a < n) && (st == 0); a += BLOCK_ROWS) {
        size_t b = (a + BLOCK_ROWS < n) ? a + BLOCK_ROWS : n;
        l.len = 0;
        st = format_rows(&l, a, b, row, ctx);
        if ((st == 0) && (l.len > 0) && (fwrite(l.p, 1, l.len, f) != l.len)) {
            st = -2;
        }
    }
    free(l.p);
    return st;
}

static void *worker(void *arg)
{
    rows_job *j = arg;

    pthread_mutex_lock(&j->mu);
    for (;;) {
        size_t k;
        int st;
        while (!j->stop && (j->next < j->nblock) &&
               (j->next >= j->written + j->window)) {
            pthread_cond_wait(&j->cv, &j->mu);
        }
        if (j->stop || (j->next >= j->nblock)) {
            break;
        }
        k = j->next++;
        pthread_mutex_unlock(&j->mu);
        st = format_block(j, k);
        pthread_mutex_lock(&j->mu);
        j->state[k] = (st == 0) ? 1 : 2;
        if (st != 0) {
            j->stop = 1;
        }
        pthread_cond_broadcast(&j->cv);
    }
    pthread_mutex_unlock(&j->mu);
    return NULL;
}

/* The workers for a table of nblock blocks: threads (0: the CPUs
 * online) at most, never more than MAX_WORKERS or the blocks. */
static size_t workers_for(size_t threads, size_t nblock)
{
    size_t t = threads;

    if (t == 0) {
        long c = sysconf(_SC_NPROCESSORS_ONLN);
        t = (c > 0) ? (size_t)c : 1;
    }
    if (t > MAX_WORKERS) {
        t = MAX_WORKERS;
    }
    return (t < nblock) ? t : nblock;
}

/* Writes the blocks in order as the workers finish them: 0, -1 (a block
 * failed) or -2 (a write failed). */
static int write_blocks(rows_job *j, FILE *f)
{
    size_t k;
    int st = 0;

    for (k = 0; (k < j->nblock) && (st == 0); k++) {
        pthread_mutex_lock(&j->mu);
        while ((j->state[k] == 0) && !j->stop) {
            pthread_cond_wait(&j->cv, &j->mu);
        }
        if (j->state[k] != 1) {
            /* failed, or still being formatted when another block failed:
             * its buffer stays its worker's (freed after the join) */
            st = -1;
        }
        pthread_mutex_unlock(&j->mu);
        if (st == 0) {
            if ((j->len[k] > 0) &&
                (fwrite(j->buf[k], 1, j->len[k], f) != j->len[k])) {
                st = -2;
            }
            free(j->buf[k]);
            j->buf[k] = NULL;
        }
        pthread_mutex_lock(&j->mu);
        j->written = k + 1;
        if (st != 0) {
            j->stop = 1;
        }
        pthread_cond_broadcast(&j->cv);
        pthread_mutex_unlock(&j->mu);
    }
    return st;
}

/* A table being written (bike_out_rows_start): the job, the file, the
 * threads (a writer and the formatters), or none when the rows were
 * written at once. */
struct bike_out_table {
    bike_out *out;
    char name[BIKE_OUT_NAME_MAX + 1];
    FILE *f;
    rows_job j;
    pthread_t writer, tid[MAX_WORKERS];
    size_t started; /* formatters running */
    int threaded;   /* 1 when j, writer and tid are in use */
    int st;         /* write_blocks' result, or the direct write's */
    int closed;     /* written and closed at the start: cst, cerr */
    int cst;
    bike_err cerr;
};

static void *writer(void *arg)
{
    bike_out_table *t = arg;

    t->st = write_blocks(&t->j, t->f);
    pthread_mutex_lock(&t->j.mu);
    t->j.stop = 1;
    pthread_cond_broadcast(&t->j.cv);
    pthread_mutex_unlock(&t->j.mu);
    return NULL;
}

static void job_free(rows_job *j)
{
    size_t k;

    if (j->buf != NULL) {
        for (k = 0; k < j->nblock; k++) {
            free(j->buf[k]);
        }
    }
    free(j->buf);
    free(j->len);
    free(j->state);
}

/* Starts the formatters and the writer: 0, or 1 when the threads could
 * not be had (nothing written yet). */
static int start_threads(bike_out_table *t, size_t n, bike_out_row_fn row,
                         void *ctx, size_t nworker)
{
    rows_job *j = &t->j;
    size_t k;

    memset(j, 0, sizeof(*j));
    j->n = n;
    j->nblock = (n + BLOCK_ROWS - 1) / BLOCK_ROWS;
    j->window = WINDOW * nworker;
    j->row = row;
    j->ctx = ctx;
    j->buf = calloc(j->nblock, sizeof(*j->buf));
    j->len = calloc(j->nblock, sizeof(*j->len));
    j->state = calloc(j->nblock, 1);
    if ((j->buf == NULL) || (j->len == NULL) || (j->state == NULL) ||
        (pthread_mutex_init(&j->mu, NULL) != 0)) {
        job_free(j);
        return 1;
    }
    if (pthread_cond_init(&j->cv, NULL) != 0) {
        pthread_mutex_destroy(&j->mu);
        job_free(j);
        return 1;
    }
    for (k = 0; k < nworker; k++) {
        if (pthread_create(&t->tid[k], NULL, worker, j) != 0) {
            break;
        }
        t->started++;
    }
    if ((t->started == 0) ||
        (pthread_create(&t->writer, NULL, writer, t) != 0)) {
        pthread_mutex_lock(&j->mu);
        j->stop = 1;
        pthread_cond_broadcast(&j->cv);
        pthread_mutex_unlock(&j->mu);
        for (k = 0; k < t->started; k++) {
            pthread_join(t->tid[k], NULL);
        }
        t->started = 0;
        pthread_cond_destroy(&j->cv);
        pthread_mutex_destroy(&j->mu);
        job_free(j);
        return 1;
    }
    t->threaded = 1;
    return 0;
}

/* Closes the file of t with the status of its rows (t->st). */
static int close_table(bike_out_table *t, bike_err *err)
{
    int st;

    if (t->st == -1) {
        (void)bike_out_fclose(t->out, t->f, t->name, NULL);
        return bike_err_file(err, BIKE_ENOMEM, t->name,
                             "out of memory formatting its rows");
    }
    st = bike_out_fclose(t->out, t->f, t->name, err);
    if ((st == BIKE_OK) && (t->st != 0)) {
        /* a failed write that the close did not see */
        st = bike_err_file(err, BIKE_EIO, t->name, "write failed");
    }
    return st;
}

int bike_out_rows_start(bike_out *out, const char *name, const char *header,
                        size_t n, bike_out_row_fn row, void *ctx,
                        size_t threads, bike_out_table **table,
                        bike_err *err)
{
    bike_out_table *t;
    size_t nworker;

    *table = NULL;
    t = calloc(1, sizeof(*t));
    if (t == NULL) {
        return bike_err_file(err, BIKE_ENOMEM, name, "out of memory");
    }
    t->f = bike_out_fopen(out, name, err);
    if (t->f == NULL) {
        free(t);
        return BIKE_EIO;
    }
    t->out = out;
    (void)snprintf(t->name, sizeof(t->name), "%s", name);
    if (header != NULL) {
        (void)fputs(header, t->f);
    }
    nworker = workers_for(threads, (n + BLOCK_ROWS - 1) / BLOCK_ROWS);
    if ((nworker <= 1) || (start_threads(t, n, row, ctx, nworker) != 0)) {
        /* Straight into the file, and closed at once, before anything the
         * caller writes meanwhile (a short table is written first, as it
         * would be without the threads). */
        t->st = serial_rows(t->f, n, row, ctx);
        t->cst = close_table(t, &t->cerr);
        t->closed = 1;
    }
    *table = t;
    return BIKE_OK;
}

int bike_out_rows_finish(bike_out_table *t, bike_err *err)
{
    size_t k;
    int st;

    if (t == NULL) {
        return BIKE_OK;
    }
    if (t->threaded) {
        pthread_join(t->writer, NULL);
        for (k = 0; k < t->started; k++) {
            pthread_join(t->tid[k], NULL);
        }
        pthread_cond_destroy(&t->j.cv);
        pthread_mutex_destroy(&t->j.mu);
        job_free(&t->j);
    }
    if (t->closed) {
        st = t->cst;
        if ((st != BIKE_OK) && (err != NULL)) {
            *err = t->cerr;
        }
    } else {
        st = close_table(t, err);
    }
    free(t);
    return st;
}

int bike_out_rows_join(bike_out_table *table, int st, const bike_err *serr,
                       bike_err *err)
{
    int tst = bike_out_rows_finish(table, err);

    if (tst != BIKE_OK) {
        return tst;
    }
    if ((st != BIKE_OK) && (err != NULL) && (serr != NULL)) {
        *err = *serr;
    }
    return st;
}

int bike_out_rows(bike_out *out, const char *name, const char *header,
                  size_t n, bike_out_row_fn row, void *ctx, size_t threads,
                  bike_err *err)
{
    bike_out_table *t;
    int st = bike_out_rows_start(out, name, header, n, row, ctx, threads,
                                 &t, err);

    return (st == BIKE_OK) ? bike_out_rows_finish(t, err) : st;
}
