/* Physics of the 23-DOF vehicle: matrices of eqs. (11)-(14), (25) and forces of eqs. (3)-(9),
 * (15)-(18), with the gaps closed as docs/model.md prescribes. No FMI in here. */
#include "rv_physics.h"

#include <math.h>
#include <string.h>

#define N RV_NDOF
/* 1-based coordinate index of the paper -> 0-based column */
#define Q(i) ((i) - 1)

/* Truck T (1 or 2) coordinate offsets: lateral, vertical, roll, pitch, yaw. */
static int truck_base(int T) { return T == 1 ? Q(9) : Q(14); }

void rv_build_As(const rv_params *p, double As[RV_NS * N])
{
    const double a = p->a, f = p->f, bf = p->b_f, bv = p->b_v;
    memset(As, 0, sizeof(double) * RV_NS * N);
#define S(row, col, val) As[((row) - 1) * N + Q(col)] += (val)
    /* rows 1-4: vertical, eq. (13); side +y uses -f on the truck roll, +f on the body roll */
    for (int side = 0; side < 2; side++) {
        const double sg = side == 0 ? 1.0 : -1.0;
        S(1 + side, 10, -1.0); S(1 + side, 11, -sg * f);
        S(1 + side, 20, 1.0);  S(1 + side, 21, sg * f); S(1 + side, 22, -a);
        S(3 + side, 15, -1.0); S(3 + side, 16, -sg * f);
        S(3 + side, 20, 1.0);  S(3 + side, 21, sg * f); S(3 + side, 22, a);
    }
    /* rows 5-8: lateral; the opposite-side element is the negated row */
    for (int side = 0; side < 2; side++) {
        const double sg = side == 0 ? 1.0 : -1.0;
        S(5 + side, 9, sg);  S(5 + side, 11, sg * bf);
        S(5 + side, 19, -sg); S(5 + side, 21, sg * bv); S(5 + side, 23, -sg * a);
        S(7 + side, 14, sg); S(7 + side, 16, sg * bf);
        S(7 + side, 19, -sg); S(7 + side, 21, sg * bv); S(7 + side, 23, sg * a);
    }
    /* rows 9-10: yaw */
    S(9, 13, -1.0); S(9, 23, 1.0);
    S(10, 18, -1.0); S(10, 23, 1.0);
#undef S
}

void rv_build_Ap(const rv_params *p, double Ap[RV_NP * N])
{
    memset(Ap, 0, sizeof(double) * RV_NP * N);
    for (int j = 1; j <= RV_NW; j++) {
        const int T = j <= 2 ? 1 : 2, t0 = truck_base(T);
        const int yT = t0, zT = t0 + 1, rollT = t0 + 2, pitchT = t0 + 3, yawT = t0 + 4;
        const double xj = (j % 2 == 1) ? p->c : -p->c; /* odd wheelset leads */
        const int u = Q(2 * j - 1), phi = Q(2 * j);
        for (int side = 0; side < 2; side++) { /* vertical rows 2j-1 (+y), 2j (-y) */
            double *row = Ap + (2 * j - 2 + side) * N;
            const double sg = side == 0 ? 1.0 : -1.0;
            row[zT] += 1.0;
            row[rollT] += sg * p->e;
            row[pitchT] += -xj;
        }
        double *lat = Ap + (8 + 2 * j - 2) * N, *opp = lat + N; /* rows 8+2j-1, 8+2j */
        lat[u] += 1.0; lat[yT] += -1.0; lat[rollT] += p->h_f; lat[yawT] += -xj;
        for (int k = 0; k < N; k++) opp[k] = -lat[k];
        double *yaw = Ap + (16 + j - 1) * N; /* row 16+j */
        yaw[phi] += -1.0;
        yaw[yawT] += 1.0;
    }
}

/* M += A^T diag(k) A for A of `rows` x N. */
static void add_congruence(double *M, const double *A, const double *k, int rows)
{
    for (int e = 0; e < rows; e++) {
        const double *ar = A + e * N;
        for (int i = 0; i < N; i++) {
            if (ar[i] == 0.0) continue;
            const double ki = k[e] * ar[i];
            for (int j = 0; j < N; j++) M[i * N + j] += ki * ar[j];
        }
    }
}

