/* ff_restart: every check a run makes before its first step, shared by
 * the run (ff_sim_init) and ffsim --check, so that --check exit 0 means
 * the run is not refused as bad input.
 *
 * For time.init = FILE (ff_state.h) it opens and validates the saved
 * state and what a restart takes over:
 *   - the saved /scene equals this scene in every key that changes the
 *     physics or the mesh (ff_restart_may_differ lists the keys that only
 *     change output or stopping); groups of another program's file (a
 *     sweep snapshot) are not compared;
 *   - step is an integer >= 0, t is finite, in [0, time.t_end) for a
 *     transient, and step is consistent with t / time.dt and the series;
 *   - the series (when taken over) has columns of one length, finite
 *     values, t non-decreasing and not past the state's t;
 *   - the frames (when taken over) are frame_0000 .. frame_(count-1),
 *     contiguous, count equal to /frames count.
 * Then the run's size: the mesh of the disk actually meshed (R*, 1, or the
 * state's R_ref) against mesh.max_nodes and the memory budget
 * (mesh.max_memory, ff_restart_memory). */
#ifndef FF_RESTART_H
#define FF_RESTART_H

#include "ff_scene.h"

/* 1 when key "section.key" may differ between a restart and the run that
 * saved the state (output and stopping keys), 0 otherwise. */
int ff_restart_may_differ(const char *key);

/* Estimated peak memory of a run on a mesh of nn nodes, in bytes (about
 * the coupled solver's UMFPACK factor and gmsh's meshing; measured on
 * meshes of 1e3 to 1e5 nodes, README "Memory"). */
double ff_restart_memory(double nn);

/* Estimated wall time of one transient step on nn nodes, in seconds
 * (measured on a 2-core machine, README "Memory"). */
double ff_restart_step_time(double nn);

/* Every check above; FF_EINPUT with "FILE:LINE: key" or "FILE: GROUP:
 * what" on failure. */
int ff_sim_precheck(const ff_scene *s, ff_err *err);

#endif
