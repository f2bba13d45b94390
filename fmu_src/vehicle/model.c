/* RailVehicle: the glue between the FMI wrapper (fmi2_cs.c), the physics (rv_physics.c) and the
 * Newmark stepper (newmark.c). Value references come from the generated model_vars.h. */
#include "fmu_model.h"

#include <math.h>
#include <string.h>

/* every rv_params field by the name it has in modelDescription.xml too (RV_PARAM_LIST, so a name
 * missing on either side is a compile error) */
static void read_params(const double *val, rv_params *p)
{
#define X(name) p->name = val[VR_##name];
    RV_PARAM_LIST(X)
#undef X
}

static int force(void *ctx, const double *q, const double *qd, double *F)
{
    const ModelData *d = (const ModelData *)ctx;
    rv_wheel_rail(&d->m, &d->p, q, qd, d->rail, d->lat, d->lat_h, F, NULL);
    return 0;
}

/* ---- lateral rail compliance and the safety warnings (docs/model.md, lateral rail compliance) */

/* After a committed step of h ending at time t: the rail state (k_r > 0), the extremes of the
 * wheel loads and flange forces, and a logStatusWarning when a wheel lifts (Q < 0, which the
 * paper's model excludes) or a flange's shear stress P_h / (c_0 h_0) passes tau_max (beyond the
 * linear elastic flange of eq. 7); logEvents when either ends. Tracked whether or not logged:
 * the state must not depend on logging. */
static void rail_and_safety(fmu_instance *in, double h, double t)
{
    ModelData *d = &in->s.d;
    double P[RV_NW][2], Ph[RV_NW][2];
    if (d->p.k_r > 0.0 && h > 0.0) rv_rail_lat_step(&d->m, &d->p, d->s.q, d->rail, h, d->lat);
    rv_wheel_safety(&d->m, &d->p, d->s.q, d->s.qd, d->rail, d->lat, P, Ph);
    const double tau_max = in->s.val[VR_tau_max];
    const double bound = tau_max > 0.0 ? tau_max * d->m.A_f : INFINITY; /* P_h at tau_max */
    /* the extremes in the order the wheels come (a NaN is passed over, as by min_P's test) */
    double P_min = INFINITY, Ph_max = -INFINITY;
    int flagged = 0;
    for (int j = 0; j < RV_NW; j++)
        for (int i = 0; i < 2; i++) {
            if (P[j][i] < P_min) P_min = P[j][i];
            if (Ph[j][i] > Ph_max) Ph_max = Ph[j][i];
            flagged |= d->lifted[j][i] | d->overstressed[j][i];
        }
    if (P_min < d->min_P) d->min_P = P_min;
    if (Ph_max > d->max_Ph) d->max_Ph = Ph_max;
    /* the usual case: no wheel lifted or overstressed, before or now, so no flag changes */
    if (!flagged && !(P_min < 0.0) && !(Ph_max > bound)) return;
    for (int j = 0; j < RV_NW; j++)
        for (int i = 0; i < 2; i++) {
            const int lifted = P[j][i] < 0.0, over = Ph[j][i] > bound;
            if (lifted == d->lifted[j][i] && over == d->overstressed[j][i]) continue;
            if (lifted != d->lifted[j][i]) {
                if (lifted)
                    fmu_log(in, FMU_WARNING, FMU_LOG_WARNING,
                            "t = %.6f s: wheel %d of wheelset %d lifts: vertical wheel load Q = %.0f N < 0 (the paper's "
                            "model assumes a wheel never leaves the rail; results are outside it while Q < 0)",
                            t, i + 1, j + 1, P[j][i]);
                else
                    fmu_log(in, FMU_OK, FMU_LOG_EVENTS, "t = %.6f s: wheel %d of wheelset %d is loaded again", t, i + 1,
                            j + 1);
            }
            if (over != d->overstressed[j][i]) {
                if (over)
                    fmu_log(in, FMU_WARNING, FMU_LOG_WARNING,
                            "t = %.6f s: flange force P_h%d = %.0f N of wheelset %d: shear stress P_h/(c_0 h_0) = %.0f MPa "
                            "> tau_max = %.0f MPa, beyond the linear elastic flange of eq. 7 (a lateral rail "
                            "stiffness k_r in series softens the impact)", t, i + 1, Ph[j][i], j + 1,
                            Ph[j][i] / d->m.A_f * 1e-6, tau_max * 1e-6);
                else
                    fmu_log(in, FMU_OK, FMU_LOG_EVENTS, "t = %.6f s: flange shear stress of wheel %d of wheelset %d "
                            "below tau_max again", t, i + 1, j + 1);
            }
            d->lifted[j][i] = lifted;
            d->overstressed[j][i] = over;
        }
}

