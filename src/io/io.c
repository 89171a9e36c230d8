/* io.c: strict design JSON (cJSON), whole-file reads, atomic writes and
 * result folders. */
#define _GNU_SOURCE
#include "bike_io.h"

#include <cjson/cJSON.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define MARKER ".bikedesign"

/* Keys quoted in messages are cut to this many characters (plus "...") so
 * that the rule after them survives the message buffer. */
#define KEY_SHOW 64
#define KEY_FMT "\"%.64s%s\""
#define KEY_ARG(k) (k), ((strlen(k) > KEY_SHOW) ? "..." : "")

/* dst = a + "/" + b; returns 0, or -1 (dst empty) if it does not fit. */
static int join(char *dst, size_t cap, const char *a, const char *b)
{
    int n = snprintf(dst, cap, "%s/%s", a, b);

    if ((n < 0) || ((size_t)n >= cap)) {
        dst[0] = '\0';
        return -1;
    }
    return 0;
}

int bike_io_read_file(const char *path, char **text, size_t *len,
                      bike_err *err)
{
    struct stat sb;
    FILE *f;
    char *buf;
    size_t n;

    *text = NULL;
    *len = 0;
    f = fopen(path, "rb");
    if (f == NULL) {
        return bike_err_set(err, BIKE_EIO, "%s: cannot open: %s", path,
                            strerror(errno));
    }
    if ((fstat(fileno(f), &sb) != 0) || !S_ISREG(sb.st_mode)) {
        fclose(f);
        return bike_err_set(err, BIKE_EIO, "%s: not a regular file", path);
    }
    if ((size_t)sb.st_size > BIKE_IO_MAX_FILE) {
        fclose(f);
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: file too large (%lld bytes; the limit is "
                            "%u)",
                            path, (long long)sb.st_size, BIKE_IO_MAX_FILE);
    }
    buf = malloc((size_t)sb.st_size + 1);
    if (buf == NULL) {
        fclose(f);
        return bike_err_set(err, BIKE_ENOMEM, "%s: out of memory", path);
    }
    n = fread(buf, 1, (size_t)sb.st_size, f);
    if (ferror(f)) {
        free(buf);
        fclose(f);
        return bike_err_set(err, BIKE_EIO, "%s: read error", path);
    }
    fclose(f);
    buf[n] = '\0';
    *text = buf;
    *len = n;
    return BIKE_OK;
}

/* Checks a parsed object for duplicate keys (cJSON keeps them all). */
static const char *duplicate_key(const cJSON *obj)
{
    const cJSON *a, *b;

    for (a = obj->child; a != NULL; a = a->next) {
        for (b = a->next; b != NULL; b = b->next) {
            if ((a->string != NULL) && (b->string != NULL) &&
                (strcmp(a->string, b->string) == 0)) {
                return a->string;
            }
        }
    }
    return NULL;
}

static int copy_string(const cJSON *item, const char *path, const char *key,
                       char *dst, size_t cap, bike_err *err)
{
    size_t n;

    if (!cJSON_IsString(item) || (item->valuestring == NULL)) {
        return bike_err_set(err, BIKE_EINVAL, "%s: \"%s\": must be a string",
                            path, key);
    }
    n = strlen(item->valuestring);
    if (n >= cap) {
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: \"%s\": longer than %zu characters", path,
                            key, cap - 1);
    }
    memcpy(dst, item->valuestring, n + 1);
    return BIKE_OK;
}

/* "uncertainty": {"KEY": sigma, ...}, KEY a parameter name, sigma a
 * finite number >= 0. */
