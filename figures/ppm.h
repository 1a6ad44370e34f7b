/* ppm: binary portable pixmaps (P6, maxval 255), the movie frames. */
#ifndef PPM_H
#define PPM_H

#include "ff_err.h"

/* Write the w x h RGB image rgb (3 bytes a pixel, rows top to bottom) to
 * path, under the temporary name path.tmp.PID renamed at the end
 * (ff_tmp.h: path absent or a regular file, the temporary created with
 * O_EXCL | O_NOFOLLOW): no partial file is ever left under path.  Returns
 * FF_OK or the ff_err status with its one-line reason (the temporary
 * removed). */
int ppm_write(const char *path, int w, int h, const unsigned char *rgb,
              ff_err *err);

#endif
