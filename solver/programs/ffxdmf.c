/* ffxdmf: the XDMF sidecar of result files (ff_xdmf.h), for files made
 * without one (a merged panel, figures/merge.sh; files of older versions).
 *
 *   ffxdmf FILE.h5...      writes FILE.xdmf beside each (none for a file
 *                          without snapshots: a note says so)
 *
 * Exit status: 0, 2 bad usage or input (a sidecar path that exists and is
 * not a regular file: ff_tmp.h), 3 library failure, 6 output failure (the
 * first failure's).  A signal removes the temporary sidecar. */
#include <stdio.h>
#include <unistd.h>

#include "ff_tmp.h"
#include "ff_xdmf.h"

int main(int argc, char **argv)
{
    int rc = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: ffxdmf FILE.h5...\n");
        return FF_EINPUT;
    }
    ff_err se = {0, ""};
    if ((rc = ff_tmp_catch_signals(&se))) {
        fprintf(stderr, "ffxdmf: %s\n", se.msg);
        return rc;
    }
    for (int i = 1; i < argc; i++) {
        ff_err err = {0, ""};
        char x[4096];
        int r = ff_xdmf_write(argv[i], &err);
        if (!r) r = ff_xdmf_name(argv[i], x, sizeof x, &err);
        if (r) fprintf(stderr, "ffxdmf: %s\n", err.msg);
        else if (access(x, F_OK) != 0)
            fprintf(stderr, "ffxdmf: %s: no snapshots or states, no sidecar\n",
                    argv[i]);
        if (r && !rc) rc = r;
    }
    return rc;
}
