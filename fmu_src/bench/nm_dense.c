/* The stepper as first committed (9fa7d1c), before its optimisation (README.md, "Performance"):
 * dense 23 x 23 products for the right-hand side every step. Kept only as the benchmark's in-process baseline
 * (bench_stepper.c), so that "how much faster" is measured on the same machine, same run. */
#include "nm_dense.h"

#include <math.h>
#include <string.h>

int nmd_init(nmd_stepper *s, int n, int nf, const double *Bdiag, const double *C, const double *K,
            const int *dep, int ndep)
{
    memset(s, 0, sizeof *s);
    if (n < 1 || n > NM_MAX_N || nf < 0 || nf > NM_MAX_F || nf > n || ndep < 0 || ndep > n)
        return NM_ESINGULAR;
    for (int k = 0; k < ndep; k++)
        if (dep[k] < 0 || dep[k] >= n) return NM_ESINGULAR;
    s->n = n; s->nf = nf; s->ndep = ndep;
    memcpy(s->dep, dep, sizeof(int) * (size_t)ndep);
    memcpy(s->Bd, Bdiag, sizeof(double) * (size_t)n);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            s->C[i * n + j] = C[i * n + j];
            s->K[i * n + j] = K[i * n + j];
        }
    return 0;
}

int nmd_set_step(nmd_stepper *s, double h)
{
    const int n = s->n;
    double L[NM_MAX_N * NM_MAX_N];
    if (!(h > 0.0) || !isfinite(h)) return NM_ESINGULAR;
    /* K* = 4/h^2 B + 2/h C + K, symmetric positive definite for B > 0 and C, K >= 0:
     * Cholesky, then the inverse column by column. */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            L[i * n + j] = s->K[i * n + j] + 2.0 / h * s->C[i * n + j] + (i == j ? 4.0 / (h * h) * s->Bd[i] : 0.0);
    for (int j = 0; j < n; j++) {
        double d = L[j * n + j];
        for (int k = 0; k < j; k++) d -= L[j * n + k] * L[j * n + k];
        if (!(d > 0.0) || !isfinite(d)) return NM_ESINGULAR;
        d = sqrt(d);
        L[j * n + j] = d;
        for (int i = j + 1; i < n; i++) {
            double x = L[i * n + j];
            for (int k = 0; k < j; k++) x -= L[i * n + k] * L[j * n + k];
            L[i * n + j] = x / d;
        }
    }
    for (int c = 0; c < n; c++) {
        double y[NM_MAX_N];
        for (int i = 0; i < n; i++) { /* L y = e_c */
            double x = (i == c) ? 1.0 : 0.0;
            for (int k = 0; k < i; k++) x -= L[i * n + k] * y[k];
            y[i] = x / L[i * n + i];
        }
        for (int i = n - 1; i >= 0; i--) { /* L^T x = y */
            double x = y[i];
            for (int k = i + 1; k < n; k++) x -= L[k * n + i] * y[k];
            y[i] = x / L[i * n + i];
        }
        for (int i = 0; i < n; i++) s->Kinv[i * n + c] = y[i];
    }
    s->h = h;
    return 0;
}

int nmd_start(nmd_stepper *s, const double *q0, const double *qd0, nm_force_fn force, void *ctx)
{
    const int n = s->n;
    double F[NM_MAX_F] = {0};
    memcpy(s->q, q0, sizeof(double) * (size_t)n);
    memcpy(s->qd, qd0, sizeof(double) * (size_t)n);
    if (s->nf > 0 && force(ctx, s->q, s->qd, F) != 0) return NM_EFORCE;
    for (int i = 0; i < n; i++) { /* q''(0) = B^-1 (F - C q' - K q), eq. (26) */
        double r = i < s->nf ? F[i] : 0.0;
        for (int j = 0; j < n; j++) r -= s->C[i * n + j] * qd0[j] + s->K[i * n + j] * q0[j];
        s->qdd[i] = r / s->Bd[i];
        if (!isfinite(s->qdd[i]) || !isfinite(q0[i]) || !isfinite(qd0[i])) return NM_ENONFINITE;
    }
    memcpy(s->F, F, sizeof F);
    memcpy(s->F_prev, F, sizeof F); /* no history yet: constant prediction for step 1 */
    s->iterations = 0;
    s->steps = s->iterations_total = 0.0;
    return 0;
}

