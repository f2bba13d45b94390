/* The stepper alone (physics + Newmark, no FMI, no Python): ns per internal step, real-time
 * factor and mean force iterations, for the optimised stepper (newmark.c with its generated kernel,
 * as in the FMU) and, in the same process, two baselines so that the ratios cancel machine noise:
 * the same newmark.c built without the kernel (-DNM_NO_KERNEL, its functions renamed nml_*: the
 * generic index loops) and the dense stepper both replaced (nm_dense.c).
 *
 * Parameters, h, epsilon, maxIterations and the initial state are the start values of
 * modelDescription.xml (the generated FMU_VARS table), i.e. the paper's settings.
 *
 *   bench_stepper [--duration S] [--repeat N] [--speeds KMH,KMH,...] [--json FILE] [--only-optimised]
 *                 [--state FILE] [--h S] [--tolerance TOL [--hmin S] [--span S]]
 *
 * --h replaces the step h of the model description. --tolerance > 0 runs the adaptive step
 * (newmark.h: h the largest step, down to h / 2^k >= hmin, default 1e-6 s) in spans of --span
 * seconds (default 0.01, like a communication step), optimised stepper only.
 *
 * --state reads the initial q and q' (23 + 23 numbers, SI) from FILE instead, e.g. a state from
 * the quasi-steady hunting, so that a short span can be compared with other integrators.
 *
 * Each timing is the best of N repeats of a full run from the initial state (the minimum is the
 * figure least disturbed by other load on the machine). */
#define _POSIX_C_SOURCE 199309L
#include "model_vars.h"
#include "newmark.h"
#include "nm_dense.h"
#include "rv_physics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* every rv_params field is listed in RV_PARAM_LIST (compile-time check) */
typedef char rv_param_list_is_complete[sizeof(rv_params) == RV_NPARAMS * sizeof(double) ? 1 : -1];

/* newmark.c compiled a second time without the generated kernel (Makefile: newmark_loops.o) */
int nml_init(nm_stepper *s, int n, int nf, const double *Bdiag, const double *C, const double *K,
             const int *dep, int ndep);
int nml_set_step(nm_stepper *s, double h);
int nml_start(nm_stepper *s, const double *q0, const double *qd0, const double *p, nm_force_fn force, void *ctx);
int nml_step(nm_stepper *s, const double *p, nm_force_fn force, void *ctx, double eps, int maxit);

enum { OPTIMISED, LOOPS, DENSE, NVARIANTS };
static const char *const VARIANT[NVARIANTS] = {"optimised", "loops", "dense"};

typedef struct {
    rv_model m;
    rv_params p;
    rv_rail rail[RV_NW];
} bench_ctx;

static int force(void *ctx, const double *q, const double *qd, double *F)
{
    const bench_ctx *c = (const bench_ctx *)ctx;
    rv_wheel_rail(&c->m, &c->p, q, qd, c->rail, NULL, 0.0, F, NULL);
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The core's effective clock, GHz, from a chain of dependent 64-bit integer multiplies (3 cycles
 * each on current x86-64 cores): on a shared virtual machine it moves with the host's load, and
 * the ns figures move with it, so it is printed beside them. NaN where there is no such probe. */
static double probe_ghz(void)
{
#if defined(__GNUC__) && defined(__x86_64__)
    double best = 0.0;
    for (int rep = 0; rep < 5; rep++) {
        unsigned long x = 3;
        const long n = 20000000;
        const double t0 = now_s();
        for (long i = 0; i < n; i++) __asm__ volatile("imul %0, %0\n\timul %0, %0" : "+r"(x));
        const double ghz = 2.0 * 3.0 * (double)n / (now_s() - t0) * 1e-9;
        if (ghz > best) best = ghz;
    }
    return best;
#else
    return NAN;
#endif
}

/* the adaptive step's settings (tol 0: the fixed step) */
typedef struct {
    double tol, hmin, span;
    nm_adapt *a;
} adapt_opts;

static const double *no_load(void *ctx, double tau)
{
    (void)ctx;
    (void)tau;
    return NULL;
}

typedef struct {
    double best_s;        /* best wall time of one run, s */
    double mean_it;       /* mean force iterations per step */
    double contact_frac;  /* fraction of steps with some |u_j| > d */
    double steps, rejected; /* internal steps taken (and rejected: adaptive only) */
    double q_end[RV_NDOF];
} run_result;

