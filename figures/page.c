/* page: printed pages with recorded text and frame boxes; see page.h. */
#include "page.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot.h"

/* Character height h (PLplot's unit, mm at 72 device units per inch) per
 * font point: measured, 'MMMMWWWW' (7.41 em in DejaVu Sans) is 66 pt long
 * at h = 2.42 mm, so a font of P points needs h = P / 3.67 mm, which is
 * 0.772 P in points. */
#define MM_PER_PT (1 / 3.67)
#define H_PER_PT 0.772
/* Box above and below the reference line (the middle of a capital), per
 * font point: ascenders reach 0.76 em, descenders 0.24 em below the
 * baseline, half a capital is 0.365 em. */
#define UP_PER_PT 0.47
#define DOWN_PER_PT 0.75
/* each level of super- or subscript: raised or lowered by about half a
 * character height, drawn 0.75 times as large */
#define LEVEL_SHIFT_PER_PT 0.61
#define LEVEL_SIZE 0.75
/* a margin on the advance widths below (measured ink is within them) */
#define WIDTH_MARGIN 1.05

/* the common part of page_open and page_open_mem; mem: memcairo's buffer */
static void open_page(page *pg, const char *dev, const char *file, double w_in, double h_in,
                      double dpi, unsigned char *mem, FILE *boxes)
{
    memset(pg, 0, sizeof *pg);
    pg->w = 72 * w_in;
    pg->h = 72 * h_in;
    pg->scale = strcmp(dev, "pdfcairo") ? dpi / 72 : 1.0;
    pg->boxes = boxes;
    int wpx = (int)lround(pg->w * pg->scale), hpx = (int)lround(pg->h * pg->scale);
    plot_open(dev, file, wpx, hpx, mem); /* the device and the colour slots */
    page_font(pg, 8);
    if (boxes && fprintf(boxes, "P 0 0 0 %.2f %.2f page\n", pg->w, pg->h) < 0) pg->failed = 1;
}

void page_open(page *pg, const char *dev, const char *file, double w_in, double h_in,
               double dpi, FILE *boxes)
{
    open_page(pg, dev, file, w_in, h_in, dpi, NULL, boxes);
}

int page_open_mem(page *pg, double w_in, double h_in, double dpi, unsigned char *mem,
                  size_t cap, int *wpx, int *hpx, FILE *boxes)
{
    *wpx = (int)lround(72 * w_in * dpi / 72);
    *hpx = (int)lround(72 * h_in * dpi / 72);
    if ((size_t)*wpx * (size_t)*hpx * 3 > cap) return -1;
    open_page(pg, "memcairo", NULL, w_in, h_in, dpi, mem, boxes);
    return 0;
}

int page_close(page *pg)
{
    plend();
    if (pg->boxes && fflush(pg->boxes)) pg->failed = 1;
    return pg->failed ? -1 : 0;
}

void page_font(page *pg, double pt)
{
    pg->text_pt = pt;
    plschr(pt * MM_PER_PT * pg->scale, 1.0);
}

void page_width(const page *pg, double pt) { plwidth(pt * pg->scale); }

double page_char_height(const page *pg) { return H_PER_PT * pg->text_pt; }

void page_viewport(const page *pg, double x0, double x1, double y0, double y1)
{
    plvpor(x0 / pg->w, x1 / pg->w, y0 / pg->h, y1 / pg->h);
}

void page_square(const page *pg, double x0, double x1, double y0, double y1)
{
    double s = fmin(x1 - x0, y1 - y0), cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    page_viewport(pg, cx - 0.5 * s, cx + 0.5 * s, cy - 0.5 * s, cy + 0.5 * s);
}

/* the current viewport in page points */
static void viewport_pt(const page *pg, double *x0, double *x1, double *y0, double *y1)
{
    PLFLT a, b, c, d;
    plgvpd(&a, &b, &c, &d);
    *x0 = a * pg->w;
    *x1 = b * pg->w;
    *y0 = c * pg->h;
    *y1 = d * pg->h;
}