static int parse_uncertainty(const cJSON *obj, const char *path,
                             bike_design *d, bike_err *err)
{
    const cJSON *item;
    const char *dup;

    if (!cJSON_IsObject(obj)) {
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: \"uncertainty\": must be an object of "
                            "standard deviations by parameter name",
                            path);
    }
    dup = duplicate_key(obj);
    if (dup != NULL) {
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: \"uncertainty\": " KEY_FMT ": duplicate key",
                            path, KEY_ARG(dup));
    }
    d->has_uncertainty = 1;
    for (item = obj->child; item != NULL; item = item->next) {
        const char *key = item->string;
        int k = bike_params_find(key);
        if (k < 0) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: \"uncertainty\": " KEY_FMT ": unknown "
                                "key (standard deviations are given by the "
                                "26 benchmark parameter names)",
                                path, KEY_ARG(key));
        }
        if (!cJSON_IsNumber(item) || !isfinite(item->valuedouble) ||
            (item->valuedouble < 0.0)) {
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: \"uncertainty\": \"%s\": must be a "
                                "finite standard deviation >= 0 (%s)",
                                path, key, bike_params_table()[k].unit);
        }
        d->sigma[k] = item->valuedouble;
        d->has_sigma[k] = 1;
    }
    return BIKE_OK;
}

/* cJSON parses 1e400 as inf and accepts NaN-free text only; values it
 * cannot represent come back non-finite, which we reject here. */
int bike_io_parse_design(const char *text, size_t len, const char *path,
                         bike_design *d, bike_err *err)
{
    const bike_param_info *tab = bike_params_table();
    int seen[BIKE_NPARAMS] = {0};
    const char *end = NULL;
    const char *dup;
    cJSON *root, *item;
    size_t i;
    int st = BIKE_OK;

    memset(d, 0, sizeof(*d));
    if (memchr(text, '\0', len) != NULL) {
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: not valid JSON (a NUL byte in the text)",
                            path);
    }
    /* text[len] is the terminating NUL; cJSON must end exactly there. */
    root = cJSON_ParseWithLengthOpts(text, len + 1, &end, 1);
    if (root == NULL) {
        size_t off = (end != NULL) ? (size_t)(end - text) : 0;
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: not valid JSON (error near byte %zu)", path,
                            off);
    }
    if (!cJSON_IsObject(root)) {
        cJSON_Delete(root);
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: a design must be a JSON object", path);
    }
    dup = duplicate_key(root);
    if (dup != NULL) {
        st = bike_err_set(err, BIKE_EINVAL, "%s: " KEY_FMT ": duplicate key",
                          path, KEY_ARG(dup));
        goto fail;
    }
    for (item = root->child; item != NULL; item = item->next) {
        const char *key = item->string;
        int k = bike_params_find(key);
        if (k >= 0) {
            double v;
            if (!cJSON_IsNumber(item)) {
                st = bike_err_set(err, BIKE_EINVAL,
                                  "%s: \"%s\": must be a number (%s)", path,
                                  key, tab[k].unit);
                goto fail;
            }
            v = item->valuedouble;
            if (!isfinite(v)) {
                st = bike_err_set(err, BIKE_EINVAL,
                                  "%s: \"%s\": must be a finite number",
                                  path, key);
                goto fail;
            }
            *bike_params_at(&d->p, (size_t)k) = v;
            seen[k] = 1;
        } else if (strcmp(key, "name") == 0) {
            st = copy_string(item, path, key, d->name, sizeof(d->name), err);
        } else if (strcmp(key, "description") == 0) {
            st = copy_string(item, path, key, d->description,
                             sizeof(d->description), err);
        } else if (strcmp(key, "source") == 0) {
            st = copy_string(item, path, key, d->source, sizeof(d->source),
                             err);
        } else if ((strcmp(key, "measured") == 0) ||
                   (strcmp(key, "allow_unphysical") == 0)) {
            if (!cJSON_IsBool(item)) {
                st = bike_err_set(err, BIKE_EINVAL,
                                  "%s: \"%s\": must be true or false", path,
                                  key);
            } else if (key[0] == 'm') {
                d->measured = cJSON_IsTrue(item);
            } else {
                d->allow_unphysical = cJSON_IsTrue(item);
            }
        } else if (strcmp(key, "uncertainty") == 0) {
            st = parse_uncertainty(item, path, d, err);
        } else {
            st = bike_err_set(err, BIKE_EINVAL,
                              "%s: " KEY_FMT ": unknown key (a design has "
                              "the 26 benchmark parameters and optional "
                              "\"name\", \"description\", \"source\", "
                              "\"measured\", \"allow_unphysical\", "
                              "\"uncertainty\")",
                              path, KEY_ARG(key));
        }
        if (st != BIKE_OK) {
            goto fail;
        }
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        if (!seen[i]) {
            st = bike_err_set(err, BIKE_EINVAL,
                              "%s: \"%s\": missing key (%s, %s)", path,
                              tab[i].name, tab[i].description, tab[i].unit);
            goto fail;
        }
    }
    if (d->measured || d->allow_unphysical) {
        st = bike_params_check_measured(&d->p,
                                        d->has_uncertainty ? d->sigma : NULL,
                                        d->allow_unphysical, d->viol,
                                        &d->nviol, err);
    } else {
        st = bike_params_check(&d->p, err);
    }
    if (st != BIKE_OK) {
        bike_err_prefix(err, path);
        goto fail;
    }
    if (d->name[0] == '\0') {
        const char *base = strrchr(path, '/');
        size_t n;
        base = (base != NULL) ? base + 1 : path;
        n = strcspn(base, ".");
        if (n >= sizeof(d->name)) {
            n = sizeof(d->name) - 1;
        }
        memcpy(d->name, base, n);
        d->name[n] = '\0';
    }