/* the rail inputs of wheelset j (1-based) in val[] (values or derivatives) */
static rv_rail rail_inputs(const double *val, int j)
{
    rv_rail r;
    r.y = val[VR_wheelset_rail_y(j)];
    r.vy = val[VR_wheelset_rail_vy(j)];
    r.z = val[VR_wheelset_rail_z(j)];
    r.vz = val[VR_wheelset_rail_vz(j)];
    r.az = val[VR_wheelset_rail_az(j)];
    return r;
}

/* The rail under every wheelset tau seconds after the communication point: the inputs' values,
 * plus their derivatives times tau when der is not NULL (input interpolation). */
static void read_inputs_at(ModelData *d, const double *val, const double *der, double tau)
{
    rv_rail *rail = d->rail;
    for (int j = 0; j < RV_NW; j++) {
        rail[j] = rail_inputs(val, j + 1);
        if (!der) continue;
        const rv_rail r = rail_inputs(der, j + 1);
        rail[j].y += r.y * tau;
        rail[j].vy += r.vy * tau;
        rail[j].z += r.z * tau;
        rail[j].vz += r.vz * tau;
        rail[j].az += r.az * tau;
    }
    d->rail_loaded = rv_rail_load(&d->m, &d->p, rail, d->rail_load);
}

static void read_inputs(ModelData *d, const double *val) { read_inputs_at(d, val, NULL, 0.0); }

/* 1 if a rail input has a non-zero derivative: the step then interpolates them (else it holds
 * them, exactly as without input derivatives) */
static int inputs_move(const double *der)
{
    for (int j = 1; j <= RV_NW; j++) {
        const rv_rail r = rail_inputs(der, j);
        if (r.y != 0.0 || r.vy != 0.0 || r.z != 0.0 || r.vz != 0.0 || r.az != 0.0) return 1;
    }
    return 0;
}

/* the rails' vertical load on the trucks, NULL when there is none (the paper's rigid track) */
static const double *rail_load(const ModelData *d) { return d->rail_loaded ? d->rail_load : NULL; }

static void update_outputs(fmu_instance *in)
{
    ModelData *d = &in->s.d;
    double *val = in->s.val;
    double F[RV_NF];
    rv_contact ct[RV_NW];
    for (int i = 0; i < RV_NDOF; i++) {
        val[VR_q(i + 1)] = d->s.q[i];
        val[VR_qd(i + 1)] = d->s.qd[i];
        val[VR_qdd(i + 1)] = d->s.qdd[i];
    }
    rv_wheel_rail(&d->m, &d->p, d->s.q, d->s.qd, d->rail, d->lat, 0.0, F, ct);
    /* wheelset positions along the track: offsets +a+c, +a-c, -a+c, -a-c (docs/model.md) */
    const double offset[RV_NW] = {d->p.a + d->p.c, d->p.a - d->p.c, -d->p.a + d->p.c, -d->p.a - d->p.c};
    for (int j = 0; j < RV_NW; j++) {
        const int w = j + 1;
        val[VR_wheelset_y(w)] = d->s.q[2 * j];
        val[VR_wheelset_yaw(w)] = d->s.q[2 * j + 1];
        val[VR_wheelset_x(w)] = val[VR_x_0] + d->distance + offset[j];
        val[VR_wheelset_P_1(w)] = ct[j].P_1;
        val[VR_wheelset_P_2(w)] = ct[j].P_2;
        val[VR_wheelset_P_h1(w)] = ct[j].P_h1;
        val[VR_wheelset_P_h2(w)] = ct[j].P_h2;
        val[VR_wheelset_F_x1(w)] = ct[j].F_x1;
        val[VR_wheelset_F_x2(w)] = ct[j].F_x2;
        val[VR_wheelset_F_y1(w)] = ct[j].F_y1;
        val[VR_wheelset_F_y2(w)] = ct[j].F_y2;
        val[VR_wheelset_railFy(w)] = -ct[j].F_u; /* reaction to the lateral load of eq. (18) */
        val[VR_wheelset_railFz(w)] = ct[j].P_1 + ct[j].P_2;
        val[VR_wheelset_rail_uy_1(w)] = ct[j].uy_1;
        val[VR_wheelset_rail_uy_2(w)] = ct[j].uy_2;
    }
    val[VR_minWheelLoad] = d->min_P;
    val[VR_maxFlangeForce] = d->max_Ph;
    val[VR_iterations] = d->s.iterations;
    val[VR_meanIterations] = d->s.steps > 0 ? d->s.iterations_total / d->s.steps : 0.0;
    val[VR_stepSize] = d->a.tol > 0.0 ? d->a.h_last : d->s.h;
    val[VR_steps] = d->s.steps;
    val[VR_rejectedSteps] = d->a.rejected;
    val[VR_time] = in->s.time;
}

