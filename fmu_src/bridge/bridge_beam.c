/* Modal superposition for a simply supported Euler-Bernoulli beam (bridge_beam.h). */
#include "bridge_beam.h"

#include <math.h>
#include <string.h>

#include "portable_math.h" /* sin, cos, exp the same to the bit on every platform */

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int bb_init(bb_beam *b, double L, double EI, double m, double zeta, int n)
{
    if (!(L > 0.0) || !(EI > 0.0) || !(m > 0.0) || !(zeta >= 0.0 && zeta < 1.0) || n < 1 || n > BB_MAX_MODES)
        return -1;
    memset(b, 0, sizeof *b);
    b->n = n;
    b->L = L; b->EI = EI; b->m = m; b->zeta = zeta;
    const double c = sqrt(EI / m);
    for (int k = 0; k < n; k++) {
        const double kn = (k + 1) * M_PI / L; /* wavenumber of mode n = k + 1 */
        b->omega[k] = kn * kn * c;
        if (!isfinite(b->omega[k]) || !(b->omega[k] > 0.0)) return -1;
    }
    return 0;
}

/* Closed-form solution of q'' + 2 z w q' + w^2 q = f0 + (f1 - f0) t / H over [0, H] from (q0, v0):
 * a particular solution linear in t plus the damped free vibration that matches the initial
 * state (0 <= z < 1). */
static void exact_response(double w, double z, double H, double q0, double v0, double f0, double f1,
                           double *q, double *v)
{
    const double s = z * w, wd = w * sqrt(1.0 - z * z);
    const double r = (f1 - f0) / H;                 /* forcing slope */
    const double B = r / (w * w);                   /* q_p(t) = A + B t */
    const double A = (f0 - 2.0 * z * w * B) / (w * w);
    const double C1 = q0 - A;
    const double C2 = (v0 - B + s * C1) / wd;
    const double e = pm_exp(-s * H);
    double sn, c;
    pm_sincos(wd * H, &sn, &c);
    *q = A + B * H + e * (C1 * c + C2 * sn);
    *v = B + e * ((wd * C2 - s * C1) * c - (wd * C1 + s * C2) * sn);
}

/* The same transition for w H < BB_SERIES_BELOW, where the closed form above loses accuracy (its
 * particular solution grows like 1/H and cancels: the rates err by about eps / (w H), relative)
 * and overflows as H -> 0. With M = A H, A = [[0, 1], [-w^2, -2 z w]] (state q, q'), the exact
 * map is
 *     Phi = sum_k M^k / k!,   Gamma_0 = H sum_k M^k e2 (k + 1) / (k + 2)!,   Gamma_1 = H sum_k M^k e2 / (k + 2)!
 * (x(H) = Phi x(0) + Gamma_0 f0 + Gamma_1 f1, from integrating e^(A s) against the linear
 * forcing); its terms fall like (w H)^k / k!, so BB_SERIES_TERMS of them reach round-off. */
#define BB_SERIES_TERMS 8
static void series_response(double w, double z, double H, double *a11, double *a12, double *a21, double *a22,
                            double *g0q, double *g0v, double *g1q, double *g1v)
{
    const double m[2][2] = {{0.0, H}, {-w * w * H, -2.0 * z * w * H}};
    double P[2][2] = {{1.0, 0.0}, {0.0, 1.0}}; /* M^k */
    double kfact = 1.0;                         /* k! */
    *a11 = *a12 = *a21 = *a22 = *g0q = *g0v = *g1q = *g1v = 0.0;
    for (int k = 0; k < BB_SERIES_TERMS; k++) {
        const double f2 = kfact * (k + 1) * (k + 2); /* (k + 2)! */
        *a11 += P[0][0] / kfact;
        *a12 += P[0][1] / kfact;
        *a21 += P[1][0] / kfact;
        *a22 += P[1][1] / kfact;
        *g0q += H * P[0][1] * (k + 1) / f2;
        *g0v += H * P[1][1] * (k + 1) / f2;
        *g1q += H * P[0][1] / f2;
        *g1v += H * P[1][1] / f2;
        const double P00 = P[0][0] * m[0][0] + P[0][1] * m[1][0], P01 = P[0][0] * m[0][1] + P[0][1] * m[1][1];
        const double P10 = P[1][0] * m[0][0] + P[1][1] * m[1][0], P11 = P[1][0] * m[0][1] + P[1][1] * m[1][1];
        P[0][0] = P00; P[0][1] = P01; P[1][0] = P10; P[1][1] = P11;
        kfact *= k + 1;
    }
}