fail:
    cJSON_Delete(root);
    return st;
}

int bike_io_load_design(const char *path, bike_design *d, bike_err *err)
{
    char *text;
    size_t len;
    int st = bike_io_read_file(path, &text, &len, err);

    if (st != BIKE_OK) {
        return st;
    }
    st = bike_io_parse_design(text, len, path, d, err);
    free(text);
    return st;
}

/* The string as a JSON literal (escaped by cJSON), or NULL. */
static char *json_literal(const char *text)
{
    cJSON *sj = cJSON_CreateString(text);
    char *q = (sj != NULL) ? cJSON_PrintUnformatted(sj) : NULL;

    cJSON_Delete(sj);
    return q;
}

/* Shortest %g form of v that reads back exactly ("0" for zero). */
static void json_number(char *num, size_t cap, double v)
{
    int prec;

    for (prec = 1; prec <= 17; prec++) {
        (void)snprintf(num, cap, "%.*g", prec, v);
        if (strtod(num, NULL) == v) {
            break;
        }
    }
    if (v == 0.0) {
        (void)snprintf(num, cap, "0");
    }
}

char *bike_io_design_json(const bike_design *d)
{
    static const char *const SKEYS[3] = {"name", "description", "source"};
    const bike_param_info *tab = bike_params_table();
    const char *svals[3] = {d->name, d->description, d->source};
    char *lit[3] = {NULL, NULL, NULL};
    size_t cap = 64, pos = 0, i;
    char *buf = NULL;

    /* Size first: each escaped string, and 26 numbers of at most 24
     * characters with their keys, twice (values and uncertainties). */
    for (i = 0; i < 3; i++) {
        if (svals[i][0] != '\0') {
            lit[i] = json_literal(svals[i]);
            if (lit[i] == NULL) {
                goto done;
            }
            cap += strlen(SKEYS[i]) + strlen(lit[i]) + 8;
        }
    }
    cap += 2 * BIKE_NPARAMS * 48 + 128;
    buf = malloc(cap);
    if (buf == NULL) {
        goto done;
    }
    pos += (size_t)snprintf(buf + pos, cap - pos, "{\n");
    for (i = 0; i < 3; i++) {
        if (lit[i] != NULL) {
            pos += (size_t)snprintf(buf + pos, cap - pos, "  \"%s\": %s,\n",
                                    SKEYS[i], lit[i]);
        }
    }
    if (d->measured) {
        pos += (size_t)snprintf(buf + pos, cap - pos, "  \"measured\": true,\n");
    }
    if (d->allow_unphysical) {
        pos += (size_t)snprintf(buf + pos, cap - pos,
                                "  \"allow_unphysical\": true,\n");
    }
    for (i = 0; i < BIKE_NPARAMS; i++) {
        char num[32];
        json_number(num, sizeof(num), bike_params_get(&d->p, i));
        pos += (size_t)snprintf(buf + pos, cap - pos, "  \"%s\": %s%s\n",
                                tab[i].name, num,
                                ((i + 1 < BIKE_NPARAMS) ||
                                 d->has_uncertainty)
                                    ? ","
                                    : "");
    }
    if (d->has_uncertainty) {
        const char *sep = "";
        pos += (size_t)snprintf(buf + pos, cap - pos, "  \"uncertainty\": {");
        for (i = 0; i < BIKE_NPARAMS; i++) {
            char num[32];
            if (!d->has_sigma[i]) {
                continue;
            }
            json_number(num, sizeof(num), d->sigma[i]);
            pos += (size_t)snprintf(buf + pos, cap - pos, "%s\n    \"%s\": %s",
                                    sep, tab[i].name, num);
            sep = ",";
        }
        pos += (size_t)snprintf(buf + pos, cap - pos, "%s}\n",
                                (sep[0] != '\0') ? "\n  " : "");
    }
    (void)snprintf(buf + pos, cap - pos, "}\n");
done:
    for (i = 0; i < 3; i++) {
        free(lit[i]);
    }
    return buf;
}

