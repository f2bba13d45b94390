/* The 23-DOF rail vehicle of Klasztorny (2004) as specified by docs/model.md.
 *
 * This module knows nothing about FMI: it builds the matrices of eq. (24) and evaluates the
 * wheel-rail forces F(q, dq/dt) of eqs. (3)-(9), (15)-(18). All quantities are SI.
 * Arrays are 0-based: q[0] is the paper's q1. */
#ifndef RV_PHYSICS_H
#define RV_PHYSICS_H

#include <stddef.h>

#define RV_NDOF 23 /* generalised coordinates q1..q23 */
#define RV_NP 20   /* first-stage (primary) elements, rows of A_p */
#define RV_NS 10   /* second-stage (secondary) elements, rows of A_s */
#define RV_NW 4    /* wheelsets */
#define RV_NF 8    /* F is non-zero only in rows 1-8 (u_j, phi_j) */

/* Physical parameters, named after the paper's symbols. Lengths a, c, e, f, b are HALF
 * spacings (docs/model.md); gamma is the tread conicity; G the flange shear modulus. */
typedef struct {
    double M_w, J_wz, M_f, J_fx, J_fy, J_fz, M_b, J_bx, J_by, J_bz;
    double k_1v, c_1v, k_1h, c_1h, k_1phi, c_1phi;
    double k_2v, c_2v, k_2h, c_2h, k_2phi, c_2phi;
    double r, a_0, h_0, eta, G, a, c, e, f, b_v, b_f, h_f, b, gamma, d, mu, g;
    double v;      /* service speed v-bar, m/s */
    double lambda; /* friction smoothing speed of eq. (6), m/s */
    double k_r, c_r; /* lateral rail stiffness (N/m) and damping (N s/m) in series with the flange
                      * spring k0 (docs/model.md, lateral rail compliance); k_r = 0: a rigid rail */
} rv_params;

/* Every field of rv_params, for X-macro loops (e.g. filling it from values by name).
 * RV_NPARAMS * sizeof(double) == sizeof(rv_params) lets a user check that none is missing. */
#define RV_PARAM_LIST(X)                                                                     \
    X(M_w) X(J_wz) X(M_f) X(J_fx) X(J_fy) X(J_fz) X(M_b) X(J_bx) X(J_by) X(J_bz)             \
    X(k_1v) X(c_1v) X(k_1h) X(c_1h) X(k_1phi) X(c_1phi) X(k_2v) X(c_2v) X(k_2h) X(c_2h)       \
    X(k_2phi) X(c_2phi) X(r) X(a_0) X(h_0) X(eta) X(G) X(a) X(c) X(e) X(f) X(b_v) X(b_f)      \
    X(h_f) X(b) X(gamma) X(d) X(mu) X(g) X(v) X(lambda) X(k_r) X(c_r)
#define RV_NPARAMS 43

/* Rail motion under one wheelset (docs/model.md, "Rail inputs"); all zero = the paper's rigid
 * track. Rates and the acceleration are taken along the moving wheelset. */
typedef struct {
    double y, vy; /* lateral position (m) and rate (m/s) */
    double z, vz; /* vertical position, z down (m), and rate (m/s) */
    double az;    /* vertical acceleration, z down (m/s2): the wheelset, which has no vertical
                   * coordinate of its own, rides on the rail, so its mass M_w is accelerated with it */
} rv_rail;

/* The lateral rail under the two wheels of one wheelset when it is compliant (k_r > 0): a
 * massless Kelvin element, spring k_r and damper c_r in parallel, in series with the flange
 * spring k0, so P_h = k0 (delta - w) = k_r w + c_r w' while the flange touches (docs/model.md). */
typedef struct {
    double w[2]; /* outward deflection of the rail at wheel 1 (+y side) and wheel 2 (-y side), m */
    double f[2]; /* force in the damper, c_r w', N */
} rv_rail_lat;

