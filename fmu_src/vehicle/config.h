/* RailVehicle: model identifier and the data one instance carries (no pointers: it is saved,
 * restored and serialized as bytes by the shared wrapper). */
#ifndef RAILVEHICLE_CONFIG_H
#define RAILVEHICLE_CONFIG_H

#include "model_vars.h" /* generated from modelDescription.xml by gen_vr.py */
#include "newmark.h"
#include "rv_physics.h"

#define MODEL_IDENTIFIER RailVehicle

/* parameters that must be strictly > 0 (the model description's min is inclusive): masses and
 * inertias (B > 0), the rolling radius and half gauge (divisors in eq. 5), the flange cantilever
 * a_0 (eqs. 7-8), the friction smoothing speed (eq. 6), the step and the force tolerance */
#define MODEL_POSITIVE_PARAMETERS                                                                  \
    VR_M_w, VR_J_wz, VR_M_f, VR_J_fx, VR_J_fy, VR_J_fz, VR_M_b, VR_J_bx, VR_J_by, VR_J_bz, VR_r, VR_a_0, VR_b, \
        VR_lambda, VR_h, VR_epsilon

typedef struct {
    rv_params p;               /* parameters as the physics uses them */
    rv_model m;                /* B, K, C, k0, G_s */
    nm_stepper s;              /* Newmark state and factorisation */
    nm_adapt a;                /* step-size control and its factor pool (all zero if tolerance = 0) */
    rv_rail rail[RV_NW];       /* rail motion inputs, held over a communication step */
    double rail_load[RV_NDOF]; /* the load they put on the trucks (rv_rail_load), N or N m */
    int rail_loaded;           /* rail_load is not all zero */
    double distance;           /* travelled distance since t = 0, m (integral of v) */
    double eps;                /* force tolerance, N */
    int max_iterations;
    int in_contact[RV_NW];     /* flange contact flags, for logEvents */
    /* lateral rail compliance and the safety warnings (docs/model.md, lateral rail compliance) */
    rv_rail_lat lat[RV_NW];    /* committed rail deflection and damper force (k_r > 0) */
    double lat_h;              /* time from the committed rail state to the force's trial state, s */
    int lifted[RV_NW][2];      /* wheel load below 0, for logStatusWarning */
    int overstressed[RV_NW][2]; /* flange shear stress above tau_max, for logStatusWarning */
    double min_P, max_Ph;      /* smallest wheel load, largest flange force since the start, N */
} ModelData;

#endif