static void record(page *pg, char kind, double x0, double y0, double x1, double y1,
                   const char *what)
{
    if (pg->show) { /* the box's outline, in page points */
        PLFLT a, c, d, e, wa, wc, wd, we;
        plgvpd(&a, &c, &d, &e);
        plgvpw(&wa, &wc, &wd, &we);
        plvpor(0, 1, 0, 1);
        plwind(0, pg->w, 0, pg->h);
        PLFLT bx[5] = {x0, x1, x1, x0, x0}, by[5] = {y0, y0, y1, y1, y0};
        plcol0(kind == 'T' ? PLOT_FG : PLOT_BOX);
        plwidth(0.3 * pg->scale);
        plline(5, bx, by);
        plvpor(a, c, d, e);
        if (wc != wa && we != wd) plwind(wa, wc, wd, we);
    }
    if (!pg->boxes) return;
    if (fprintf(pg->boxes, "%c %d %.2f %.2f %.2f %.2f %s\n", kind, pg->group, x0, y0, x1, y1,
                what) < 0)
        pg->failed = 1;
}

void page_frame(page *pg, const char *what)
{
    double x0, x1, y0, y1;
    viewport_pt(pg, &x0, &x1, &y0, &y1);
    record(pg, 'F', x0, y0, x1, y1, what);
}

/* Advance width of one character of DejaVu Sans in em, rounded up within
 * classes of similar widths. */
static double advance(int c)
{
    if (c >= '0' && c <= '9') return 0.64;
    if (strchr("il.,:;!|'`", c)) return 0.32;
    if (strchr("fjtrI()[]{} ", c)) return 0.42;
    if (strchr("mwMW%", c)) return 1.0;
    if (strchr("=+<>~^", c)) return 0.84;
    if (strchr("-/", c)) return 0.37;
    if (c >= 'A' && c <= 'Z') return 0.80;
    return 0.64;
}

void page_text_extent(const page *pg, const char *t, double *w, double *up, double *down)
{
    double P = pg->text_pt, width = 0;
    int level = 0, top = 0, bottom = 0;
    for (const char *s = t; *s; s++) {
        double adv;
        if (*s == '#' && s[1]) {
            char e = s[1];
            s++;
            if (e == 'u') { level++; top = level > top ? level : top; continue; }
            if (e == 'd') { level--; bottom = level < bottom ? level : bottom; continue; }
            if (e == 'f' && s[1]) { s++; continue; } /* font change */
            if (e == 'g' && s[1]) { s++; adv = 0.66; }      /* a Greek letter */
            else if (e == '[' || e == '(') {                 /* one symbol */
                const char *q = strchr(s, e == '[' ? ']' : ')');
                if (q) s = q;
                adv = 0.84;
            } else if (e == '#') adv = 0.84;
            else continue;                                  /* #b, #+, #- ... */
        } else {
            adv = advance((unsigned char)*s);
        }
        width += adv * pow(LEVEL_SIZE, level < 0 ? -level : level);
    }
    *w = WIDTH_MARGIN * width * P;
    *up = P * (UP_PER_PT + LEVEL_SHIFT_PER_PT * top);
    *down = P * (DOWN_PER_PT + LEVEL_SHIFT_PER_PT * -bottom);
}

/* The box of text whose reference point is (x, y), justified by just
 * along the direction of writing, horizontal or vertical (reading up). */
static void box_at(const page *pg, double x, double y, double just, int vertical,
                   const char *text, double b[4])
{
    double w, up, down;
    page_text_extent(pg, text, &w, &up, &down);
    if (!vertical) {
        b[0] = x - just * w; b[2] = x + (1 - just) * w;
        b[1] = y - down; b[3] = y + up;
    } else { /* reading upwards: "up" is towards -x */
        b[1] = y - just * w; b[3] = y + (1 - just) * w;
        b[0] = x - up; b[2] = x + down;
    }
}