fmu_status model_initialize(fmu_instance *in)
{
    ModelData *d = &in->s.d;
    double q0[RV_NDOF], qd0[RV_NDOF];
    int dep[RV_NDOF];
    memset(d, 0, sizeof *d);
    read_params(in->s.val, &d->p);
    d->eps = in->s.val[VR_epsilon];
    d->max_iterations = (int)in->s.val[VR_maxIterations];
    rv_model_init(&d->m, &d->p);
    read_inputs(d, in->s.val);
    const int ndep = rv_force_dependencies(&d->m, dep);
    if (nm_init(&d->s, RV_NDOF, RV_NF, d->m.Bdiag, d->m.C, d->m.K, dep, ndep) != 0 ||
        nm_set_step(&d->s, in->s.val[VR_h]) != 0) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "effective stiffness is not positive definite for h = %g", in->s.val[VR_h]);
        return FMU_ERROR;
    }
    const double tol = in->s.val[VR_tolerance], hmin = in->s.val[VR_hMin];
    if (tol > 0.0 && hmin > in->s.val[VR_h]) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "hMin = %g must not exceed h = %g (with tolerance = %g)", hmin,
                in->s.val[VR_h], tol);
        return FMU_ERROR;
    }
    if (tol > 0.0) {
        if (nm_adapt_init(&d->a, &d->s, tol, in->s.val[VR_h], hmin) != 0) {
            fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "effective stiffness is not positive definite for a step "
                    "between hMin = %g and h = %g", hmin, in->s.val[VR_h]);
            return FMU_ERROR;
        }
        int nk = 0;
        for (int k = 0; k <= d->a.kmax; k++) nk += d->a.pool[k].kernel;
        fmu_log(in, FMU_OK, FMU_LOG_ALL, "adaptive step: tolerance = %g, steps h/2^k from %g s to %g s (%d levels, "
                "%d of them on the generated kernel)", tol, in->s.val[VR_h], ldexp(in->s.val[VR_h], -d->a.kmax),
                d->a.kmax + 1, nk);
    }
    fmu_log(in, FMU_OK, FMU_LOG_ALL, "stepper: %s", d->s.kernel ? "the kernel generated for the matrices' sparsity pattern"
            : "generic sparse loops (the matrices do not fit the generated kernel's pattern; same results, slower)");
    for (int i = 0; i < RV_NDOF; i++) {
        q0[i] = in->s.val[VR_q_start(i + 1)];
        qd0[i] = in->s.val[VR_qd_start(i + 1)];
    }
    rv_rail_lat_start(&d->m, &d->p, q0, d->rail, d->lat);
    d->min_P = INFINITY;
    d->max_Ph = 0.0;
    if (nm_start(&d->s, q0, qd0, rail_load(d), force, d) != 0) {
        /* name the initial values most likely at fault: the largest displacement and velocity */
        int iq = 0, iv = 0;
        for (int i = 1; i < RV_NDOF; i++) {
            if (!(fabs(q0[i]) <= fabs(q0[iq]))) iq = i;
            if (!(fabs(qd0[i]) <= fabs(qd0[iv]))) iv = i;
        }
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR,
                "initial accelerations are not finite (largest initial values q_start[%d] = %g, qd_start[%d] = %g)",
                iq + 1, q0[iq], iv + 1, qd0[iv]);
        return FMU_ERROR;
    }
    for (int j = 0; j < RV_NW; j++) d->in_contact[j] = fabs(q0[2 * j] - d->rail[j].y) > d->p.d;
    rail_and_safety(in, 0.0, 0.0);
    update_outputs(in);
    return FMU_OK;
}

