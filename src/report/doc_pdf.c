/* doc_pdf.c: a document as PDF (see bike_doc.h): the HTML page printed by
 * a headless browser, Debian's Chromium (--print-to-pdf), in the page's
 * print style (A4, figures and table rows kept whole).
 *
 * The browser runs as its own process group with a fresh profile in a
 * temporary folder, no network services of its own, its output thrown
 * away, TZ=UTC, and a time limit; it is killed (the group) when the limit
 * passes.  It prints untagged: the structure of a tagged PDF names
 * table cells by node ids that change from run to run.  Its PDF then
 * differs from one run to the next only in the two dates of the document
 * information (/CreationDate, /ModDate), which are set as in the figures'
 * PDFs (bike_plot_pdf_fix_date: SOURCE_DATE_EPOCH, else 2000-01-01), and
 * the same page prints the same bytes. */
#define _XOPEN_SOURCE 700 /* nftw, realpath */
#include "bike_doc.h"

#include "bike_report.h"
#include "bike_text.h"

#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

/* The browser (BIKE_CHROMIUM overrides it). */
static const char CHROMIUM[] = "/usr/bin/chromium";
/* How long the browser may take to print [s]. */
static const double PDF_TIMEOUT = 120.0;
/* How often its end is polled [s]. */
static const double PDF_POLL = 0.02;

static const char *const FLAGS[] = {
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--disable-default-apps",
    "--mute-audio",
    "--no-pdf-header-footer",
    /* The structure tags of a tagged PDF name table cells by the browser's
     * node ids, which change from run to run. */
    "--disable-pdf-tagging",
};
#define NFLAGS (sizeof(FLAGS) / sizeof(FLAGS[0]))

static int rm_entry(const char *path, const struct stat *sb, int flag,
                    struct FTW *ftw)
{
    (void)sb;
    (void)ftw;
    (void)((flag == FTW_DP) ? rmdir(path) : unlink(path));
    return 0;
}

/* A file: URL of the absolute path p (RFC 8089; bytes other than
 * letters, digits, '/', '-', '.', '_', '~' percent-encoded). */
static void file_url(bike_text *b, const char *p)
{
    static const char HEX[] = "0123456789ABCDEF";

    bike_text_add(b, "file://");
    for (; *p != '\0'; p++) {
        unsigned char c = (unsigned char)*p;
        if (((c >= 'a') && (c <= 'z')) || ((c >= 'A') && (c <= 'Z')) ||
            ((c >= '0') && (c <= '9')) || (c == '/') || (c == '-') ||
            (c == '.') || (c == '_') || (c == '~')) {
            bike_text_addn(b, (const char *)&c, 1);
        } else {
            char e[3] = {'%', HEX[c >> 4], HEX[c & 15]};
            bike_text_addn(b, e, 3);
        }
    }
}

/* Checks that the browser wrote a PDF at path, then fixes its dates. */
static int normalize(const char *path, bike_err *err)
{
    char head[5];
    FILE *f = fopen(path, "rb");
    int pdf = (f != NULL) && (fread(head, 1, 5, f) == 5) &&
              (memcmp(head, "%PDF-", 5) == 0);

    if (f != NULL) {
        (void)fclose(f);
    }
    if (!pdf) {
        return bike_err_set(err, BIKE_EFAIL, "%s: the browser wrote no PDF",
                            path);
    }
    if (bike_plot_pdf_fix_date(path) != BIKE_OK) {
        return bike_err_set(err, BIKE_EIO, "%s: cannot set its dates", path);
    }
    return BIKE_OK;
}

/* Runs argv as its own process group, with the environment but TZ=UTC
 * (the dates in the PDF), within PDF_TIMEOUT; its exit status in
 * *status. */
