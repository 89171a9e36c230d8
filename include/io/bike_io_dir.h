/* bike_io_dir.h: the files of a folder (the designs gallery). */
#ifndef BIKE_IO_DIR_H
#define BIKE_IO_DIR_H

#include <stddef.h>

#include "bike_err.h"

/* The names of the regular files in dir (not its subfolders, not hidden
 * files) that end in suffix and are longer than it, in byte order of
 * their names, into *names (n of them; the caller frees each and the
 * array with bike_io_names_free).  More than max files is BIKE_EINVAL
 * ("DIR: more than MAX designs", what being "designs"); a folder that
 * cannot be read is BIKE_EIO ("DIR: cannot open the folder"). */
int bike_io_list(const char *dir, const char *suffix, size_t max,
                 const char *what, char ***names, size_t *n, bike_err *err);

void bike_io_names_free(char **names, size_t n);

#endif
