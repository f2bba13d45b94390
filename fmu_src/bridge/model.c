/* Bridge: the glue between the shared FMI wrapper (fmi2_cs.c) and the beam (bridge_beam.c).
 *
 * Timing over a communication step [t, t + H]: the inputs are the loads' values at t (FMI
 * semantics). Each load keeps its force (zero-order hold, as FMI holds inputs) and moves on at
 * the speed v, so the modal forcing goes linearly from its value at the positions x_k(t) to its
 * value at x_k(t) + v H; the beam integrates that exactly. The outputs are the rail motion at the
 * loads' positions at t + H, ready for the vehicles' next step. */
#include "fmu_model.h"

#include <math.h>
#include <string.h>

#define N_LOADS N_load_x /* the load[k] of the interface, k = 1..N_LOADS */

static void read_loads(const double *val, double *x, double *Fz, double *Fy)
{
    for (int k = 0; k < N_LOADS; k++) {
        x[k] = val[VR_load_x(k + 1)];
        Fz[k] = val[VR_load_Fz(k + 1)];
        Fy[k] = val[VR_load_Fy(k + 1)];
    }
}


/* Rail motion under each load at x_end (position, rate and vertical acceleration along the moving
 * load), midspan response; from the current modal state. The two beams span the same L with the
 * same modes (model_state_valid), so each position's mode shapes are computed once for both.
 * on[0..n_on-1]: the loads on the span at x_end, increasing; every other load reads the rail at
 * rest. */
static void outputs_listed(fmu_instance *in, const int *on, int n_on)
{
    ModelData *d = &in->s.d;
    double *val = in->s.val;
    double sn[BB_MAX_MODES], cn[BB_MAX_MODES];
    for (int k = 0, next = 0; k < N_LOADS; k++) {
        double z = 0.0, vz = 0.0, az = 0.0, y = 0.0, vy = 0.0; /* off the span: the rail at rest */
        if (next < n_on && on[next] == k) {
            next++;
            bb_shapes(&d->vert, d->x_end[k], sn, cn);
            bb_moving_point_at(&d->vert, sn, cn, d->v, &z, &vz, &az);
            bb_moving_point_at(&d->lat, sn, cn, d->v, &y, &vy, NULL);
        }
        val[VR_load_z(k + 1)] = z;
        val[VR_load_vz(k + 1)] = vz;
        val[VR_load_az(k + 1)] = az;
        val[VR_load_y(k + 1)] = y;
        val[VR_load_vy(k + 1)] = vy;
    }
    const int mid = bb_shapes(&d->vert, 0.5 * d->vert.L, sn, NULL);
    bb_point_at(&d->vert, mid ? sn : NULL, &val[VR_midspan_z], &val[VR_midspan_az]);
    bb_point_at(&d->lat, mid ? sn : NULL, &val[VR_midspan_y], &val[VR_midspan_ay]);
    val[VR_time] = in->s.time;
}

static void update_outputs(fmu_instance *in)
{
    int on[N_LOADS], n_on = 0;
    for (int k = 0; k < N_LOADS; k++)
        if (bb_on_span(&in->s.d.vert, in->s.d.x_end[k])) on[n_on++] = k;
    outputs_listed(in, on, n_on);
}

/* The modal forcing of both beams by the loads listed in on[0..n_on-1] (increasing; each on the
 * span with a force), at positions x and forces F_z, F_y, with each position's mode shapes
 * computed once for both beams; every f_n sums the same terms in the same order as
 * bb_modal_forcing (which skips the loads off the span or without force), so the result is the
 * same to the bit. */
static void modal_forcing_listed(const ModelData *d, const int *on, int n_on, const double *x, const double *Fz,
                                 const double *Fy, double *fz, double *fy)
{
    double sn[BB_MAX_MODES];
    for (int k = 0; k < d->vert.n; k++) fz[k] = fy[k] = 0.0;
    for (int i = 0; i < n_on; i++) {
        const int j = on[i];
        bb_shapes(&d->vert, x[j], sn, NULL);
        if (Fz[j] != 0.0) bb_modal_forcing_add(&d->vert, Fz[j], sn, fz);
        if (Fy[j] != 0.0) bb_modal_forcing_add(&d->lat, Fy[j], sn, fy);
    }
}

