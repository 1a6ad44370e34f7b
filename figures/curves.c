/* curves: runs of usable points; see curves.h. */
#include "curves.h"

int curves_next_run(int n, const int *use, int *i, int *first)
{
    while (*i < n && !use[*i]) ++*i;
    *first = *i;
    while (*i < n && use[*i]) ++*i;
    return *i - *first;
}