void rv_model_init(rv_model *m, const rv_params *p)
{
    double Ap[RV_NP * N], As[RV_NS * N];
    double kp[RV_NP], cp[RV_NP], ks[RV_NS], cs[RV_NS];
    memset(m, 0, sizeof *m);
    /* B, docs/model.md (replaces eq. 11) */
    for (int j = 0; j < RV_NW; j++) { m->Bdiag[2 * j] = p->M_w; m->Bdiag[2 * j + 1] = p->J_wz; }
    for (int T = 1; T <= 2; T++) {
        const int t0 = truck_base(T);
        m->Bdiag[t0] = p->M_f; m->Bdiag[t0 + 1] = p->M_f;
        m->Bdiag[t0 + 2] = p->J_fx; m->Bdiag[t0 + 3] = p->J_fy; m->Bdiag[t0 + 4] = p->J_fz;
    }
    m->Bdiag[Q(19)] = p->M_b; m->Bdiag[Q(20)] = p->M_b;
    m->Bdiag[Q(21)] = p->J_bx; m->Bdiag[Q(22)] = p->J_by; m->Bdiag[Q(23)] = p->J_bz;

    /* element stiffness/damping diagonals {k_p}, {c_p}, {k_s}, {c_s} */
    for (int e = 0; e < RV_NP; e++) {
        kp[e] = e < 8 ? p->k_1v : e < 16 ? p->k_1h : p->k_1phi;
        cp[e] = e < 8 ? p->c_1v : e < 16 ? p->c_1h : p->c_1phi;
    }
    for (int e = 0; e < RV_NS; e++) {
        ks[e] = e < 4 ? p->k_2v : e < 8 ? p->k_2h : p->k_2phi;
        cs[e] = e < 4 ? p->c_2v : e < 8 ? p->c_2h : p->c_2phi;
    }
    rv_build_Ap(p, Ap);
    rv_build_As(p, As);
    /* eq. (25) */
    add_congruence(m->K, Ap, kp, RV_NP);
    add_congruence(m->K, As, ks, RV_NS);
    add_congruence(m->C, Ap, cp, RV_NP);
    add_congruence(m->C, As, cs, RV_NS);

    m->G_s = 0.5 * (0.25 * p->M_b + 0.5 * p->M_f + p->M_w) * p->g;       /* eq. (15) */
    const double c0 = sqrt((2.0 * p->r + p->a_0) * p->a_0);               /* eq. (8) */
    m->k0 = p->eta * p->G * c0 * p->h_0 / p->a_0;                         /* eq. (7) */
    m->A_f = c0 * p->h_0;

    for (int j = 0; j < RV_NW; j++) { /* A_p rows 2j-1 + 2j: the truck coordinates they read */
        const int t0 = truck_base(j < 2 ? 1 : 2);
        rv_row_pair *w = &m->Ap_vert_pair[j];
        w->n = 0;
        for (int k = t0 + 1; k <= t0 + 3; k++) { /* vertical, roll, pitch */
            const double v = Ap[(2 * j) * N + k] + Ap[(2 * j + 1) * N + k];
            if (v != 0.0) { w->col[w->n] = k; w->val[w->n] = v; w->n++; }
        }
    }
    for (int row = 0; row < 2 * RV_NW; row++) { /* keep the non-zeros of A_p rows 1-8 */
        rv_sparse_row *s = &m->Ap_vert[row];
        s->n = 0;
        for (int k = 0; k < N; k++)
            if (Ap[row * N + k] != 0.0) { s->col[s->n] = k; s->val[s->n] = Ap[row * N + k]; s->n++; }
    }
}

int rv_force_dependencies(const rv_model *m, int dep[N])
{
    int used[N] = {0}, n = 0;
    for (int k = 0; k < RV_NF; k++) used[k] = 1;
    for (int j = 0; j < RV_NW; j++)
        for (int k = 0; k < m->Ap_vert_pair[j].n; k++) used[m->Ap_vert_pair[j].col[k]] = 1;
    for (int k = 0; k < N; k++)
        if (used[k]) dep[n++] = k;
    return n;
}

