/* Generate nm_kernel.h: the sparse products of nm_step (newmark.c) written out, straight-line, for
 * the sparsity pattern of the vehicle's matrices.
 *
 * Why: the step is a few hundred multiply-adds in short sparse rows; looping over index arrays
 * costs more than the arithmetic (loads of row bounds and column indices, a branch per row). With
 * the pattern known when the FMU is built, every index becomes a constant. The arithmetic is the
 * same, in the same order, as newmark.c's generic loops, so both give bit-identical results (a test
 * checks it); newmark.c falls back to the loops whenever the matrices do not fit the pattern.
 *
 * The pattern is structural: the union over the model description's start values and a few
 * deterministic perturbations of every parameter, so that an entry that happens to cancel at one
 * parameter set is still in it. A parameter set whose matrices have fewer non-zeros still fits
 * (the kernel multiplies the missing ones as zeros); one with an entry outside the pattern does
 * not, and runs the generic loops.
 *
 * Built and run by the Makefile (compiled with -DNM_NO_KERNEL, so newmark.c does not need the
 * header it is generating):  gen_kernel > nm_kernel.h */
#include "model_vars.h"
#include "newmark.h"
#include "rv_physics.h"

#include <stdio.h>
#include <string.h>

#define N RV_NDOF
#define NSAMPLES 8

/* perturb() walks rv_params as an array: every field is a double listed in RV_PARAM_LIST */
typedef char rv_params_is_doubles_only[sizeof(rv_params) == RV_NPARAMS * sizeof(double) ? 1 : -1];

typedef struct {
    int C[N][N], L[N][N], Lt[N][N]; /* union of the patterns: 1 where some sample has a non-zero */
    int ng, nit, gi[N];             /* flex's rows, which must agree between samples */
} pattern;

static int var_index(const char *name)
{
    for (int k = 0; k < N_VARS; k++)
        if (strcmp(FMU_VARS[k].name, name) == 0) return k;
    return -1;
}

static void mark(int P[N][N], const nm_csr *S)
{
    for (int i = 0; i < N; i++)
        for (int p = S->row[i]; p < S->row[i + 1]; p++) P[i][S->col[p]] = 1;
}

/* Scale every parameter by a factor in [0.75, 1.33] from a fixed linear congruential sequence. */
static void perturb(rv_params *p, unsigned *seed)
{
    double *x = (double *)p;
    for (int k = 0; k < RV_NPARAMS; k++) {
        *seed = *seed * 1103515245u + 12345u;
        x[k] *= 0.75 + 0.58 * (double)((*seed >> 8) & 0xffff) / 65535.0;
    }
}

static int sample(const rv_params *p, double h, pattern *pat, int first)
{
    static rv_model m; /* large: keep it off the stack; this is a one-shot build tool */
    static nm_stepper s;
    int dep[N];
    rv_model_init(&m, p);
    const int ndep = rv_force_dependencies(&m, dep);
    if (nm_init(&s, N, RV_NF, m.Bdiag, m.C, m.K, dep, ndep) != 0 || nm_set_step(&s, h) != 0) return 0;
    mark(pat->C, &s.Cs);
    mark(pat->L, &s.L);
    mark(pat->Lt, &s.Lt);
    if (first) {
        pat->ng = s.ng; pat->nit = s.nit;
        memcpy(pat->gi, s.gi, sizeof pat->gi);
    } else if (s.ng != pat->ng || s.nit != pat->nit || memcmp(s.gi, pat->gi, sizeof(int) * (size_t)s.ng) != 0) {
        fprintf(stderr, "gen_kernel: the rows of flex differ between parameter samples\n");
        return -1;
    }
    return 1;
}

/* Emit row offsets and columns of pattern P, and return the offsets in off[]. */
static void emit_pattern(const char *name, int P[N][N], int off[N + 1])
{
    off[0] = 0;
    for (int i = 0; i < N; i++) {
        off[i + 1] = off[i];
        for (int j = 0; j < N; j++) off[i + 1] += P[i][j];
    }
    printf("static const int nmk_%s_row[NMK_N + 1] = {", name);
    for (int i = 0; i <= N; i++) printf("%s%d", i ? ", " : "", off[i]);
    printf("};\nstatic const int nmk_%s_col[%d] = {", name, off[N] > 0 ? off[N] : 1);
    int first = 1;
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++)
            if (P[i][j]) { printf("%s%d", first ? "" : ", ", j); first = 0; }
    printf("%s};\n", first ? "0" : "");
}

