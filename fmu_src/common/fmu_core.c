/* The version-neutral core of the FMI wrappers (fmu_core.h): calling-sequence checks against the
 * layer's mask, value access through the generated variable table, FMU state save/restore and
 * validated serialization, and the one logging path. The physics lives in the model's own files
 * (fmu_model.h); the FMI 2.0 and 3.0 signatures in fmi2_cs.c and fmi3_cs.c. */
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

static const char *const LOG_CATEGORY[] = {"logStatusError", "logStatusWarning", "logEvents", "logAll"};
#define N_LOG_CATEGORIES 4
#define LOG_AT_INSTANTIATION (FMU_LOG_ERROR | FMU_LOG_WARNING | FMU_LOG_EVENTS)

typedef struct {
    unsigned magic;
    fmu_state s;
} saved_state;

/* ---------------------------------------------------------------- memory and logging ---- */

/* The importer's memory functions (FMI 2.0 only) are used only when the model description allows
 * it (canNotUseMemoryManagementFunctions = false, MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS 0) and both
 * are given; otherwise the C library's, so that importers passing none (or only one) still work. */
#ifndef MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS
#define MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS 0
#endif
static int use_callbacks(const fmu_host *h)
{
    return !MODEL_CAN_NOT_USE_MEMORY_FUNCTIONS && h->alloc && h->dealloc;
}

static void *fmu_calloc(const fmu_host *h, size_t n, size_t size)
{
    void *p = use_callbacks(h) ? h->alloc(n, size) : calloc(n, size);
    if (p) memset(p, 0, n * size); /* an importer's allocator need not zero */
    return p;
}

static void fmu_dealloc(const fmu_host *h, void *p)
{
    if (!p) return;
    if (use_callbacks(h)) h->dealloc(p);
    else free(p);
}

const char *fmu_api(const fmu_instance *in)
{
    return in && in->host.layer && in->host.layer->api ? in->host.layer->api : "fmi";
}

int fmu_log_enabled(const fmu_instance *in, unsigned category)
{
    if (!in || !in->host.logger) return 0;
    if (category == FMU_LOG_ERROR) return 1;
    return in->logging_on && (in->log_mask & (category | FMU_LOG_ALL));
}

static const char *category_name(unsigned category)
{
    for (int k = 0; k < N_LOG_CATEGORIES; k++)
        if (category == (1u << k)) return LOG_CATEGORY[k];
    return "logAll";
}

static void log_vformat(const fmu_host *h, const char *name, fmu_status status, unsigned category, const char *fmt,
                        va_list ap)
{
    char msg[512];
    vsnprintf(msg, sizeof msg, fmt, ap);
    h->layer->emit(h, name, status, category_name(category), msg);
}

void fmu_log(const fmu_instance *in, fmu_status status, unsigned category, const char *fmt, ...)
{
    if (!fmu_log_enabled(in, category)) return;
    va_list ap;
    va_start(ap, fmt);
    log_vformat(&in->host, in->name, status, category, fmt, ap);
    va_end(ap);
}

/* An error ends the instance's usefulness until Reset (FMI 2.0 fmi2Error, FMI 3.0 fmi3Error). */
fmu_status fmu_fail(fmu_instance *in, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "%s", msg);
    in->s.fsm = FMU_ST_ERROR;
    return FMU_ERROR;
}

static const char *state_name(const fmu_instance *in, unsigned fsm)
{
    for (int k = 0; k < FMU_N_STATES; k++)
        if (fsm == (1u << k)) return in->host.layer->state_names[k];
    return "fatal";
}

static int valid_fsm(unsigned fsm)
{
    return fsm == FMU_ST_INSTANTIATED || fsm == FMU_ST_INIT_MODE || fsm == FMU_ST_STEP_COMPLETE ||
           fsm == FMU_ST_STEP_FAILED || fsm == FMU_ST_TERMINATED || fsm == FMU_ST_ERROR;
}