/* One run of `steps` steps of stepper `which`. The steppers live in caller-provided storage so
 * that nothing is allocated here. */
static int run_adaptive(nm_stepper *s, const bench_ctx *c, const double *q0, const double *qd0, double h,
                        double eps, int maxit, double duration, const adapt_opts *ad, run_result *out)
{
    int dep[RV_NDOF];
    const int ndep = rv_force_dependencies(&c->m, dep);
    void *ctx = (void *)c;
    if (nm_init(s, RV_NDOF, RV_NF, c->m.Bdiag, c->m.C, c->m.K, dep, ndep) || nm_set_step(s, h) ||
        nm_start(s, q0, qd0, NULL, force, ctx) || nm_adapt_init(ad->a, s, ad->tol, h, ad->hmin))
        return -1;
    const nm_adapt_io io = {force, no_load, NULL, ctx};
    const long spans = (long)floor(duration / ad->span + 0.5);
    const double t0 = now_s();
    for (long k = 0; k < spans; k++) {
        double done;
        const int rc = nm_adapt_advance(ad->a, s, ad->span, &io, eps, maxit, &done);
        if (rc < 0) return rc;
    }
    const double dt = now_s() - t0;
    if (dt < out->best_s) out->best_s = dt;
    out->mean_it = s->iterations_total / s->steps;
    out->contact_frac = NAN;
    out->steps = s->steps;
    out->rejected = ad->a->rejected;
    memcpy(out->q_end, s->q, sizeof out->q_end);
    return 0;
}

static int run_once(int which, nm_stepper *s, nmd_stepper *sd, const bench_ctx *c, const double *q0,
                    const double *qd0, double h, double eps, int maxit, long steps, run_result *out)
{
    int dep[RV_NDOF];
    const int ndep = rv_force_dependencies(&c->m, dep);
    void *ctx = (void *)c;
    long contact = 0;
    int rc;
    if (which == DENSE)
        rc = nmd_init(sd, RV_NDOF, RV_NF, c->m.Bdiag, c->m.C, c->m.K, dep, ndep) || nmd_set_step(sd, h) ||
             nmd_start(sd, q0, qd0, force, ctx);
    else if (which == LOOPS)
        rc = nml_init(s, RV_NDOF, RV_NF, c->m.Bdiag, c->m.C, c->m.K, dep, ndep) || nml_set_step(s, h) ||
             nml_start(s, q0, qd0, NULL, force, ctx);
    else
        rc = nm_init(s, RV_NDOF, RV_NF, c->m.Bdiag, c->m.C, c->m.K, dep, ndep) || nm_set_step(s, h) ||
             nm_start(s, q0, qd0, NULL, force, ctx);
    if (rc) return -1;
    if (which == OPTIMISED && !s->kernel) {
        fprintf(stderr, "the generated kernel does not fit these matrices: not the FMU's fast path\n");
        return -1;
    }
    const double *q = which == DENSE ? sd->q : s->q;
    const double t0 = now_s();
    for (long k = 0; k < steps; k++) {
        rc = which == DENSE ? nmd_step(sd, force, ctx, eps, maxit)
             : which == LOOPS ? nml_step(s, NULL, force, ctx, eps, maxit) : nm_step(s, NULL, force, ctx, eps, maxit);
        if (rc < 0) return rc;
        /* cheap enough not to matter next to a step, and keeps the bench honest about contact */
        contact += fabs(q[0]) > c->p.d || fabs(q[2]) > c->p.d || fabs(q[4]) > c->p.d || fabs(q[6]) > c->p.d;
    }
    const double dt = now_s() - t0;
    if (dt < out->best_s) out->best_s = dt;
    out->mean_it = which == DENSE ? sd->iterations_total / sd->steps : s->iterations_total / s->steps;
    out->contact_frac = (double)contact / (double)steps;
    out->steps = (double)steps;
    out->rejected = 0.0;
    memcpy(out->q_end, q, sizeof out->q_end);
    return 0;
}

static int var_index(const char *name)
{
    for (int k = 0; k < N_VARS; k++)
        if (strcmp(FMU_VARS[k].name, name) == 0) return k;
    return -1;
}

