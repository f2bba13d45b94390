/* The compiled inner loop of the co-simulation master (python/railfmu/cosim/master.py, loop
 * "compiled"): fixed communication steps H over FMI 2.0 Co-Simulation instances that another
 * program (fmpy) has loaded, instantiated and initialised, calling their fmi2SetReal, fmi2DoStep
 * and fmi2GetReal through the function pointers given here.
 *
 * It makes exactly the FMI calls, with exactly the arguments, of the master's Python loop (the
 * reference path), so that the results are bit-identical:
 *   step k (k = 0, 1, ...) starts at t_k = t0 + k H and is taken with doStep(c, t_k, H, fmi2True);
 *   Gauss-Seidel: per component in order, setReal(inputs), doStep, getReal(outputs);
 *   Jacobi: setReal of every component, then every doStep, then every getReal;
 *   a component's inputs are Y[in_src[j]] (the newest outputs), copied into in_buf first;
 *   a component without inputs (outputs) makes no setReal (getReal) call;
 *   after step k, when (k + 1) is a multiple of record_every, Y is copied into row r of rows
 *   and t0 + (k + 1) H into times[r], and r advances.
 * A status above fmi2Warning stops the loop at once: nothing after the failing call is made. */
#ifndef COSIM_LOOP_H
#define COSIM_LOOP_H

#include <stddef.h>
#include "fmi2Functions.h"

/* One instance. The caller owns every array; the loop writes in_buf, time and Y only. */
typedef struct {
    fmi2Component c;
    fmi2DoStepTYPE *doStep;
    fmi2SetRealTYPE *setReal;
    fmi2GetRealTYPE *getReal;
    const fmi2ValueReference *in_vr; /* n_in inputs, in the order of in_src */
    const size_t *in_src;            /* index in Y of each input's source output */
    double *in_buf;                  /* n_in values: the buffer handed to setReal */
    size_t n_in;
    const fmi2ValueReference *out_vr; /* n_out outputs, read into Y[out_at .. out_at + n_out) */
    size_t n_out;
    size_t out_at;
    double time;                     /* in/out: the communication point the instance is at, s */
} cl_component;

/* The system and its record. Y holds ny values (every output read, each component's slice at
 * its out_at); rows holds n_rows rows of ny values, times n_rows times. */
typedef struct {
    cl_component *comp;
    size_t n_comp;
    int jacobi;                      /* 0: Gauss-Seidel, else Jacobi */
    double t0, H;                    /* s */
    double *Y;
    size_t ny;
    double *rows, *times;
    size_t n_rows;
    size_t record_every;             /* >= 1 */
} cl_system;

/* Which call failed. */
enum { CL_NONE = 0, CL_SET_REAL = 1, CL_DO_STEP = 2, CL_GET_REAL = 3 };

/* Where a run is; cl_run continues from it and updates it. */
typedef struct {
    long long k;                     /* the next step to take */
    size_t r;                        /* the next row to record */
    int status;                      /* out: fmi2OK, or the status of the failing call */
    int failed_comp;                 /* out: the index of the failing component, or -1 */
    int failed_call;                 /* out: CL_NONE or the failing call */
} cl_progress;

/* Steps p->k .. k_to - 1. Returns fmi2OK (also when a call returned fmi2Warning), the status
 * of the first call above fmi2Warning (p says which, p->k is the failing step, and the
 * components' times say how far each got), or CL_BAD_ARGUMENTS, before any call, when the
 * system is inconsistent (a NULL pointer where a call or a value needs one, an index outside
 * Y, H not finite and positive, record_every 0, or too few rows for the steps asked); it never
 * writes past the n_rows rows (CL_BAD_ARGUMENTS, mid-run, rather than that). */
#define CL_BAD_ARGUMENTS (-1)
int cl_run(const cl_system *s, cl_progress *p, long long k_to);

/* sizeof cl_component, cl_system, cl_progress for which = 0, 1, 2 (else 0): a caller that
 * mirrors these structs (railfmu.cosim.compiled) checks its layout against the build's. */
size_t cl_struct_size(int which);

#endif