/* Fatal is kept for one cause: the instance's own memory no longer makes sense. */
static fmu_status fatal(fmu_instance *in, const char *fn, const char *what)
{
    in->s.fsm = FMU_ST_FATAL;
    fmu_log(in, FMU_FATAL, FMU_LOG_ERROR, "%s: %s; the instance is corrupted, only %sFreeInstance is possible", fn, what,
            in->host.layer->api);
    return FMU_FATAL;
}

fmu_instance *fmu_enter(void *handle, unsigned mask, const char *fn, fmu_status *st)
{
    fmu_instance *in = (fmu_instance *)handle;
    *st = FMU_OK;
    if (!in || in->magic != INSTANCE_MAGIC) { *st = FMU_ERROR; return NULL; }
    if (in->s.fsm == FMU_ST_FATAL) { *st = FMU_FATAL; return NULL; }
    if (!valid_fsm(in->s.fsm)) { *st = fatal(in, fn, "invalid instance state"); return NULL; }
    if (!(in->s.fsm & mask)) {
        if (in->s.fsm == FMU_ST_ERROR)
            fmu_log(in, FMU_ERROR, FMU_LOG_ERROR, "%s: the instance is in the error state; call %sReset or %sFreeInstance",
                    fn, in->host.layer->api, in->host.layer->api);
        else
            fmu_fail(in, "%s: not allowed in state '%s'", fn, state_name(in, in->s.fsm));
        *st = FMU_ERROR;
        return NULL;
    }
    if (fmu_log_enabled(in, FMU_LOG_ALL))
        fmu_log(in, FMU_OK, FMU_LOG_ALL, "%s", fn);
    return in;
}

/* ---------------------------------------------------------------- variables ---- */

static void set_start_values(fmu_state *s)
{
    for (int k = 0; k < N_VARS; k++) s->val[k] = FMU_VARS[k].start;
}

/* 1 if vr names a variable (the model description may leave references unused: FMU_UNUSED) */
int fmu_known_vr(fmu_vr vr) { return vr < N_VARS && FMU_VARS[vr].type != FMU_UNUSED; }

const char *fmu_type_name(fmu_type t)
{
    return t == FMU_REAL ? "Real" : t == FMU_INTEGER ? "Integer" : t == FMU_BOOLEAN ? "Boolean" : "none (not used)";
}

