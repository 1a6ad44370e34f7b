/* ff_units: the units and a one-line description of every dataset the
 * programs write, attached to each as the attributes "units" and
 * "description" (the convention of H5MD and Dedalus) by ff_h5 when a file
 * is committed.
 *
 * Units are those of the dimensionless model (R0 = k = mu = rho0 = 1):
 * lengths in R0 (stress-free radius), times in mu/k, velocities in
 * R0 k/mu, densities in rho0, tractions (force per area) in k/R0, friction
 * coefficients in mu/R0^2; "1" is a pure number or a count, "s" seconds of
 * wall-clock time, "none" text. */
#ifndef FF_UNITS_H
#define FF_UNITS_H

typedef struct {
    const char *units;
    const char *description;
} ff_quantity;

/* The quantity of the dataset at path ("/series/V", "/a1/snap_0003/rho",
 * ...), or NULL when the table does not know it. */
const ff_quantity *ff_units_of(const char *path);

#endif
