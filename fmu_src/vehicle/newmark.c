/* Newmark average-acceleration stepper with an iteration on the interaction forces
 * (the recurrent-iterative algorithm the paper cites as Ref. [5]); see newmark.h. */
#include "newmark.h"

#include <math.h>
#include <string.h>

#ifndef NM_NO_KERNEL
/* generated at build time (fmu_src/tools/gen_kernel.c): this file's sparse loops unrolled for the
 * vehicle's sparsity pattern; used only when the matrices fit that pattern (s->kernel) */
#include "nm_kernel.h"
#endif

/* Keep the non-zeros of row-major n x n `A` (the strictly lower part only if `lower`). */
static void to_csr(nm_csr *S, const double *A, int n, int lower)
{
    int nnz = 0;
    for (int i = 0; i < n; i++) {
        S->row[i] = nnz;
        const int end = lower ? i : n;
        for (int j = 0; j < end; j++)
            if (A[i * n + j] != 0.0) { S->col[nnz] = j; S->val[nnz] = A[i * n + j]; nnz++; }
    }
    S->row[n] = nnz;
}

#ifndef NM_NO_KERNEL
/* 1 if every non-zero of row-major n x n A (strictly lower if part < 0, strictly upper if > 0)
 * lies in the pattern row/col */
static int fits(const double *A, int n, int part, const int *row, const int *col)
{
    for (int i = 0; i < n; i++)
        for (int j = part > 0 ? i + 1 : 0; j < (part < 0 ? i : n); j++) {
            int found = A[i * n + j] == 0.0;
            for (int p = row[i]; p < row[i + 1] && !found; p++) found = col[p] == j;
            if (!found) return 0;
        }
    return 1;
}

/* S <- A on exactly the pattern row/col (zeros included) */
static void to_pattern(nm_csr *S, const double *A, int n, const int *row, const int *col)
{
    for (int i = 0; i <= n; i++) S->row[i] = row[i];
    for (int i = 0; i < n; i++)
        for (int p = row[i]; p < row[i + 1]; p++) {
            S->col[p] = col[p];
            S->val[p] = A[i * n + col[p]];
        }
}

/* 1 if s has the kernel's sizes and rows of flex */
static int kernel_shape(const nm_stepper *s)
{
    if (s->n != NMK_N || s->nf != NMK_NF || s->ng != NMK_NG || s->nit != NMK_NIT) return 0;
    for (int r = 0; r < NMK_NG; r++)
        if (s->gi[r] != nmk_gi[r]) return 0;
    return 1;
}

/* 1 if s's C, L, L^T and flex rows have exactly the generated kernel's pattern */
static int kernel_matches(const nm_stepper *s)
{
    if (!kernel_shape(s)) return 0;
    const nm_csr *S[3] = {&s->Cs, &s->L, &s->Lt};
    const int *row[3] = {nmk_C_row, nmk_L_row, nmk_Lt_row}, *col[3] = {nmk_C_col, nmk_L_col, nmk_Lt_col};
    for (int m = 0; m < 3; m++) {
        for (int i = 0; i <= NMK_N; i++)
            if (S[m]->row[i] != row[m][i]) return 0;
        for (int p = 0; p < row[m][NMK_N]; p++)
            if (S[m]->col[p] != col[m][p]) return 0;
    }
    return 1;
}
#endif

/* y <- (K*)^-1 y with K* = L L^T: forward substitution by rows of L, back substitution by rows
 * of L^T, both touching only the non-zeros. (nm_step fuses the forward pass with its
 * right-hand side; this is for nm_set_step.) */
static void solve(const nm_stepper *s, double *y)
{
    for (int i = 0; i < s->n; i++) {
        double x = y[i];
        for (int p = s->L.row[i]; p < s->L.row[i + 1]; p++) x -= s->L.val[p] * y[s->L.col[p]];
        y[i] = x * s->Ldinv[i];
    }
    for (int i = s->n - 1; i >= 0; i--) {
        double x = y[i];
        for (int p = s->Lt.row[i]; p < s->Lt.row[i + 1]; p++) x -= s->Lt.val[p] * y[s->Lt.col[p]];
        y[i] = x * s->Ldinv[i];
    }
}