int main(int argc, char **argv)
{
    double duration = 60.0, speeds[16] = {200.0, 250.0};
    int repeat = 3, nspeeds = 2, only_opt = 0;
    const char *json = NULL, *state = NULL;
    double h_opt = 0.0;
    static nm_adapt pool; /* static storage only for size, as below */
    adapt_opts ad = {0.0, 1e-6, 0.01, &pool};
    for (int a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--duration") && a + 1 < argc) duration = atof(argv[++a]);
        else if (!strcmp(argv[a], "--repeat") && a + 1 < argc) repeat = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--json") && a + 1 < argc) json = argv[++a];
        else if (!strcmp(argv[a], "--only-optimised")) only_opt = 1; /* e.g. under callgrind */
        else if (!strcmp(argv[a], "--state") && a + 1 < argc) state = argv[++a];
        else if (!strcmp(argv[a], "--h") && a + 1 < argc) h_opt = atof(argv[++a]);
        else if (!strcmp(argv[a], "--tolerance") && a + 1 < argc) ad.tol = atof(argv[++a]);
        else if (!strcmp(argv[a], "--hmin") && a + 1 < argc) ad.hmin = atof(argv[++a]);
        else if (!strcmp(argv[a], "--span") && a + 1 < argc) ad.span = atof(argv[++a]);
        else if (!strcmp(argv[a], "--speeds") && a + 1 < argc) {
            char *p = argv[++a];
            nspeeds = 0;
            while (*p && nspeeds < 16) {
                speeds[nspeeds++] = strtod(p, &p);
                if (*p == ',') p++;
            }
        } else {
            fprintf(stderr, "usage: %s [--duration S] [--repeat N] [--speeds KMH,...] [--json FILE] [--only-optimised] [--state FILE] [--h S] [--tolerance TOL [--hmin S] [--span S]]\n", argv[0]);
            return 2;
        }
    }
    if (!(duration > 0.0) || repeat < 1 || nspeeds < 1 || ad.tol < 0.0 || !(ad.span > 0.0)) { fprintf(stderr, "bad arguments\n"); return 2; }
    if (ad.tol > 0.0) only_opt = 1;

    double val[N_VARS];
    for (int k = 0; k < N_VARS; k++) val[k] = FMU_VARS[k].start;
    const double h = h_opt > 0.0 ? h_opt : val[VR_h], eps = val[VR_epsilon];
    const int maxit = (int)val[VR_maxIterations];
    double q0[RV_NDOF], qd0[RV_NDOF];
    for (int i = 0; i < RV_NDOF; i++) { q0[i] = val[VR_q_start(i + 1)]; qd0[i] = val[VR_qd_start(i + 1)]; }
    if (state) {
        FILE *f = fopen(state, "r");
        int ok = f != NULL;
        for (int i = 0; ok && i < 2 * RV_NDOF; i++) ok = fscanf(f, "%lf", i < RV_NDOF ? &q0[i] : &qd0[i - RV_NDOF]) == 1;
        if (f) fclose(f);
        if (!ok) { fprintf(stderr, "%s: expected 46 numbers (q then q')\n", state); return 2; }
    }
    const long steps = (long)floor(duration / h + 0.5);

    static bench_ctx c; /* static storage only for size; no state survives between runs */
    static nm_stepper s;
    static nmd_stepper sd;
    memset(&c, 0, sizeof c);
#define X(name) { const int k = var_index(#name); if (k < 0) { fprintf(stderr, "no variable %s\n", #name); return 1; } c.p.name = val[k]; }
    RV_PARAM_LIST(X)
#undef X

    FILE *js = json ? fopen(json, "w") : NULL;
    if (json && !js) { perror(json); return 1; }
    /* everything a run touches is these fixed-size structs: memory does not grow with duration */
    const double ghz_before = probe_ghz();
    printf("stepper alone: h = %g s, epsilon = %g N, %g s simulated (%ld steps), best of %d; "
           "state %zu + %zu bytes (stepper + model)\n", h, eps, duration, steps, repeat, sizeof s, sizeof c.m);
    printf("%8s  %-9s %10s %12s %10s %9s\n", "km/h", "stepper", "ns/step", "real-time x", "mean it", "contact");
    if (js)
        fprintf(js, "{\n  \"h_s\": %.17g, \"epsilon_N\": %.17g, \"duration_s\": %.17g, \"steps\": %ld, \"repeat\": %d,\n"
                    "  \"state_bytes\": %zu,\n  \"speeds\": [\n", h, eps, duration, steps, repeat, sizeof s + sizeof c.m);
    for (int sp = 0; sp < nspeeds; sp++) {
        c.p.v = speeds[sp] / 3.6;
        rv_model_init(&c.m, &c.p);
        run_result r[NVARIANTS];
        const int nvar = only_opt ? 1 : NVARIANTS;
        memset(r, 0, sizeof r);
        for (int w = 0; w < NVARIANTS; w++) r[w].best_s = INFINITY;
        for (int k = 0; k < repeat; k++) /* interleaved, so that all see the same machine load */
            for (int which = 0; which < nvar; which++) {
                const int rc = ad.tol > 0.0 ? run_adaptive(&s, &c, q0, qd0, h, eps, maxit, duration, &ad, &r[which])
                                            : run_once(which, &s, &sd, &c, q0, qd0, h, eps, maxit, steps, &r[which]);
                if (rc) { fprintf(stderr, "stepper %s failed (%d) at %g km/h\n", VARIANT[which], rc, speeds[sp]); return 1; }
            }
        for (int which = 0; which < nvar; which++)
            printf("%8.0f  %-9s %10.1f %12.0f %10.3f %8.2f%%\n", speeds[sp], VARIANT[which],
                   1e9 * r[which].best_s / r[which].steps, duration / r[which].best_s, r[which].mean_it,
                   100.0 * r[which].contact_frac);
        if (ad.tol > 0.0)
            printf("%8s  adaptive: tolerance %g, h %g s down to >= %g s, spans of %g s: %.0f steps (%.0f rejected)\n", "",
                   ad.tol, h, ad.hmin, ad.span, r[0].steps, r[0].rejected);
        double dq[NVARIANTS] = {0};
        for (int w = 1; w < nvar; w++)
            for (int i = 0; i < RV_NDOF; i++) dq[w] = fmax(dq[w], fabs(r[0].q_end[i] - r[w].q_end[i]));
        if (!only_opt)
            printf("%8s  speed-up over the loops %.2f (final states differ by %.3g), over dense %.2f (%.3g; m or rad)\n",
                   "", r[LOOPS].best_s / r[0].best_s, dq[LOOPS], r[DENSE].best_s / r[0].best_s, dq[DENSE]);
        if (js) {
            fprintf(js, "    {\"speed_kmh\": %.17g, \"ns_per_step\": %.6g, \"realtime_factor\": %.6g, "
                        "\"mean_iterations\": %.6g, \"steps\": %.17g, \"rejected_steps\": %.17g, \"tolerance\": %.17g, "
                        "\"h_s\": %.17g", speeds[sp], 1e9 * r[0].best_s / r[0].steps, duration / r[0].best_s, r[0].mean_it,
                    r[0].steps, r[0].rejected, ad.tol, h);
            if (isfinite(r[0].contact_frac)) fprintf(js, ", \"contact_fraction\": %.6g", r[0].contact_frac);
            fprintf(js, ", \"q_end\": [");
            for (int i = 0; i < RV_NDOF; i++) fprintf(js, "%.17g%s", r[0].q_end[i], i + 1 < RV_NDOF ? ", " : "]");
            if (!only_opt)
                fprintf(js, ", \"loops_ns_per_step\": %.6g, \"speedup_vs_loops\": %.6g, \"max_abs_state_difference_loops\": %.6g"
                            ", \"dense_ns_per_step\": %.6g, \"dense_mean_iterations\": %.6g, "
                            "\"speedup_vs_dense\": %.6g, \"max_abs_state_difference\": %.6g",
                        1e9 * r[LOOPS].best_s / r[LOOPS].steps, r[LOOPS].best_s / r[0].best_s, dq[LOOPS],
                        1e9 * r[DENSE].best_s / r[DENSE].steps, r[DENSE].mean_it, r[DENSE].best_s / r[0].best_s, dq[DENSE]);
            fprintf(js, "}%s\n", sp + 1 < nspeeds ? "," : "");
        }
    }
    const double ghz_after = probe_ghz();
    printf("effective clock (dependent multiplies) %.2f GHz before, %.2f GHz after: the ns figures scale with it\n",
           ghz_before, ghz_after);
    if (js) {
        fprintf(js, "  ],\n  \"effective_clock_ghz_before\": %.4g, \"effective_clock_ghz_after\": %.4g\n}\n",
                ghz_before, ghz_after);
        fclose(js);
    }
    return 0;
}