int bike_io_write_atomic(const char *path, const char *text, size_t len,
                         bike_err *err)
{
    char tmp[PATH_MAX];
    int fd;
    size_t off = 0;

    if ((size_t)snprintf(tmp, sizeof(tmp), "%s.tmp.%ld", path,
                         (long)getpid()) >= sizeof(tmp)) {
        return bike_err_set(err, BIKE_EIO, "%s: path too long", path);
    }
    /* O_EXCL: never write through a link or a file someone else made; a
     * stale temporary of a killed run (same pid) is removed first. */
    (void)unlink(tmp);
    fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        return bike_err_set(err, BIKE_EIO, "%s: cannot write: %s", path,
                            strerror(errno));
    }
    while (off < len) {
        ssize_t w = write(fd, text + off, len - off);
        if (w < 0) {
            if (errno == EINTR) {
                continue;
            }
            close(fd);
            unlink(tmp);
            return bike_err_set(err, BIKE_EIO, "%s: write error: %s", path,
                                strerror(errno));
        }
        off += (size_t)w;
    }
    if ((fsync(fd) != 0) || (close(fd) != 0)) {
        unlink(tmp);
        return bike_err_set(err, BIKE_EIO, "%s: write error: %s", path,
                            strerror(errno));
    }
    if (rename(tmp, path) != 0) {
        int e = errno;
        unlink(tmp);
        return bike_err_set(err, BIKE_EIO, "%s: cannot rename into place: %s",
                            path, strerror(e));
    }
    return BIKE_OK;
}

int bike_io_mkdirs(const char *dir, bike_err *err)
{
    char buf[PATH_MAX];
    size_t n = strlen(dir), i;

    if ((n == 0) || (n >= sizeof(buf))) {
        return bike_err_set(err, BIKE_EIO, "%s: bad folder name", dir);
    }
    memcpy(buf, dir, n + 1);
    for (i = 1; i <= n; i++) {
        if ((buf[i] == '/') || (buf[i] == '\0')) {
            char c = buf[i];
            struct stat sb;
            buf[i] = '\0';
            if ((mkdir(buf, 0755) != 0) && (errno != EEXIST)) {
                return bike_err_set(err, BIKE_EIO,
                                    "%s: cannot create folder: %s", buf,
                                    strerror(errno));
            }
            if ((stat(buf, &sb) != 0) || !S_ISDIR(sb.st_mode)) {
                return bike_err_set(err, BIKE_EIO, "%s: not a folder", buf);
            }
            buf[i] = c;
        }
    }
    return BIKE_OK;
}

