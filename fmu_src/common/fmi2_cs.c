/* FMI 2.0 Co-Simulation layer over the version-neutral core (fmu_core.h): the standard's
 * signatures, its state table (one mask per function), the '%'-safe logger call and the memory
 * callbacks. Every check and every change of state is the core's. */
#if defined(__MINGW32__) && !defined(__USE_MINGW_ANSI_STDIO)
#define __USE_MINGW_ANSI_STDIO 1
#endif
#include "fmi2Functions.h"
#include "fmu_core.h"

#include <string.h>

/* FMI2_FUNCTION_PREFIX (fmu_core.h): headers that ignore the prefix (fmpy's) get it here. */
#if defined(FMI2_FUNCTION_PREFIX) && !defined(fmi2Paste)
#undef fmi2FullName
#define fmi2FullName(name) FMU_PREFIXED(name)
#endif

/* ---- one mask per function: the states in which the FMI 2.0 standard's Co-Simulation table
 * (section 4.2.4) allows the call. stepInProgress and stepCanceled never occur: fmi2DoStep is
 * synchronous (canRunAsynchronuously = false), so fmi2CancelStep is never allowed. ---- */
#define ST_STEP_IN_PROGRESS 0u /* no such state in a synchronous slave */
#define ST_FREE_OK (FMU_ST_INSTANTIATED | FMU_ST_INIT_MODE | FMU_ST_STEP_COMPLETE | FMU_ST_STEP_FAILED | \
                    FMU_ST_TERMINATED | FMU_ST_ERROR)
#define MASK_fmi2SetDebugLogging ST_FREE_OK
#define MASK_fmi2SetupExperiment FMU_ST_INSTANTIATED
#define MASK_fmi2EnterInitializationMode FMU_ST_INSTANTIATED
#define MASK_fmi2ExitInitializationMode FMU_ST_INIT_MODE
#define MASK_fmi2Terminate (FMU_ST_STEP_COMPLETE | FMU_ST_STEP_FAILED)
#define MASK_fmi2Reset ST_FREE_OK
#define MASK_fmi2GetValue (FMU_ST_INIT_MODE | FMU_ST_STEP_COMPLETE | FMU_ST_STEP_FAILED | FMU_ST_TERMINATED | FMU_ST_ERROR)
#define MASK_fmi2SetValue (FMU_ST_INSTANTIATED | FMU_ST_INIT_MODE | FMU_ST_STEP_COMPLETE)
#define MASK_fmi2FMUstate ST_FREE_OK /* Get/Set/Free/SerializedSize/Serialize/DeSerialize */
#define MASK_fmi2GetDirectionalDerivative MASK_fmi2GetValue
#define MASK_fmi2SetRealInputDerivatives (FMU_ST_INSTANTIATED | FMU_ST_INIT_MODE | FMU_ST_STEP_COMPLETE)
#define MASK_fmi2GetRealOutputDerivatives (FMU_ST_STEP_COMPLETE | FMU_ST_STEP_FAILED | FMU_ST_TERMINATED | FMU_ST_ERROR)
#define MASK_fmi2DoStep FMU_ST_STEP_COMPLETE
#define MASK_fmi2CancelStep ST_STEP_IN_PROGRESS
#define MASK_fmi2GetStatus (FMU_ST_STEP_COMPLETE | ST_STEP_IN_PROGRESS | FMU_ST_STEP_FAILED | FMU_ST_TERMINATED)

/* The FMI 2.0 logger takes a printf format: any '%' in the finished text is escaped. */
static void emit2(const fmu_host *h, const char *name, fmu_status status, const char *category, const char *msg)
{
    char safe[1024];
    size_t k = 0;
    for (const char *c = msg; *c && k + 2 < sizeof safe; c++) {
        if (*c == '%') safe[k++] = '%';
        safe[k++] = *c;
    }
    safe[k] = '\0';
    const fmi2CallbackLogger logger = (fmi2CallbackLogger)h->logger;
    logger((fmi2ComponentEnvironment)h->env, name, (fmi2Status)status, category, safe);
}

static const fmu_layer LAYER2 = {
    "fmi2",
    "GUID",
    {"instantiated", "initialization mode", "step complete", "step failed", "terminated", "error", "fatal"},
    emit2};

