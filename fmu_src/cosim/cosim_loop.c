/* The compiled inner loop of the co-simulation master: see cosim_loop.h for what it calls and
 * in which order. */
#include "cosim_loop.h"

#include <math.h>
#include <string.h>

#if defined(__GNUC__)
#define CL_EXPORT __attribute__((visibility("default")))
#else
#define CL_EXPORT
#endif

static int component_ok(const cl_component *c, size_t ny)
{
    size_t j;
    if (c->doStep == NULL || (c->n_in > 0 && (c->setReal == NULL || c->in_vr == NULL || c->in_src == NULL
                                             || c->in_buf == NULL))
        || (c->n_out > 0 && (c->getReal == NULL || c->out_vr == NULL)))
        return 0;
    if (c->out_at > ny || c->n_out > ny - c->out_at)
        return 0;
    for (j = 0; j < c->n_in; j++)
        if (c->in_src[j] >= ny)
            return 0;
    return 1;
}

/* the rows steps k_from .. k_to - 1 record */
static long long rows_needed(long long k_from, long long k_to, long long every)
{
    return k_to / every - k_from / every;
}

static int check(const cl_system *s, const cl_progress *p, long long k_to)
{
    size_t i;
    if (s == NULL || p == NULL || (s->n_comp > 0 && s->comp == NULL) || (s->ny > 0 && s->Y == NULL))
        return 0;
    if (!(isfinite(s->H) && s->H > 0) || !isfinite(s->t0) || s->record_every == 0 || p->k < 0 || k_to < p->k)
        return 0;
    if (rows_needed(p->k, k_to, (long long)s->record_every) > 0
        && (s->times == NULL || (s->ny > 0 && s->rows == NULL) || p->r > s->n_rows
            || (unsigned long long)rows_needed(p->k, k_to, (long long)s->record_every) > s->n_rows - p->r))
        return 0;
    for (i = 0; i < s->n_comp; i++)
        if (!component_ok(&s->comp[i], s->ny))
            return 0;
    return 1;
}

static fmi2Status set_inputs(cl_component *c, const double *Y)
{
    size_t j;
    if (c->n_in == 0)
        return fmi2OK;
    for (j = 0; j < c->n_in; j++)
        c->in_buf[j] = Y[c->in_src[j]];
    return c->setReal(c->c, c->in_vr, c->n_in, c->in_buf);
}

static fmi2Status get_outputs(cl_component *c, double *Y)
{
    if (c->n_out == 0)
        return fmi2OK;
    return c->getReal(c->c, c->out_vr, c->n_out, Y + c->out_at);
}

static fmi2Status do_step(cl_component *c, double t, double H)
{
    fmi2Status st = c->doStep(c->c, t, H, fmi2True);
    if (st <= fmi2Warning)
        c->time = t + H; /* as the Python instance layer keeps its time */
    return st;
}

static int fail(cl_progress *p, fmi2Status st, size_t i, int call)
{
    p->status = (int)st;
    p->failed_comp = (int)i;
    p->failed_call = call;
    return (int)st;
}

CL_EXPORT int cl_run(const cl_system *s, cl_progress *p, long long k_to)
{
    long long k;
    size_t i;
    fmi2Status st;
    if (!check(s, p, k_to)) {
        if (p != NULL) {
            p->status = CL_BAD_ARGUMENTS;
            p->failed_comp = -1;
            p->failed_call = CL_NONE;
        }
        return CL_BAD_ARGUMENTS;
    }
    p->status = fmi2OK;
    p->failed_comp = -1;
    p->failed_call = CL_NONE;
    for (k = p->k; k < k_to; k++) {
        const double t = s->t0 + (double)k * s->H; /* the Python loop's t0 + k * H */
        p->k = k;
        if (!s->jacobi) {
            for (i = 0; i < s->n_comp; i++) {
                cl_component *c = &s->comp[i];
                if ((st = set_inputs(c, s->Y)) > fmi2Warning)
                    return fail(p, st, i, CL_SET_REAL);
                if ((st = do_step(c, t, s->H)) > fmi2Warning)
                    return fail(p, st, i, CL_DO_STEP);
                if ((st = get_outputs(c, s->Y)) > fmi2Warning)
                    return fail(p, st, i, CL_GET_REAL);
            }
        } else {
            for (i = 0; i < s->n_comp; i++)
                if ((st = set_inputs(&s->comp[i], s->Y)) > fmi2Warning)
                    return fail(p, st, i, CL_SET_REAL);
            for (i = 0; i < s->n_comp; i++)
                if ((st = do_step(&s->comp[i], t, s->H)) > fmi2Warning)
                    return fail(p, st, i, CL_DO_STEP);
            for (i = 0; i < s->n_comp; i++)
                if ((st = get_outputs(&s->comp[i], s->Y)) > fmi2Warning)
                    return fail(p, st, i, CL_GET_REAL);
        }
        if ((unsigned long long)(k + 1) % s->record_every == 0) {
            /* never past the rows given, even if this rule and rows_needed ever disagree */
            if (p->r >= s->n_rows) return CL_BAD_ARGUMENTS;
            s->times[p->r] = s->t0 + (double)(k + 1) * s->H;
            if (s->ny > 0)
                memcpy(s->rows + p->r * s->ny, s->Y, s->ny * sizeof *s->Y);
            p->r++;
        }
    }
    p->k = k_to;
    return fmi2OK;
}

CL_EXPORT size_t cl_struct_size(int which)
{
    switch (which) {
    case 0: return sizeof(cl_component);
    case 1: return sizeof(cl_system);
    case 2: return sizeof(cl_progress);
    default: return 0;
    }
}