struct bike_out {
    char dir[PATH_MAX];     /* final folder */
    char stage[PATH_MAX];   /* staging folder, a hidden sibling */
    char path[PATH_MAX];    /* scratch for bike_out_path */
    unsigned figure_formats; /* opaque to io: the report layer's mask */
};

static void remove_tree(const char *dir)
{
    struct stat ls;
    DIR *d;
    struct dirent *e;
    char p[PATH_MAX];

    /* Never follow a symbolic link: remove the link, not its target. */
    if ((lstat(dir, &ls) == 0) && !S_ISDIR(ls.st_mode)) {
        unlink(dir);
        return;
    }
    d = opendir(dir);
    if (d == NULL) {
        return;
    }
    while ((e = readdir(d)) != NULL) {
        struct stat sb;
        if ((strcmp(e->d_name, ".") == 0) || (strcmp(e->d_name, "..") == 0)) {
            continue;
        }
        if ((size_t)snprintf(p, sizeof(p), "%s/%s", dir, e->d_name) >=
            sizeof(p)) {
            continue;
        }
        if ((lstat(p, &sb) == 0) && S_ISDIR(sb.st_mode)) {
            remove_tree(p);
        } else {
            unlink(p);
        }
    }
    closedir(d);
    rmdir(dir);
}

static void split_parent(const char *dir, char *parent, size_t cap,
                         const char **base)
{
    const char *slash;
    size_t n = strlen(dir);

    /* Drop trailing slashes. */
    while ((n > 1) && (dir[n - 1] == '/')) {
        n--;
    }
    slash = NULL;
    {
        size_t i;
        for (i = 0; i < n; i++) {
            if (dir[i] == '/') {
                slash = dir + i;
            }
        }
    }
    if (slash == NULL) {
        (void)snprintf(parent, cap, ".");
        *base = dir;
    } else if (slash == dir) {
        (void)snprintf(parent, cap, "/");
        *base = dir + 1;
    } else {
        (void)snprintf(parent, cap, "%.*s", (int)(slash - dir), dir);
        *base = slash + 1;
    }
}

/* Removes staging folders ".BASE.tmp.PID" in parent left by a run that was
 * killed (its PID no longer exists).  Folders of live runs are kept. */
static void remove_stale_stages(const char *parent, const char *base)
{
    DIR *d = opendir(parent);
    struct dirent *e;
    size_t nb = strlen(base);

    if (d == NULL) {
        return;
    }
    while ((e = readdir(d)) != NULL) {
        const char *s = e->d_name;
        char *endp = NULL;
        char p[PATH_MAX];
        long pid;
        if ((s[0] != '.') || (strncmp(s + 1, base, nb) != 0) ||
            (strncmp(s + 1 + nb, ".tmp.", 5) != 0)) {
            continue;
        }
        errno = 0;
        pid = strtol(s + nb + 6, &endp, 10);
        if ((errno != 0) || (endp == s + nb + 6) || (*endp != '\0') ||
            (pid <= 0) || (pid > INT_MAX)) {
            continue;
        }
        if ((kill((pid_t)pid, 0) == 0) || (errno != ESRCH)) {
            continue; /* alive (or not ours to judge) */
        }
        if (join(p, sizeof(p), parent, s) == 0) {
            remove_tree(p);
        }
    }
    closedir(d);
}

