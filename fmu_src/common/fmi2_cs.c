/* Shared FMI 2.0 Co-Simulation wrapper: calling-sequence checks (one state mask per function),
 * value access through the generated variable table, FMU state save/restore/serialization,
 * and the one logging path. The physics lives in the model's own files (fmu_model.h). */
/* MinGW: MinGW's own C99 printf family (%zu, %g as the standard says) rather than the Microsoft
 * runtime's; it is linked in statically, so the DLL still needs only system DLLs */
#if defined(__MINGW32__) && !defined(__USE_MINGW_ANSI_STDIO)
#define __USE_MINGW_ANSI_STDIO 1
#endif
#include "fmu_model.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define INSTANCE_MAGIC 0x52464d55u /* "RFMU" */
#define STATE_MAGIC 0x52465354u    /* "RFST" */
#define SERIAL_VERSION 1u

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

static const char *const LOG_CATEGORY[] = {"logStatusError", "logStatusWarning", "logEvents", "logAll"};
#define N_LOG_CATEGORIES 4
#define LOG_AT_INSTANTIATION (FMU_LOG_ERROR | FMU_LOG_WARNING | FMU_LOG_EVENTS)

typedef struct {
    unsigned magic;
    fmu_state s;
} saved_state;

/* ---------------------------------------------------------------- memory and logging ---- */

/* The importer's memory functions are used only when the model description allows it
 * (canNotUseMemoryManagementFunctions = false, MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS 0) and both are
 * given; otherwise the C library's, so that importers passing none (or only one) still work. */
#ifndef MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS
#define MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS 0
#endif
static int use_callbacks(const fmi2CallbackFunctions *cb)
{
    return !MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS && cb->allocateMemory && cb->freeMemory;
}

static void *fmu_calloc(const fmi2CallbackFunctions *cb, size_t n, size_t size)
{
    void *p = use_callbacks(cb) ? cb->allocateMemory(n, size) : calloc(n, size);
    if (p) memset(p, 0, n * size); /* an importer's allocator need not zero */
    return p;
}

static void fmu_free(const fmi2CallbackFunctions *cb, void *p)
{
    if (!p) return;
    if (use_callbacks(cb)) cb->freeMemory(p);
    else free(p);
}

int fmu_log_enabled(const fmu_instance *in, unsigned category)
{
    if (!in || !in->cb.logger) return 0;
    if (category == FMU_LOG_ERROR) return 1;
    return in->logging_on && (in->log_mask & (category | FMU_LOG_ALL));
}

static const char *category_name(unsigned category)
{
    for (int k = 0; k < N_LOG_CATEGORIES; k++)
        if (category == (1u << k)) return LOG_CATEGORY[k];
    return "logAll";
}

static void log_vformat(const fmi2CallbackFunctions *cb, const char *name, fmi2Status status, unsigned category,
                        const char *fmt, va_list ap)
{
    char msg[512], safe[1024];
    vsnprintf(msg, sizeof msg, fmt, ap);
    /* the FMI 2.0 logger takes a printf format: escape any '%' in the finished text */
    size_t k = 0;
    for (const char *c = msg; *c && k + 2 < sizeof safe; c++) {
        if (*c == '%') safe[k++] = '%';
        safe[k++] = *c;
    }
    safe[k] = '\0';
    cb->logger(cb->componentEnvironment, name, status, category_name(category), safe);
}

void fmu_log(const fmu_instance *in, fmi2Status status, unsigned category, const char *fmt, ...)
{
    if (!fmu_log_enabled(in, category)) return;
    va_list ap;
    va_start(ap, fmt);
    log_vformat(&in->cb, in->name, status, category, fmt, ap);
    va_end(ap);
}

/* An error ends the instance's usefulness until fmi2Reset (FMI 2.0, fmi2Error). */
static fmi2Status fail(fmu_instance *in, const char *fmt, ...) FMU_PRINTF(2, 3);
static fmi2Status fail(fmu_instance *in, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fmu_log(in, fmi2Error, FMU_LOG_ERROR, "%s", msg);
    in->s.fsm = FMU_ST_ERROR;
    return fmi2Error;
}

static const char *state_name(unsigned fsm)
{
    switch (fsm) {
    case FMU_ST_INSTANTIATED: return "instantiated";
    case FMU_ST_INIT_MODE: return "initialization mode";
    case FMU_ST_STEP_COMPLETE: return "step complete";
    case FMU_ST_STEP_FAILED: return "step failed";
    case FMU_ST_TERMINATED: return "terminated";
    case FMU_ST_ERROR: return "error";
    default: return "fatal";
    }
}

static int valid_fsm(unsigned fsm)
{
    return fsm == FMU_ST_INSTANTIATED || fsm == FMU_ST_INIT_MODE || fsm == FMU_ST_STEP_COMPLETE ||
           fsm == FMU_ST_STEP_FAILED || fsm == FMU_ST_TERMINATED || fsm == FMU_ST_ERROR;
}