/* Why `value` may not be given to variable vr now (NULL if it may). */
static const char *set_refusal(const fmu_instance *in, fmu_vr vr, fmu_type t, double value)
{
    if (!fmu_known_vr(vr)) return "unknown value reference";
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
static const char *derivative_refusal(fmu_vr vr)
{
    const fmu_var *v = &FMU_VARS[vr];
    if (!MODEL_CAN_INTERPOLATE_INPUTS) return "the FMU does not interpolate inputs";
    if (v->causality != FMU_INPUT || v->type != FMU_REAL || v->variability != FMU_CONTINUOUS)
        return "not a continuous Real input";
    return model_input_derivative_refusal(vr);
}

fmu_status fmu_set_values(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const double *values,
                          fmu_type t)
{
    if (nvr > 0 && (!vr || !values)) return fmu_fail(in, "%s: NULL array with nvr = %zu", fn, nvr);
    /* validate everything first, so that a refused call changes nothing */
    int tunable_changed = 0, inputs = 0;
    for (size_t k = 0; k < nvr; k++) {
        const char *why = set_refusal(in, vr[k], t, values[k]);
        if (why) {
            if (!fmu_known_vr(vr[k])) return fmu_fail(in, "%s: value reference %u: %s", fn, (unsigned)vr[k], why);
            const fmu_var *v = &FMU_VARS[vr[k]];
            if (v->has_min || v->has_max)
                return fmu_fail(in, "%s: %s = %g refused: %s (range [%g, %g])", fn, v->name, values[k], why,
                                v->has_min ? v->min : -INFINITY, v->has_max ? v->max : INFINITY);
            return fmu_fail(in, "%s: %s = %g refused: %s", fn, v->name, values[k], why);
        }
        if (FMU_VARS[vr[k]].causality == FMU_PARAMETER && in->s.fsm == FMU_ST_STEP_COMPLETE) tunable_changed = 1;
        if (FMU_VARS[vr[k]].causality == FMU_INPUT) inputs = 1;
    }
    /* outputs that depend on inputs at the same instant follow them at the next get */
    const int stale = in->s.fsm == FMU_ST_STEP_COMPLETE && inputs;
    if (!tunable_changed) {
        for (size_t k = 0; k < nvr; k++) in->s.val[vr[k]] = values[k];
        in->s.outputs_stale |= stale;
        return FMU_OK;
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
        return fmu_fail(in, "%s: %s = %g refused: must be > 0", fn, FMU_VARS[bad].name, x);
    }
    const unsigned fsm = in->s.fsm;
    fmu_status st = model_tunables_changed(in);
    if (st > FMU_WARNING) {
        memcpy(in->s.val, old, sizeof old);
        const fmu_var *v = &FMU_VARS[vr[0]];
        return fmu_fail(in, "%s: %s = %g%s refused by the model (values restored)", fn, v->name, values[0],
                        nvr > 1 ? " and the other values set with it" : "");
    }
    in->s.fsm = fsm;
    in->s.outputs_stale |= stale;
    return st;
}

fmu_status fmu_get_check(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const void *values,
                         fmu_type t)
{
    if (nvr > 0 && (!vr || !values)) return fmu_fail(in, "%s: NULL array with nvr = %zu", fn, nvr);
    for (size_t k = 0; k < nvr; k++) {
        if (!fmu_known_vr(vr[k])) return fmu_fail(in, "%s: unknown value reference %u", fn, (unsigned)vr[k]);
        if (FMU_VARS[vr[k]].type != t)
            return fmu_fail(in, "%s: %s is of type %s", fn, FMU_VARS[vr[k]].name, fmu_type_name(FMU_VARS[vr[k]].type));
    }
    return FMU_OK;
}

void fmu_refresh_outputs(fmu_instance *in)
{
    if (in->s.outputs_stale && in->s.initialized) model_inputs_changed(in);
    in->s.outputs_stale = 0;
}

/* Strictly positive parameters, as the model lists them (config.h) */
static const fmu_vr POSITIVE[] = {MODEL_POSITIVE_PARAMETERS};

int fmu_nonpositive_parameter(const double *val)
{
    for (size_t k = 0; k < sizeof POSITIVE / sizeof POSITIVE[0]; k++)
        if (!(val[POSITIVE[k]] > 0.0)) return (int)POSITIVE[k];
    return -1;
}

int fmu_to_integer(double x)
{
    if (!(x == x)) return 0;
    if (x >= 2147483647.0) return 2147483647;
    if (x <= -2147483648.0) return -2147483647 - 1;
    return (int)x;
}

/* ---------------------------------------------------------------- instance ---- */

fmu_status fmu_set_debug_logging(fmu_instance *in, const char *fn, int on, size_t n, const char *const categories[])
{
    if (n > 0 && !categories) return fmu_fail(in, "%s: NULL categories with nCategories = %zu", fn, n);
    const unsigned all = FMU_LOG_ERROR | FMU_LOG_WARNING | FMU_LOG_EVENTS | FMU_LOG_ALL;
    unsigned mask = 0;
    for (size_t k = 0; k < n; k++) {
        int found = 0;
        for (int j = 0; j < N_LOG_CATEGORIES; j++)
            if (categories[k] && strcmp(categories[k], LOG_CATEGORY[j]) == 0) { mask |= 1u << j; found = 1; }
        if (!found) return fmu_fail(in, "%s: unknown log category '%s'", fn, categories[k] ? categories[k] : "(null)");
    }
    /* no categories: switch all; with categories, on = exactly those, off = those off, the rest kept */
    const unsigned current = in->logging_on ? in->log_mask : 0u;
    if (n == 0) in->log_mask = on ? all : 0u;
    else in->log_mask = on ? mask : (current & ~mask);
    in->logging_on = in->log_mask != 0;
    return FMU_OK;
}

/* Errors before an instance exists (no instance struct on the stack: it can be large). */
static void instantiate_error(const fmu_host *h, const char *name, const char *fmt, ...) FMU_PRINTF(3, 4);
static void instantiate_error(const fmu_host *h, const char *name, const char *fmt, ...)
{
    if (!h->logger) return;
    va_list ap;
    va_start(ap, fmt);
    log_vformat(h, name, FMU_ERROR, FMU_LOG_ERROR, fmt, ap);
    va_end(ap);
}

fmu_instance *fmu_instantiate(const fmu_host *host, const char *fn, const char *instance_name, const char *guid,
                              int logging_on, const char *kind_refusal)
{
    const char *name = instance_name ? instance_name : "";
    if (!instance_name || !*instance_name) {
        instantiate_error(host, name, "%s: missing instance name", fn);
        return NULL;
    }
    if (kind_refusal) {
        instantiate_error(host, name, "%s: %s", fn, kind_refusal);
        return NULL;
    }
    if (!guid || strcmp(guid, MODEL_GUID) != 0) {
        instantiate_error(host, name, "%s: %s '%s' does not match %s", fn, host->layer->token_name,
                          guid ? guid : "(null)", MODEL_GUID);
        return NULL;
    }
    fmu_instance *in = (fmu_instance *)fmu_calloc(host, 1, sizeof *in);
    if (!in) {
        instantiate_error(host, name, "%s: out of memory", fn);
        return NULL;
    }
    in->magic = INSTANCE_MAGIC;
    in->host = *host;
    snprintf(in->name, sizeof in->name, "%s", name);
    /* loggingOn: errors, warnings and events; the per-call trace (logAll) costs a master much of
     * its time, so it comes only when asked for with SetDebugLogging */
    in->logging_on = logging_on ? 1 : 0;
    in->log_mask = logging_on ? LOG_AT_INSTANTIATION : 0u;
    in->s.fsm = FMU_ST_INSTANTIATED;
    set_start_values(&in->s);
    return in;
}

void fmu_free_instance(void *handle, const char *fn)
{
    fmu_instance *in = (fmu_instance *)handle;
    if (!in || in->magic != INSTANCE_MAGIC) return;
    if (fmu_log_enabled(in, FMU_LOG_ALL)) fmu_log(in, FMU_OK, FMU_LOG_ALL, "%s", fn);
    const fmu_host h = in->host;
    in->magic = 0;
    fmu_dealloc(&h, in);
}

fmu_status fmu_setup_experiment(fmu_instance *in, const char *fn, double start_time, int stop_time_defined,
                                double stop_time)
{
    if (!isfinite(start_time)) return fmu_fail(in, "%s: startTime = %g is not finite", fn, start_time);
    if (stop_time_defined && !(stop_time >= start_time))
        return fmu_fail(in, "%s: stopTime = %g is before startTime = %g", fn, stop_time, start_time);
    in->s.start_time = start_time;
    in->s.stop_time = stop_time;
    in->s.stop_time_defined = stop_time_defined ? 1 : 0;
    return FMU_OK;
}

void fmu_enter_initialization(fmu_instance *in)
{
    in->s.time = in->s.start_time;
    in->s.fsm = FMU_ST_INIT_MODE;
}

fmu_status fmu_exit_initialization(fmu_instance *in, const char *fn)
{
    for (int k = 0; k < N_VARS; k++) { /* every parameter and input against its range */
        const fmu_var *v = &FMU_VARS[k];
        if (v->causality != FMU_PARAMETER && v->causality != FMU_INPUT) continue;
        const double x = in->s.val[k];
        if (!isfinite(x) || (v->has_min && x < v->min) || (v->has_max && x > v->max))
            return fmu_fail(in, "%s: %s = %g is out of its range [%g, %g]", fn, v->name, x,
                            v->has_min ? v->min : -INFINITY, v->has_max ? v->max : INFINITY);
    }
    const int bad = fmu_nonpositive_parameter(in->s.val);
    if (bad >= 0) return fmu_fail(in, "%s: %s = %g must be > 0", fn, FMU_VARS[bad].name, in->s.val[bad]);
    in->s.last_successful_time = in->s.time;
    fmu_status st = model_initialize(in);
    if (st > FMU_WARNING) {
        memset(&in->s.d, 0, sizeof in->s.d); /* a half-built ModelData means nothing */
        return fmu_fail(in, "%s: model initialization failed", fn);
    }
    in->s.initialized = 1;
    in->s.fsm = FMU_ST_STEP_COMPLETE;
    return st;
}

void fmu_terminate(fmu_instance *in) { in->s.fsm = FMU_ST_TERMINATED; }

void fmu_reset(fmu_instance *in)
{
    memset(&in->s, 0, sizeof in->s); /* input derivatives 0 again, outputs not stale */
    in->s.fsm = FMU_ST_INSTANTIATED;
    set_start_values(&in->s);
}

/* ---------------------------------------------------------------- FMU state ---- */

fmu_status fmu_get_state(fmu_instance *in, const char *fn, void **state)
{
    if (!state) return fmu_fail(in, "%s: NULL FMUstate pointer", fn);
    saved_state *ss = (saved_state *)*state;
    if (ss && ss->magic != STATE_MAGIC) return fmu_fail(in, "%s: *FMUstate is not a state of this FMU", fn);
    if (!ss) {
        ss = (saved_state *)fmu_calloc(&in->host, 1, sizeof *ss);
        if (!ss) return fmu_fail(in, "%s: out of memory", fn);
        ss->magic = STATE_MAGIC;
    }
    memcpy(&ss->s, &in->s, sizeof ss->s); /* bytewise, padding included: equal states, equal bytes */
    *state = ss;
    return FMU_OK;
}

fmu_status fmu_set_state(fmu_instance *in, const char *fn, const void *state)
{
    const saved_state *ss = (const saved_state *)state;
    if (!ss || ss->magic != STATE_MAGIC) return fmu_fail(in, "%s: not a state of this FMU", fn);
    memcpy(&in->s, &ss->s, sizeof in->s); /* the mode, the input derivatives and whether the outputs
                                           * wait for a refresh come back too: the state is the whole instance */
    return FMU_OK;
}

fmu_status fmu_free_state(fmu_instance *in, const char *fn, void **state)
{
    if (!state || !*state) return FMU_OK;
    saved_state *ss = (saved_state *)*state;
    if (ss->magic != STATE_MAGIC) return fmu_fail(in, "%s: not a state of this FMU", fn);
    ss->magic = 0;
    fmu_dealloc(&in->host, ss);
    *state = NULL;
    return FMU_OK;
}

/* Serialized layout (little-endian host order, same build):
 *   u32 magic | u32 format version | u64 layout id | u64 payload size | payload | u64 FNV-1a
 * The payload is the fmu_state struct, which holds no pointers; the FNV-1a sum covers everything
 * before it. Bump SERIAL_VERSION when the meaning of the bytes changes at equal sizes. The format
 * is the same for both FMI versions (the state is version-neutral). */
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

fmu_status fmu_serialized_size(fmu_instance *in, const char *fn, const void *state, size_t *size)
{
    const saved_state *ss = (const saved_state *)state;
    if (!ss || ss->magic != STATE_MAGIC) return fmu_fail(in, "%s: not a state of this FMU", fn);
    if (!size) return fmu_fail(in, "%s: NULL size pointer", fn);
    *size = SER_SIZE;
    return FMU_OK;
}

fmu_status fmu_serialize(fmu_instance *in, const char *fn, const void *state, unsigned char *p, size_t size)
{
    const saved_state *ss = (const saved_state *)state;
    if (!ss || ss->magic != STATE_MAGIC) return fmu_fail(in, "%s: not a state of this FMU", fn);
    if (!p) return fmu_fail(in, "%s: NULL buffer", fn);
    if (size < SER_SIZE) return fmu_fail(in, "%s: buffer of %zu bytes, %zu needed", fn, size, (size_t)SER_SIZE);
    const uint32_t magic = STATE_MAGIC, version = SERIAL_VERSION;
    const uint64_t id = layout_id();
    const uint64_t payload = sizeof(fmu_state);
    memcpy(p, &magic, 4); memcpy(p + 4, &version, 4); memcpy(p + 8, &id, 8); memcpy(p + 16, &payload, 8);
    memcpy(p + SER_HEADER, &ss->s, sizeof(fmu_state));
    const uint64_t sum = fnv1a(p, SER_HEADER + sizeof(fmu_state), FNV_SEED);
    memcpy(p + SER_HEADER + sizeof(fmu_state), &sum, 8);
    return FMU_OK;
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
        if (t->input_der[k] != 0.0 && (!isfinite(t->input_der[k]) || derivative_refusal((fmu_vr)k)))
            return "input derivative of a variable that takes none";
    }
    static const ModelData zero; /* before initialization the model data is all zero bytes */
    if (t->initialized ? !model_state_valid(&t->d) : memcmp(&t->d, &zero, sizeof zero) != 0)
        return "model data inconsistent";
    return NULL;
}