int bike_out_open(const char *dir, bike_out **outp, bike_err *err)
{
    bike_out *out;
    char parent[PATH_MAX];
    const char *base;
    size_t n;
    int st;

    *outp = NULL;
    n = strlen(dir);
    if ((n == 0) || (n >= PATH_MAX - 64)) {
        return bike_err_set(err, BIKE_EINVAL, "--out: bad folder name");
    }
    out = calloc(1, sizeof(*out));
    if (out == NULL) {
        return bike_err_set(err, BIKE_ENOMEM, "out of memory");
    }
    memcpy(out->dir, dir, n + 1);
    while ((n > 1) && (out->dir[n - 1] == '/')) {
        out->dir[--n] = '\0';
    }
    split_parent(out->dir, parent, sizeof(parent), &base);
    if ((strcmp(base, ".") == 0) || (strcmp(base, "..") == 0) ||
        (base[0] == '\0')) {
        free(out);
        return bike_err_set(err, BIKE_EINVAL,
                            "%s: --out must name a folder, not . or ..",
                            dir);
    }
    {
        /* The result folder is swapped in whole: a symbolic link there
         * would be replaced, so it is refused (give the real folder). */
        struct stat ls;
        if ((lstat(out->dir, &ls) == 0) && S_ISLNK(ls.st_mode)) {
            free(out);
            return bike_err_set(err, BIKE_EINVAL,
                                "%s: --out is a symbolic link; give the "
                                "folder it points to",
                                dir);
        }
        /* Found now, before any work, rather than at the commit. */
        if ((lstat(out->dir, &ls) == 0) && !S_ISDIR(ls.st_mode)) {
            int st2 = bike_err_set(err, BIKE_EIO,
                                   "%s: exists and is not a folder",
                                   out->dir);
            free(out);
            return st2;
        }
    }
    st = bike_io_mkdirs(parent, err);
    if (st != BIKE_OK) {
        free(out);
        return st;
    }
    {
        int nn = snprintf(out->stage, sizeof(out->stage), "%s/.%s.tmp.%ld",
                          parent, base, (long)getpid());
        if ((nn < 0) || ((size_t)nn >= sizeof(out->stage))) {
            free(out);
            return bike_err_set(err, BIKE_EINVAL, "--out: path too long");
        }
    }
    remove_tree(out->stage);
    remove_stale_stages(parent, base);
    if (mkdir(out->stage, 0755) != 0) {
        st = bike_err_set(err, BIKE_EIO, "%s: cannot write in %s: %s", dir,
                          parent, strerror(errno));
        free(out);
        return st;
    }
    *outp = out;
    return BIKE_OK;
}

const char *bike_out_dir(const bike_out *out)
{
    return out->dir;
}

void bike_out_set_figure_formats(bike_out *out, unsigned formats)
{
    out->figure_formats = formats;
}

unsigned bike_out_figure_formats(const bike_out *out)
{
    return out->figure_formats;
}

const char *bike_out_path(bike_out *out, const char *name)
{
    (void)join(out->path, sizeof(out->path), out->stage, name);
    return out->path;
}

FILE *bike_out_fopen(bike_out *out, const char *name, bike_err *err)
{
    FILE *f = fopen(bike_out_path(out, name), "w");

    if (f == NULL) {
        bike_err_set(err, BIKE_EIO, "%s/%s: cannot write: %s", out->dir,
                     name, strerror(errno));
    }
    return f;
}

int bike_out_fclose(bike_out *out, FILE *f, const char *name, bike_err *err)
{
    int bad = (ferror(f) != 0);

    bad = (fclose(f) != 0) || bad;
    if (bad) {
        return bike_err_set(err, BIKE_EIO, "%s/%s: write error", out->dir,
                            name);
    }
    return BIKE_OK;
}

int bike_out_write(bike_out *out, const char *name, const char *text,
                   bike_err *err)
{
    FILE *f = bike_out_fopen(out, name, err);
    size_t n = strlen(text);
    int bad;

    if (f == NULL) {
        return BIKE_EIO;
    }
    bad = (fwrite(text, 1, n, f) != n);

    bad = (fclose(f) != 0) || bad;
    if (bad) {
        return bike_err_set(err, BIKE_EIO, "%s/%s: write error", out->dir,
                            name);
    }
    return BIKE_OK;
}

int bike_out_mkdir(bike_out *out, const char *name, bike_err *err)
{
    if ((strchr(name, '/') != NULL) || (name[0] == '.') ||
        (name[0] == '\0')) {
        return bike_err_set(err, BIKE_EINVAL, "%s/%s: not a plain folder name",
                            out->dir, name);
    }
    if ((mkdir(bike_out_path(out, name), 0755) != 0) && (errno != EEXIST)) {
        return bike_err_set(err, BIKE_EIO, "%s/%s: cannot create: %s",
                            out->dir, name, strerror(errno));
    }
    return BIKE_OK;
}

