/* bike_mem.h: address space for libraries that fail badly without it.
 *
 * Under an address-space limit (ulimit -v, RLIMIT_AS) some libraries do
 * not return an error when an allocation fails: OpenBLAS retries its work
 * buffer forever, fontconfig and pango crash or abort.  Before calling
 * them bikedesign checks that the space they take can be had, so that it
 * can say "out of memory" instead (exit 1).
 */
#ifndef BIKE_MEM_H
#define BIKE_MEM_H

#include <stddef.h>

/* 1 when bytes of address space can be reserved now (an anonymous
 * mapping made and removed at once: nothing is touched), or when the
 * address space is not limited; 0 otherwise. */
int bike_mem_headroom(size_t bytes);

/* 1 when the address space of the process is limited (RLIMIT_AS or
 * RLIMIT_DATA is finite). */
int bike_mem_limited(void);

#endif