fmu_status model_tunables_changed(fmu_instance *in)
{
    ModelData *d = &in->s.d;
    read_params(in->s.val, &d->p); /* fixed ones cannot have changed: the wrapper refuses them */
    d->eps = in->s.val[VR_epsilon];
    d->max_iterations = (int)in->s.val[VR_maxIterations];
    update_outputs(in);
    return FMU_OK;
}

/* The wheel-rail outputs (loads, flange and friction forces, railFy, railFz) are functions of
 * the state and the rail under each wheelset at the same instant; q, q', q'' and the positions
 * are the stepper's state and do not depend on the inputs. Reading the rail from val[] here is
 * what the next step does first, so the step is unchanged. */
void model_inputs_changed(fmu_instance *in)
{
    read_inputs(&in->s.d, in->s.val);
    update_outputs(in);
}

static const char *step_error(int rc)
{
    switch (rc) {
    case NM_ENOCONV: return "the force iteration did not converge within maxIterations";
    case NM_ENONFINITE: return "the state became non-finite";
    default: return "the stepper failed";
    }
}

/* what the adaptive step's hooks (nm_adapt_io) need: the instance, its input derivatives (NULL
 * when the inputs are held), the start of the communication step, the end of the last step */
typedef struct {
    fmu_instance *in;
    const double *der;
    double t0, tau;
    int events;
} adapt_ctx;

static int adapt_force(void *ctx, const double *q, const double *qd, double *F)
{
    return force(&((adapt_ctx *)ctx)->in->s.d, q, qd, F);
}

static const double *adapt_load(void *ctx, double tau)
{
    adapt_ctx *c = (adapt_ctx *)ctx;
    ModelData *d = &c->in->s.d;
    if (c->der) read_inputs_at(d, c->in->s.val, c->der, tau);
    d->lat_h = tau - c->tau; /* the trial step's length, for the rail element in the forces */
    return rail_load(d);
}

/* flags tracked whether or not events are logged: the state must not depend on logging */
static void track_contacts(fmu_instance *in, double t, int events)
{
    ModelData *d = &in->s.d;
    for (int j = 0; j < RV_NW; j++) {
        const int c = fabs(d->s.q[2 * j] - d->rail[j].y) > d->p.d;
        if (events && c != d->in_contact[j])
            fmu_log(in, FMU_OK, FMU_LOG_EVENTS, "t = %.6f s: flange contact of wheelset %d %s", t, j + 1,
                    c ? "begins" : "ends");
        d->in_contact[j] = c;
    }
}

static void adapt_accepted(void *ctx, double tau)
{
    adapt_ctx *c = (adapt_ctx *)ctx;
    ModelData *d = &c->in->s.d;
    d->distance += d->p.v * (tau - c->tau);
    d->lat_h = 0.0;
    rail_and_safety(c->in, tau - c->tau, c->t0 + tau);
    c->tau = tau;
    track_contacts(c->in, c->t0 + tau, c->events);
}

/* DoStep with tolerance > 0: controlled steps (newmark.h, docs/model.md "Adaptive step") */
static fmu_status adaptive_do_step(fmu_instance *in, double H)
{
    ModelData *d = &in->s.d;
    const double t0 = in->s.time, hg = ldexp(d->a.hmax, -d->a.kmax);
    if (H / hg > 1e12) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "communicationStepSize = %g needs more than 1e12 steps of h/2^%d = %g",
                H, d->a.kmax, hg);
        return FMU_ERROR;
    }
    adapt_ctx c = {in, inputs_move(in->s.input_der) ? in->s.input_der : NULL, t0, 0.0,
                   fmu_log_enabled(in, FMU_LOG_EVENTS)};
    const nm_adapt_io io = {adapt_force, adapt_load, adapt_accepted, &c};
    read_inputs(d, in->s.val);
    double done = 0.0;
    const int rc = nm_adapt_advance(&d->a, &d->s, H, &io, d->eps, d->max_iterations, &done);
    d->lat_h = 0.0;
    if (rc < 0) {
        in->s.time = t0 + done;
        in->s.last_successful_time = in->s.time;
        if (c.der) read_inputs_at(d, in->s.val, c.der, done); /* the rail of the last good state */
        update_outputs(in);
        fmu_log(in, FMU_DISCARD, FMU_LOG_ERROR,
                "%sDoStep: %s at t = %.9g s (v = %g m/s, step %g s, the smallest hMin allows; epsilon = %g N, "
                "maxIterations = %d); state kept at the last successful time %.9g s",
                fmu_api(in), step_error(rc), in->s.time, d->p.v, d->s.h, d->eps, d->max_iterations, in->s.time);
        return FMU_DISCARD;
    }
    in->s.time = t0 + H;
    update_outputs(in);
    return FMU_OK;
}