int nm_init(nm_stepper *s, int n, int nf, const double *Bdiag, const double *C, const double *K,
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
    memcpy(s->C, C, sizeof(double) * (size_t)(n * n));
    memcpy(s->K, K, sizeof(double) * (size_t)(n * n));
    return 0;
}

/* Factor the matrix of `form` for step size h: K* = 4/h^2 B + 2/h C + K (displacement form) or
 * M* = B + h/2 C + h^2/4 K = (h^2/4) K* (acceleration form) */
static int set_step(nm_stepper *s, double h, int form)
{
    const int n = s->n, nf = s->nf;
    double L[NM_MAX_N * NM_MAX_N] = {0}, flexd[NM_MAX_N * NM_MAX_F] = {0};
    if (!(h > 0.0) || !isfinite(h)) return NM_ESINGULAR;
    /* symmetric positive definite for B > 0 and C, K >= 0: dense Cholesky here (once per step
     * size), kept sparse for the steps. Nothing in s changes until the factorisation has
     * succeeded. */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            L[i * n + j] = form == NM_DISPLACEMENT
                               ? s->K[i * n + j] + 2.0 / h * s->C[i * n + j] + (i == j ? 4.0 / (h * h) * s->Bd[i] : 0.0)
                               : (i == j ? s->Bd[i] : 0.0) + 0.5 * h * s->C[i * n + j] + 0.25 * h * h * s->K[i * n + j];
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
    double Lt[NM_MAX_N * NM_MAX_N] = {0};
    for (int i = 0; i < n; i++) /* L^T, strictly upper part, by rows */
        for (int j = 0; j < n; j++) Lt[i * n + j] = j > i ? L[j * n + i] : 0.0;
    to_csr(&s->Cs, s->C, n, 0);
    to_csr(&s->L, L, n, 1);
    to_csr(&s->Lt, Lt, n, 0);
    for (int i = 0; i < n; i++) s->Ldinv[i] = 1.0 / L[i * n + i];

    /* flex: the columns of (K*)^-1 that F drives (F lives in rows 0..nf-1 only) */
    for (int k = 0; k < nf; k++) {
        double e[NM_MAX_N] = {0};
        e[k] = 1.0;
        solve(s, e);
        for (int i = 0; i < n; i++) flexd[i * NM_MAX_F + k] = e[i];
    }
    /* keep the rows with a non-zero entry: first those F reads (the iteration's), then the rest */
    int is_dep[NM_MAX_N] = {0};
    for (int d = 0; d < s->ndep; d++) is_dep[s->dep[d]] = 1;
    s->ng = 0;
    for (int pass = 1; pass >= 0; pass--) {
        for (int i = 0; i < n; i++) {
            int nz = 0;
            for (int k = 0; k < nf; k++) nz |= flexd[i * NM_MAX_F + k] != 0.0;
            if (!nz || is_dep[i] != pass) continue;
            s->gi[s->ng] = i;
            memcpy(s->flex + s->ng * NM_MAX_F, flexd + i * NM_MAX_F, sizeof(double) * NM_MAX_F);
            s->ng++;
        }
        if (pass == 1) s->nit = s->ng;
    }
    int in_g[NM_MAX_N] = {0};
    for (int r = 0; r < s->ng; r++) in_g[s->gi[r]] = 1;
    s->nfix = 0;
    for (int d = 0; d < s->ndep; d++)
        if (!in_g[s->dep[d]]) s->fix[s->nfix++] = s->dep[d];
    s->kernel = 0;
#ifndef NM_NO_KERNEL
    /* the generated kernel if the matrices fit its pattern (explicit zeros where they have fewer
     * non-zeros), else the loops below on the plain patterns; the kernel is the displacement
     * form's */
    if (form == NM_DISPLACEMENT && kernel_shape(s) && fits(s->C, n, 0, nmk_C_row, nmk_C_col) && fits(L, n, -1, nmk_L_row, nmk_L_col) &&
        fits(Lt, n, 1, nmk_Lt_row, nmk_Lt_col)) {
        to_pattern(&s->Cs, s->C, n, nmk_C_row, nmk_C_col);
        to_pattern(&s->L, L, n, nmk_L_row, nmk_L_col);
        to_pattern(&s->Lt, Lt, n, nmk_Lt_row, nmk_Lt_col);
        s->kernel = 1;
    }
#endif
    s->form = form;
    s->h = h;
    s->four_over_h2 = 4.0 / (h * h);
    s->two_over_h = 2.0 / h;
    s->four_over_h = 4.0 / h;
    return 0;
}