int rv_model_valid(const rv_model *m)
{
    for (int row = 0; row < 2 * RV_NW; row++) {
        if (m->Ap_vert[row].n < 0 || m->Ap_vert[row].n > N) return 0;
        for (int k = 0; k < m->Ap_vert[row].n; k++)
            if (m->Ap_vert[row].col[k] < 0 || m->Ap_vert[row].col[k] >= N) return 0;
    }
    for (int j = 0; j < RV_NW; j++) {
        if (m->Ap_vert_pair[j].n < 0 || m->Ap_vert_pair[j].n > RV_PAIR_NNZ) return 0;
        for (int k = 0; k < m->Ap_vert_pair[j].n; k++)
            if (m->Ap_vert_pair[j].col[k] < 0 || m->Ap_vert_pair[j].col[k] >= N) return 0;
    }
    return 1;
}

/* The lever weights of eq. (16): wheel 1 takes w[0] of spring 2j-1's force and w[1] of 2j's. */
static void lever_weights(double b, double e, double w[2])
{
    const double wa = (b + e) / (2.0 * b), wb = (b - e) / (2.0 * b);
    w[0] = wa;
    w[1] = wb;
}

static double sparse_dot(const rv_sparse_row *s, const double *x)
{
    double acc = 0.0;
    for (int k = 0; k < s->n; k++) acc += s->val[k] * x[s->col[k]];
    return acc;
}

/* sparse_dot of one row with x and with y in one pass over its non-zeros (each sum in the same
 * order as sparse_dot's, so the same to the bit); the safety check after every step needs both */
static inline void sparse_dot2(const rv_sparse_row *s, const double *x, const double *y, double *sx, double *sy)
{
    double ax = 0.0, ay = 0.0;
    if (s->n == 3) { /* the rows of eq. (16) with e, c != 0: truck bounce, roll, pitch; the loop unrolled */
        const int c0 = s->col[0], c1 = s->col[1], c2 = s->col[2];
        const double v0 = s->val[0], v1 = s->val[1], v2 = s->val[2];
        ax = ((ax + v0 * x[c0]) + v1 * x[c1]) + v2 * x[c2];
        ay = ((ay + v0 * y[c0]) + v1 * y[c1]) + v2 * y[c2];
        *sx = ax;
        *sy = ay;
        return;
    }
    for (int k = 0; k < s->n; k++) {
        const int c = s->col[k];
        ax += s->val[k] * x[c];
        ay += s->val[k] * y[c];
    }
    *sx = ax;
    *sy = ay;
}

double rv_flange_series(double k0, double k_r, double c_r, double h, double w_n, double f_n, double delta,
                        double *w, double *f)
{
    double wn, P;
    if (c_r == 0.0) { /* static series springs: k0 (delta - w) = k_r w */
        wn = delta > 0.0 ? k0 * delta / (k0 + k_r) : 0.0;
        P = delta > 0.0 ? k0 * (delta - wn) : 0.0;
        if (f) *f = 0.0;
    } else if (h == 0.0) { /* at the committed instant the damper holds the rail where it is */
        wn = w_n;
        P = delta > wn ? k0 * (delta - wn) : 0.0;
        if (f) *f = f_n;
    } else {
        /* trapezoidal rule: alpha (w - w_n) = f_n + P - k_r w, alpha = 2 c_r / h */
        const double alpha = 2.0 * c_r / h;
        const double wc = (alpha * w_n + f_n + k0 * delta) / (alpha + k0 + k_r); /* flange touching */
        if (wc < delta) {
            wn = wc;
            P = k0 * (delta - wc);
        } else { /* free: the rail relaxes on its own */
            wn = (alpha * w_n + f_n) / (alpha + k_r);
            P = 0.0;
        }
        if (f) *f = alpha * (wn - w_n) - f_n;
    }
    if (w) *w = wn;
    return P;
}

