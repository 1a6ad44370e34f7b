/* ff_err: status codes and the error record every module fills in.
 *
 * Functions return 0 on success or one of the FF_E* codes below; on failure
 * they write a one-line human-readable reason into an ff_err supplied by the
 * caller.  Nothing prints from inside the library. */
#ifndef FF_ERR_H
#define FF_ERR_H

enum {
    FF_OK = 0,
    FF_EINPUT = 2,  /* bad scene file or command line (exit status 2)      */
    FF_ELIB = 3,    /* a call into gmsh, CHOLMOD, HDF5, GSL, ... failed     */
    FF_ENUM = 4,    /* numerical failure: no convergence, NaN, inverted mesh */
    FF_ENOMEM = 5,  /* allocation failed                                    */
    FF_EIO = 6      /* file system error                                    */
};

typedef struct {
    int code;       /* last status, FF_OK if none */
    char msg[1024]; /* reason, "where: what" */
} ff_err;

/* The exit status of a program for status code: one table for ffsim,
 * ffsweep, ffmovie and ffplot (README "Exit status"):
 *   0 ok, 2 bad input or command line (nothing written), 3 a library,
 *   system or memory failure (FF_ELIB, FF_ENOMEM, FF_EIO), 4 numerical
 *   failure; 128 + N when stopped by signal N (ff_tmp.h). */
int ff_exit_status(int code);

/* Record an error and return its code, printf-style. */
int ff_err_set(ff_err *err, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Prefix the message already in err with "where: " and return err->code. */
int ff_err_prefix(ff_err *err, const char *where);

/* Propagate a nonzero status from a call. */
#define FF_TRY(call)                    \
    do {                                \
        int ff_try_rc_ = (call);        \
        if (ff_try_rc_) return ff_try_rc_; \
    } while (0)

#endif
