/* ff_monitor: progress lines; see ff_monitor.h. */
#define _POSIX_C_SOURCE 200809L

#include "ff_monitor.h"

#include <math.h>
#include <stdarg.h>
#include <string.h>
#include <unistd.h>

#include "ff_clock.h"

void ff_monitor_init(ff_monitor *m, FILE *out, const char *name, int quiet)
{
    memset(m, 0, sizeof *m);
    m->out = out;
    snprintf(m->name, sizeof m->name, "%s", name);
    m->quiet = quiet;
    m->tty = !quiet && isatty(fileno(out));
    m->t0 = m->last = ff_clock_now();
    m->every = 10.0;
}

void ff_monitor_sweep(ff_monitor *m, int n, double coarse_guess)
{
    m->n = n;
    m->coarse_guess = coarse_guess;
}

/* Seconds left of a sweep: the points left in each pass at the mean cost
 * of that pass so far (a coarse point costs coarse_guess fine points until
 * one is measured); -1 before any point. */
static double sweep_left(const ff_monitor *m)
{
    if (!m->done[0]) return -1;
    double fine = m->wall[0] / m->done[0];
    double coarse = m->done[1] ? m->wall[1] / m->done[1] : fine * m->coarse_guess;
    double left = (m->n - m->done[0]) * fine;
    if (m->coarse_guess > 0) left += (m->n - m->done[1]) * coarse;
    return left;
}

static void clear_status(ff_monitor *m)
{
    if (m->status) fputs("\r\033[K", m->out);
    m->status = 0;
}

/* The terminal's status line: overall progress of a sweep or a run. */
static void show_status(ff_monitor *m, const char *what)
{
    if (!m->tty) return;
    fprintf(m->out, "\r\033[K%s: %s", m->name, what);
    fflush(m->out);
    m->status = 1;
}

static void say(ff_monitor *m, const char *fmt, va_list ap)
{
    clear_status(m);
    fprintf(m->out, "%s: ", m->name);
    vfprintf(m->out, fmt, ap);
    fputc('\n', m->out);
    fflush(m->out);
    m->last = ff_clock_now();
}

void ff_monitor_say(ff_monitor *m, const char *fmt, ...)
{
    va_list ap;
    if (m->quiet) return;
    va_start(ap, fmt);
    say(m, fmt, ap);
    va_end(ap);
}

void ff_monitor_point(ff_monitor *m, int pass, int i, const char *param,
                      double value, const ff_steady_report *rep, double V,
                      double E)
{
    if (pass < 0 || pass > 1) pass = 0;
    m->done[pass]++;
    m->wall[pass] += rep->wall;
    if (m->quiet) return;
    char head[192] = "", left[48] = "";
    if (m->n && param)
        snprintf(head, sizeof head, "%s %d/%d, %s = %.6g", pass ? "coarse" : "fine",
                 i + 1, m->n, param, value);
    else if (param)
        snprintf(head, sizeof head, "%s = %.6g", param, value);
    else
        snprintf(head, sizeof head, "steady state");
    if (rep->converged)
        ff_monitor_say(m, "%s: converged, %ld steps, %ld factorisations, "
                       "V = %.6e, E = %.6e, %.1f s", head, rep->steps,
                       rep->factorizations, V, E, rep->wall);
    else
        ff_monitor_say(m, "%s: NOT converged (%s), %ld steps, %ld "
                       "factorisations, V = %.6e, E = %.6e, %.1f s", head,
                       rep->reason, rep->steps, rep->factorizations, V, E,
                       rep->wall);
    if (!m->n || !m->tty) return;
    double rest = sweep_left(m);
    if (rest >= 0) snprintf(left, sizeof left, ", ~%.0f s left", rest);
    char what[192], coarse[48] = "";
    if (m->coarse_guess > 0)
        snprintf(coarse, sizeof coarse, ", coarse %d/%d", m->done[1], m->n);
    snprintf(what, sizeof what, "fine %d/%d%s, %.0f s elapsed%s", m->done[0],
             m->n, coarse, ff_clock_now() - m->t0, left);
    show_status(m, what);
}

void ff_monitor_step(ff_monitor *m, long step, double t, double t_end,
                     double V, double E, int force)
{
    if (m->quiet) return;
    double el = ff_clock_now() - m->t0, frac = t_end > 0 ? t / t_end : 0;
    char left[48] = "";
    if (frac > 0 && frac < 1)
        snprintf(left, sizeof left, ", ~%.0f s left", el * (1 - frac) / frac);
    if (force || ff_clock_now() - m->last >= m->every)
        ff_monitor_say(m, "step %ld, t = %.6g of %g (%.0f%%), V = %.6e, "
                       "E = %.6e, %.0f s elapsed%s", step, t, t_end,
                       100 * frac, V, E, el, left);
    if (m->tty) {
        char what[160];
        snprintf(what, sizeof what, "step %ld, t = %.4g of %g (%.0f%%)%s", step,
                 t, t_end, 100 * frac, left);
        show_status(m, what);
    }
}

void ff_monitor_done(ff_monitor *m)
{
    clear_status(m);
    fflush(m->out);
}
