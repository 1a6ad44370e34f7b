/* Triangle rules: centroid (degree 1); three interior points (degree 2,
 * Strang & Fix); Dunavant's 6-point degree-4 and 7-point degree-5 rules
 * (Dunavant 1985, Int. J. Numer. Meth. Eng. 21, 1129). */
#include "ff_quad.h"

#include <stddef.h>

static const double l1[][3] = {{1. / 3, 1. / 3, 1. / 3}};
static const double w1[] = {1.0};

static const double l2[][3] = {
    {2. / 3, 1. / 6, 1. / 6}, {1. / 6, 2. / 3, 1. / 6}, {1. / 6, 1. / 6, 2. / 3}};
static const double w2[] = {1. / 3, 1. / 3, 1. / 3};

#define A4 0.108103018168070
#define B4 0.445948490915965
#define C4 0.816847572980459
#define D4 0.091576213509771
static const double l4[][3] = {{A4, B4, B4}, {B4, A4, B4}, {B4, B4, A4},
                               {C4, D4, D4}, {D4, C4, D4}, {D4, D4, C4}};
static const double w4[] = {0.223381589678011, 0.223381589678011,
                            0.223381589678011, 0.109951743655322,
                            0.109951743655322, 0.109951743655322};

#define A5 0.059715871789770
#define B5 0.470142064105115
#define C5 0.797426985353087
#define D5 0.101286507323456
static const double l5[][3] = {{1. / 3, 1. / 3, 1. / 3}, {A5, B5, B5},
                               {B5, A5, B5},             {B5, B5, A5},
                               {C5, D5, D5},             {D5, C5, D5},
                               {D5, D5, C5}};
static const double w5[] = {0.225,
                            0.132394152788506, 0.132394152788506,
                            0.132394152788506, 0.125939180544827,
                            0.125939180544827, 0.125939180544827};

static const ff_quad_tri rules[] = {
    {1, 1, l1, w1}, {2, 3, l2, w2}, {4, 6, l4, w4}, {5, 7, l5, w5}};

const ff_quad_tri *ff_quad_tri_rule(int d)
{
    for (size_t i = 0; i < sizeof rules / sizeof rules[0]; i++)
        if (rules[i].degree >= d) return &rules[i];
    return NULL;
}

/* Gauss-Legendre nodes (1 -+ sqrt(3/5)... mapped to [0, 1]). */
static const double s1[] = {0.5}, g1[] = {1.0};
static const double s2[] = {0.21132486540518713, 0.78867513459481287};
static const double g2[] = {0.5, 0.5};
static const double s3[] = {0.11270166537925831, 0.5, 0.88729833462074169};
static const double g3[] = {5. / 18, 8. / 18, 5. / 18};

int ff_quad_line(int n, const double **s, const double **w)
{
    switch (n) {
    case 1: *s = s1; *w = g1; return 0;
    case 2: *s = s2; *w = g2; return 0;
    case 3: *s = s3; *w = g3; return 0;
    default: return -1;
    }
}