/* logEvents when a load enters or leaves the span; on_end[k]: load k on the span at x_end */
static void log_span_events(fmu_instance *in, double t, const int *on_end)
{
    ModelData *d = &in->s.d;
    const int events = fmu_log_enabled(in, FMU_LOG_EVENTS);
    for (int k = 0; k < N_LOADS; k++) {
        if (events && on_end[k] != d->on_span[k])
            fmu_log(in, FMU_OK, FMU_LOG_EVENTS, "t = %.6f s: load %d %s the span (x = %.3f m)", t, k + 1,
                    on_end[k] ? "enters" : "leaves", d->x_end[k]);
        d->on_span[k] = on_end[k];
    }
}

fmu_status model_initialize(fmu_instance *in)
{
    ModelData *d = &in->s.d;
    double x[N_LOADS], Fz[N_LOADS], Fy[N_LOADS], f[BB_MAX_MODES];
    memset(d, 0, sizeof *d);
    const double *val = in->s.val;
    const int n = (int)val[VR_nModes];
    if (bb_init(&d->vert, val[VR_L], val[VR_EI_z], val[VR_m], val[VR_zeta], n) != 0 ||
        bb_init(&d->lat, val[VR_L], val[VR_EI_y], val[VR_m], val[VR_zeta], n) != 0) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR,
                "no finite natural frequencies for L = %g, EI_z = %g, EI_y = %g, m = %g, zeta = %g, nModes = %d",
                val[VR_L], val[VR_EI_z], val[VR_EI_y], val[VR_m], val[VR_zeta], n);
        return FMU_ERROR;
    }
    d->v = val[VR_v];
    read_loads(val, x, Fz, Fy);
    /* at rest; the accelerations at t = 0 follow from the loads already on the span */
    bb_modal_forcing(&d->vert, N_LOADS, x, Fz, f);
    bb_set_accelerations(&d->vert, f);
    bb_modal_forcing(&d->lat, N_LOADS, x, Fy, f);
    bb_set_accelerations(&d->lat, f);
    memcpy(d->x_end, x, sizeof x);
    memcpy(d->Fz_now, Fz, sizeof Fz);
    memcpy(d->Fy_now, Fy, sizeof Fy);
    for (int k = 0; k < N_LOADS; k++) d->on_span[k] = x[k] >= 0.0 && x[k] <= d->vert.L;
    if (!bb_bounded(&d->vert, d->v) || !bb_bounded(&d->lat, d->v)) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "the initial accelerations are not finite (L = %g, m = %g)", val[VR_L],
                val[VR_m]);
        return FMU_ERROR;
    }
    update_outputs(in);
    return FMU_OK;
}

fmu_status model_tunables_changed(fmu_instance *in)
{
    ModelData *d = &in->s.d;
    if (!bb_bounded(&d->vert, in->s.val[VR_v]) || !bb_bounded(&d->lat, in->s.val[VR_v])) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "v = %g makes the rates under the loads non-finite", in->s.val[VR_v]);
        return FMU_ERROR;
    }
    d->v = in->s.val[VR_v];
    update_outputs(in); /* the rates under the loads depend on v */
    return FMU_OK;
}

/* No output to refresh: the rail under the loads and the midspan response come from the modal
 * state (and the positions the last step advanced the loads to), not from the forces and positions
 * set at this instant, which the next step integrates. The forces set are the ones at this
 * instant for the outputs' derivatives. */
void model_inputs_changed(fmu_instance *in)
{
    double x[N_LOADS];
    read_loads(in->s.val, x, in->s.d.Fz_now, in->s.d.Fy_now);
}