fmu_status fmu_deserialize(fmu_instance *in, const char *fn, const unsigned char *p, size_t size, void **state)
{
    if (!p || !state) return fmu_fail(in, "%s: NULL argument", fn);
    if (size != SER_SIZE) return fmu_fail(in, "%s: %zu bytes, expected %zu", fn, size, (size_t)SER_SIZE);
    uint32_t magic, version;
    uint64_t id, payload, sum;
    memcpy(&magic, p, 4); memcpy(&version, p + 4, 4); memcpy(&id, p + 8, 8); memcpy(&payload, p + 16, 8);
    memcpy(&sum, p + SER_HEADER + sizeof(fmu_state), 8);
    if (magic != STATE_MAGIC) return fmu_fail(in, "%s: not a serialized state of this FMU", fn);
    if (version != SERIAL_VERSION) return fmu_fail(in, "%s: format version %u, expected %u", fn, version, SERIAL_VERSION);
    if (id != layout_id()) return fmu_fail(in, "%s: state of another model or build (GUID or layout differs)", fn);
    if (payload != sizeof(fmu_state)) return fmu_fail(in, "%s: payload size differs", fn);
    if (sum != fnv1a(p, SER_HEADER + sizeof(fmu_state), FNV_SEED))
        return fmu_fail(in, "%s: checksum mismatch (truncated or altered state)", fn);
    saved_state *ss = (saved_state *)*state;
    if (ss && ss->magic != STATE_MAGIC) return fmu_fail(in, "%s: *FMUstate is not a state of this FMU", fn);
    /* validated in a heap copy (a state can be large for an importer's thread stack), so that a
     * refused one leaves *state as it was */
    saved_state *tmp = (saved_state *)fmu_calloc(&in->host, 1, sizeof *tmp);
    if (!tmp) return fmu_fail(in, "%s: out of memory", fn);
    memcpy(&tmp->s, p + SER_HEADER, sizeof tmp->s);
    const char *why = state_refusal(&tmp->s);
    if (why) {
        fmu_dealloc(&in->host, tmp);
        return fmu_fail(in, "%s: the state's contents are inconsistent (%s)", fn, why);
    }
    tmp->magic = STATE_MAGIC;
    if (ss) { /* reuse the given state, as the standard suggests */
        memcpy(&ss->s, &tmp->s, sizeof ss->s);
        fmu_dealloc(&in->host, tmp);
    } else {
        ss = tmp;
    }
    *state = ss;
    return FMU_OK;
}