/* fmi2Fatal is kept for one cause: the instance's own memory no longer makes sense. */
static fmi2Status fatal(fmu_instance *in, const char *fn, const char *what)
{
    in->s.fsm = FMU_ST_FATAL;
    fmu_log(in, fmi2Fatal, FMU_LOG_ERROR, "%s: %s; the instance is corrupted, only fmi2FreeInstance is possible", fn, what);
    return fmi2Fatal;
}

/* Checks the instance pointer and its state against the function's mask. A NULL or foreign
 * pointer gets fmi2Error without a message: there is no logger to reach. */
static fmu_instance *check(fmi2Component c, unsigned mask, const char *fn, fmi2Status *st)
{
    fmu_instance *in = (fmu_instance *)c;
    *st = fmi2OK;
    if (!in || in->magic != INSTANCE_MAGIC) { *st = fmi2Error; return NULL; }
    if (in->s.fsm == FMU_ST_FATAL) { *st = fmi2Fatal; return NULL; }
    if (!valid_fsm(in->s.fsm)) { *st = fatal(in, fn, "invalid instance state"); return NULL; }
    if (!(in->s.fsm & mask)) {
        if (in->s.fsm == FMU_ST_ERROR)
            fmu_log(in, fmi2Error, FMU_LOG_ERROR, "%s: the instance is in the error state; call fmi2Reset or fmi2FreeInstance", fn);
        else
            fail(in, "%s: not allowed in state '%s'", fn, state_name(in->s.fsm));
        *st = fmi2Error;
        return NULL;
    }
    if (fmu_log_enabled(in, FMU_LOG_ALL))
        fmu_log(in, fmi2OK, FMU_LOG_ALL, "%s", fn);
    return in;
}