/* Wheel-rail quantities of one wheelset (wheel 1 on the +y side). */
typedef struct {
    double P_1, P_2;   /* vertical wheel loads, N (eq. 15 + 16, less half the wheelset's inertia M_w az) */
    double P_h1, P_h2; /* flange forces, N (eq. 9) */
    double F_x1, F_x2, F_y1, F_y2; /* Coulomb friction, N (eq. 6) */
    double F_u, F_phi; /* generalised loads of eq. (18): N and N m */
    double uy_1, uy_2; /* outward rail deflection at wheels 1 and 2, m (0 on a rigid rail) */
} rv_contact;

/* Sparse row of A_p: the primary vertical deformations that set the wheel loads (eq. 16). */
typedef struct {
    int n;
    int col[RV_NDOF];
    double val[RV_NDOF];
} rv_sparse_row;

/* A_p,2j-1 + A_p,2j: the two vertical rows of A_p over wheelset j, summed, non-zeros only.
 * The generalised loads of eq. (18) need only the total load P_1 + P_2 = 2 G_s + R_{2j-1} +
 * R_{2j} (the lever weights of eq. 16 add up to 1), and in that sum the truck roll drops out
 * (+e and -e), leaving truck vertical and pitch. */
#define RV_PAIR_NNZ 3
typedef struct {
    int n;
    int col[RV_PAIR_NNZ];
    double val[RV_PAIR_NNZ];
} rv_row_pair;

/* Everything derived from the parameters. Plain data (no pointers), so it can be copied. */
typedef struct {
    double Bdiag[RV_NDOF];          /* mass matrix B (diagonal) */
    double K[RV_NDOF * RV_NDOF];    /* eq. (25), row-major */
    double C[RV_NDOF * RV_NDOF];
    double G_s;                     /* static wheel load, eq. (15), N */
    double k0;                      /* flange stiffness, eqs. (7)-(8), N/m */
    double A_f;                     /* sheared section of the flange c_0 h_0 (eqs. 7-8), m2 */
    rv_sparse_row Ap_vert[2 * RV_NW]; /* A_p rows 1-8, the vertical primary elements: rows 2j-1, 2j
                                       * (0-based 2j-2, 2j-1) are the two springs over wheelset j */
    rv_row_pair Ap_vert_pair[RV_NW];  /* A_p,2j-1 + A_p,2j per wheelset j, for the total load in F */
} rv_model;

/* 1 if every index in m is in range (after restoring m from untrusted bytes). */
int rv_model_valid(const rv_model *m);

/* A_p (20 x 23) and A_s (10 x 23), row-major, compression positive (eqs. 12-13, docs/model.md). */
void rv_build_Ap(const rv_params *p, double Ap[RV_NP * RV_NDOF]);
void rv_build_As(const rv_params *p, double As[RV_NS * RV_NDOF]);

/* Fill B, K, C, G_s, k0 and the sparse vertical rows of A_p. */
void rv_model_init(rv_model *m, const rv_params *p);

/* The coordinates F of rv_wheel_rail depends on (0-based, ascending): the wheelsets' own and,
 * through the total wheel loads, the truck vertical and pitch coordinates (Ap_vert_pair).
 * Returns how many (12 here). The per-wheel outputs in rv_contact also read the truck roll. */
int rv_force_dependencies(const rv_model *m, int dep[RV_NDOF]);

/* F(q, dq/dt) rows 1-8 (eq. 18) for the given rail motion; `out` (may be NULL) receives the
 * per-wheelset contact quantities. The wheel loads are the contact forces: the primary springs'
 * and dampers' share of eq. (16) less the inertia of the wheelset riding on the rail,
 * P_1 + P_2 = 2 G_s + R_{2j-1} + R_{2j} - M_w az (z down), so the friction of eq. (6) grows
 * with the same load the rails carry.
 * On a compliant rail (p->k_r > 0) `lat` holds the committed rail state at t_n and h the time
 * from t_n to the instant of q (the trial of a step; 0: q is the committed state itself): the
 * rail deflection at that instant is solved with the trapezoidal rule (rv_rail_lat_step). On a
 * rigid rail lat and h are not read (lat may be NULL) and F is the paper's, bit for bit. */