/* ---------------------------------------------------------------- derivatives ---- */

fmu_status fmu_set_input_derivatives(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const int order[],
                                     const double value[])
{
    if (!MODEL_CAN_INTERPOLATE_INPUTS) return fmu_fail(in, "%s: not supported (canInterpolateInputs=false)", fn);
    if (nvr > 0 && (!vr || !order || !value)) return fmu_fail(in, "%s: NULL array with nvr = %zu", fn, nvr);
    for (size_t k = 0; k < nvr; k++) {
        if (!fmu_known_vr(vr[k])) return fmu_fail(in, "%s: unknown value reference %u", fn, (unsigned)vr[k]);
        const char *name = FMU_VARS[vr[k]].name, *why = derivative_refusal(vr[k]);
        if (why) return fmu_fail(in, "%s: %s: %s", fn, name, why);
        if (order[k] != 1)
            return fmu_fail(in, "%s: %s: order %d refused: only the first derivative is used "
                            "(inputs are interpolated linearly)", fn, name, order[k]);
        if (!isfinite(value[k]))
            return fmu_fail(in, "%s: %s: derivative %g refused: not a finite number", fn, name, value[k]);
    }
    for (size_t k = 0; k < nvr; k++) in->s.input_der[vr[k]] = value[k];
    return FMU_OK;
}