/* The terms of row i of P with values V[off[i]..], as " + V[p] * x[j]" (sign '+' or '-'). */
static void emit_terms(int P[N][N], const int off[N + 1], int i, char sign, const char *V, const char *x)
{
    int p = off[i];
    for (int j = 0; j < N; j++)
        if (P[i][j]) printf(" %c %s[%d] * %s[%d]", sign, V, p++, x, j);
}

int main(void)
{
    static pattern pat;
    rv_params p0, p;
    double val[N_VARS];
    for (int k = 0; k < N_VARS; k++) val[k] = FMU_VARS[k].start;
#define X(name) { const int k = var_index(#name); if (k < 0) { fprintf(stderr, "gen_kernel: no variable %s\n", #name); return 1; } p0.name = val[k]; }
    RV_PARAM_LIST(X)
#undef X
    const double h = val[VR_h];
    unsigned seed = 2004u;
    int used = 0;
    for (int k = 0; k < NSAMPLES; k++) {
        p = p0;
        if (k > 0) perturb(&p, &seed);
        const int rc = sample(&p, h, &pat, used == 0);
        if (rc < 0) return 1;
        used += rc;
    }
    if (used == 0 || pat.nit > NM_MAX_F) { fprintf(stderr, "gen_kernel: no usable parameter sample\n"); return 1; }

    int oC[N + 1], oL[N + 1], oLt[N + 1];
    printf("/* Generated by fmu_src/tools/gen_kernel.c from the start values of modelDescription.xml\n"
           " * (%d parameter samples): do not edit. The sparse products of nm_step for this pattern,\n"
           " * straight-line; included by newmark.c, which checks the pattern before using them. */\n"
           "#ifndef NM_KERNEL_H\n#define NM_KERNEL_H\n\n#include \"newmark.h\"\n\n", used);
    printf("#define NMK_N %d\n#define NMK_NF %d\n#define NMK_NG %d\n#define NMK_NIT %d\n", N, RV_NF, pat.ng, pat.nit);
    emit_pattern("C", pat.C, oC);
    emit_pattern("L", pat.L, oL);
    emit_pattern("Lt", pat.Lt, oLt);
    printf("static const int nmk_gi[NMK_NG] = {");
    for (int r = 0; r < pat.ng; r++) printf("%s%d", r ? ", " : "", pat.gi[r]);
    printf("};\n\n");

    printf("/* base <- (K*)^-1 (base + C w): the right-hand side fused with the forward substitution,\n"
           " * then the back substitution (nm_step's loops, unrolled) */\n"
           "static void nmk_solve(const nm_stepper *s, const double *w, double *base)\n{\n"
           "    const double *Cv = s->Cs.val, *Lv = s->L.val, *Ltv = s->Lt.val, *d = s->Ldinv;\n");
    for (int i = 0; i < N; i++) {
        printf("    base[%d] = (base[%d]", i, i);
        emit_terms(pat.C, oC, i, '+', "Cv", "w");
        emit_terms(pat.L, oL, i, '-', "Lv", "base");
        printf(") * d[%d];\n", i);
    }
    for (int i = N - 1; i >= 0; i--) {
        printf("    base[%d] = (base[%d]", i, i);
        emit_terms(pat.Lt, oLt, i, '-', "Ltv", "base");
        printf(") * d[%d];\n", i);
    }
    printf("}\n\n");

    printf("/* rows of base + flex F: the first NMK_NIT (the force iteration's, with their rates), or all */\n"
           "static void nmk_iterate(const nm_stepper *s, const double *F, const double *base, double two_over_h,\n"
           "                        double *qn, double *qdn)\n{\n    const double *flex = s->flex;\n");
    for (int r = 0; r < pat.nit; r++) {
        const int i = pat.gi[r];
        printf("    qn[%d] = base[%d]", i, i);
        for (int k = 0; k < NM_MAX_F; k++) printf(" + flex[%d] * F[%d]", r * NM_MAX_F + k, k);
        printf(";\n    qdn[%d] = two_over_h * (qn[%d] - s->q[%d]) - s->qd[%d];\n", i, i, i, i);
    }
    printf("}\n\nstatic void nmk_commit(const nm_stepper *s, const double *F, const double *base, double *qn)\n"
           "{\n    const double *flex = s->flex;\n");
    for (int r = 0; r < pat.ng; r++) {
        const int i = pat.gi[r];
        printf("    qn[%d] = base[%d]", i, i);
        for (int k = 0; k < NM_MAX_F; k++) printf(" + flex[%d] * F[%d]", r * NM_MAX_F + k, k);
        printf(";\n");
    }
    printf("}\n\n#endif\n");
    return 0;
}