void page_mtex_box(const page *pg, const char *side, double disp, double pos, double just,
                   const char *text, double b[4])
{
    double x0, x1, y0, y1, h = page_char_height(pg);
    viewport_pt(pg, &x0, &x1, &y0, &y1);
    /* PLplot puts the reference line of text parallel to an edge at disp
     * character heights outside it; horizontal text on a vertical edge
     * has its reference point there */
    if (side[0] == 't') box_at(pg, x0 + pos * (x1 - x0), y1 + disp * h, just, 0, text, b);
    else if (side[0] == 'b') box_at(pg, x0 + pos * (x1 - x0), y0 - disp * h, just, 0, text, b);
    else if (side[1] == 'v') box_at(pg, side[0] == 'l' ? x0 - disp * h : x1 + disp * h,
                                    y0 + pos * (y1 - y0), just, 0, text, b);
    else if (side[0] == 'l') box_at(pg, x0 - disp * h, y0 + pos * (y1 - y0), just, 1, text, b);
    else { /* "r": PLplot writes it reading upwards too, its top towards -x */
        box_at(pg, x1 + disp * h, y0 + pos * (y1 - y0), just, 1, text, b);
    }
}

void page_mtex(page *pg, const char *side, double disp, double pos, double just,
               const char *text)
{
    double b[4];
    page_mtex_box(pg, side, disp, pos, just, text, b);
    if (!pg->no_text) plmtex(side, disp, pos, just, text);
    record(pg, 'T', b[0], b[1], b[2], b[3], text);
}

void page_text(page *pg, double x, double y, double just, const char *text)
{
    double b[4];
    box_at(pg, x, y, just, 0, text, b);
    /* plptex draws in world coordinates: a page-wide viewport for it */
    PLFLT a, c, d, e, wa, wc, wd, we;
    plgvpd(&a, &c, &d, &e);
    plgvpw(&wa, &wc, &wd, &we);
    plvpor(0, 1, 0, 1);
    plwind(0, pg->w, 0, pg->h);
    if (!pg->no_text) plptex(x, y, 1, 0, just, text);
    if (c > a && e > d) plvpor(a, c, d, e);
    if (wc != wa && we != wd) plwind(wa, wc, wd, we); /* none set yet: leave it */
    record(pg, 'T', b[0], b[1], b[2], b[3], text);
}

void page_number(double v, int sig, char *buf, size_t n)
{
    if (v == 0 || !isfinite(v)) { snprintf(buf, n, "%g", v); return; }
    double a = fabs(v);
    int e = (int)floor(log10(a));
    if (a >= 1e-2 && a < 1e4) { /* plain digits, trailing zeros dropped */
        int dec = sig - 1 - e;
        snprintf(buf, n, "%.*f", dec > 0 ? dec : 0, v);
        if (strchr(buf, '.')) {
            char *z = buf + strlen(buf) - 1;
            while (*z == '0') *z-- = 0;
            if (*z == '.') *z = 0;
        }
        return;
    }
    double m = v / pow(10, e);
    char mant[32];
    snprintf(mant, sizeof mant, "%.*f", sig - 1, m);
    if (fabs(atof(mant)) >= 10) { e++; snprintf(mant, sizeof mant, "%.*f", sig - 1, m / 10); }
    if (strchr(mant, '.')) {
        char *z = mant + strlen(mant) - 1;
        while (*z == '0') *z-- = 0;
        if (*z == '.') *z = 0;
    }
    if (!strcmp(mant, "1") || !strcmp(mant, "-1"))
        snprintf(buf, n, "%s10#u%d#d", v < 0 ? "-" : "", e);
    else
        snprintf(buf, n, "%s#[0x00d7]10#u%d#d", mant, e);
}
