/* workprec: the work-precision diagram of the convergence study (written
 * by ffconv convergence as OUT.h5: one group zeta_Z per friction with the
 * per-level datasets V, E, nodes, wall, err_V, err_E, errors relative to
 * the finest level), drawn for print: one column, 3.4 in, text boxes
 * recorded as page.h describes.  ffplot convergence FILE.h5 OUTBASE. */
#ifndef WORKPREC_H
#define WORKPREC_H

#include <stdio.h>

/* Draw the diagram of the study in file on device dev ("pdfcairo",
 * "pngcairo") to out; boxes (may be NULL) receives the box record.
 * Returns 0, 3 when the file cannot be read (message on stderr), 6 when
 * the record cannot be written. */
int workprec_render(const char *file, const char *dev, const char *out, FILE *boxes,
                    int show);

#endif