#define ENTER(fn, mask)                                       \
    fmi2Status st_;                                           \
    fmu_instance *in = check(c, (mask), #fn, &st_);           \
    if (!in) return st_

/* ---------------------------------------------------------------- variables ---- */

static void set_start_values(fmu_state *s)
{
    for (int k = 0; k < N_VARS; k++) s->val[k] = FMU_VARS[k].start;
}

static const char *type_name(fmu_type t)
{
    return t == FMU_REAL ? "Real" : t == FMU_INTEGER ? "Integer" : t == FMU_BOOLEAN ? "Boolean" : "none (not used)";
}

/* 1 if vr names a variable (the model description may leave references unused: FMU_UNUSED) */
static int known_vr(fmi2ValueReference vr) { return vr < N_VARS && FMU_VARS[vr].type != FMU_UNUSED; }

/* Why `value` may not be given to variable vr now (NULL if it may). */
static const char *set_refusal(const fmu_instance *in, fmi2ValueReference vr, fmu_type t, double value)
{
    if (!known_vr(vr)) return "unknown value reference";
    const fmu_var *v = &FMU_VARS[vr];
    if (v->type != t) return "wrong type";
    const unsigned fsm = in->s.fsm;
    switch (v->causality) {
    case FMU_INPUT: break;
    case FMU_PARAMETER:
        if (v->variability == FMU_FIXED && fsm == FMU_ST_STEP_COMPLETE)
            return "fixed parameter, cannot change after initialization";
        break;
    default: return "not settable (only parameters and inputs are)";
    }
    if (!isfinite(value)) return "not a finite number";
    if (v->has_min && value < v->min) return "below its minimum";
    if (v->has_max && value > v->max) return "above its maximum";
    return NULL;
}

/* Why variable vr (< N_VARS) takes no input derivative (NULL if it takes one). */
static const char *derivative_refusal(fmi2ValueReference vr)
{
    const fmu_var *v = &FMU_VARS[vr];
    if (!MODEL_CAN_INTERPOLATE_INPUTS) return "the FMU does not interpolate inputs";
    if (v->causality != FMU_INPUT || v->type != FMU_REAL || v->variability != FMU_CONTINUOUS)
        return "not a continuous Real input";
    return model_input_derivative_refusal(vr);
}

static int any_input(const fmi2ValueReference vr[], size_t nvr)
{
    for (size_t k = 0; k < nvr; k++)
        if (FMU_VARS[vr[k]].causality == FMU_INPUT) return 1;
    return 0;
}

static fmi2Status set_values(fmu_instance *in, const char *fn, const fmi2ValueReference vr[], size_t nvr,
                             const double *values, fmu_type t)
{
    if (nvr > 0 && (!vr || !values)) return fail(in, "%s: NULL array with nvr = %zu", fn, nvr);
    /* validate everything first, so that a refused call changes nothing */
    int tunable_changed = 0;
    for (size_t k = 0; k < nvr; k++) {
        const char *why = set_refusal(in, vr[k], t, values[k]);
        if (why) {
            if (!known_vr(vr[k])) return fail(in, "%s: value reference %u: %s", fn, (unsigned)vr[k], why);
            const fmu_var *v = &FMU_VARS[vr[k]];
            if (v->has_min || v->has_max)
                return fail(in, "%s: %s = %g refused: %s (range [%g, %g])", fn, v->name, values[k], why,
                            v->has_min ? v->min : -INFINITY, v->has_max ? v->max : INFINITY);
            return fail(in, "%s: %s = %g refused: %s", fn, v->name, values[k], why);
        }
        if (FMU_VARS[vr[k]].causality == FMU_PARAMETER && in->s.fsm == FMU_ST_STEP_COMPLETE) tunable_changed = 1;
    }
    /* outputs that depend on inputs at the same instant follow them at the next get */
    const int stale = in->s.fsm == FMU_ST_STEP_COMPLETE && any_input(vr, nvr);
    if (!tunable_changed) {
        for (size_t k = 0; k < nvr; k++) in->s.val[vr[k]] = values[k];
        in->s.outputs_stale |= stale;
        return fmi2OK;
    }
    /* tunable parameters during the run: the wrapper, then the model validate the new set; undo
     * if refused */
    double old[N_VARS];
    memcpy(old, in->s.val, sizeof old);
    for (size_t k = 0; k < nvr; k++) in->s.val[vr[k]] = values[k];
    const int bad = fmu_nonpositive_parameter(in->s.val);
    if (bad >= 0) {
        const double x = in->s.val[bad];
        memcpy(in->s.val, old, sizeof old);
        return fail(in, "%s: %s = %g refused: must be > 0", fn, FMU_VARS[bad].name, x);
    }
    const unsigned fsm = in->s.fsm;
    fmi2Status st = model_tunables_changed(in);
    if (st > fmi2Warning) {
        memcpy(in->s.val, old, sizeof old);
        const fmu_var *v = &FMU_VARS[vr[0]];
        return fail(in, "%s: %s = %g%s refused by the model (values restored)", fn, v->name, values[0],
                    nvr > 1 ? " and the other values set with it" : "");
    }
    in->s.fsm = fsm;
    in->s.outputs_stale |= stale;
    return st;
}

static fmi2Status get_check(fmu_instance *in, const char *fn, const fmi2ValueReference vr[], size_t nvr,
                            const void *values, fmu_type t)
{
    if (nvr > 0 && (!vr || !values)) return fail(in, "%s: NULL array with nvr = %zu", fn, nvr);
    for (size_t k = 0; k < nvr; k++) {
        if (!known_vr(vr[k])) return fail(in, "%s: unknown value reference %u", fn, (unsigned)vr[k]);
        if (FMU_VARS[vr[k]].type != t)
            return fail(in, "%s: %s is of type %s", fn, FMU_VARS[vr[k]].name, type_name(FMU_VARS[vr[k]].type));
    }
    return fmi2OK;
}

/* Before outputs are read: bring those that depend on inputs set since the last step up to date. */
static void refresh_outputs(fmu_instance *in)
{
    if (in->s.outputs_stale && in->s.initialized) model_inputs_changed(in);
    in->s.outputs_stale = 0;
}

/* Strictly positive parameters, as the model lists them (config.h) */
static const fmi2ValueReference POSITIVE[] = {MODEL_POSITIVE_PARAMETERS};

int fmu_nonpositive_parameter(const double *val)
{
    for (size_t k = 0; k < sizeof POSITIVE / sizeof POSITIVE[0]; k++)
        if (!(val[POSITIVE[k]] > 0.0)) return (int)POSITIVE[k];
    return -1;
}

/* Integer values are held as doubles; the conversion saturates so that no value (a restored
 * state included) can overflow the cast. */
static fmi2Integer to_integer(double x)
{
    if (!(x == x)) return 0;
    if (x >= 2147483647.0) return 2147483647;
    if (x <= -2147483648.0) return (fmi2Integer)(-2147483647 - 1);
    return (fmi2Integer)x;
}

/* ---------------------------------------------------------------- inquiry, instance ---- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[])
{
    ENTER(fmi2SetDebugLogging, MASK_fmi2SetDebugLogging);
    if (nCategories > 0 && !categories) return fail(in, "fmi2SetDebugLogging: NULL categories with nCategories = %zu", nCategories);
    const unsigned all = FMU_LOG_ERROR | FMU_LOG_WARNING | FMU_LOG_EVENTS | FMU_LOG_ALL;
    unsigned mask = 0;
    for (size_t k = 0; k < nCategories; k++) {
        int found = 0;
        for (int j = 0; j < N_LOG_CATEGORIES; j++)
            if (categories[k] && strcmp(categories[k], LOG_CATEGORY[j]) == 0) { mask |= 1u << j; found = 1; }
        if (!found) return fail(in, "fmi2SetDebugLogging: unknown log category '%s'", categories[k] ? categories[k] : "(null)");
    }
    /* no categories: switch all; with categories, on = exactly those, off = those off, the rest kept */
    const unsigned current = in->logging_on ? in->log_mask : 0u;
    if (nCategories == 0) in->log_mask = loggingOn ? all : 0u;
    else in->log_mask = loggingOn ? mask : (current & ~mask);
    in->logging_on = in->log_mask != 0;
    return fmi2OK;
}