void rv_wheel_rail(const rv_model *m, const rv_params *p, const double q[RV_NDOF],
                   const double qd[RV_NDOF], const rv_rail rail[RV_NW], const rv_rail_lat lat[RV_NW],
                   double h, double F[RV_NF], rv_contact out[RV_NW]);

/* One side of the series element: the flange force P (N) and the rail deflection *w (m) at
 * penetration delta = |u| - d (m, negative: clearance left) after h seconds from the committed
 * (w_n, f_n). Trapezoidal rule, c_r (w - w_n) = h/2 (f_n + f) with f = P - k_r w and
 * P = k0 max(0, delta - w): one linear equation per branch, exactly one branch consistent (the
 * residual is increasing in w). c_r = 0: the static series spring, P = k0 k_r/(k0 + k_r) delta.
 * c_r > 0 and h = 0: w = w_n (the damper does not let the rail jump). The new damper force is
 * written to *f (may be NULL). */
double rv_flange_series(double k0, double k_r, double c_r, double h, double w_n, double f_n, double delta,
                        double *w, double *f);

/* Advance the committed rail state by a step of h to the committed q (p->k_r > 0). */
void rv_rail_lat_step(const rv_model *m, const rv_params *p, const double q[RV_NDOF], const rv_rail rail[RV_NW],
                      double h, rv_rail_lat lat[RV_NW]);

/* The rail state at the start: undeflected; with c_r > 0 the damper carries any initial flange
 * force (f = k0 max(0, delta)), with c_r = 0 the springs share it statically. */
void rv_rail_lat_start(const rv_model *m, const rv_params *p, const double q[RV_NDOF], const rv_rail rail[RV_NW],
                       rv_rail_lat lat[RV_NW]);

/* What the safety checks read after a step, cheaply (no friction): the wheel loads P[j][0..1]
 * (eq. 16, as rv_wheel_rail's P_1, P_2) and the flange forces Ph[j][0..1] at the committed state. */
void rv_wheel_safety(const rv_model *m, const rv_params *p, const double q[RV_NDOF], const double qd[RV_NDOF],
                     const rv_rail rail[RV_NW], const rv_rail_lat lat[RV_NW], double P[RV_NW][2],
                     double Ph[RV_NW][2]);

/* Time derivatives of the wheel loads P_1, P_2 and flange forces P_h1, P_h2 of rv_wheel_rail
 * (those fields of `out`; the others 0) at (q, q', q''), the rail under wheelset j moving at
 * rate[j] (each field the time derivative of the same field of rail[j]). The flange force's is
 * the one-sided k0 (u' - y_r') while in contact; on a compliant rail k0 (delta' - w') with
 * w' = f / c_r from the committed `lat`, or the series stiffness times delta' when c_r = 0. */
void rv_contact_rates(const rv_model *m, const rv_params *p, const double q[RV_NDOF], const double qd[RV_NDOF],
                      const double qdd[RV_NDOF], const rv_rail rail[RV_NW], const rv_rail rate[RV_NW],
                      const rv_rail_lat lat[RV_NW], rv_contact out[RV_NW]);

/* The load that the rails' vertical motion puts on the trucks through the primary vertical
 * springs and dampers: their deformation is (truck terms) - z_r (docs/model.md, rail inputs), so
 * F = -A_p^T R_p (eq. 22) gains P = sum over rows 2j-1, 2j of A_p^T (k_1v z_r + c_1v vz_r).
 * Writes P (23 values) and returns 0 when every rail is at rest vertically (P = 0), else 1. */
int rv_rail_load(const rv_model *m, const rv_params *p, const rv_rail rail[RV_NW], double P[RV_NDOF]);

/* The wheel-rail terms linearised about straight running, in the smoothed zone of eq. (6)
 * (slope mu G_s / lambda per wheel): F ~ -Kw q - Cw dq/dt. Row-major 23 x 23. */
void rv_linear_wheel_rail(const rv_model *m, const rv_params *p, double Kw[RV_NDOF * RV_NDOF],
                          double Cw[RV_NDOF * RV_NDOF]);

#endif
