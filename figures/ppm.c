/* ppm: P6 writer; see ppm.h. */
#include "ppm.h"

#include <errno.h>
#include <stdio.h>
#include <unistd.h>

int ppm_write(const char *path, int w, int h, const unsigned char *rgb)
{
    char tmp[4200];
    if (snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid()) >=
        (int)sizeof tmp) {
        errno = ENAMETOOLONG;
        return -1;
    }
    FILE *f = fopen(tmp, "wb");
    if (!f) return -1;
    size_t n = (size_t)w * (size_t)h * 3;
    int ok = fprintf(f, "P6\n%d %d\n255\n", w, h) > 0 &&
             fwrite(rgb, 1, n, f) == n;
    int e = errno;
    if (fclose(f) != 0 && ok) { ok = 0; e = errno; }
    if (ok && rename(tmp, path) != 0) { ok = 0; e = errno; }
    if (!ok) {
        unlink(tmp);
        errno = e;
        return -1;
    }
    return 0;
}
