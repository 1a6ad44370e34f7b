/* ppm: binary portable pixmaps (P6, maxval 255), the movie frames. */
#ifndef PPM_H
#define PPM_H

/* Write the w x h RGB image rgb (3 bytes a pixel, rows top to bottom) to
 * path, under the temporary name path.tmp.PID renamed at the end: no
 * partial file is ever left under path.  Returns 0, or -1 with errno set
 * (the temporary file removed). */
int ppm_write(const char *path, int w, int h, const unsigned char *rgb);

#endif