/* Errors before an instance exists (no instance struct on the stack: it can be large). */
static void instantiate_error(const fmi2CallbackFunctions *cb, const char *name, const char *fmt, ...) FMU_PRINTF(3, 4);
static void instantiate_error(const fmi2CallbackFunctions *cb, const char *name, const char *fmt, ...)
{
    if (!cb->logger) return;
    va_list ap;
    va_start(ap, fmt);
    log_vformat(cb, name, fmi2Error, FMU_LOG_ERROR, fmt, ap);
    va_end(ap);
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)fmuResourceLocation; /* the models need no resources */
    (void)visible;
    fmi2CallbackFunctions cb; /* all fields may be NULL, or the struct itself */
    memset(&cb, 0, sizeof cb);
    if (functions) cb = *functions;
    const char *name = instanceName ? instanceName : "";
    if (!instanceName || !*instanceName) {
        instantiate_error(&cb, name, "fmi2Instantiate: missing instance name");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        instantiate_error(&cb, name, "fmi2Instantiate: %s supports Co-Simulation only", MODEL_IDENTIFIER_STR);
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, MODEL_GUID) != 0) {
        instantiate_error(&cb, name, "fmi2Instantiate: GUID '%s' does not match %s", fmuGUID ? fmuGUID : "(null)", MODEL_GUID);
        return NULL;
    }
    fmu_instance *in = (fmu_instance *)fmu_calloc(&cb, 1, sizeof *in);
    if (!in) {
        instantiate_error(&cb, name, "fmi2Instantiate: out of memory");
        return NULL;
    }
    in->magic = INSTANCE_MAGIC;
    in->cb = cb;
    snprintf(in->name, sizeof in->name, "%s", name);
    /* loggingOn: errors, warnings and events; the per-call trace (logAll) costs a master much of
     * its time, so it comes only when asked for with fmi2SetDebugLogging */
    in->logging_on = loggingOn ? 1 : 0;
    in->log_mask = loggingOn ? LOG_AT_INSTANTIATION : 0u;
    in->s.fsm = FMU_ST_INSTANTIATED;
    set_start_values(&in->s);
    return in;
}

/* Frees in every state, fatal included: refusing would only leak the instance. */
void fmi2FreeInstance(fmi2Component c)
{
    fmu_instance *in = (fmu_instance *)c;
    if (!in || in->magic != INSTANCE_MAGIC) return;
    if (fmu_log_enabled(in, FMU_LOG_ALL)) fmu_log(in, fmi2OK, FMU_LOG_ALL, "fmi2FreeInstance");
    fmi2CallbackFunctions cb = in->cb;
    in->magic = 0;
    fmu_free(&cb, in);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    ENTER(fmi2SetupExperiment, MASK_fmi2SetupExperiment);
    (void)toleranceDefined; (void)tolerance; /* fixed-step: epsilon and h are parameters */
    if (!isfinite(startTime)) return fail(in, "fmi2SetupExperiment: startTime = %g is not finite", startTime);
    if (stopTimeDefined && !(stopTime >= startTime))
        return fail(in, "fmi2SetupExperiment: stopTime = %g is before startTime = %g", stopTime, startTime);
    in->s.start_time = startTime;
    in->s.stop_time = stopTime;
    in->s.stop_time_defined = stopTimeDefined ? 1 : 0;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    ENTER(fmi2EnterInitializationMode, MASK_fmi2EnterInitializationMode);
    in->s.time = in->s.start_time;
    in->s.fsm = FMU_ST_INIT_MODE;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    ENTER(fmi2ExitInitializationMode, MASK_fmi2ExitInitializationMode);
    for (int k = 0; k < N_VARS; k++) { /* every parameter and input against its range */
        const fmu_var *v = &FMU_VARS[k];
        if (v->causality != FMU_PARAMETER && v->causality != FMU_INPUT) continue;
        const double x = in->s.val[k];
        if (!isfinite(x) || (v->has_min && x < v->min) || (v->has_max && x > v->max))
            return fail(in, "fmi2ExitInitializationMode: %s = %g is out of its range [%g, %g]", v->name, x,
                        v->has_min ? v->min : -INFINITY, v->has_max ? v->max : INFINITY);
    }
    const int bad = fmu_nonpositive_parameter(in->s.val);
    if (bad >= 0)
        return fail(in, "fmi2ExitInitializationMode: %s = %g must be > 0", FMU_VARS[bad].name, in->s.val[bad]);
    in->s.last_successful_time = in->s.time;
    fmi2Status st = model_initialize(in);
    if (st > fmi2Warning) {
        memset(&in->s.d, 0, sizeof in->s.d); /* a half-built ModelData means nothing */
        return fail(in, "fmi2ExitInitializationMode: model initialization failed");
    }
    in->s.initialized = 1;
    in->s.fsm = FMU_ST_STEP_COMPLETE;
    return st;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    ENTER(fmi2Terminate, MASK_fmi2Terminate);
    in->s.fsm = FMU_ST_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    ENTER(fmi2Reset, MASK_fmi2Reset);
    memset(&in->s, 0, sizeof in->s); /* input derivatives 0 again, outputs not stale */
    in->s.fsm = FMU_ST_INSTANTIATED;
    set_start_values(&in->s);
    return fmi2OK;
}