fmu_status model_do_step(fmu_instance *in, double H)
{
    ModelData *d = &in->s.d;
    /* the step is taken in place and undone unless the new state (hence every output) is finite:
     * on a discard nothing changes. A step changes the modal state (q, q', q'') and, for a new H,
     * the transition coefficients: the former is saved every step, the whole beams (memcpy:
     * padding bytes too, so that equal states serialize to equal bytes) only for a new H, which
     * keeps the 2 x 5 kB copies of every beam out of the steady state. */
    bb_beam *vert = &d->vert, *lat = &d->lat;
    bb_beam vert_old, lat_old;
    double modal_old[6][BB_MAX_MODES];
    const size_t nb = (size_t)vert->n * sizeof(double);
    const int new_step = fabs(H - vert->H) > 1e-15 * H;
    if (new_step) {
        memcpy(&vert_old, vert, sizeof vert_old);
        memcpy(&lat_old, lat, sizeof lat_old);
    } else {
        memcpy(modal_old[0], vert->q, nb); memcpy(modal_old[1], vert->qd, nb); memcpy(modal_old[2], vert->qdd, nb);
        memcpy(modal_old[3], lat->q, nb); memcpy(modal_old[4], lat->qd, nb); memcpy(modal_old[5], lat->qdd, nb);
    }
    double x[N_LOADS], x_end[N_LOADS], Fz[N_LOADS], Fy[N_LOADS], Fz_end[N_LOADS], Fy_end[N_LOADS];
    double f0z[BB_MAX_MODES], f1z[BB_MAX_MODES], f0y[BB_MAX_MODES], f1y[BB_MAX_MODES];
    if (new_step) { /* exact coefficients for this step length */
        bb_set_step(vert, H);
        bb_set_step(lat, H);
    }
    /* loads move on at v; forces held, or with input derivatives linear to F + F' H (the beam
     * integrates a forcing linear over the step exactly either way). One pass over the loads
     * lists those that load the span at either end of the step (most are off it). */
    const double *val = in->s.val, *der = in->s.input_der;
    int load0[N_LOADS], load1[N_LOADS], on_end[N_LOADS], out[N_LOADS], n0 = 0, n1 = 0, n_out = 0;
    for (int k = 0; k < N_LOADS; k++) {
        x[k] = val[VR_load_x(k + 1)];
        Fz[k] = val[VR_load_Fz(k + 1)];
        Fy[k] = val[VR_load_Fy(k + 1)];
        x_end[k] = x[k] + d->v * H;
        const double dz = der[VR_load_Fz(k + 1)], dy = der[VR_load_Fy(k + 1)]; /* F + F' H where F' != 0 */
        Fz_end[k] = dz != 0.0 ? Fz[k] + dz * H : Fz[k];
        Fy_end[k] = dy != 0.0 ? Fy[k] + dy * H : Fy[k];
        if ((Fz[k] != 0.0 || Fy[k] != 0.0) && bb_on_span(vert, x[k])) load0[n0++] = k;
        on_end[k] = bb_on_span(vert, x_end[k]);
        if (on_end[k]) {
            out[n_out++] = k;
            if (Fz_end[k] != 0.0 || Fy_end[k] != 0.0) load1[n1++] = k;
        }
    }
    modal_forcing_listed(d, load0, n0, x, Fz, Fy, f0z, f0y);
    modal_forcing_listed(d, load1, n1, x_end, Fz_end, Fy_end, f1z, f1y);
    bb_step(vert, f0z, f1z);
    bb_step(lat, f0y, f1y);
    if (!bb_bounded(vert, d->v) || !bb_bounded(lat, d->v)) {
        if (new_step) {
            memcpy(vert, &vert_old, sizeof vert_old);
            memcpy(lat, &lat_old, sizeof lat_old);
        } else {
            memcpy(vert->q, modal_old[0], nb); memcpy(vert->qd, modal_old[1], nb); memcpy(vert->qdd, modal_old[2], nb);
            memcpy(lat->q, modal_old[3], nb); memcpy(lat->qd, modal_old[4], nb); memcpy(lat->qdd, modal_old[5], nb);
        }
        fmu_log(in, FMU_DISCARD, FMU_LOG_ERROR,
                "%sDoStep: the modal state became non-finite at t = %.9g s (H = %g s); state kept at the last "
                "successful time %.9g s", fmu_api(in), in->s.time + H, H, in->s.time);
        return FMU_DISCARD;
    }
    memcpy(d->x_end, x_end, sizeof x_end);
    memcpy(d->Fz_now, Fz_end, sizeof Fz_end);
    memcpy(d->Fy_now, Fy_end, sizeof Fy_end);
    in->s.time += H;
    log_span_events(in, in->s.time, on_end);
    outputs_listed(in, out, n_out);
    return FMU_OK;
}