static int run(char *const argv[], int *status, bike_err *err)
{
    static char tz[] = "TZ=UTC";
    char **envp;
    size_t n = 0, k = 0, i;
    posix_spawn_file_actions_t fa;
    posix_spawnattr_t at;
    struct timespec nap;
    double waited = 0.0;
    pid_t pid;
    int rc;

    nap.tv_sec = 0;
    nap.tv_nsec = (long)(PDF_POLL * 1e9);
    while (environ[n] != NULL) {
        n++;
    }
    envp = malloc((n + 2) * sizeof(*envp));
    if (envp == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    for (i = 0; i < n; i++) {
        if (strncmp(environ[i], "TZ=", 3) != 0) {
            envp[k++] = environ[i];
        }
    }
    envp[k++] = tz;
    envp[k] = NULL;
    if ((posix_spawn_file_actions_init(&fa) != 0) ||
        (posix_spawnattr_init(&at) != 0)) {
        free(envp);
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    (void)posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    (void)posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    (void)posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    (void)posix_spawnattr_setpgroup(&at, 0);
    (void)posix_spawnattr_setflags(&at, POSIX_SPAWN_SETPGROUP);
    rc = posix_spawn(&pid, argv[0], &fa, &at, argv, envp);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    free(envp);
    if (rc != 0) {
        return bike_err_set(err, BIKE_EFAIL, "cannot start %s: %s", argv[0],
                            strerror(rc));
    }
    for (;;) {
        pid_t w = waitpid(pid, status, WNOHANG);
        if (w == pid) {
            (void)kill(-pid, SIGKILL); /* what it left behind */
            return BIKE_OK;
        }
        if ((w < 0) && (errno != EINTR)) {
            return bike_err_set(err, BIKE_EIO, "%s: %s", argv[0],
                                strerror(errno));
        }
        if (waited > PDF_TIMEOUT) {
            (void)kill(-pid, SIGKILL);
            (void)waitpid(pid, status, 0);
            return bike_err_set(err, BIKE_EFAIL,
                                "%s did not print within %g s", argv[0],
                                PDF_TIMEOUT);
        }
        (void)nanosleep(&nap, NULL);
        waited += PDF_POLL;
    }
}

int bike_doc_pdf(bike_out *out, const char *base, bike_err *err)
{
    const char *browser = getenv("BIKE_CHROMIUM");
    char html[PATH_MAX], name[256], prof[64];
    const char *tmp = getenv("TMPDIR");
    bike_text url = BIKE_TEXT_INIT, dir = BIKE_TEXT_INIT,
              to = BIKE_TEXT_INIT, pdf_arg = BIKE_TEXT_INIT;
    char *argv[NFLAGS + 5];
    size_t i;
    int st = BIKE_OK, status = 0;

    if ((browser == NULL) || (browser[0] == '\0')) {
        browser = CHROMIUM;
    }
    (void)snprintf(name, sizeof(name), "%s.html", base);
    if (realpath(bike_out_path(out, name), html) == NULL) {
        return bike_err_set(err, BIKE_EIO, "%s/%s: %s", bike_out_dir(out),
                            name, strerror(errno));
    }
    if (access(browser, X_OK) != 0) {
        return bike_err_set(err, BIKE_EFAIL,
                            "%s/%s.pdf needs a browser to print it: %s: %s "
                            "(Debian's chromium; or leave pdf out of "
                            "--formats)",
                            bike_out_dir(out), base, browser,
                            strerror(errno));
    }
    (void)snprintf(prof, sizeof(prof), "%.40s/bikedesign-pdf-XXXXXX",
                   ((tmp != NULL) && (tmp[0] == '/')) ? tmp : "/tmp");
    if (mkdtemp(prof) == NULL) {
        return bike_err_set(err, BIKE_EIO, "%s: %s", prof, strerror(errno));
    }
    (void)snprintf(name, sizeof(name), "%s.pdf", base);
    file_url(&url, html);
    bike_text_add(&dir, "--user-data-dir=%s", prof);
    bike_text_add(&to, "%s", bike_out_path(out, name));
    bike_text_add(&pdf_arg, "--print-to-pdf=%s", bike_text_str(&to));
    if (url.oom || dir.oom || to.oom || pdf_arg.oom) {
        st = bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    if (st == BIKE_OK) {
        size_t k = 0;
        argv[k++] = (char *)browser;
        for (i = 0; i < NFLAGS; i++) {
            argv[k++] = (char *)FLAGS[i];
        }
        argv[k++] = dir.s;
        argv[k++] = pdf_arg.s;
        argv[k++] = url.s;
        argv[k] = NULL;
        st = run(argv, &status, err);
    }
    if ((st == BIKE_OK) &&
        !(WIFEXITED(status) && (WEXITSTATUS(status) == 0))) {
        st = bike_err_set(err, BIKE_EFAIL, "%s/%s: %s failed to print it "
                                         "(exit %d)",
                          bike_out_dir(out), name, browser,
                          WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    if (st == BIKE_OK) {
        st = normalize(bike_text_str(&to), err);
    }
    (void)nftw(prof, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
    bike_text_free(&url);
    bike_text_free(&dir);
    bike_text_free(&to);
    bike_text_free(&pdf_arg);
    return st;
}