int nm_set_step(nm_stepper *s, double h) { return set_step(s, h, NM_DISPLACEMENT); }

int nm_set_short_step(nm_stepper *s, double h) { return set_step(s, h, NM_ACCELERATION); }

int nm_start(nm_stepper *s, const double *q0, const double *qd0, const double *p, nm_force_fn force,
             void *ctx)
{
    const int n = s->n;
    double F[NM_MAX_F] = {0};
    memcpy(s->q, q0, sizeof(double) * (size_t)n);
    memcpy(s->qd, qd0, sizeof(double) * (size_t)n);
    if (s->nf > 0 && force(ctx, s->q, s->qd, F) != 0) return NM_EFORCE;
    for (int i = 0; i < n; i++) { /* q''(0) = B^-1 (F - C q' - K q), eq. (26) */
        double r = (i < s->nf ? F[i] : 0.0) + (p ? p[i] : 0.0);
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

/* nm_step's body; `kernel` is a constant in each of its two calls, so that each inlined copy
 * compiles to one path only (the generated kernel's, or the loops'), kept small for the
 * instruction cache */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int step(nm_stepper *s, const double *p, nm_force_fn force, void *ctx, double eps, int maxit,
                const int kernel)
{
    const int n = s->n, nf = s->nf;
    const double four_over_h2 = s->four_over_h2, two_over_h = s->two_over_h, four_over_h = s->four_over_h;
    const nm_csr *C = &s->Cs, *L = &s->L, *Lt = &s->Lt;
    /* Every vector is zero beyond n (and F beyond nf, as flex is), so loops over the fixed sizes
     * NM_MAX_N, NM_MAX_F are harmless, and the compiler can unroll and vectorise them. */
    double w[NM_MAX_N], base[NM_MAX_N], qn[NM_MAX_N], qdn[NM_MAX_N], qddn[NM_MAX_N];
    double F[NM_MAX_F] = {0}, Fn[NM_MAX_F] = {0};

    /* K* q_{n+1} = F_{n+1} + p + B(four_over_h2 q + four_over_h q' + q'') + C(two_over_h q + q'): the F-free part once per
     * step. The forward substitution with L runs in the same row loop as the right-hand side,
     * the back substitution with L^T overwrites it in place. */
    for (int i = 0; i < NM_MAX_N; i++) {
        w[i] = two_over_h * s->q[i] + s->qd[i];
        base[i] = s->Bd[i] * (four_over_h2 * s->q[i] + four_over_h * s->qd[i] + s->qdd[i]);
    }
    if (p)
        for (int i = 0; i < n; i++) base[i] += p[i];
#ifndef NM_NO_KERNEL
    if (kernel)
        nmk_solve(s, w, base);
    else
#else
    (void)kernel;
#endif
    {
        for (int i = 0; i < n; i++) {
            double x = base[i];
            for (int p = C->row[i]; p < C->row[i + 1]; p++) x += C->val[p] * w[C->col[p]];
            for (int p = L->row[i]; p < L->row[i + 1]; p++) x -= L->val[p] * base[L->col[p]];
            base[i] = x * s->Ldinv[i];
        }
        for (int i = n - 1; i >= 0; i--) {
            double x = base[i];
            for (int p = Lt->row[i]; p < Lt->row[i + 1]; p++) x -= Lt->val[p] * base[Lt->col[p]];
            base[i] = x * s->Ldinv[i];
        }
    }
    for (int k = 0; k < nf; k++) F[k] = 2.0 * s->F[k] - s->F_prev[k]; /* linear prediction */
    for (int d = 0; d < s->nfix; d++) { /* what F reads but cannot move: F-free values */
        const int i = s->fix[d];
        qn[i] = base[i];
        qdn[i] = two_over_h * (base[i] - s->q[i]) - s->qd[i];
    }

    int it = 0, converged = nf == 0;
    while (!converged) {
        if (it >= maxit) return NM_ENOCONV;
        it++;
#ifndef NM_NO_KERNEL
        if (kernel)
            nmk_iterate(s, F, base, two_over_h, qn, qdn);
        else
#endif
            for (int r = 0; r < s->nit; r++) { /* q = base + flex F where F both reads and moves */
                const int i = s->gi[r];
                const double *g = s->flex + r * NM_MAX_F;
                double x = base[i];
                for (int k = 0; k < NM_MAX_F; k++) x += g[k] * F[k];
                qn[i] = x;
                qdn[i] = two_over_h * (x - s->q[i]) - s->qd[i];
            }
        if (force(ctx, qn, qdn, Fn) != 0) return NM_EFORCE;
        /* max |change| and sum (NaN or Inf anywhere makes it non-finite) in two independent
         * lanes, which the compiler can run as one vector; zeros beyond nf change nothing */
        double diff[2] = {0.0, 0.0}, sum[2] = {0.0, 0.0};
        for (int k = 0; k < NM_MAX_F; k += 2)
            for (int l = 0; l < 2; l++) {
                const double dk = fabs(Fn[k + l] - F[k + l]);
                diff[l] = dk > diff[l] ? dk : diff[l];
                sum[l] += Fn[k + l];
                F[k + l] = Fn[k + l];
            }
        if (!isfinite(sum[0] + sum[1])) return NM_ENONFINITE;
        converged = diff[0] < eps && diff[1] < eps;
    }
    /* commit: the full state with the converged F, into locals first so that a failure
     * leaves s untouched */
    memcpy(qn, base, sizeof qn);
#ifndef NM_NO_KERNEL
    if (kernel)
        nmk_commit(s, F, base, qn);
    else
#endif
        for (int r = 0; r < s->ng; r++) {
            const double *g = s->flex + r * NM_MAX_F;
            double x = base[s->gi[r]];
            for (int k = 0; k < NM_MAX_F; k++) x += g[k] * F[k];
            qn[s->gi[r]] = x;
        }
    for (int i = 0; i < NM_MAX_N; i++) {
        const double dq = qn[i] - s->q[i];
        qdn[i] = two_over_h * dq - s->qd[i];
        qddn[i] = four_over_h2 * dq - four_over_h * s->qd[i] - s->qdd[i];
    }
    double sum[2] = {0.0, 0.0}; /* a non-finite q or q' makes q'' non-finite too (four_over_h2 > two_over_h) */
    for (int i = 0; i < NM_MAX_N; i += 2) {
        sum[0] += qddn[i];
        sum[1] += qddn[i + 1];
    }
    if (!isfinite(sum[0] + sum[1])) return NM_ENONFINITE;
    memcpy(s->q, qn, sizeof qn);
    memcpy(s->qd, qdn, sizeof qdn);
    memcpy(s->qdd, qddn, sizeof qddn);
    memcpy(s->F_prev, s->F, sizeof s->F);
    memcpy(s->F, F, sizeof F);
    s->iterations = it;
    s->steps += 1.0;
    s->iterations_total += it;
    return it;
}

/* The same step in the acceleration form (newmark.h): with the predictors
 *     u = q + h q' + h^2/4 q'',   u' = q' + h/2 q''
 * the equation of motion at t_n + h gives  M* q''_{n+1} = F_{n+1} + p - C u' - K u,  and then
 *     q_{n+1} = u + h^2/4 q''_{n+1},   q'_{n+1} = u' + h/2 q''_{n+1}.
 * flex holds columns of (M*)^-1 here, so the force iteration is the displacement form's with q''
 * in place of q. Generic loops only: short steps are rare. */
static int step_short(nm_stepper *s, const double *p, nm_force_fn force, void *ctx, double eps, int maxit)
{
    const int n = s->n, nf = s->nf;
    const double h = s->h, hh4 = 0.25 * h * h, h2 = 0.5 * h;
    double u[NM_MAX_N], ud[NM_MAX_N], base[NM_MAX_N] = {0}, qn[NM_MAX_N], qdn[NM_MAX_N], qddn[NM_MAX_N];
    double F[NM_MAX_F] = {0}, Fn[NM_MAX_F] = {0};
    for (int i = 0; i < NM_MAX_N; i++) {
        u[i] = s->q[i] + h * s->qd[i] + hh4 * s->qdd[i];
        ud[i] = s->qd[i] + h2 * s->qdd[i];
    }
    for (int i = 0; i < n; i++) { /* base = (M*)^-1 (p - C u' - K u): q''_{n+1} without F */
        double x = p ? p[i] : 0.0;
        for (int j = 0; j < n; j++) x -= s->C[i * n + j] * ud[j] + s->K[i * n + j] * u[j];
        base[i] = x;
    }
    solve(s, base);
    for (int k = 0; k < nf; k++) F[k] = 2.0 * s->F[k] - s->F_prev[k]; /* linear prediction */
    for (int d = 0; d < s->nfix; d++) {
        const int i = s->fix[d];
        qn[i] = u[i] + hh4 * base[i];
        qdn[i] = ud[i] + h2 * base[i];
    }
    int it = 0, converged = nf == 0;
    while (!converged) {
        if (it >= maxit) return NM_ENOCONV;
        it++;
        for (int r = 0; r < s->nit; r++) {
            const int i = s->gi[r];
            double x = base[i];
            for (int k = 0; k < NM_MAX_F; k++) x += s->flex[r * NM_MAX_F + k] * F[k];
            qn[i] = u[i] + hh4 * x;
            qdn[i] = ud[i] + h2 * x;
        }
        if (force(ctx, qn, qdn, Fn) != 0) return NM_EFORCE;
        double diff = 0.0, sum = 0.0;
        for (int k = 0; k < NM_MAX_F; k++) {
            diff = fmax(diff, fabs(Fn[k] - F[k]));
            sum += Fn[k];
            F[k] = Fn[k];
        }
        if (!isfinite(sum)) return NM_ENONFINITE;
        converged = diff < eps;
    }
    memcpy(qddn, base, sizeof qddn);
    for (int r = 0; r < s->ng; r++) {
        double x = base[s->gi[r]];
        for (int k = 0; k < NM_MAX_F; k++) x += s->flex[r * NM_MAX_F + k] * F[k];
        qddn[s->gi[r]] = x;
    }
    double sum = 0.0;
    for (int i = 0; i < NM_MAX_N; i++) {
        qn[i] = u[i] + hh4 * qddn[i];
        qdn[i] = ud[i] + h2 * qddn[i];
        sum += qn[i] + qdn[i] + qddn[i];
    }
    if (!isfinite(sum)) return NM_ENONFINITE;
    memcpy(s->q, qn, sizeof qn);
    memcpy(s->qd, qdn, sizeof qdn);
    memcpy(s->qdd, qddn, sizeof qddn);
    memcpy(s->F_prev, s->F, sizeof s->F);
    memcpy(s->F, F, sizeof F);
    s->iterations = it;
    s->steps += 1.0;
    s->iterations_total += it;
    return it;
}

int nm_step(nm_stepper *s, const double *p, nm_force_fn force, void *ctx, double eps, int maxit)
{
    if (s->form == NM_ACCELERATION) return step_short(s, p, force, ctx, eps, maxit);
    return s->kernel ? step(s, p, force, ctx, eps, maxit, 1) : step(s, p, force, ctx, eps, maxit, 0);
}

/* part: -1 strictly lower, +1 strictly upper, 0 anywhere in the n x n matrix */
static int csr_valid(const nm_csr *S, int n, int part)
{
    if (S->row[0] != 0) return 0;
    for (int i = 0; i < n; i++) {
        if (S->row[i + 1] < S->row[i] || S->row[i + 1] > NM_MAX_NNZ) return 0;
        const int lo = part > 0 ? i + 1 : 0, hi = part < 0 ? i : n;
        for (int p = S->row[i]; p < S->row[i + 1]; p++)
            if (S->col[p] < lo || S->col[p] >= hi) return 0;
    }
    return 1;
}

int nm_valid(const nm_stepper *s)
{
    const int n = s->n;
    if (n < 1 || n > NM_MAX_N || s->nf < 0 || s->nf > NM_MAX_F || s->nf > n) return 0;
    if (s->ndep < 0 || s->ndep > n || s->ng < 0 || s->ng > n || s->nit < 0 || s->nit > s->ng) return 0;
    for (int k = 0; k < s->ndep; k++)
        if (s->dep[k] < 0 || s->dep[k] >= n) return 0;
    for (int r = 0; r < s->ng; r++)
        if (s->gi[r] < 0 || s->gi[r] >= n) return 0;
    if (s->nfix < 0 || s->nfix > s->ndep) return 0;
    for (int d = 0; d < s->nfix; d++)
        if (s->fix[d] < 0 || s->fix[d] >= n) return 0;
    /* the fixed-length loops of nm_step rely on zeros beyond n and nf */
    for (int i = n; i < NM_MAX_N; i++)
        if (s->Bd[i] != 0.0 || s->q[i] != 0.0 || s->qd[i] != 0.0 || s->qdd[i] != 0.0) return 0;
    for (int k = s->nf; k < NM_MAX_F; k++) {
        if (s->F[k] != 0.0 || s->F_prev[k] != 0.0) return 0;
        for (int r = 0; r < s->ng; r++)
            if (s->flex[r * NM_MAX_F + k] != 0.0) return 0;
    }
    if (s->form != NM_DISPLACEMENT && !(s->form == NM_ACCELERATION && s->kernel == 0)) return 0;
#ifndef NM_NO_KERNEL
    if (s->kernel != 0 && !(s->kernel == 1 && kernel_matches(s))) return 0;
#else
    if (s->kernel != 0) return 0;
#endif
    if (!(s->h > 0.0) || s->four_over_h2 != 4.0 / (s->h * s->h) || s->two_over_h != 2.0 / s->h || s->four_over_h != 4.0 / s->h) return 0;
    return csr_valid(&s->Cs, n, 0) && csr_valid(&s->L, n, -1) && csr_valid(&s->Lt, n, 1);
}

/* ---- step-size control (newmark.h) ---- */

static void tri_pack(nm_tri *d, const nm_csr *S, int n)
{
    const int nnz = S->row[n];
    memcpy(d->row, S->row, sizeof(int) * (size_t)(n + 1));
    memcpy(d->col, S->col, sizeof(int) * (size_t)nnz);
    memcpy(d->val, S->val, sizeof(double) * (size_t)nnz);
}

static void tri_unpack(nm_csr *d, const nm_tri *S, int n)
{
    const int nnz = S->row[n];
    memcpy(d->row, S->row, sizeof(int) * (size_t)(n + 1));
    memcpy(d->col, S->col, sizeof(int) * (size_t)nnz);
    memcpy(d->val, S->val, sizeof(double) * (size_t)nnz);
}

static void factor_save(nm_factor *f, const nm_stepper *s)
{
    f->h = s->h; f->four_over_h2 = s->four_over_h2; f->two_over_h = s->two_over_h; f->four_over_h = s->four_over_h;
    f->form = s->form; f->kernel = s->kernel;
    tri_pack(&f->L, &s->L, s->n);
    tri_pack(&f->Lt, &s->Lt, s->n);
    memcpy(f->Ldinv, s->Ldinv, sizeof f->Ldinv);
    f->ng = s->ng; f->nit = s->nit;
    memcpy(f->gi, s->gi, sizeof f->gi);
    memcpy(f->flex, s->flex, sizeof f->flex);
    f->nfix = s->nfix;
    memcpy(f->fix, s->fix, sizeof f->fix);
}

/* the stepper takes f's factorisation: only the non-zeros are copied (a change of step is then
 * cheap), which leaves the stepper as nm_set_step(f->h) would in every entry nm_step reads */
static void factor_load(nm_stepper *s, const nm_factor *f)
{
    const int n = s->n;
    if (f->kernel != s->kernel) { /* C's layout follows the kernel (set_step) */
#ifndef NM_NO_KERNEL
        if (f->kernel) to_pattern(&s->Cs, s->C, n, nmk_C_row, nmk_C_col);
        else
#endif
            to_csr(&s->Cs, s->C, n, 0);
    }
    s->h = f->h; s->four_over_h2 = f->four_over_h2; s->two_over_h = f->two_over_h; s->four_over_h = f->four_over_h;
    s->form = f->form; s->kernel = f->kernel;
    tri_unpack(&s->L, &f->L, n);
    tri_unpack(&s->Lt, &f->Lt, n);
    memcpy(s->Ldinv, f->Ldinv, sizeof s->Ldinv);
    s->ng = f->ng; s->nit = f->nit;
    memcpy(s->gi, f->gi, sizeof s->gi);
    memcpy(s->flex, f->flex, sizeof(double) * (size_t)(f->ng * NM_MAX_F));
    s->nfix = f->nfix;
    memcpy(s->fix, f->fix, sizeof s->fix);
}

int nm_adapt_init(nm_adapt *a, nm_stepper *s, double tol, double hmax, double hmin)
{
    memset(a, 0, sizeof *a);
    if (!(tol > 0.0) || !isfinite(tol) || !(hmax > 0.0) || !isfinite(hmax)) return NM_ESINGULAR;
    int kmax = 0;
    while (kmax < NM_POOL - 1 && ldexp(hmax, -(kmax + 1)) >= hmin) kmax++;
    for (int k = kmax; k >= 0; k--) { /* level 0 last: the stepper is left holding it */
        if (nm_set_step(s, ldexp(hmax, -k)) != 0) return NM_ESINGULAR;
        factor_save(&a->pool[k], s);
    }
    a->tol = tol;
    a->hmax = hmax;
    a->kmax = kmax;
    a->level = 0;
    a->loaded = 0;
    a->tick = 0;
    return 0;
}

/* what a step changes in the stepper: saved before a trial step, put back if it is rejected */
typedef struct {
    double q[NM_MAX_N], qd[NM_MAX_N], qdd[NM_MAX_N], F[NM_MAX_F], F_prev[NM_MAX_F];
    double steps, iterations_total;
    int iterations;
} nm_snapshot;

static void snapshot_take(nm_snapshot *z, const nm_stepper *s)
{
    memcpy(z->q, s->q, sizeof z->q);
    memcpy(z->qd, s->qd, sizeof z->qd);
    memcpy(z->qdd, s->qdd, sizeof z->qdd);
    memcpy(z->F, s->F, sizeof z->F);
    memcpy(z->F_prev, s->F_prev, sizeof z->F_prev);
    z->steps = s->steps;
    z->iterations_total = s->iterations_total;
    z->iterations = s->iterations;
}

static void snapshot_put(nm_stepper *s, const nm_snapshot *z)
{
    memcpy(s->q, z->q, sizeof z->q);
    memcpy(s->qd, z->qd, sizeof z->qd);
    memcpy(s->qdd, z->qdd, sizeof z->qdd);
    memcpy(s->F, z->F, sizeof z->F);
    memcpy(s->F_prev, z->F_prev, sizeof z->F_prev);
    s->steps = z->steps;
    s->iterations_total = z->iterations_total;
    s->iterations = z->iterations;
}

/* the finer level a rejected step of level k asks for: the estimate falls as h^3 (a factor 8
 * per level), so as many levels as that needs, at least one */
static int finer_level(const nm_adapt *a, int k, double ratio)
{
    int dk = 1;
    double fall = 8.0;
    while (k + dk < a->kmax && ratio > fall) { dk++; fall *= 8.0; }
    return k + dk;
}

int nm_adapt_advance(nm_adapt *a, nm_stepper *s, double span, const nm_adapt_io *io, double eps, int maxit,
                     double *done)
{
    const double hg = ldexp(a->hmax, -a->kmax); /* the grid */
    const double x = span / hg;
    long long n = llround(x);
    const int on_grid = n >= 1 && fabs(x - (double)n) <= 1e-9 * x;
    if (!on_grid) n = (long long)floor(x);
    long long done_ticks = 0;
    nm_snapshot z;
    *done = 0.0;
    while (done_ticks < n) {
        int k = a->level;
        long long st = 1LL << (a->kmax - k);
        while (st > n - done_ticks || a->tick % st != 0) { k++; st >>= 1; } /* land, stay aligned */
        if (k != a->loaded) { factor_load(s, &a->pool[k]); a->loaded = k; }
        snapshot_take(&z, s);
        const double *p = io->load(io->ctx, (double)(done_ticks + st) * hg);
        const int rc = nm_step(s, p, io->force, io->ctx, eps, maxit);
        if (rc == NM_EFORCE || (rc < 0 && k == a->kmax)) return rc;
        double est = INFINITY;
        if (rc >= 0) { /* est = h^2/12 max |q''_{n+1} - q''_n| */
            double dmax = 0.0;
            for (int i = 0; i < s->n; i++) { /* not fmax: a libm call per coordinate */
                const double dd = fabs(s->qdd[i] - z.qdd[i]);
                dmax = dd > dmax ? dd : dmax;
            }
            est = s->h * s->h / 12.0 * dmax;
        }
        if (rc < 0 || (est > a->tol && k < a->kmax)) {
            if (rc >= 0) snapshot_put(s, &z); /* a failed step changed nothing */
            a->level = finer_level(a, k, rc < 0 ? 1.0 : est / a->tol); /* no convergence: one level */
            a->rejected += 1.0;
            continue;
        }
        a->tick = (a->tick + st) % (1LL << a->kmax);
        done_ticks += st;
        a->accepted += 1.0;
        a->h_last = s->h;
        *done = (double)done_ticks * hg;
        if (io->accepted) io->accepted(io->ctx, *done);
        if (k == a->level && k > 0 && est <= a->tol / 16.0) a->level = k - 1; /* 8 est <= tol / 2 */
    }
    if (!on_grid) { /* the rest, shorter than the grid: one step of its own, off the grid */
        const double rest = span - (double)n * hg;
        const int rc = rest < 0.5 * hg ? nm_set_short_step(s, rest) : nm_set_step(s, rest);
        if (rc != 0) return NM_ESINGULAR;
        a->loaded = -1;
        const double *p = io->load(io->ctx, span);
        const int rs = nm_step(s, p, io->force, io->ctx, eps, maxit);
        if (rs < 0) { /* back to the grid's factor, so that the state stays consistent */
            factor_load(s, &a->pool[a->level]);
            a->loaded = a->level;
            return rs;
        }
        a->tick = 0; /* the grid's origin moves to the end of span */
        a->accepted += 1.0;
        a->h_last = rest;
        if (io->accepted) io->accepted(io->ctx, span);
    }
    *done = span;
    return 0;
}

int nm_adapt_valid(const nm_adapt *a, const nm_stepper *s)
{
    if (!(a->tol > 0.0) || !isfinite(a->tol) || !(a->hmax > 0.0) || !isfinite(a->hmax)) return 0;
    if (a->kmax < 0 || a->kmax >= NM_POOL || a->level < 0 || a->level > a->kmax) return 0;
    if (a->loaded < -1 || a->loaded > a->kmax || a->tick < 0 || a->tick >= (1LL << a->kmax)) return 0;
    if (a->loaded >= 0 && s->h != a->pool[a->loaded].h) return 0;
    for (int k = 0; k <= a->kmax; k++) {
        const nm_factor *f = &a->pool[k];
        if (f->h != ldexp(a->hmax, -k) || f->form != NM_DISPLACEMENT) return 0;
        if (f->ng < 0 || f->ng > s->n || s->n < 1 || s->n > NM_MAX_N) return 0;
        if (f->L.row[s->n] < 0 || f->L.row[s->n] > NM_TRI_NNZ || f->Lt.row[s->n] < 0 || f->Lt.row[s->n] > NM_TRI_NNZ)
            return 0;
        if (f->kernel != 0 && f->kernel != 1) return 0;
#ifndef NM_NO_KERNEL
        if (f->kernel && s->n != NMK_N) return 0; /* factor_load lays C out on the kernel's rows */
#endif
        nm_stepper t = *s; /* the stepper as it would be with this level: nm_valid checks it all */
        t.ng = 0; /* flex's rows are copied up to ng: bound it first */
        factor_load(&t, f);
        if (!nm_valid(&t)) return 0;
    }
    return 1;
}