/* ---------------------------------------------------------------- get / set ---- */

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    ENTER(fmi2GetReal, MASK_fmi2GetValue);
    if (get_check(in, "fmi2GetReal", vr, nvr, value, FMU_REAL) != fmi2OK) return fmi2Error;
    refresh_outputs(in);
    for (size_t k = 0; k < nvr; k++) value[k] = in->s.val[vr[k]];
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    ENTER(fmi2GetInteger, MASK_fmi2GetValue);
    if (get_check(in, "fmi2GetInteger", vr, nvr, value, FMU_INTEGER) != fmi2OK) return fmi2Error;
    refresh_outputs(in);
    for (size_t k = 0; k < nvr; k++) value[k] = to_integer(in->s.val[vr[k]]);
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    ENTER(fmi2GetBoolean, MASK_fmi2GetValue);
    if (get_check(in, "fmi2GetBoolean", vr, nvr, value, FMU_BOOLEAN) != fmi2OK) return fmi2Error;
    refresh_outputs(in);
    for (size_t k = 0; k < nvr; k++) value[k] = in->s.val[vr[k]] != 0.0 ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    ENTER(fmi2GetString, MASK_fmi2GetValue);
    if (nvr > 0 && (!vr || !value)) return fail(in, "fmi2GetString: NULL array with nvr = %zu", nvr);
    if (nvr > 0) return fail(in, "fmi2GetString: value reference %u: the model has no String variables", (unsigned)vr[0]);
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    ENTER(fmi2SetReal, MASK_fmi2SetValue);
    return set_values(in, "fmi2SetReal", vr, nvr, value, FMU_REAL);
}