fmu_status model_do_step(fmu_instance *in, double H)
{
    ModelData *d = &in->s.d;
    if (d->a.tol > 0.0) return adaptive_do_step(in, H);
    const double t0 = in->s.time;
    /* equal sub-steps no longer than h that land exactly on t + H */
    const double h = in->s.val[VR_h];
    double nsub = ceil(H / h * (1.0 - 1e-12));
    if (nsub < 1.0) nsub = 1.0;
    if (nsub > 1e9) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "communicationStepSize = %g needs more than 1e9 steps of h = %g", H, h);
        return FMU_ERROR;
    }
    const long n = (long)nsub;
    const double hs = H / (double)n;
    /* sub-steps are in (h/2, h] unless H itself is shorter: then the one step takes the
     * acceleration form, which stays exact to round-off however short it is (newmark.h) */
    const int form = hs < 0.5 * h ? NM_ACCELERATION : NM_DISPLACEMENT;
    if ((fabs(hs - d->s.h) > 1e-12 * hs || form != d->s.form) &&
        (form == NM_ACCELERATION ? nm_set_short_step(&d->s, hs) : nm_set_step(&d->s, hs)) != 0) {
        fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "effective stiffness is not positive definite for step %g", hs);
        return FMU_ERROR;
    }
    /* inputs held over the step, or (with input derivatives) each sub-step solved with the rail
     * at its end, u(t) + u'(t) tau: Newmark's equilibrium is at t_n + h */
    const double *der = inputs_move(in->s.input_der) ? in->s.input_der : NULL;
    read_inputs(d, in->s.val);
    const int events = fmu_log_enabled(in, FMU_LOG_EVENTS);
    for (long k = 0; k < n; k++) {
        if (der) read_inputs_at(d, in->s.val, der, k + 1 == n ? H : (double)(k + 1) * hs);
        d->lat_h = hs;
        const int rc = nm_step(&d->s, rail_load(d), force, d, d->eps, d->max_iterations);
        d->lat_h = 0.0;
        if (rc < 0) {
            in->s.time = t0 + (double)k * hs;
            in->s.last_successful_time = in->s.time;
            if (der) read_inputs_at(d, in->s.val, der, (double)k * hs); /* the rail of the last good state */
            update_outputs(in);
            fmu_log(in, FMU_DISCARD, FMU_LOG_ERROR,
                    "%sDoStep: %s at t = %.9g s (v = %g m/s, h = %g s, epsilon = %g N, maxIterations = %d); "
                    "state kept at the last successful time %.9g s",
                    fmu_api(in), step_error(rc), t0 + (double)(k + 1) * hs, d->p.v, hs, d->eps, d->max_iterations, in->s.time);
            return FMU_DISCARD;
        }
        d->distance += d->p.v * hs;
        rail_and_safety(in, hs, t0 + (double)(k + 1) * hs);
        track_contacts(in, t0 + (double)(k + 1) * hs, events);
    }
    in->s.time = t0 + H;
    update_outputs(in);
    return FMU_OK;
}

/* Every input is a rail quantity under a wheelset, interpolated over a step. */
const char *model_input_derivative_refusal(fmu_vr vr)
{
    (void)vr;
    return NULL;
}

/* Time derivatives of the outputs: q' = qd, qd' = qdd (the stepper's state), the positions' v, the
 * wheel loads and flange forces from rv_contact_rates with the rail moving as the inputs'
 * derivatives say. Not provided: qdd (Newmark's average acceleration carries no third
 * derivative), the Coulomb friction forces and railFy (their slip saturates at lambda and the
 * flange contact switches), meanIterations. */
