/* version.c: the version of bikedesign, from the VERSION file (one place)
 * and `git describe` when the build had a git checkout; the Makefile
 * writes both into the generated header version.h. */
#include "bike_cli.h"

#include "version.h"

const char *bike_cli_version(void)
{
    return BIKE_VERSION_TEXT;
}