/* Flange forces P_h1, P_h2 >= 0 of eq. (9) at the relative position u, rigid or compliant rail;
 * the outward rail deflections go to w[2]. */
static inline void flange_forces(const rv_model *m, const rv_params *p, const rv_rail_lat *lat, double h, double u,
                          double Ph[2], double w[2])
{
    const double d = p->d, k0 = m->k0;
    if (p->k_r == 0.0) { /* eq. (9) as the paper has it */
        Ph[0] = u > d ? k0 * (u - d) : 0.0;
        Ph[1] = u < -d ? -k0 * (u + d) : 0.0;
        w[0] = w[1] = 0.0;
        return;
    }
    const double delta[2] = {u - d, -u - d}; /* penetration of wheel 1 (+y) and wheel 2 (-y) */
    for (int i = 0; i < 2; i++)
        Ph[i] = rv_flange_series(k0, p->k_r, p->c_r, h, lat ? lat->w[i] : 0.0, lat ? lat->f[i] : 0.0, delta[i],
                                 &w[i], NULL);
}

/* Wheel loads P_1, P_2 of wheelset j, eq. (16) with its lever rule, less half the inertia of the
 * wheelset riding on the rail (its centre is midway between its wheels). */
static inline void wheel_loads(const rv_model *m, const rv_params *p, int j, const double q[N], const double qd[N],
                        const rv_rail *rl, const double lever[2], double P[2])
{
    const double k1 = p->k_1v, c1 = p->c_1v, Gs = m->G_s;
    const double wa = lever[0], wb = lever[1];
    double s1, sd1, s2, sd2;
    sparse_dot2(&m->Ap_vert[2 * j], q, qd, &s1, &sd1);
    sparse_dot2(&m->Ap_vert[2 * j + 1], q, qd, &s2, &sd2);
    const double R1 = k1 * (s1 - rl->z) + c1 * (sd1 - rl->vz);
    const double R2 = k1 * (s2 - rl->z) + c1 * (sd2 - rl->vz);
    const double inertia = 0.5 * p->M_w * rl->az;
    P[0] = Gs + wa * R1 + wb * R2 - inertia;
    P[1] = Gs + wb * R1 + wa * R2 - inertia;
}

void rv_wheel_rail(const rv_model *m, const rv_params *p, const double q[N], const double qd[N],
                   const rv_rail rail[RV_NW], const rv_rail_lat lat[RV_NW], double h, double F[RV_NF],
                   rv_contact out[RV_NW])
{
    /* local copies: F and out may alias p and m as far as C knows, so the compiler would reload
     * every parameter after each store otherwise (this runs once per force iteration) */
    const double b = p->b, v = p->v, mu = p->mu, d = p->d, lambda = p->lambda;
    const double k1 = p->k_1v, c1 = p->c_1v, Gs = m->G_s, k0 = m->k0, Mw = p->M_w;
    const double vgr = v * p->gamma / p->r;
    const int rigid = p->k_r == 0.0;
    for (int j = 0; j < RV_NW; j++) {
        const rv_rail *rl = &rail[j];
        /* total wheel load P_1 + P_2 = 2 G_s + R_{2j-1} + R_{2j} - M_w az (eqs. 14-16); the
         * rail's vertical motion shortens both springs from below, and the wheelset, riding on
         * the rail, is accelerated with it (docs/model.md, "Rail inputs") */
        const rv_row_pair *w = &m->Ap_vert_pair[j];
        double s = 0.0, sd = 0.0;
        for (int k = 0; k < w->n; k++) {
            s += w->val[k] * q[w->col[k]];
            sd += w->val[k] * qd[w->col[k]];
        }
        const double P = 2.0 * Gs + k1 * (s - 2.0 * rl->z) + c1 * (sd - 2.0 * rl->vz) - Mw * rl->az;

        const double u = q[2 * j] - rl->y, phi = q[2 * j + 1];
        const double vx = vgr * u + b * qd[2 * j + 1];                    /* eq. (17) */
        const double vy = qd[2 * j] - rl->vy - v * phi;
        const double vabs = sqrt(vx * vx + vy * vy);
        const double vn = vabs > lambda ? vabs : lambda;                 /* eq. (6) */
        const double mv = mu / vn; /* friction per newton of wheel load, per m/s of slip */

        double Ph1, Ph2, wr[2] = {0.0, 0.0};
        if (rigid) {
            Ph1 = u > d ? k0 * (u - d) : 0.0;                             /* eq. (9) */
            Ph2 = u < -d ? -k0 * (u + d) : 0.0;
        } else { /* eq. (9) through the rail's series element */
            double Ph[2];
            flange_forces(m, p, lat ? &lat[j] : NULL, h, u, Ph, wr);
            Ph1 = Ph[0];
            Ph2 = Ph[1];
        }

        F[2 * j] = Ph2 - Ph1 - mv * P * vy;                               /* eq. (18) */
        F[2 * j + 1] = -mv * P * vx * b;
        if (out) { /* the individual wheels, eq. (16) with its lever rule */
            double Pw[2], lever[2];
            lever_weights(b, p->e, lever);
            wheel_loads(m, p, j, q, qd, rl, lever, Pw);
            rv_contact *c = &out[j];
            c->P_1 = Pw[0];
            c->P_2 = Pw[1];
            c->P_h1 = Ph1; c->P_h2 = Ph2;
            c->F_x1 = mv * c->P_1 * vx; c->F_x2 = mv * c->P_2 * vx;
            c->F_y1 = mv * c->P_1 * vy; c->F_y2 = mv * c->P_2 * vy;
            c->F_u = F[2 * j]; c->F_phi = F[2 * j + 1];
            c->uy_1 = wr[0]; c->uy_2 = wr[1];
        }
    }
}