/* The forces are interpolated; the positions are not: over a step the loads move at the speed v,
 * a parameter, exactly (a derivative of a position would say the same, or contradict v). */
const char *model_input_derivative_refusal(fmu_vr vr)
{
    for (int k = 1; k <= N_LOADS; k++)
        if ((int)vr == VR_load_x(k)) return "the loads move at the parameter v over a step (set v, not a derivative of the position)";
    return NULL;
}

/* Time derivatives of every output, from the modal state: along the moving loads z' = vz,
 * vz' = az, y' = vy, vy' = the lateral rail acceleration under the load, az' the third
 * derivative (bb_moving_point_jerk); at midspan the deflection rates and the accelerations'
 * rates. The third derivatives take the forcing's rate from the forces at this instant, their
 * input derivatives and the loads' motion at v. */
int model_output_derivatives(fmu_instance *in, const fmu_vr vr[], size_t nvr, double value[])
{
    const ModelData *d = &in->s.d;
    const double *val = in->s.val;
    double fz[BB_MAX_MODES], fy[BB_MAX_MODES], dFz[N_LOADS], dFy[N_LOADS], w, wdot, wddot;
    for (int j = 0; j < N_LOADS; j++) {
        dFz[j] = in->s.input_der[VR_load_Fz(j + 1)];
        dFy[j] = in->s.input_der[VR_load_Fy(j + 1)];
    }
    bb_modal_forcing_rate(&d->vert, N_LOADS, d->x_end, d->Fz_now, dFz, d->v, fz);
    bb_modal_forcing_rate(&d->lat, N_LOADS, d->x_end, d->Fy_now, dFy, d->v, fy);
    const double xm = 0.5 * d->vert.L;
    int missing = -1;
    for (size_t k = 0; k < nvr; k++) {
        const int r = (int)vr[k];
        int found = 1;
        if (r == VR_midspan_z) bb_moving_point(&d->vert, xm, 0.0, &w, &value[k], NULL);
        else if (r == VR_midspan_y) bb_moving_point(&d->lat, xm, 0.0, &w, &value[k], NULL);
        else if (r == VR_midspan_az) value[k] = bb_moving_point_jerk(&d->vert, fz, xm, 0.0);
        else if (r == VR_midspan_ay) value[k] = bb_moving_point_jerk(&d->lat, fy, xm, 0.0);
        else {
            found = 0;
            for (int j = 1; j <= N_LOADS && !found; j++) {
                found = 1;
                if (r == VR_load_z(j)) value[k] = val[VR_load_vz(j)];
                else if (r == VR_load_vz(j)) value[k] = val[VR_load_az(j)];
                else if (r == VR_load_az(j)) value[k] = bb_moving_point_jerk(&d->vert, fz, d->x_end[j - 1], d->v);
                else if (r == VR_load_y(j)) value[k] = val[VR_load_vy(j)];
                else if (r == VR_load_vy(j)) {
                    bb_moving_point(&d->lat, d->x_end[j - 1], d->v, &w, &wdot, &wddot);
                    value[k] = wddot;
                } else found = 0;
            }
        }
        if (!found) {
            value[k] = 0.0;
            if (missing < 0) missing = (int)k;
        }
    }
    return missing;
}

int model_state_valid(const ModelData *d)
{
    const bb_beam *b[2] = {&d->vert, &d->lat};
    for (int k = 0; k < 2; k++)
        if (b[k]->n < 1 || b[k]->n > BB_MAX_MODES || !(b[k]->L > 0.0) || !(b[k]->m > 0.0) || !(b[k]->H >= 0.0))
            return 0;
    /* the same L and n: the step and the outputs use one set of mode shapes for both beams */
    return d->vert.n == d->lat.n && d->vert.L == d->lat.L;
}