void bb_set_step(bb_beam *b, double H)
{
    /* the map (q0, v0, f0, f1) -> (q, v) is linear: its coefficients are the responses to unit
     * values of each argument */
    for (int k = 0; k < b->n; k++) {
        const double w = b->omega[k], z = b->zeta;
        if (w * H < BB_SERIES_BELOW) {
            series_response(w, z, H, &b->a11[k], &b->a12[k], &b->a21[k], &b->a22[k], &b->g0q[k], &b->g0v[k],
                            &b->g1q[k], &b->g1v[k]);
            continue;
        }
        exact_response(w, z, H, 1.0, 0.0, 0.0, 0.0, &b->a11[k], &b->a21[k]);
        exact_response(w, z, H, 0.0, 1.0, 0.0, 0.0, &b->a12[k], &b->a22[k]);
        exact_response(w, z, H, 0.0, 0.0, 1.0, 0.0, &b->g0q[k], &b->g0v[k]);
        exact_response(w, z, H, 0.0, 0.0, 0.0, 1.0, &b->g1q[k], &b->g1v[k]);
    }
    b->H = H;
}

/* sin(n t) and cos(n t) for n = 1..N by the angle-addition recurrence (one sin/cos per call). */
static void harmonics(double t, int N, double *sn, double *cn)
{
    double s1, c1;
    pm_sincos(t, &s1, &c1);
    double s = s1, c = c1;
    for (int k = 0; k < N; k++) {
        sn[k] = s;
        if (cn) cn[k] = c;
        const double s_next = s * c1 + c * s1;
        c = c * c1 - s * s1;
        s = s_next;
    }
}

int bb_shapes(const bb_beam *b, double x, double *sn, double *cn)
{
    if (!bb_on_span(b, x)) return 0; /* off the span: no load, no motion */
    harmonics(M_PI * x / b->L, b->n, sn, cn);
    return 1;
}

void bb_modal_forcing_add(const bb_beam *b, double F, const double *sn, double *f)
{
    const double scale = 2.0 / (b->m * b->L);
    for (int k = 0; k < b->n; k++) f[k] += scale * F * sn[k];
}

void bb_modal_forcing(const bb_beam *b, int nloads, const double *x, const double *F, double *f)
{
    double sn[BB_MAX_MODES];
    for (int k = 0; k < b->n; k++) f[k] = 0.0;
    for (int j = 0; j < nloads; j++)
        if (F[j] != 0.0 && bb_shapes(b, x[j], sn, NULL)) bb_modal_forcing_add(b, F[j], sn, f);
}

void bb_set_accelerations(bb_beam *b, const double *f)
{
    for (int k = 0; k < b->n; k++) {
        const double w = b->omega[k];
        b->qdd[k] = f[k] - 2.0 * b->zeta * w * b->qd[k] - w * w * b->q[k];
    }
}

void bb_step(bb_beam *b, const double *f0, const double *f1)
{
    for (int k = 0; k < b->n; k++) {
        const double q = b->q[k], v = b->qd[k];
        b->q[k] = b->a11[k] * q + b->a12[k] * v + b->g0q[k] * f0[k] + b->g1q[k] * f1[k];
        b->qd[k] = b->a21[k] * q + b->a22[k] * v + b->g0v[k] * f0[k] + b->g1v[k] * f1[k];
    }
    bb_set_accelerations(b, f1);
}

