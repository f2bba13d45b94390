/* Track: the glue between the shared FMI wrapper (fmi2_cs.c) and the irregularity generator
 * (track_irreg.c).
 *
 * Timing over a communication step [t, t + H]: the inputs are the wheelset positions at t (FMI
 * semantics); the wheelsets move on at the speed v, and the outputs are the rail motion at
 * x_j(t) + v H, the positions at t + H, ready for the vehicle's next step. Rail rates are
 * v dr/ds and the vertical acceleration v^2 d2r/ds2 (the irregularity is fixed in space, the
 * wheelsets move at v). The base inputs (e.g. a bridge's deflection under the wheelset, its rate
 * and acceleration along the moving wheelset) are added unchanged, so a bridge can feed the
 * vehicle through the track. */
#include "fmu_model.h"

#include <math.h>
#include <string.h>

/* The base inputs of wheelset j (1-based) in val[] (values or derivatives): y, z, vy, vz, az. */
static void base_inputs(const double *val, int j, double b[5])
{
    b[0] = val[VR_wheelset_base_y(j)];
    b[1] = val[VR_wheelset_base_z(j)];
    b[2] = val[VR_wheelset_base_vy(j)];
    b[3] = val[VR_wheelset_base_vz(j)];
    b[4] = val[VR_wheelset_base_az(j)];
}

/* The base tau seconds after the communication point: the values, plus their derivatives times
 * tau where there are any. */
static void base_at(const double *val, const double *der, double tau, double base[TRACK_NW][5])
{
    for (int j = 1; j <= TRACK_NW; j++) {
        double db[5];
        base_inputs(val, j, base[j - 1]);
        base_inputs(der, j, db);
        for (int c = 0; c < 5; c++)
            if (db[c] != 0.0) base[j - 1][c] += db[c] * tau;
    }
}

/* The outputs for wheelsets at x_end (m) over the base `base` (out: one value per output, in the
 * order below). Returns 1 if they are all finite. */
#define N_PER 6 /* outputs per wheelset */
#define N_OUT (N_PER * TRACK_NW)
static int compute_outputs(ModelData *d, double base[TRACK_NW][5], const double *x_end, double out[N_OUT])
{
    double sum = 0.0;
    for (int j = 1; j <= TRACK_NW; j++) {
        double r[TI_NPROF], drds[TI_NPROF], d2rds2[TI_NPROF], *o = out + N_PER * (j - 1);
        const double *b = base[j - 1];
        ti_sample(&d->prof, x_end[j - 1], r, drds, d2rds2, NULL);
        o[0] = b[0] + r[0];
        o[1] = b[1] + r[1];
        o[2] = b[2] + d->v * drds[0];
        o[3] = b[3] + d->v * drds[1];
        o[4] = r[2];
        o[5] = b[4] + d->v * d->v * d2rds2[1]; /* d2/dt2 of r(x_j(t)), x_j' = v */
        for (int k = 0; k < N_PER; k++) sum += fabs(o[k]);
    }
    return isfinite(sum);
}

static void store_outputs(fmu_instance *in, const double out[N_OUT])
{
    double *val = in->s.val;
    for (int j = 1; j <= TRACK_NW; j++) {
        const double *o = out + N_PER * (j - 1);
        val[VR_wheelset_rail_y(j)] = o[0];
        val[VR_wheelset_rail_z(j)] = o[1];
        val[VR_wheelset_rail_vy(j)] = o[2];
        val[VR_wheelset_rail_vz(j)] = o[3];
        val[VR_wheelset_crossLevel(j)] = o[4];
        val[VR_wheelset_rail_az(j)] = o[5];
    }
    val[VR_time] = in->s.time;
}

fmu_status model_initialize(fmu_instance *in)
{
    ModelData *d = &in->s.d;
    const double *val = in->s.val;
    double out[N_OUT];
    memset(d, 0, sizeof *d);
    if (!(val[VR_lambdaMax] > val[VR_lambdaMin])) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "lambdaMax = %g must be greater than lambdaMin = %g", val[VR_lambdaMax],
                val[VR_lambdaMin]);
        return FMU_ERROR;
    }
    if (ti_init(&d->prof, (int)val[VR_spectrum], (uint64_t)val[VR_seed], val[VR_lambdaMin], val[VR_lambdaMax],
                (int)val[VR_nHarmonics], val[VR_b], (int)val[VR_samplesPerLambda]) != 0) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR,
                "no finite realisation for spectrum = %g, lambdaMin = %g, lambdaMax = %g, nHarmonics = %g, b = %g, "
                "samplesPerLambda = %g", val[VR_spectrum], val[VR_lambdaMin], val[VR_lambdaMax], val[VR_nHarmonics],
                val[VR_b], val[VR_samplesPerLambda]);
        return FMU_ERROR;
    }
    d->v = val[VR_v];
    for (int j = 1; j <= TRACK_NW; j++) d->x_end[j - 1] = val[VR_wheelset_x(j)];
    base_at(val, in->s.input_der, 0.0, d->base);
    if (!compute_outputs(d, d->base, d->x_end, out)) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "the rail motion at t = %g s is not finite (base inputs too large)",
                in->s.time);
        return FMU_ERROR;
    }
    store_outputs(in, out);
    return FMU_OK;
}

