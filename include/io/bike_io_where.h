/* bike_io_where.h: where in a JSON text a message points: the line and
 * column of a syntax error, and the line of a key named by a message.
 *
 * cJSON reports only the byte where parsing stopped and keeps no
 * positions for the values it made, so a message "error near byte 88"
 * left the user counting.  These helpers turn the byte into "line 4,
 * column 9" (columns count characters: UTF-8 continuation bytes do not
 * start one) and find a key by scanning the text again, which is cheap
 * beside reading the file.
 */
#ifndef BIKE_IO_WHERE_H
#define BIKE_IO_WHERE_H

#include <stddef.h>

#include "bike_err.h"

/* Line and column (both from 1) of byte offset off (clamped to len) in
 * text[0 .. len - 1]. */
void bike_io_line_col(const char *text, size_t len, size_t off,
                      size_t *line, size_t *col);

/* A syntax error at byte offset off (cJSON's return_parse_end minus
 * text): sets err to "PATH: line L, column C: not valid JSON (WHAT)",
 * WHAT naming what is there ("at 'x'", "at byte 0x01", "the text ends too
 * early"); an offset on spaces (cJSON may stop just past the character
 * that broke it) is moved back to the character before them.  Returns
 * BIKE_EINVAL. */
int bike_io_json_syntax_error(bike_err *err, const char *path,
                              const char *text, size_t len, size_t off);

/* The line of the key at the end of the path keys[0 .. nkeys - 1] (each
 * the member key of an object inside the previous one, from the top
 * object), its nth occurrence (n >= 1: a duplicate key is occurrence 2).
 * Keys compare after JSON unescaping (\uXXXX below 0x80 and the one-letter
 * escapes; a key with other escapes never matches).  0 when not found. */
size_t bike_io_json_key_line(const char *text, size_t len,
                             const char *const *keys, size_t nkeys,
                             size_t n);

/* The key a loader's message names, located: when err->msg is "PATH:
 * "K1": "K2": ... rule" (keys quoted one after the other right after the
 * path, as the loaders write them; a key "a.b" is the path a, b) and the
 * last key is found in text, inserts "line N: " after "PATH: ".  A
 * duplicate key (the rule says "duplicate key") is located at its second
 * occurrence; a missing key is not located.  Nothing changes otherwise
 * (also when the longer message would not fit). */
void bike_io_json_locate(bike_err *err, const char *path, const char *text,
                         size_t len);

#endif