#define ENTER(fn, mask)                                       \
    fmu_status st_;                                           \
    fmu_instance *in = fmu_enter(c, (mask), #fn, &st_);       \
    if (!in) return (fmi2Status)st_

/* fmi2ValueReference is unsigned int, the core's fmu_vr: arrays pass through as they are */
typedef char vr_is_fmu_vr[sizeof(fmi2ValueReference) == sizeof(fmu_vr) ? 1 : -1];

/* ---------------------------------------------------------------- inquiry, instance ---- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[])
{
    ENTER(fmi2SetDebugLogging, MASK_fmi2SetDebugLogging);
    return (fmi2Status)fmu_set_debug_logging(in, "fmi2SetDebugLogging", loggingOn != fmi2False, nCategories, categories);
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)fmuResourceLocation; /* the models need no resources */
    (void)visible;
    fmu_host h; /* all fields may be NULL, or the struct itself */
    memset(&h, 0, sizeof h);
    h.layer = &LAYER2;
    if (functions) {
        h.env = functions->componentEnvironment;
        h.logger = (void (*)(void))functions->logger;
        h.alloc = functions->allocateMemory;
        h.dealloc = functions->freeMemory;
    }
    return fmu_instantiate(&h, "fmi2Instantiate", instanceName, fmuGUID, loggingOn != fmi2False,
                           fmuType != fmi2CoSimulation ? MODEL_IDENTIFIER_STR " supports Co-Simulation only" : NULL);
}

void fmi2FreeInstance(fmi2Component c) { fmu_free_instance(c, "fmi2FreeInstance"); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    ENTER(fmi2SetupExperiment, MASK_fmi2SetupExperiment);
    (void)toleranceDefined; (void)tolerance; /* fixed-step: epsilon and h are parameters */
    return (fmi2Status)fmu_setup_experiment(in, "fmi2SetupExperiment", startTime, stopTimeDefined != fmi2False, stopTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    ENTER(fmi2EnterInitializationMode, MASK_fmi2EnterInitializationMode);
    fmu_enter_initialization(in);
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    ENTER(fmi2ExitInitializationMode, MASK_fmi2ExitInitializationMode);
    return (fmi2Status)fmu_exit_initialization(in, "fmi2ExitInitializationMode");
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    ENTER(fmi2Terminate, MASK_fmi2Terminate);
    fmu_terminate(in);
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    ENTER(fmi2Reset, MASK_fmi2Reset);
    fmu_reset(in);
    return fmi2OK;
}

/* ---------------------------------------------------------------- get / set ---- */

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    ENTER(fmi2GetReal, MASK_fmi2GetValue);
    if (fmu_get_check(in, "fmi2GetReal", vr, nvr, value, FMU_REAL) != FMU_OK) return fmi2Error;
    fmu_refresh_outputs(in);
    for (size_t k = 0; k < nvr; k++) value[k] = in->s.val[vr[k]];
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    ENTER(fmi2GetInteger, MASK_fmi2GetValue);
    if (fmu_get_check(in, "fmi2GetInteger", vr, nvr, value, FMU_INTEGER) != FMU_OK) return fmi2Error;
    fmu_refresh_outputs(in);
    for (size_t k = 0; k < nvr; k++) value[k] = fmu_to_integer(in->s.val[vr[k]]);
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    ENTER(fmi2GetBoolean, MASK_fmi2GetValue);
    if (fmu_get_check(in, "fmi2GetBoolean", vr, nvr, value, FMU_BOOLEAN) != FMU_OK) return fmi2Error;
    fmu_refresh_outputs(in);
    for (size_t k = 0; k < nvr; k++) value[k] = in->s.val[vr[k]] != 0.0 ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    ENTER(fmi2GetString, MASK_fmi2GetValue);
    if (nvr > 0 && (!vr || !value)) return (fmi2Status)fmu_fail(in, "fmi2GetString: NULL array with nvr = %zu", nvr);
    if (nvr > 0)
        return (fmi2Status)fmu_fail(in, "fmi2GetString: value reference %u: the model has no String variables", (unsigned)vr[0]);
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    ENTER(fmi2SetReal, MASK_fmi2SetValue);
    return (fmi2Status)fmu_set_values(in, "fmi2SetReal", vr, nvr, value, FMU_REAL);
}