fmu_status model_tunables_changed(fmu_instance *in)
{
    ModelData *d = &in->s.d;
    double out[N_OUT];
    const double v = d->v;
    d->v = in->s.val[VR_v];
    if (!compute_outputs(d, d->base, d->x_end, out)) {
        d->v = v;
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "v = %g makes the rail rates non-finite", in->s.val[VR_v]);
        return FMU_ERROR;
    }
    store_outputs(in, out);
    return FMU_OK;
}

/* rail = base + irregularity: the base inputs pass through at once; the positions are read at the
 * step start (the irregularity is sampled where the wheelsets will be at the step end). */
void model_inputs_changed(fmu_instance *in)
{
    double out[N_OUT], base[TRACK_NW][5];
    base_at(in->s.val, in->s.input_der, 0.0, base);
    if (compute_outputs(&in->s.d, base, in->s.d.x_end, out)) {
        memcpy(in->s.d.base, base, sizeof base);
        store_outputs(in, out);
    }
}

fmu_status model_do_step(fmu_instance *in, double H)
{
    ModelData *d = &in->s.d;
    double x_end[TRACK_NW], out[N_OUT], base[TRACK_NW][5];
    for (int j = 1; j <= TRACK_NW; j++) x_end[j - 1] = in->s.val[VR_wheelset_x(j)] + d->v * H;
    base_at(in->s.val, in->s.input_der, H, base); /* the base at t + H: held, or by its derivatives */
    /* committed only if every position and output is finite: on a discard nothing changes (the
     * cache in d->prof holds pure functions of the grid index, whatever it was asked) */
    if (!isfinite(x_end[0] + x_end[1] + x_end[2] + x_end[3]) || !compute_outputs(d, base, x_end, out)) {
        fmu_log(in, FMU_DISCARD, FMU_LOG_ERROR,
                "%sDoStep: the rail motion at t = %.9g s (H = %g s, wheelset[1].x = %g m) is not finite; state "
                "kept at the last successful time %.9g s", fmu_api(in), in->s.time + H, H, in->s.val[VR_wheelset_x(1)], in->s.time);
        return FMU_DISCARD;
    }
    memcpy(d->x_end, x_end, sizeof x_end);
    memcpy(d->base, base, sizeof base);
    in->s.time += H;
    store_outputs(in, out);
    return FMU_OK;
}

/* The base inputs are interpolated; the positions are not: over a step the wheelsets move at the
 * speed v, a parameter, exactly. */
const char *model_input_derivative_refusal(fmu_vr vr)
{
    for (int j = 1; j <= TRACK_NW; j++)
        if ((int)vr == VR_wheelset_x(j))
            return "the wheelsets move at the parameter v over a step (set v, not a derivative of the position)";
    return NULL;
}

/* Time derivatives of every output along the wheelsets moving at v: base' + v r' and
 * base' + v^2 r'' for positions and rates, base.az' + v^3 r^(3) (the level), v times the
 * cross-level's slope. */
int model_output_derivatives(fmu_instance *in, const fmu_vr vr[], size_t nvr, double value[])
{
    ModelData *d = &in->s.d;
    const double v = d->v;
    double der[N_VARS];
    unsigned char has[N_VARS];
    memset(has, 0, sizeof has);
    for (int j = 1; j <= TRACK_NW; j++) {
        double r[TI_NPROF], d1[TI_NPROF], d2[TI_NPROF], d3[TI_NPROF], db[5];
        ti_sample(&d->prof, d->x_end[j - 1], r, d1, d2, d3);
        base_inputs(in->s.input_der, j, db);
        const int vr_of[] = {VR_wheelset_rail_y(j), VR_wheelset_rail_z(j), VR_wheelset_rail_vy(j), VR_wheelset_rail_vz(j),
                             VR_wheelset_rail_az(j), VR_wheelset_crossLevel(j)};
        const double x[] = {db[0] + v * d1[0], db[1] + v * d1[1], db[2] + v * v * d2[0], db[3] + v * v * d2[1],
                            db[4] + v * v * v * d3[1], v * d1[2]};
        for (int k = 0; k < 6; k++) {
            der[vr_of[k]] = x[k];
            has[vr_of[k]] = 1;
        }
    }
    int missing = -1;
    for (size_t k = 0; k < nvr; k++) {
        value[k] = has[vr[k]] ? der[vr[k]] : 0.0;
        if (!has[vr[k]] && missing < 0) missing = (int)k;
    }
    return missing;
}

int model_state_valid(const ModelData *d)
{
    return d->prof.n >= 0 && d->prof.n <= TI_MAX_HARMONICS && (d->prof.n == 0 || d->prof.dom > 0.0) &&
           d->prof.ds >= 0.0 && isfinite(d->prof.ds);
}