int nmd_step(nmd_stepper *s, nm_force_fn force, void *ctx, double eps, int maxit)
{
    const int n = s->n, nf = s->nf;
    const double h = s->h, four_over_h2 = 4.0 / (h * h), two_over_h = 2.0 / h, four_over_h = 4.0 / h;
    double rhs[NM_MAX_N], base[NM_MAX_N], qn[NM_MAX_N], qdn[NM_MAX_N];
    double F[NM_MAX_F], Fn[NM_MAX_F];

    /* K* q_{n+1} = F_{n+1} + B(four_over_h2 q + four_over_h q' + q'') + C(two_over_h q + q'): the F-free part once */
    for (int i = 0; i < n; i++) {
        double r = s->Bd[i] * (four_over_h2 * s->q[i] + four_over_h * s->qd[i] + s->qdd[i]);
        const double *Ci = s->C + i * n;
        for (int j = 0; j < n; j++) r += Ci[j] * (two_over_h * s->q[j] + s->qd[j]);
        rhs[i] = r;
    }
    for (int i = 0; i < n; i++) {
        const double *Ki = s->Kinv + i * n;
        double x = 0.0;
        for (int j = 0; j < n; j++) x += Ki[j] * rhs[j];
        base[i] = x;
    }
    for (int k = 0; k < nf; k++) F[k] = 2.0 * s->F[k] - s->F_prev[k]; /* linear prediction */
    memcpy(qn, s->q, sizeof(double) * (size_t)n);
    memcpy(qdn, s->qd, sizeof(double) * (size_t)n);

    int it = 0, converged = nf == 0;
    while (!converged) {
        if (it >= maxit) return NM_ENOCONV;
        it++;
        for (int d = 0; d < s->ndep; d++) { /* only what F reads */
            const int i = s->dep[d];
            const double *Ki = s->Kinv + i * n;
            double x = base[i];
            for (int k = 0; k < nf; k++) x += Ki[k] * F[k];
            qn[i] = x;
            qdn[i] = two_over_h * (x - s->q[i]) - s->qd[i];
        }
        if (force(ctx, qn, qdn, Fn) != 0) return NM_EFORCE;
        double diff = 0.0;
        for (int k = 0; k < nf; k++) {
            const double dk = fabs(Fn[k] - F[k]);
            diff = dk > diff ? dk : diff;
            if (!isfinite(Fn[k])) return NM_ENONFINITE;
            F[k] = Fn[k];
        }
        converged = diff < eps;
    }
    /* commit: full state with the converged F */
    double qddn[NM_MAX_N];
    for (int i = 0; i < n; i++) {
        const double *Ki = s->Kinv + i * n;
        double x = base[i];
        for (int k = 0; k < nf; k++) x += Ki[k] * F[k];
        const double dq = x - s->q[i];
        qn[i] = x;
        qdn[i] = two_over_h * dq - s->qd[i];
        qddn[i] = four_over_h2 * dq - four_over_h * s->qd[i] - s->qdd[i];
        if (!isfinite(x) || !isfinite(qdn[i]) || !isfinite(qddn[i])) return NM_ENONFINITE;
    }
    memcpy(s->q, qn, sizeof(double) * (size_t)n);
    memcpy(s->qd, qdn, sizeof(double) * (size_t)n);
    memcpy(s->qdd, qddn, sizeof(double) * (size_t)n);
    memcpy(s->F_prev, s->F, sizeof s->F);
    memcpy(s->F, F, sizeof F);
    s->iterations = it;
    s->steps += 1.0;
    s->iterations_total += it;
    return it;
}