#define SET_CONVERTED(fn, ctype, conv, t)                                                         \
    fmi2Status fn(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const ctype value[]) \
    {                                                                                              \
        ENTER(fn, MASK_fmi2SetValue);                                                              \
        double buf[N_VARS];                                                                        \
        if (nvr > 0 && (!vr || !value)) return fail(in, #fn ": NULL array with nvr = %zu", nvr);   \
        if (nvr > N_VARS) return fail(in, #fn ": nvr = %zu exceeds the %d variables", nvr, N_VARS); \
        for (size_t k = 0; k < nvr; k++) buf[k] = conv;                                            \
        return set_values(in, #fn, vr, nvr, buf, t);                                               \
    }
SET_CONVERTED(fmi2SetInteger, fmi2Integer, (double)value[k], FMU_INTEGER)
SET_CONVERTED(fmi2SetBoolean, fmi2Boolean, value[k] ? 1.0 : 0.0, FMU_BOOLEAN)

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    ENTER(fmi2SetString, MASK_fmi2SetValue);
    if (nvr > 0 && (!vr || !value)) return fail(in, "fmi2SetString: NULL array with nvr = %zu", nvr);
    if (nvr > 0) return fail(in, "fmi2SetString: value reference %u: the model has no String variables", (unsigned)vr[0]);
    return fmi2OK;
}

/* ---------------------------------------------------------------- FMU state ---- */

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    ENTER(fmi2GetFMUstate, MASK_fmi2FMUstate);
    if (!FMUstate) return fail(in, "fmi2GetFMUstate: NULL FMUstate pointer");
    saved_state *ss = (saved_state *)*FMUstate;
    if (ss && ss->magic != STATE_MAGIC) return fail(in, "fmi2GetFMUstate: *FMUstate is not a state of this FMU");
    if (!ss) {
        ss = (saved_state *)fmu_calloc(&in->cb, 1, sizeof *ss);
        if (!ss) return fail(in, "fmi2GetFMUstate: out of memory");
        ss->magic = STATE_MAGIC;
    }
    memcpy(&ss->s, &in->s, sizeof ss->s); /* bytewise, padding included: equal states, equal bytes */
    *FMUstate = ss;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    ENTER(fmi2SetFMUstate, MASK_fmi2FMUstate);
    const saved_state *ss = (const saved_state *)FMUstate;
    if (!ss || ss->magic != STATE_MAGIC) return fail(in, "fmi2SetFMUstate: not a state of this FMU");
    memcpy(&in->s, &ss->s, sizeof in->s); /* the mode, the input derivatives and whether the outputs
                                           * wait for a refresh come back too: the state is the whole instance */
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    ENTER(fmi2FreeFMUstate, MASK_fmi2FMUstate);
    if (!FMUstate || !*FMUstate) return fmi2OK;
    saved_state *ss = (saved_state *)*FMUstate;
    if (ss->magic != STATE_MAGIC) return fail(in, "fmi2FreeFMUstate: not a state of this FMU");
    ss->magic = 0;
    fmu_free(&in->cb, ss);
    *FMUstate = NULL;
    return fmi2OK;
}

/* Serialized layout (little-endian host order, same build):
 *   u32 magic | u32 format version | u64 layout id | u64 payload size | payload | u64 FNV-1a
 * The payload is the fmu_state struct, which holds no pointers; the FNV-1a sum covers everything
 * before it. Bump SERIAL_VERSION when the meaning of the bytes changes at equal sizes. */
#define SER_HEADER (4 + 4 + 8 + 8)
#define SER_SIZE (SER_HEADER + sizeof(fmu_state) + 8)

static uint64_t fnv1a(const unsigned char *p, size_t n, uint64_t h)
{
    for (size_t k = 0; k < n; k++) { h ^= p[k]; h *= 1099511628211ull; }
    return h;
}
#define FNV_SEED 14695981039346656037ull

/* The model's GUID and the sizes that fix the payload layout: a state from another model, or
 * from a build whose ModelData differs, is refused before its contents are looked at. */
static uint64_t layout_id(void)
{
    const uint64_t sizes[3] = {sizeof(fmu_state), sizeof(ModelData), N_VARS};
    uint64_t h = fnv1a((const unsigned char *)MODEL_GUID, strlen(MODEL_GUID), FNV_SEED);
    return fnv1a((const unsigned char *)sizes, sizeof sizes, h);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    ENTER(fmi2SerializedFMUstateSize, MASK_fmi2FMUstate);
    const saved_state *ss = (const saved_state *)FMUstate;
    if (!ss || ss->magic != STATE_MAGIC) return fail(in, "fmi2SerializedFMUstateSize: not a state of this FMU");
    if (!size) return fail(in, "fmi2SerializedFMUstateSize: NULL size pointer");
    *size = SER_SIZE;
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    ENTER(fmi2SerializeFMUstate, MASK_fmi2FMUstate);
    const saved_state *ss = (const saved_state *)FMUstate;
    if (!ss || ss->magic != STATE_MAGIC) return fail(in, "fmi2SerializeFMUstate: not a state of this FMU");
    if (!serializedState) return fail(in, "fmi2SerializeFMUstate: NULL buffer");
    if (size < SER_SIZE) return fail(in, "fmi2SerializeFMUstate: buffer of %zu bytes, %zu needed", size, (size_t)SER_SIZE);
    unsigned char *p = (unsigned char *)serializedState;
    const uint32_t magic = STATE_MAGIC, version = SERIAL_VERSION;
    const uint64_t id = layout_id();
    const uint64_t payload = sizeof(fmu_state);
    memcpy(p, &magic, 4); memcpy(p + 4, &version, 4); memcpy(p + 8, &id, 8); memcpy(p + 16, &payload, 8);
    memcpy(p + SER_HEADER, &ss->s, sizeof(fmu_state));
    const uint64_t sum = fnv1a(p, SER_HEADER + sizeof(fmu_state), FNV_SEED);
    memcpy(p + SER_HEADER + sizeof(fmu_state), &sum, 8);
    return fmi2OK;
}

/* Why a deserialized state may not be used (NULL if it may): everything an index, a loop bound
 * or a cast depends on is checked, so that even bytes with a forged checksum cannot make the
 * wrapper or the model read or write out of bounds. */
static const char *state_refusal(const fmu_state *t)
{
    if (!valid_fsm(t->fsm)) return "invalid instance state";
    if (!isfinite(t->time) || !isfinite(t->start_time) || !isfinite(t->last_successful_time))
        return "non-finite time";
    if (t->stop_time_defined != 0 && t->stop_time_defined != 1) return "invalid stop-time flag";
    if (t->initialized != 0 && t->initialized != 1) return "invalid initialization flag";
    const int must_be_initialized = t->fsm == FMU_ST_STEP_COMPLETE || t->fsm == FMU_ST_STEP_FAILED || t->fsm == FMU_ST_TERMINATED;
    const int cannot_be_initialized = t->fsm == FMU_ST_INSTANTIATED || t->fsm == FMU_ST_INIT_MODE;
    if ((must_be_initialized && !t->initialized) || (cannot_be_initialized && t->initialized))
        return "initialization flag contradicts the mode";
    if (t->stop_time_defined && isnan(t->stop_time)) return "invalid stop time";
    if (t->outputs_stale != 0 && t->outputs_stale != 1) return "invalid refresh flag";
    for (int k = 0; k < N_VARS; k++) {
        const fmu_var *v = &FMU_VARS[k];
        const double x = t->val[k];
        if (isnan(x)) return "NaN value";
        if (v->type != FMU_REAL && !(x == floor(x) && fabs(x) <= 2147483647.0)) return "non-integer Integer or Boolean value";
        if (v->causality == FMU_PARAMETER || v->causality == FMU_INPUT) {
            if (!isfinite(x) || (v->has_min && x < v->min) || (v->has_max && x > v->max)) return "parameter or input out of range";
        }
        if (t->input_der[k] != 0.0 && (!isfinite(t->input_der[k]) || derivative_refusal((fmi2ValueReference)k)))
            return "input derivative of a variable that takes none";
    }
    static const ModelData zero; /* before initialization the model data is all zero bytes */
    if (t->initialized ? !model_state_valid(&t->d) : memcmp(&t->d, &zero, sizeof zero) != 0)
        return "model data inconsistent";
    return NULL;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size, fmi2FMUstate *FMUstate)
{
    ENTER(fmi2DeSerializeFMUstate, MASK_fmi2FMUstate);
    if (!serializedState || !FMUstate) return fail(in, "fmi2DeSerializeFMUstate: NULL argument");
    if (size != SER_SIZE) return fail(in, "fmi2DeSerializeFMUstate: %zu bytes, expected %zu", size, (size_t)SER_SIZE);
    const unsigned char *p = (const unsigned char *)serializedState;
    uint32_t magic, version;
    uint64_t id, payload, sum;
    memcpy(&magic, p, 4); memcpy(&version, p + 4, 4); memcpy(&id, p + 8, 8); memcpy(&payload, p + 16, 8);
    memcpy(&sum, p + SER_HEADER + sizeof(fmu_state), 8);
    if (magic != STATE_MAGIC) return fail(in, "fmi2DeSerializeFMUstate: not a serialized state of this FMU");
    if (version != SERIAL_VERSION) return fail(in, "fmi2DeSerializeFMUstate: format version %u, expected %u", version, SERIAL_VERSION);
    if (id != layout_id()) return fail(in, "fmi2DeSerializeFMUstate: state of another model or build (GUID or layout differs)");
    if (payload != sizeof(fmu_state)) return fail(in, "fmi2DeSerializeFMUstate: payload size differs");
    if (sum != fnv1a(p, SER_HEADER + sizeof(fmu_state), FNV_SEED))
        return fail(in, "fmi2DeSerializeFMUstate: checksum mismatch (truncated or altered state)");
    saved_state *ss = (saved_state *)*FMUstate;
    if (ss && ss->magic != STATE_MAGIC) return fail(in, "fmi2DeSerializeFMUstate: *FMUstate is not a state of this FMU");
    /* validated in a heap copy (a state can be large for an importer's thread stack), so that a
     * refused one leaves *FMUstate as it was */
    saved_state *tmp = (saved_state *)fmu_calloc(&in->cb, 1, sizeof *tmp);
    if (!tmp) return fail(in, "fmi2DeSerializeFMUstate: out of memory");
    memcpy(&tmp->s, p + SER_HEADER, sizeof tmp->s);
    const char *why = state_refusal(&tmp->s);
    if (why) {
        fmu_free(&in->cb, tmp);
        return fail(in, "fmi2DeSerializeFMUstate: the state's contents are inconsistent (%s)", why);
    }
    tmp->magic = STATE_MAGIC;
    if (ss) { /* reuse the given state, as the standard suggests */
        memcpy(&ss->s, &tmp->s, sizeof ss->s);
        fmu_free(&in->cb, tmp);
    } else {
        ss = tmp;
    }
    *FMUstate = ss;
    return fmi2OK;
}

/* ---------------------------------------------------------------- derivatives ---- */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown[], size_t nUnknown,
                                        const fmi2ValueReference vKnown[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    ENTER(fmi2GetDirectionalDerivative, MASK_fmi2GetDirectionalDerivative);
    (void)vUnknown; (void)nUnknown; (void)vKnown; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    return fail(in, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false)");
}

/* Input and output derivatives of the first order (the model description's canInterpolateInputs and
 * maxOutputDerivativeOrder; model_input_derivative_refusal and model_output_derivatives in
 * fmu_model.h). Validated in full before anything is stored, like a set. */
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    ENTER(fmi2SetRealInputDerivatives, MASK_fmi2SetRealInputDerivatives);
    if (!MODEL_CAN_INTERPOLATE_INPUTS)
        return fail(in, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs=false)");
    if (nvr > 0 && (!vr || !order || !value)) return fail(in, "fmi2SetRealInputDerivatives: NULL array with nvr = %zu", nvr);
    for (size_t k = 0; k < nvr; k++) {
        if (!known_vr(vr[k])) return fail(in, "fmi2SetRealInputDerivatives: unknown value reference %u", (unsigned)vr[k]);
        const char *name = FMU_VARS[vr[k]].name, *why = derivative_refusal(vr[k]);
        if (why) return fail(in, "fmi2SetRealInputDerivatives: %s: %s", name, why);
        if (order[k] != 1)
            return fail(in, "fmi2SetRealInputDerivatives: %s: order %d refused: only the first derivative is used "
                        "(inputs are interpolated linearly)", name, (int)order[k]);
        if (!isfinite(value[k]))
            return fail(in, "fmi2SetRealInputDerivatives: %s: derivative %g refused: not a finite number", name, value[k]);
    }
    for (size_t k = 0; k < nvr; k++) in->s.input_der[vr[k]] = value[k];
    return fmi2OK;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    ENTER(fmi2GetRealOutputDerivatives, MASK_fmi2GetRealOutputDerivatives);
    if (MODEL_MAX_OUTPUT_DERIVATIVE_ORDER < 1)
        return fail(in, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder=0)");
    if (nvr > 0 && (!vr || !order || !value)) return fail(in, "fmi2GetRealOutputDerivatives: NULL array with nvr = %zu", nvr);
    for (size_t k = 0; k < nvr; k++) {
        if (!known_vr(vr[k])) return fail(in, "fmi2GetRealOutputDerivatives: unknown value reference %u", (unsigned)vr[k]);
        const fmu_var *v = &FMU_VARS[vr[k]];
        if (v->causality != FMU_OUTPUT || v->type != FMU_REAL)
            return fail(in, "fmi2GetRealOutputDerivatives: %s is not a Real output", v->name);
        if (order[k] < 1 || order[k] > MODEL_MAX_OUTPUT_DERIVATIVE_ORDER)
            return fail(in, "fmi2GetRealOutputDerivatives: %s: order %d refused (1 to maxOutputDerivativeOrder = %d)",
                        v->name, (int)order[k], MODEL_MAX_OUTPUT_DERIVATIVE_ORDER);
    }
    if (nvr == 0) return fmi2OK;
    if (!in->s.initialized) /* the error state before initialization: no trajectory to differentiate */
        return fail(in, "fmi2GetRealOutputDerivatives: the instance is not initialized");
    refresh_outputs(in);
    const int missing = model_output_derivatives(in, vr, nvr, value);
    if (missing < 0) return fmi2OK;
    fmu_log(in, fmi2Warning, FMU_LOG_WARNING,
            "fmi2GetRealOutputDerivatives: %s: no derivative is provided for it; the value is 0 (FMI 2.0: an order "
            "the model does not reach)", FMU_VARS[vr[missing]].name);
    return fmi2Warning;
}