static int fsync_dir_files(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char p[PATH_MAX];

    if (d == NULL) {
        return -1;
    }
    while ((e = readdir(d)) != NULL) {
        int fd;
        if (e->d_name[0] == '.' && (e->d_name[1] == '\0' ||
                                    (e->d_name[1] == '.' &&
                                     e->d_name[2] == '\0'))) {
            continue;
        }
        if ((size_t)snprintf(p, sizeof(p), "%s/%s", dir, e->d_name) >=
            sizeof(p)) {
            continue;
        }
        fd = open(p, O_RDONLY | O_CLOEXEC);
        if (fd >= 0) {
            (void)fsync(fd);
            close(fd);
        }
    }
    closedir(d);
    return 0;
}

int bike_out_commit(bike_out *out, bike_err *err)
{
    struct stat sb;
    char marker[PATH_MAX];
    int st = BIKE_OK;

    (void)join(marker, sizeof(marker), out->stage, MARKER);
    {
        FILE *f = fopen(marker, "w");
        int bad = (f == NULL);
        if (f != NULL) {
            bad = (fputs("This folder was written by bikedesign; it is "
                         "replaced whole when the command runs again.\n",
                         f) < 0);
            bad = (fclose(f) != 0) || bad;
        }
        if (bad) {
            /* Without the marker the next run would merge file by file. */
            st = bike_err_set(err, BIKE_EIO, "%s: cannot write %s",
                              out->dir, MARKER);
            remove_tree(out->stage);
            free(out);
            return st;
        }
    }
    (void)fsync_dir_files(out->stage);
    if (stat(out->dir, &sb) != 0) {
        if (rename(out->stage, out->dir) != 0) {
            st = bike_err_set(err, BIKE_EIO, "%s: cannot create: %s",
                              out->dir, strerror(errno));
            remove_tree(out->stage);
        }
    } else if (!S_ISDIR(sb.st_mode)) {
        st = bike_err_set(err, BIKE_EIO, "%s: exists and is not a folder",
                          out->dir);
        remove_tree(out->stage);
    } else {
        char om[PATH_MAX];
        (void)join(om, sizeof(om), out->dir, MARKER);
        if (access(om, F_OK) == 0) {
            /* Ours: swap old and new in one step, then drop the old. */
            if (renameat2(AT_FDCWD, out->stage, AT_FDCWD, out->dir,
                          RENAME_EXCHANGE) != 0) {
                st = bike_err_set(err, BIKE_EIO, "%s: cannot replace: %s",
                                  out->dir, strerror(errno));
            }
            remove_tree(out->stage);
        } else {
            /* Someone else's folder: move file by file, never deleting. */
            DIR *d = opendir(out->stage);
            struct dirent *e;
            if (d == NULL) {
                st = bike_err_set(err, BIKE_EIO, "%s: %s", out->stage,
                                  strerror(errno));
            } else {
                while ((e = readdir(d)) != NULL) {
                    char from[PATH_MAX], to[PATH_MAX];
                    if (e->d_name[0] == '.') {
                        continue;
                    }
                    if ((join(from, sizeof(from), out->stage,
                              e->d_name) != 0) ||
                        (join(to, sizeof(to), out->dir, e->d_name) != 0)) {
                        continue;
                    }
                    if ((rename(from, to) != 0) && (st == BIKE_OK)) {
                        st = bike_err_set(err, BIKE_EIO, "%s: %s", to,
                                          strerror(errno));
                    }
                }
                closedir(d);
            }
            remove_tree(out->stage);
        }
    }
    free(out);
    return st;
}

void bike_out_abort(bike_out *out)
{
    if (out != NULL) {
        remove_tree(out->stage);
        free(out);
    }
}