void rv_rail_lat_step(const rv_model *m, const rv_params *p, const double q[N], const rv_rail rail[RV_NW], double h,
                      rv_rail_lat lat[RV_NW])
{
    for (int j = 0; j < RV_NW; j++) {
        const double u = q[2 * j] - rail[j].y;
        const double delta[2] = {u - p->d, -u - p->d};
        for (int i = 0; i < 2; i++) {
            double w, f;
            rv_flange_series(m->k0, p->k_r, p->c_r, h, lat[j].w[i], lat[j].f[i], delta[i], &w, &f);
            lat[j].w[i] = w;
            lat[j].f[i] = f;
        }
    }
}

void rv_rail_lat_start(const rv_model *m, const rv_params *p, const double q[N], const rv_rail rail[RV_NW],
                       rv_rail_lat lat[RV_NW])
{
    memset(lat, 0, sizeof(rv_rail_lat) * RV_NW);
    if (p->k_r == 0.0) return;
    for (int j = 0; j < RV_NW; j++) {
        const double u = q[2 * j] - rail[j].y;
        const double delta[2] = {u - p->d, -u - p->d};
        for (int i = 0; i < 2; i++) {
            if (p->c_r == 0.0)
                rv_flange_series(m->k0, p->k_r, 0.0, 0.0, 0.0, 0.0, delta[i], &lat[j].w[i], NULL);
            else
                lat[j].f[i] = delta[i] > 0.0 ? m->k0 * delta[i] : 0.0; /* w = 0: all in the damper */
        }
    }
}

void rv_wheel_safety(const rv_model *m, const rv_params *p, const double q[N], const double qd[N],
                     const rv_rail rail[RV_NW], const rv_rail_lat lat[RV_NW], double P[RV_NW][2], double Ph[RV_NW][2])
{
    double lever[2];
    lever_weights(p->b, p->e, lever);
    for (int j = 0; j < RV_NW; j++) {
        double w[2];
        wheel_loads(m, p, j, q, qd, &rail[j], lever, P[j]);
        flange_forces(m, p, lat ? &lat[j] : NULL, 0.0, q[2 * j] - rail[j].y, Ph[j], w);
    }
}