void bb_moving_point_at(const bb_beam *b, const double *sn, const double *cn, double v, double *w, double *wdot,
                        double *wddot)
{
    *w = 0.0;
    *wdot = 0.0;
    if (wddot) *wddot = 0.0;
    if (!sn) return;
    for (int k = 0; k < b->n; k++) {
        const double kn = (k + 1) * M_PI / b->L;
        *w += b->q[k] * sn[k];
        *wdot += b->qd[k] * sn[k] + v * b->q[k] * kn * cn[k]; /* w_t + v w_x */
    }
    if (!wddot) return;
    double a = 0.0;
    for (int k = 0; k < b->n; k++) { /* w_tt + 2 v w_xt + v^2 w_xx, with w_xx = -k_n^2 w_n */
        const double kn = (k + 1) * M_PI / b->L;
        a += (b->qdd[k] - v * v * kn * kn * b->q[k]) * sn[k] + 2.0 * v * kn * b->qd[k] * cn[k];
    }
    *wddot = a;
}

void bb_moving_point(const bb_beam *b, double x, double v, double *w, double *wdot, double *wddot)
{
    double sn[BB_MAX_MODES], cn[BB_MAX_MODES];
    const int on = bb_shapes(b, x, sn, cn);
    bb_moving_point_at(b, on ? sn : NULL, cn, v, w, wdot, wddot);
}

void bb_point_at(const bb_beam *b, const double *sn, double *w, double *wdd)
{
    *w = 0.0;
    *wdd = 0.0;
    if (!sn) return;
    for (int k = 0; k < b->n; k++) {
        *w += b->q[k] * sn[k];
        *wdd += b->qdd[k] * sn[k];
    }
}

void bb_point(const bb_beam *b, double x, double *w, double *wdd)
{
    double sn[BB_MAX_MODES];
    const int on = bb_shapes(b, x, sn, NULL);
    bb_point_at(b, on ? sn : NULL, w, wdd);
}

void bb_modal_forcing_rate(const bb_beam *b, int nloads, const double *x, const double *F, const double *Fdot,
                           double v, double *fdot)
{
    double sn[BB_MAX_MODES], cn[BB_MAX_MODES];
    const double scale = 2.0 / (b->m * b->L);
    for (int k = 0; k < b->n; k++) fdot[k] = 0.0;
    for (int j = 0; j < nloads; j++) {
        if (!(x[j] >= 0.0 && x[j] <= b->L)) continue;
        harmonics(M_PI * x[j] / b->L, b->n, sn, cn);
        for (int k = 0; k < b->n; k++)
            fdot[k] += scale * (Fdot[j] * sn[k] + F[j] * v * ((k + 1) * M_PI / b->L) * cn[k]);
    }
}

double bb_moving_point_jerk(const bb_beam *b, const double *fdot, double x, double v)
{
    double sn[BB_MAX_MODES], cn[BB_MAX_MODES], j = 0.0;
    if (!(x >= 0.0 && x <= b->L)) return 0.0;
    harmonics(M_PI * x / b->L, b->n, sn, cn);
    for (int k = 0; k < b->n; k++) {
        const double kn = (k + 1) * M_PI / b->L, w = b->omega[k];
        const double qddd = fdot[k] - 2.0 * b->zeta * w * b->qdd[k] - w * w * b->qd[k];
        j += (qddd - 3.0 * v * v * kn * kn * b->qd[k]) * sn[k] + (3.0 * v * kn * b->qdd[k] - v * v * v * kn * kn * kn * b->q[k]) * cn[k];
    }
    return j;
}

int bb_bounded(const bb_beam *b, double v)
{
    double w = 0.0, wdot = 0.0, wdd = 0.0;
    for (int k = 0; k < b->n; k++) {
        const double kn = (k + 1) * M_PI / b->L;
        w += fabs(b->q[k]);
        wdot += fabs(b->qd[k]) + fabs(v * b->q[k] * kn);
        wdd += fabs(b->qdd[k]) + fabs(2.0 * v * kn * b->qd[k]) + fabs(v * v * kn * kn * b->q[k]);
    }
    return isfinite(w) && isfinite(wdot) && isfinite(wdd);
}