#define SET_CONVERTED(fn, ctype, conv, t)                                                                  \
    fmi2Status fn(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const ctype value[])          \
    {                                                                                                       \
        ENTER(fn, MASK_fmi2SetValue);                                                                       \
        double buf[N_VARS];                                                                                 \
        if (nvr > 0 && (!vr || !value)) return (fmi2Status)fmu_fail(in, #fn ": NULL array with nvr = %zu", nvr); \
        if (nvr > N_VARS) return (fmi2Status)fmu_fail(in, #fn ": nvr = %zu exceeds the %d variables", nvr, N_VARS); \
        for (size_t k = 0; k < nvr; k++) buf[k] = conv;                                                     \
        return (fmi2Status)fmu_set_values(in, #fn, vr, nvr, buf, t);                                        \
    }
SET_CONVERTED(fmi2SetInteger, fmi2Integer, (double)value[k], FMU_INTEGER)
SET_CONVERTED(fmi2SetBoolean, fmi2Boolean, value[k] ? 1.0 : 0.0, FMU_BOOLEAN)

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    ENTER(fmi2SetString, MASK_fmi2SetValue);
    if (nvr > 0 && (!vr || !value)) return (fmi2Status)fmu_fail(in, "fmi2SetString: NULL array with nvr = %zu", nvr);
    if (nvr > 0)
        return (fmi2Status)fmu_fail(in, "fmi2SetString: value reference %u: the model has no String variables", (unsigned)vr[0]);
    return fmi2OK;
}

/* ---------------------------------------------------------------- FMU state ---- */

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    ENTER(fmi2GetFMUstate, MASK_fmi2FMUstate);
    return (fmi2Status)fmu_get_state(in, "fmi2GetFMUstate", FMUstate);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    ENTER(fmi2SetFMUstate, MASK_fmi2FMUstate);
    return (fmi2Status)fmu_set_state(in, "fmi2SetFMUstate", FMUstate);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    ENTER(fmi2FreeFMUstate, MASK_fmi2FMUstate);
    return (fmi2Status)fmu_free_state(in, "fmi2FreeFMUstate", FMUstate);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    ENTER(fmi2SerializedFMUstateSize, MASK_fmi2FMUstate);
    return (fmi2Status)fmu_serialized_size(in, "fmi2SerializedFMUstateSize", FMUstate, size);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    ENTER(fmi2SerializeFMUstate, MASK_fmi2FMUstate);
    return (fmi2Status)fmu_serialize(in, "fmi2SerializeFMUstate", FMUstate, (unsigned char *)serializedState, size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size, fmi2FMUstate *FMUstate)
{
    ENTER(fmi2DeSerializeFMUstate, MASK_fmi2FMUstate);
    return (fmi2Status)fmu_deserialize(in, "fmi2DeSerializeFMUstate", (const unsigned char *)serializedState, size,
                                       FMUstate);
}

/* ---------------------------------------------------------------- derivatives ---- */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown[], size_t nUnknown,
                                        const fmi2ValueReference vKnown[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    ENTER(fmi2GetDirectionalDerivative, MASK_fmi2GetDirectionalDerivative);
    (void)vUnknown; (void)nUnknown; (void)vKnown; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    return (fmi2Status)fmu_fail(in, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false)");
}

/* fmi2Integer is int, the core's order type */
typedef char order_is_int[sizeof(fmi2Integer) == sizeof(int) ? 1 : -1];

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    ENTER(fmi2SetRealInputDerivatives, MASK_fmi2SetRealInputDerivatives);
    return (fmi2Status)fmu_set_input_derivatives(in, "fmi2SetRealInputDerivatives", vr, nvr, order, value);
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    ENTER(fmi2GetRealOutputDerivatives, MASK_fmi2GetRealOutputDerivatives);
    return (fmi2Status)fmu_output_derivatives(in, "fmi2GetRealOutputDerivatives", vr, nvr, order, value);
}

/* ---------------------------------------------------------------- stepping ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    ENTER(fmi2DoStep, MASK_fmi2DoStep);
    (void)noSetFMUStatePriorToCurrentPoint;
    return (fmi2Status)fmu_do_step(in, "fmi2DoStep", currentCommunicationPoint, communicationStepSize);
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    ENTER(fmi2CancelStep, MASK_fmi2CancelStep);
    return (fmi2Status)fmu_fail(in, "fmi2CancelStep: no asynchronous step is in progress");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    ENTER(fmi2GetStatus, MASK_fmi2GetStatus);
    if (!value) return (fmi2Status)fmu_fail(in, "fmi2GetStatus: NULL value");
    if (s != fmi2DoStepStatus) return (fmi2Status)fmu_fail(in, "fmi2GetStatus: status kind %d not available", (int)s);
    *value = in->s.fsm == FMU_ST_STEP_FAILED ? fmi2Discard : fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    ENTER(fmi2GetRealStatus, MASK_fmi2GetStatus);
    if (!value) return (fmi2Status)fmu_fail(in, "fmi2GetRealStatus: NULL value");
    if (s != fmi2LastSuccessfulTime) return (fmi2Status)fmu_fail(in, "fmi2GetRealStatus: status kind %d not available", (int)s);
    *value = in->s.last_successful_time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    ENTER(fmi2GetIntegerStatus, MASK_fmi2GetStatus);
    (void)s; (void)value;
    return (fmi2Status)fmu_fail(in, "fmi2GetIntegerStatus: no integer status is provided");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    ENTER(fmi2GetBooleanStatus, MASK_fmi2GetStatus);
    if (!value) return (fmi2Status)fmu_fail(in, "fmi2GetBooleanStatus: NULL value");
    if (s != fmi2Terminated) return (fmi2Status)fmu_fail(in, "fmi2GetBooleanStatus: status kind %d not available", (int)s);
    *value = fmi2False; /* the models never ask to end the simulation */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    ENTER(fmi2GetStringStatus, MASK_fmi2GetStatus);
    if (!value) return (fmi2Status)fmu_fail(in, "fmi2GetStringStatus: NULL value");
    if (s != fmi2PendingStatus) return (fmi2Status)fmu_fail(in, "fmi2GetStringStatus: status kind %d not available", (int)s);
    *value = "";
    return fmi2OK;
}