/* ---------------------------------------------------------------- stepping ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    ENTER(fmi2DoStep, MASK_fmi2DoStep);
    (void)noSetFMUStatePriorToCurrentPoint;
    const double t = in->s.time, H = communicationStepSize;
    if (!(H > 0.0) || !isfinite(H)) return fail(in, "fmi2DoStep: communicationStepSize = %g must be > 0", H);
    if (!isfinite(currentCommunicationPoint) ||
        fabs(currentCommunicationPoint - t) > 1e-9 * fmax(1.0, fabs(t)))
        return fail(in, "fmi2DoStep: currentCommunicationPoint = %.17g is not the instance's time %.17g",
                    currentCommunicationPoint, t);
    if (in->s.stop_time_defined && currentCommunicationPoint + H > in->s.stop_time + 1e-9 * fmax(1.0, fabs(in->s.stop_time)))
        return fail(in, "fmi2DoStep: step to %.17g passes the stop time %.17g", currentCommunicationPoint + H, in->s.stop_time);
    in->s.time = currentCommunicationPoint;
    in->s.outputs_stale = 0; /* the step reads the inputs and computes every output */
    fmi2Status st = model_do_step(in, H);
    if (st == fmi2Discard) {
        /* the model left s.time (and everything else) at its last good state */
        in->s.fsm = FMU_ST_STEP_FAILED;
        in->s.last_successful_time = in->s.time;
    } else if (st > fmi2Discard) {
        return fail(in, "fmi2DoStep: the model failed at t = %.17g", in->s.time);
    } else {
        in->s.time = currentCommunicationPoint + H; /* land exactly on the master's grid */
        in->s.last_successful_time = in->s.time;
    }