fmu_status fmu_output_derivatives(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const int order[],
                                  double value[])
{
    if (MODEL_MAX_OUTPUT_DERIVATIVE_ORDER < 1) return fmu_fail(in, "%s: not supported (maxOutputDerivativeOrder=0)", fn);
    if (nvr > 0 && (!vr || !order || !value)) return fmu_fail(in, "%s: NULL array with nvr = %zu", fn, nvr);
    for (size_t k = 0; k < nvr; k++) {
        if (!fmu_known_vr(vr[k])) return fmu_fail(in, "%s: unknown value reference %u", fn, (unsigned)vr[k]);
        const fmu_var *v = &FMU_VARS[vr[k]];
        if (v->causality != FMU_OUTPUT || v->type != FMU_REAL)
            return fmu_fail(in, "%s: %s is not a Real output", fn, v->name);
        if (order[k] < 1 || order[k] > MODEL_MAX_OUTPUT_DERIVATIVE_ORDER)
            return fmu_fail(in, "%s: %s: order %d refused (1 to maxOutputDerivativeOrder = %d)", fn, v->name, order[k],
                            MODEL_MAX_OUTPUT_DERIVATIVE_ORDER);
    }
    if (nvr == 0) return FMU_OK;
    if (!in->s.initialized) /* the error state before initialization: no trajectory to differentiate */
        return fmu_fail(in, "%s: the instance is not initialized", fn);
    fmu_refresh_outputs(in);
    const int missing = model_output_derivatives(in, vr, nvr, value);
    if (missing < 0) return FMU_OK;
    fmu_log(in, FMU_WARNING, FMU_LOG_WARNING,
            "%s: %s: no derivative is provided for it; the value is 0 (FMI 2.0: an order the model does not reach)",
            fn, FMU_VARS[vr[missing]].name);
    return FMU_WARNING;
}

