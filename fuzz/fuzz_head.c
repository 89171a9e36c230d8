/* fuzz_head.c: libFuzzer harness for the verdict on a connection's first
 * head (bike_serve_head_check, src/cli/serve_head.c), which reads bytes
 * from the network before libmicrohttpd does.
 *
 * An input is any bytes.  The verdict must be MORE, OK (with a length
 * within the input, ending at a line feed) or REFUSE (a status of 400,
 * 413, 414, 431 or 505 and a message starting "request: "); MORE never
 * comes at BIKE_SERVE_HEAD_MAX bytes or more; and the verdict on every
 * prefix (each byte's, up to 4 kB, then a few) is MORE or the whole's. */
#include "bike_serve.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_BODY (256u * 1024u)

static void must(int cond)
{
    if (!cond) {
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *buf = (const char *)data;
    bike_serve_head v, p;
    size_t k, step;

    (void)bike_serve_head_check(buf, size, MAX_BODY, &v);
    switch (v.verdict) {
    case BIKE_SERVE_HEAD_MORE:
        must(size < BIKE_SERVE_HEAD_MAX);
        break;
    case BIKE_SERVE_HEAD_OK:
        must((v.len > 0) && (v.len <= size) && (buf[v.len - 1] == '\n'));
        must(v.len <= BIKE_SERVE_HEAD_MAX);
        break;
    case BIKE_SERVE_HEAD_REFUSE:
        must((v.status == 400) || (v.status == 413) || (v.status == 414) ||
             (v.status == 431) || (v.status == 505));
        must(strncmp(v.msg, "request: ", 9) == 0);
        break;
    default:
        abort();
    }
    step = (size > 4096) ? size / 64 : 1;
    for (k = 0; k < size; k += step) {
        (void)bike_serve_head_check(buf, k, MAX_BODY, &p);
        must((p.verdict == BIKE_SERVE_HEAD_MORE) ||
             ((p.verdict == v.verdict) && (p.status == v.status) &&
              (p.len == v.len)));
    }
    return 0;
}
