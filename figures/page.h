/* page: a printed page for the figures, sized in inches with text in
 * points, on top of PLplot's cairo drivers (vector PDF and PNG), and a
 * record of where every text item and every frame (axes box, map, colour
 * bar, legend) was drawn, so that a test can prove that no text overlaps
 * another text or a frame and that nothing leaves the page.
 *
 * Sizes.  The cairo drivers draw text at a fixed size in device units
 * (points for PDF, pixels for PNG) whatever the page size, so a PNG of
 * DPI pixels per inch needs its text and line widths scaled by DPI/72 to
 * look like the PDF; page_* functions take sizes in points and apply the
 * scale.  A font of P points is PLplot's character height h = P / 3.67
 * mm (measured on DejaVu Sans, page.c), and h, 0.772 P in points, is
 * the unit of PLplot's distances from the frame (disp).
 *
 * Text boxes.  PLplot does not give the extent of a string, so page.c
 * estimates it from DejaVu Sans advance widths per character class (on
 * the generous side) and from the height of a capital plus descenders
 * and any super- or subscript; boxes are written in points from the
 * page's lower left corner, one line each:
 *     T GROUP X0 Y0 X1 Y1 TEXT      a text item
 *     F GROUP X0 Y0 X1 Y1 WHAT      a frame
 *     P 0 0 0 W H page              the page (first line)
 * A text item may lie inside a frame of its own group (legend entries in
 * their legend box) and nowhere else in a frame. */
#ifndef PAGE_H
#define PAGE_H

#include <stdio.h>

typedef struct {
    double w, h;     /* page size, points                                */
    double scale;    /* device units per point (1 PDF, DPI/72 PNG)       */
    double text_pt;  /* current font size, points                       */
    FILE *boxes;     /* the record (NULL: none)                          */
    int group;       /* group of the items drawn now (0: none)           */
    int failed;      /* a write to the record failed                     */
    int show;        /* 1: outline every recorded box (to check them)    */
    int no_text;     /* 1: record text boxes but draw no text (the ink
                        check: a page with and one without its text)    */
} page;

/* Open a page of w x h inches on device dev ("pdfcairo" or "pngcairo")
 * writing to file, at dpi pixels per inch for PNG; boxes (may be NULL)
 * receives the record.  The colour slots are plot.h's (PLOT_BG white,
 * PLOT_FG black, ...). */
void page_open(page *pg, const char *dev, const char *file, double w_in, double h_in,
               double dpi, FILE *boxes);
/* The same page drawn into memory (PLplot's memcairo): mem holds cap
 * bytes, RGB rows from the top, at dpi pixels per inch; the page's pixel
 * size is *wpx x *hpx.  Returns -1 (nothing opened) when mem is too small. */
int page_open_mem(page *pg, double w_in, double h_in, double dpi, unsigned char *mem,
                  size_t cap, int *wpx, int *hpx, FILE *boxes);
/* Finish the page; returns 0, or -1 when writing the record failed. */
int page_close(page *pg);

/* Font size for the text drawn next, in points. */
void page_font(page *pg, double pt);
/* Line width, points. */
void page_width(const page *pg, double pt);
/* PLplot's character height at the current font, points. */
double page_char_height(const page *pg);

/* Viewport from page coordinates in points (x0, x1, y0, y1 from the lower
 * left corner); page_square: the largest square centred in that box. */
void page_viewport(const page *pg, double x0, double x1, double y0, double y1);
void page_square(const page *pg, double x0, double x1, double y0, double y1);
/* Record the current viewport as a frame named what. */
void page_frame(page *pg, const char *what);

/* Text at the edge of the current viewport, as plmtex (side "t", "b",
 * "l", "r" parallel to the edge, "lv"/"rv" horizontal on a vertical edge;
 * disp in character heights outwards, pos along the edge 0..1, just 0
 * left, 0.5 centre, 1 right), recorded. */
void page_mtex(page *pg, const char *side, double disp, double pos, double just,
               const char *text);
/* The box page_mtex would record (x0, y0, x1, y1), nothing drawn. */
void page_mtex_box(const page *pg, const char *side, double disp, double pos, double just,
                   const char *text, double b[4]);
/* Horizontal text at page point (x, y) (points; y the middle of a
 * capital), justified by just, recorded. */
void page_text(page *pg, double x, double y, double just, const char *text);

/* Estimated size of text at the current font, points: width along the
 * baseline, and the extents above and below the reference line (the
 * middle of a capital). */
void page_text_extent(const page *pg, const char *text, double *w, double *up,
                      double *down);

/* A number as a physicist writes it in PLplot escapes, sig significant
 * digits: 0.58, 120, 1.8#[0x00d7]10#u-3#d. */
void page_number(double v, int sig, char *buf, size_t n);

#endif