/* ---------------------------------------------------------------- stepping ---- */

fmu_status fmu_do_step(fmu_instance *in, const char *fn, double t_point, double H)
{
    const double t = in->s.time;
    if (!(H > 0.0) || !isfinite(H)) return fmu_fail(in, "%s: communicationStepSize = %g must be > 0", fn, H);
    if (!isfinite(t_point) || fabs(t_point - t) > 1e-9 * fmax(1.0, fabs(t)))
        return fmu_fail(in, "%s: currentCommunicationPoint = %.17g is not the instance's time %.17g", fn, t_point, t);
    if (in->s.stop_time_defined && t_point + H > in->s.stop_time + 1e-9 * fmax(1.0, fabs(in->s.stop_time)))
        return fmu_fail(in, "%s: step to %.17g passes the stop time %.17g", fn, t_point + H, in->s.stop_time);
    in->s.time = t_point;
    in->s.outputs_stale = 0; /* the step reads the inputs and computes every output */
    fmu_status st = model_do_step(in, H);
    if (st == FMU_DISCARD) {
        /* the model left s.time (and everything else) at its last good state */
        in->s.fsm = FMU_ST_STEP_FAILED;
        in->s.last_successful_time = in->s.time;
    } else if (st > FMU_DISCARD) {
        return fmu_fail(in, "%s: the model failed at t = %.17g", fn, in->s.time);
    } else {
        in->s.time = t_point + H; /* land exactly on the master's grid */
        in->s.last_successful_time = in->s.time;
    }
#ifdef FMU_VR_INDEPENDENT
    in->s.val[FMU_VR_INDEPENDENT] = in->s.time;
#endif
    return st;
}
