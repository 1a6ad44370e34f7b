#include "ff_err.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int ff_err_set(ff_err *err, int code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        err->code = code;
    }
    return code;
}

int ff_err_prefix(ff_err *err, const char *where)
{
    char tmp[sizeof err->msg];
    size_t nw = strlen(where), nm = strlen(err->msg);
    if (nw > sizeof tmp - 3) nw = sizeof tmp - 3;
    if (nm > sizeof tmp - 3 - nw) nm = sizeof tmp - 3 - nw;
    memcpy(tmp, where, nw);
    memcpy(tmp + nw, ": ", 2);
    memcpy(tmp + nw + 2, err->msg, nm);
    tmp[nw + 2 + nm] = '\0';
    memcpy(err->msg, tmp, sizeof tmp);
    return err->code;
}

int ff_exit_status(int code)
{
    switch (code) {
    case FF_OK: return 0;
    case FF_EINPUT: return 2;
    case FF_ENUM: return 4;
    default: return 3; /* FF_ELIB, FF_ENOMEM, FF_EIO */
    }
}