int model_output_derivatives(fmu_instance *in, const fmu_vr vr[], size_t nvr, double value[])
{
    const ModelData *d = &in->s.d;
    double der[N_VARS];
    unsigned char has[N_VARS];
    memset(has, 0, sizeof has);
    for (int i = 0; i < RV_NDOF; i++) {
        der[VR_q(i + 1)] = d->s.qd[i];
        der[VR_qd(i + 1)] = d->s.qdd[i];
        has[VR_q(i + 1)] = has[VR_qd(i + 1)] = 1;
    }
    rv_rail rate[RV_NW];
    rv_contact ct[RV_NW];
    for (int j = 0; j < RV_NW; j++) rate[j] = rail_inputs(in->s.input_der, j + 1);
    rv_contact_rates(&d->m, &d->p, d->s.q, d->s.qd, d->s.qdd, d->rail, rate, d->lat, ct);
    for (int j = 0; j < RV_NW; j++) {
        const int w = j + 1;
        const int vr_of[] = {VR_wheelset_y(w), VR_wheelset_yaw(w), VR_wheelset_x(w), VR_wheelset_P_1(w),
                             VR_wheelset_P_2(w), VR_wheelset_P_h1(w), VR_wheelset_P_h2(w), VR_wheelset_railFz(w)};
        const double x[] = {d->s.qd[2 * j], d->s.qd[2 * j + 1], d->p.v, ct[j].P_1,
                            ct[j].P_2, ct[j].P_h1, ct[j].P_h2, ct[j].P_1 + ct[j].P_2};
        for (size_t k = 0; k < sizeof x / sizeof x[0]; k++) {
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
    const nm_stepper *s = &d->s;
    if (!nm_valid(s) || !rv_model_valid(&d->m)) return 0; /* every index the hot loop follows */
    if (s->n != RV_NDOF || s->nf != RV_NF || s->ndep < 0 || s->ndep > RV_NDOF) return 0;
    for (int k = 0; k < s->ndep; k++)
        if (s->dep[k] < 0 || s->dep[k] >= RV_NDOF) return 0;
    for (int row = 0; row < 2 * RV_NW; row++) {
        if (d->m.Ap_vert[row].n < 0 || d->m.Ap_vert[row].n > RV_NDOF) return 0;
        for (int k = 0; k < d->m.Ap_vert[row].n; k++)
            if (d->m.Ap_vert[row].col[k] < 0 || d->m.Ap_vert[row].col[k] >= RV_NDOF) return 0;
    }
    for (int j = 0; j < RV_NW; j++)
        for (int i = 0; i < 2; i++)
            if (!isfinite(d->lat[j].w[i]) || !isfinite(d->lat[j].f[i])) return 0;
    if (d->a.tol != 0.0 && !nm_adapt_valid(&d->a, s)) return 0;
    /* loop bounds too: a forged state must not make a step run for hours */
    return d->max_iterations >= 1 && d->max_iterations <= 1000000 && d->eps > 0.0 && isfinite(d->eps) &&
           s->h > 0.0 && s->h <= FMU_VARS[VR_h].max;
}

/* ---- outside FMI: the linearised system for stability analysis (python/railfmu/stability.py).
 * `val` holds one value per value reference (e.g. the start values with overrides). Fills B
 * (diagonal, 23), K, C, Kw, Cw (23 x 23 row-major) from the same code the FMU steps with.
 * Returns 0, or 1 + the value reference of a parameter that must be > 0 and is not. */
FMU_EXPORT int railfmu_linear_system(const double *val, double *Bdiag, double *K, double *C, double *Kw, double *Cw);
FMU_EXPORT int railfmu_linear_system(const double *val, double *Bdiag, double *K, double *C, double *Kw, double *Cw)
{
    rv_params p;
    rv_model m;
    const int bad = fmu_nonpositive_parameter(val);
    if (bad >= 0) return 1 + bad;
    read_params(val, &p);
    rv_model_init(&m, &p);
    memcpy(Bdiag, m.Bdiag, sizeof m.Bdiag);
    memcpy(K, m.K, sizeof m.K);
    memcpy(C, m.C, sizeof m.C);
    rv_linear_wheel_rail(&m, &p, Kw, Cw);
    return 0;
}

FMU_EXPORT int railfmu_n_vars(void);
FMU_EXPORT int railfmu_n_vars(void) { return N_VARS; }
