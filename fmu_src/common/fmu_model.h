/* The contract between the shared, version-neutral wrapper core (fmu_core.c, driven by the FMI
 * 2.0 and FMI 3.0 Co-Simulation layers fmi2_cs.c and fmi3_cs.c) and one model. The hooks speak
 * the core's types (fmu_status, fmu_vr), never an FMI version's; "ExitInitializationMode",
 * "DoStep" etc. below are the calls of either version.
 *
 * Each model directory provides config.h (defining ModelData, a plain struct without pointers,
 * including the generated model_vars.h, and listing MODEL_POSITIVE_PARAMETERS) and model.c
 * implementing the hooks below. All variable values live in fmu_state.val[], indexed by value
 * reference. */
#ifndef FMU_MODEL_H
#define FMU_MODEL_H

#include "fmu_core.h"

/* Static linking with a prefix (fmu_core.h): the hooks get it too. */
#ifdef FMU_NAME_PREFIX
#define model_initialize FMU_PREFIXED(model_initialize)
#define model_tunables_changed FMU_PREFIXED(model_tunables_changed)
#define model_inputs_changed FMU_PREFIXED(model_inputs_changed)
#define model_do_step FMU_PREFIXED(model_do_step)
#define model_state_valid FMU_PREFIXED(model_state_valid)
#define model_input_derivative_refusal FMU_PREFIXED(model_input_derivative_refusal)
#define model_output_derivatives FMU_PREFIXED(model_output_derivatives)
#endif

/* ---- hooks each model implements (model.c) ---- */

/* At ExitInitializationMode, after the wrapper has checked every value against its
 * min/max and MODEL_POSITIVE_PARAMETERS: cross-checks, derived data, initial state, outputs.
 * Logs why it refuses (variable and value) before it returns FMU_ERROR. */
fmu_status model_initialize(fmu_instance *in);

/* After tunable parameters changed in step-complete mode (values already in val[], already
 * checked against min/max and MODEL_POSITIVE_PARAMETERS); the wrapper restores the old values if
 * this returns FMU_ERROR, which it logs why. */
fmu_status model_tunables_changed(fmu_instance *in);

/* Inputs were set in step-complete mode and an output is about to be read (called at most once
 * per get after a set): recompute, from the current state and val[], every output that the model
 * description declares to depend on an input (ModelStructure/Outputs dependencies), and nothing
 * the next step reads. Idempotent: with the inputs the last step held (and no input derivatives),
 * it reproduces the step's outputs bit for bit, so reading outputs never changes a run. */
void model_inputs_changed(fmu_instance *in);

/* Advance from s.time by any H > 0 (a step much shorter than the model's own time scales, e.g.
 * the 1e-13 s a master adds up to before its stop time, is still a step: outputs stay finite and
 * right); outputs updated. On FMU_DISCARD (no convergence, a non-finite state or output) the
 * model logs the time and the cause and leaves everything, s.time, ModelData and val[]
 * included, at its last good state (for a model without sub-steps: unchanged); the wrapper
 * records s.time as the last successful time. FMU_ERROR (logged) for arguments it cannot step
 * with. Must not allocate. */
fmu_status model_do_step(fmu_instance *in, double H);

/* Input interpolation (canInterpolateInputs): over a step from t the model uses each continuous
 * Real input as val[vr] + s.input_der[vr] (tau - t), the value and its first derivative as set at
 * t (FMI 2.0: "with respect to the beginning of a communication time step"); with every
 * derivative 0 it steps bit for bit as without interpolation. The outputs after the step belong
 * to the inputs' values at t + H by that line. This hook says which inputs the model interpolates:
 * NULL if vr's derivative is used, else why not (the wrapper logs it and refuses the call). */
const char *model_input_derivative_refusal(fmu_vr vr);

/* Output derivatives (maxOutputDerivativeOrder = 1): value[k] = the time derivative of Real output
 * vr[k] at the current instant, the inputs' derivatives taken as their interpolation slopes
 * (s.input_der). Called with validated output references and the outputs current. Returns the
 * position k of the first output whose derivative the model does not provide (its value 0, as
 * FMI 2.0 prescribes for an order the model does not reach; the others are still filled), or -1. */
int model_output_derivatives(fmu_instance *in, const fmu_vr vr[], size_t nvr, double value[]);

/* 1 if an initialized ModelData is internally consistent (array sizes, indices, loop bounds), so
 * that using it cannot read or write out of bounds, nor make a step run unboundedly long.
 * Called on every deserialized state past initialization. */
int model_state_valid(const ModelData *d);

#endif
