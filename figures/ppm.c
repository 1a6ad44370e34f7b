/* ppm: P6 writer; see ppm.h. */
#include "ppm.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "ff_tmp.h"

int ppm_write(const char *path, int w, int h, const unsigned char *rgb,
              ff_err *err)
{
    ff_tmp t;
    int rc;
    FILE *f = ff_tmp_fopen(&t, path, &rc, err);
    if (!f) return rc;
    size_t n = (size_t)w * (size_t)h * 3;
    int ok = fprintf(f, "P6\n%d %d\n255\n", w, h) > 0 &&
             fwrite(rgb, 1, n, f) == n;
    int e = errno;
    if (fclose(f) != 0 && ok) { ok = 0; e = errno; }
    if (!ok) {
        ff_tmp_discard(&t);
        return ff_err_set(err, FF_EIO, "%s: write failed: %s", t.tmp,
                          strerror(e ? e : EIO));
    }
    return ff_tmp_commit(&t, err);
}
