/* A simply supported Euler-Bernoulli beam bending in one plane, by modal superposition with the
 * sine modes phi_n(x) = sin(n pi x / L). Knows nothing about FMI; SI units throughout.
 *
 * Each modal coordinate obeys
 *     q_n'' + 2 zeta w_n q_n' + w_n^2 q_n = f_n(t),   w_n = (n pi / L)^2 sqrt(EI / m),
 *     f_n = (2 / (m L)) sum_k F_k phi_n(x_k)            (modal mass m L / 2),
 * and is advanced EXACTLY over a step for a forcing f_n linear in time over the step (the
 * closed-form solution of the ODE, no numerical damping or period error). */
#ifndef BRIDGE_BEAM_H
#define BRIDGE_BEAM_H

#define BB_MAX_MODES 50
#define BB_MAX_LOADS 64

typedef struct {
    int n;                       /* modes used, 1..BB_MAX_MODES */
    double L, EI, m, zeta;       /* span (m), bending stiffness (N m2), mass per length (kg/m), damping ratio */
    double omega[BB_MAX_MODES];  /* natural circular frequencies w_n, rad/s */
    double q[BB_MAX_MODES], qd[BB_MAX_MODES], qdd[BB_MAX_MODES]; /* modal state, m, m/s, m/s2 */
    /* exact transition over a step of length H (0: not yet computed):
     *   q(H)  = a11 q + a12 q' + g0q f(0) + g1q f(H)
     *   q'(H) = a21 q + a22 q' + g0v f(0) + g1v f(H) */
    double H;
    double a11[BB_MAX_MODES], a12[BB_MAX_MODES], a21[BB_MAX_MODES], a22[BB_MAX_MODES];
    double g0q[BB_MAX_MODES], g1q[BB_MAX_MODES], g0v[BB_MAX_MODES], g1v[BB_MAX_MODES];
} bb_beam;

/* Set up the beam at rest. Returns 0, or -1 when a parameter is out of its range (L, EI, m > 0,
 * 0 <= zeta < 1, 1 <= n <= BB_MAX_MODES). */
int bb_init(bb_beam *b, double L, double EI, double m, double zeta, int n);

/* (Re)compute the exact transition coefficients for steps of length H > 0: the closed form, or
 * for the modes with w_n H < BB_SERIES_BELOW its Taylor series (the closed form divides by H
 * and would cancel or overflow for a step much shorter than the mode's period). No allocation. */
#define BB_SERIES_BELOW 1e-3
void bb_set_step(bb_beam *b, double H);

/* The mode shapes at x (m): sn[k] = phi_{k+1}(x) = sin((k + 1) pi x / L) and, if cn is not NULL,
 * cn[k] = cos((k + 1) pi x / L), for the beam's n modes. Returns 1, or 0 (sn, cn untouched) for x
 * outside [0, L]. sn does not depend on whether cn is asked for, and two beams of the same L and n
 * have the same shapes to the bit: computed once, they serve every function below that takes them. */
int bb_shapes(const bb_beam *b, double x, double *sn, double *cn);

/* 1 if x (m) is on the span [0, L]: where bb_shapes gives shapes and a load acts. */
static inline int bb_on_span(const bb_beam *b, double x) { return x >= 0.0 && x <= b->L; }

/* Adds one point load F (N) with the mode shapes sn at its position (bb_shapes) to the modal
 * forcing f; bb_modal_forcing is f = 0 followed by this for each load on the span with F != 0, in
 * order. */
void bb_modal_forcing_add(const bb_beam *b, double F, const double *sn, double *f);

/* Modal forcing per unit modal mass, f_n = (2/(m L)) sum_k F_k phi_n(x_k), of `nloads` point
 * loads F_k (N) at x_k (m); loads outside [0, L] contribute nothing. */
void bb_modal_forcing(const bb_beam *b, int nloads, const double *x, const double *F, double *f);

/* Advance the modal state by the step H of the last bb_set_step, the forcing varying linearly
 * from f0 to f1; accelerations are set from the equations of motion with f1. */
void bb_step(bb_beam *b, const double *f0, const double *f1);

/* Accelerations q_n'' from the equations of motion for the forcing f (e.g. at t = 0). */
void bb_set_accelerations(bb_beam *b, const double *f);

/* The beam under a point moving along it at speed v (m/s), at x (m): deflection w (m), its rate
 * along the moving point, dw/dt = w_t + v w_x (m/s), and (if wddot is not NULL) its acceleration
 * along the moving point, d2w/dt2 = w_tt + 2 v w_xt + v^2 w_xx (m/s2; the last two terms are the
 * convective ones: the point moves through the deflected, moving shape). Zero outside [0, L]. */
void bb_moving_point(const bb_beam *b, double x, double v, double *w, double *wdot, double *wddot);

/* bb_moving_point from the shapes sn, cn at x (bb_shapes; both NULL off the span: all zero). */
void bb_moving_point_at(const bb_beam *b, const double *sn, const double *cn, double v, double *w, double *wdot,
                        double *wddot);

/* Deflection and acceleration at x (m). Zero outside [0, L]. */
void bb_point(const bb_beam *b, double x, double *w, double *wdd);
/* bb_point from the shapes sn at x (bb_shapes; NULL off the span: both zero). */
void bb_point_at(const bb_beam *b, const double *sn, double *w, double *wdd);

/* Rate of the modal forcing, fdot_n = (2/(m L)) sum_k (F_k' phi_n(x_k) + F_k v phi_n'(x_k)), of
 * point loads F_k (N) at x_k (m) changing at F_k' (N/s) and moving at v (m/s); loads outside
 * [0, L] contribute nothing. */
void bb_modal_forcing_rate(const bb_beam *b, int nloads, const double *x, const double *F, const double *Fdot,
                           double v, double *fdot);

/* The third time derivative of the rail under a point moving at v, at x, for the modal forcing
 * rate fdot: d3w/dt3 = w_ttt + 3 v w_xtt + 3 v^2 w_xxt + v^3 w_xxx, with q_n^(3) = fdot_n -
 * 2 zeta w_n q_n'' - w_n^2 q_n' from the modal equations (m/s3; v = 0 at a fixed point). Zero
 * outside [0, L]. */
double bb_moving_point_jerk(const bb_beam *b, const double *fdot, double x, double v);

/* 1 if the modal state is finite and so is everything bb_moving_point (at speed v) and bb_point
 * can return for it: the sums of |q_n|, |q_n'| + v |q_n| k_n and |q_n''| + 2 v |q_n'| k_n +
 * v^2 |q_n| k_n^2 bound them (k_n = n pi / L). */
int bb_bounded(const bb_beam *b, double v);

#endif