void rv_contact_rates(const rv_model *m, const rv_params *p, const double q[N], const double qd[N], const double qdd[N],
                      const rv_rail rail[RV_NW], const rv_rail rate[RV_NW], const rv_rail_lat lat[RV_NW],
                      rv_contact out[RV_NW])
{
    double lever[2];
    lever_weights(p->b, p->e, lever);
    const double wa = lever[0], wb = lever[1];
    for (int j = 0; j < RV_NW; j++) {
        const rv_rail *rr = &rate[j];
        /* eq. (14) differentiated: R' = k_1v (A_p q' - z_r') + c_1v (A_p q'' - z_r'') */
        const double R1 = p->k_1v * (sparse_dot(&m->Ap_vert[2 * j], qd) - rr->z) +
                          p->c_1v * (sparse_dot(&m->Ap_vert[2 * j], qdd) - rr->vz);
        const double R2 = p->k_1v * (sparse_dot(&m->Ap_vert[2 * j + 1], qd) - rr->z) +
                          p->c_1v * (sparse_dot(&m->Ap_vert[2 * j + 1], qdd) - rr->vz);
        const double inertia = 0.5 * p->M_w * rr->az;
        const double u = q[2 * j] - rail[j].y, du = qd[2 * j] - rr->y;
        rv_contact *c = &out[j];
        memset(c, 0, sizeof *c);
        c->P_1 = wa * R1 + wb * R2 - inertia;
        c->P_2 = wb * R1 + wa * R2 - inertia;
        if (p->k_r == 0.0) {
            c->P_h1 = u > p->d ? m->k0 * du : 0.0; /* eq. (9) differentiated */
            c->P_h2 = u < -p->d ? -m->k0 * du : 0.0;
        } else { /* through the series element: P_h = k0 (delta - w), delta' = +-du */
            const double delta[2] = {u - p->d, -u - p->d}, ddelta[2] = {du, -du};
            double Ph[2];
            for (int i = 0; i < 2; i++) {
                double w;
                Ph[i] = rv_flange_series(m->k0, p->k_r, p->c_r, 0.0, lat[j].w[i], lat[j].f[i], delta[i], &w, NULL);
                if (Ph[i] > 0.0) /* in contact */
                    Ph[i] = p->c_r == 0.0 ? m->k0 * p->k_r / (m->k0 + p->k_r) * ddelta[i]
                                          : m->k0 * (ddelta[i] - lat[j].f[i] / p->c_r);
            }
            c->P_h1 = Ph[0];
            c->P_h2 = Ph[1];
        }
    }
}

int rv_rail_load(const rv_model *m, const rv_params *p, const rv_rail rail[RV_NW], double P[RV_NDOF])
{
    int any = 0;
    memset(P, 0, sizeof(double) * RV_NDOF);
    for (int j = 0; j < RV_NW; j++) {
        const double R = p->k_1v * rail[j].z + p->c_1v * rail[j].vz; /* per vertical element */
        if (R == 0.0) continue;
        any = 1;
        for (int side = 0; side < 2; side++) {
            const rv_sparse_row *row = &m->Ap_vert[2 * j + side];
            for (int k = 0; k < row->n; k++) P[row->col[k]] += row->val[k] * R;
        }
    }
    return any;
}

void rv_linear_wheel_rail(const rv_model *m, const rv_params *p, double Kw[N * N], double Cw[N * N])
{
    /* Near straight running every wheel is in the smoothed zone of eq. (6) with P = G_s;
     * products of dynamic loads and slips are second order and drop out. */
    const double kf = 2.0 * p->mu * m->G_s / p->lambda; /* both wheels, N s/m */
    memset(Kw, 0, sizeof(double) * N * N);
    memset(Cw, 0, sizeof(double) * N * N);
    for (int j = 0; j < RV_NW; j++) {
        const int u = 2 * j, phi = 2 * j + 1;
        Cw[u * N + u] += kf;                                   /* -(F_y1+F_y2): du/dt term */
        Kw[u * N + phi] += -kf * p->v;                         /*               -v phi term */
        Kw[phi * N + u] += kf * p->b * p->v * p->gamma / p->r; /* -(F_x1+F_x2) b */
        Cw[phi * N + phi] += kf * p->b * p->b;
    }
}
