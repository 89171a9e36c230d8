/* mem.c: address-space checks (see bike_mem.h). */
#define _DEFAULT_SOURCE
#include "bike_mem.h"

#include <sys/mman.h>
#include <sys/resource.h>

int bike_mem_limited(void)
{
    struct rlimit as, data;

    return ((getrlimit(RLIMIT_AS, &as) == 0) &&
            (as.rlim_cur != RLIM_INFINITY)) ||
           ((getrlimit(RLIMIT_DATA, &data) == 0) &&
            (data.rlim_cur != RLIM_INFINITY));
}

int bike_mem_headroom(size_t bytes)
{
    void *p;

    if (!bike_mem_limited()) {
        return 1;
    }
    p = mmap(NULL, bytes, PROT_READ | PROT_WRITE,
             MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) {
        return 0;
    }
    (void)munmap(p, bytes);
    return 1;
}