#ifdef FMU_VR_INDEPENDENT
    in->s.val[FMU_VR_INDEPENDENT] = in->s.time;
#endif
    return st;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    ENTER(fmi2CancelStep, MASK_fmi2CancelStep);
    return fail(in, "fmi2CancelStep: no asynchronous step is in progress");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    ENTER(fmi2GetStatus, MASK_fmi2GetStatus);
    if (!value) return fail(in, "fmi2GetStatus: NULL value");
    if (s != fmi2DoStepStatus) return fail(in, "fmi2GetStatus: status kind %d not available", (int)s);
    *value = in->s.fsm == FMU_ST_STEP_FAILED ? fmi2Discard : fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    ENTER(fmi2GetRealStatus, MASK_fmi2GetStatus);
    if (!value) return fail(in, "fmi2GetRealStatus: NULL value");
    if (s != fmi2LastSuccessfulTime) return fail(in, "fmi2GetRealStatus: status kind %d not available", (int)s);
    *value = in->s.last_successful_time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    ENTER(fmi2GetIntegerStatus, MASK_fmi2GetStatus);
    (void)s; (void)value;
    return fail(in, "fmi2GetIntegerStatus: no integer status is provided");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    ENTER(fmi2GetBooleanStatus, MASK_fmi2GetStatus);
    if (!value) return fail(in, "fmi2GetBooleanStatus: NULL value");
    if (s != fmi2Terminated) return fail(in, "fmi2GetBooleanStatus: status kind %d not available", (int)s);
    *value = fmi2False; /* the models never ask to end the simulation */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    ENTER(fmi2GetStringStatus, MASK_fmi2GetStatus);
    if (!value) return fail(in, "fmi2GetStringStatus: NULL value");
    if (s != fmi2PendingStatus) return fail(in, "fmi2GetStringStatus: status kind %d not available", (int)s);
    *value = "";
    return fmi2OK;
}
