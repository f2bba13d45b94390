/* The version-neutral core of the FMI wrappers (fmu_core.c): the instance and its state, value
 * checks through the generated variable table, calling-sequence checks against a mask, the FMU
 * state with its validated serialization, and the one logging path. The thin layers fmi2_cs.c
 * (FMI 2.0) and fmi3_cs.c (FMI 3.0) own the standard's function signatures, their state tables
 * (one mask per function) and the translation of types; everything they refuse or accept is
 * decided here, so both versions give the same verdicts.
 *
 * Function names in messages come from the layer (`fn` arguments, fmu_layer.api), so a log line
 * names the function the importer called. */
#ifndef FMU_CORE_H
#define FMU_CORE_H

#include <stddef.h>

#include "config.h"

/* Status of the core and of the model hooks. The values are those of fmi2Status and fmi3Status
 * (OK, Warning, Discard, Error, Fatal), so the layers convert by a cast. */
typedef enum { FMU_OK = 0, FMU_WARNING = 1, FMU_DISCARD = 2, FMU_ERROR = 3, FMU_FATAL = 4 } fmu_status;

/* A value reference as the core sees it: the index of one scalar in fmu_state.val[] (the FMI 2
 * reference; an FMI 3 array is the run of scalars from its reference on). */
typedef unsigned int fmu_vr;

/* FMI2_FUNCTION_PREFIX or FMI3_FUNCTION_PREFIX (e.g. -DFMI2_FUNCTION_PREFIX=Bridge_) compiles the
 * FMU for static linking beside others in one program: the FMI functions get the prefix from the
 * standard's headers, and the other global names the wrapper and the model share get it here (the
 * physics modules have their own prefixes: rv_, nm_, bb_, ti_). */
#if defined(FMI2_FUNCTION_PREFIX)
#define FMU_NAME_PREFIX FMI2_FUNCTION_PREFIX
#elif defined(FMI3_FUNCTION_PREFIX)
#define FMU_NAME_PREFIX FMI3_FUNCTION_PREFIX
#endif
#ifdef FMU_NAME_PREFIX
#define FMU_PASTE_(a, b) a##b
#define FMU_PASTE(a, b) FMU_PASTE_(a, b)
#define FMU_PREFIXED(name) FMU_PASTE(FMU_NAME_PREFIX, name)
#define fmu_log FMU_PREFIXED(fmu_log)
#define fmu_log_enabled FMU_PREFIXED(fmu_log_enabled)
#define fmu_api FMU_PREFIXED(fmu_api)
#define fmu_nonpositive_parameter FMU_PREFIXED(fmu_nonpositive_parameter)
#define fmu_fail FMU_PREFIXED(fmu_fail)
#define fmu_enter FMU_PREFIXED(fmu_enter)
#define fmu_instantiate FMU_PREFIXED(fmu_instantiate)
#define fmu_free_instance FMU_PREFIXED(fmu_free_instance)
#define fmu_set_debug_logging FMU_PREFIXED(fmu_set_debug_logging)
#define fmu_setup_experiment FMU_PREFIXED(fmu_setup_experiment)
#define fmu_enter_initialization FMU_PREFIXED(fmu_enter_initialization)
#define fmu_exit_initialization FMU_PREFIXED(fmu_exit_initialization)
#define fmu_terminate FMU_PREFIXED(fmu_terminate)
#define fmu_reset FMU_PREFIXED(fmu_reset)
#define fmu_set_values FMU_PREFIXED(fmu_set_values)
#define fmu_get_check FMU_PREFIXED(fmu_get_check)
#define fmu_refresh_outputs FMU_PREFIXED(fmu_refresh_outputs)
#define fmu_to_integer FMU_PREFIXED(fmu_to_integer)
#define fmu_type_name FMU_PREFIXED(fmu_type_name)
#define fmu_known_vr FMU_PREFIXED(fmu_known_vr)
#define fmu_get_state FMU_PREFIXED(fmu_get_state)
#define fmu_set_state FMU_PREFIXED(fmu_set_state)
#define fmu_free_state FMU_PREFIXED(fmu_free_state)
#define fmu_serialized_size FMU_PREFIXED(fmu_serialized_size)
#define fmu_serialize FMU_PREFIXED(fmu_serialize)
#define fmu_deserialize FMU_PREFIXED(fmu_deserialize)
#define fmu_set_input_derivatives FMU_PREFIXED(fmu_set_input_derivatives)
#define fmu_output_derivatives FMU_PREFIXED(fmu_output_derivatives)
#define fmu_do_step FMU_PREFIXED(fmu_do_step)
#endif

/* A function a model exports beside the FMI ones (e.g. for the Python package's linear analysis),
 * declared as the standard's headers declare theirs. */
#if defined(_WIN32) || defined(__CYGWIN__)
#define FMU_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define FMU_EXPORT __attribute__((visibility("default")))
#else
#define FMU_EXPORT
#endif

/* printf-style checking of the logging functions' formats. MinGW's GCC checks `printf` against
 * the Microsoft runtime, which lacks %zu; the wrapper formats with MinGW's own C99 printf
 * (__USE_MINGW_ANSI_STDIO), so it is checked as gnu_printf there. */
#if defined(__MINGW32__)
#define FMU_PRINTF(fmt, args) __attribute__((format(gnu_printf, fmt, args)))
#elif defined(__GNUC__)
#define FMU_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define FMU_PRINTF(fmt, args)
#endif

/* Instance states, one bit each. The FMI 2.0 Co-Simulation states; FMI 3.0 calls step complete
 * "Step Mode" and step failed "Step Discarded". FMI 3.0's Configuration Mode, Event Mode and the
 * others are never entered by these FMUs (no structural parameters, no event mode), so they have
 * no bit: a saved state holding one is refused. */
enum {
    FMU_ST_INSTANTIATED = 1u << 0,
    FMU_ST_INIT_MODE = 1u << 1,
    FMU_ST_STEP_COMPLETE = 1u << 2,
    FMU_ST_STEP_FAILED = 1u << 3,
    FMU_ST_TERMINATED = 1u << 4,
    FMU_ST_ERROR = 1u << 5,
    FMU_ST_FATAL = 1u << 6
};
#define FMU_N_STATES 7

/* Log categories declared in every model description, in this order. */
enum { FMU_LOG_ERROR = 1u << 0, FMU_LOG_WARNING = 1u << 1, FMU_LOG_EVENTS = 1u << 2, FMU_LOG_ALL = 1u << 3 };

/* Everything that GetFMUstate saves: no pointers, so it serializes as bytes. */
typedef struct {
    unsigned fsm;
    double time;                 /* current communication point, s */
    double start_time, stop_time;
    int stop_time_defined;
    int initialized;             /* 1 from a successful ExitInitializationMode to Reset;
                                  * before that, ModelData is all zero bytes */
    double last_successful_time; /* fmi2GetRealStatus(fmi2LastSuccessfulTime), fmi3DoStep's lastSuccessfulTime */
    double val[N_VARS];
    ModelData d;
    double input_der[N_VARS];    /* first time derivatives of the continuous Real inputs, as
                                  * fmi2SetRealInputDerivatives set them (0 for every other variable,
                                  * and until set; always 0 in FMI 3.0, which has no such call); like
                                  * a value, each holds until it is set again */
    int outputs_stale;           /* inputs were set since the outputs were last computed; the next
                                  * get refreshes them (model_inputs_changed). Saved with the state:
                                  * a state saved between a set and a get refreshes when restored,
                                  * one saved after a step keeps the outputs the step computed. */
} fmu_state;

struct fmu_host;

/* What a layer tells the core about its FMI version. */
typedef struct {
    const char *api;                           /* "fmi2" or "fmi3": prefix of function names in messages */
    const char *token_name;                    /* what the version calls MODEL_GUID ("GUID", "instantiation token") */
    const char *state_names[FMU_N_STATES];     /* the standard's name of each state bit */
    /* Passes one finished message to the importer's logger (host->logger, not NULL). */
    void (*emit)(const struct fmu_host *host, const char *instance_name, fmu_status status, const char *category,
                 const char *message);
} fmu_layer;

/* The importer's side of an instance, as the layer received it. Five pointers, in this order:
 * the instance layout up to fmu_state is the same as that of the FMI 2.0-only wrapper before it
 * (tests/fmi2_ctypes.py reads the state field at that offset). */
typedef struct fmu_host {
    const fmu_layer *layer;
    void *env;                                /* componentEnvironment / instanceEnvironment */
    void (*logger)(void);                     /* the importer's logger in the layer's type, or NULL */
    void *(*alloc)(size_t n, size_t size);    /* FMI 2.0 memory functions, or NULL (FMI 3.0 has none) */
    void (*dealloc)(void *p);
} fmu_host;

typedef struct fmu_instance {
    unsigned magic;
    char name[128];
    fmu_host host;
    int logging_on;
    unsigned log_mask;
    fmu_state s;
} fmu_instance;

/* ---- logging ---- */

/* The one logging path: errors are always passed to the logger; other categories only when
 * logging is on and the category is enabled. */
void fmu_log(const fmu_instance *in, fmu_status status, unsigned category, const char *fmt, ...) FMU_PRINTF(4, 5);
int fmu_log_enabled(const fmu_instance *in, unsigned category);
/* The prefix of the layer's function names, "fmi2" or "fmi3", for a model's message that names
 * the call it answers ("%sDoStep: ..."): the FMI 2.0 messages keep their text, the FMI 3.0 ones
 * name fmi3DoStep. Never NULL. */
const char *fmu_api(const fmu_instance *in);
/* Logs the message as an error and puts the instance in the error state (until Reset). */
fmu_status fmu_fail(fmu_instance *in, const char *fmt, ...) FMU_PRINTF(2, 3);

/* ---- calling sequence ---- */

/* The instance behind an importer's handle if it is one of ours in a state of `mask`, else NULL
 * with *st the status to return (Error, with a log line naming fn and the state; Fatal for a
 * corrupted instance; Error without a message for a NULL or foreign handle: no logger to reach). */
fmu_instance *fmu_enter(void *handle, unsigned mask, const char *fn, fmu_status *st);

/* ---- instance life cycle ---- */

/* A new instance in state instantiated with the start values, or NULL after logging why (missing
 * name, then kind_refusal if the layer gives one (e.g. not Co-Simulation), GUID/instantiation
 * token that is not MODEL_GUID, out of memory). */
fmu_instance *fmu_instantiate(const fmu_host *host, const char *fn, const char *name, const char *guid, int logging_on,
                              const char *kind_refusal);
/* Frees in every state, fatal included: refusing would only leak the instance. */
void fmu_free_instance(void *handle, const char *fn);
fmu_status fmu_set_debug_logging(fmu_instance *in, const char *fn, int on, size_t n, const char *const categories[]);
fmu_status fmu_setup_experiment(fmu_instance *in, const char *fn, double start_time, int stop_time_defined,
                                double stop_time);
void fmu_enter_initialization(fmu_instance *in);
/* Checks every parameter and input, then model_initialize; step complete on success. */
fmu_status fmu_exit_initialization(fmu_instance *in, const char *fn);
void fmu_terminate(fmu_instance *in);
void fmu_reset(fmu_instance *in);

/* ---- values (held as doubles in s.val[], indexed by fmu_vr) ---- */

/* Sets nvr scalars after validating all of them (reference, type, causality and variability in
 * the current state, finite, min/max; tunable changes also MODEL_POSITIVE_PARAMETERS and
 * model_tunables_changed): a refused call changes nothing. */
fmu_status fmu_set_values(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const double *values,
                          fmu_type t);
/* FMU_OK if every vr[k] is a variable of type t (values may be NULL only when nvr = 0). */
fmu_status fmu_get_check(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const void *values,
                         fmu_type t);
/* Before outputs are read: bring those that depend on inputs set since the last step up to date. */
void fmu_refresh_outputs(fmu_instance *in);
/* Integer values are held as doubles; the conversion saturates (a restored state included). */
int fmu_to_integer(double x);
const char *fmu_type_name(fmu_type t);
/* 1 if vr names a variable: below N_VARS and not a reference the description leaves unused */
int fmu_known_vr(fmu_vr vr);
/* The value reference of the first parameter in MODEL_POSITIVE_PARAMETERS (config.h: those that
 * must be strictly > 0, which an inclusive min in the model description cannot say) whose value
 * in val[] is not > 0, or -1 if there is none. Checked at ExitInitializationMode and on every
 * tunable change; a model can use it outside FMI calls too. */
int fmu_nonpositive_parameter(const double *val);

/* ---- FMU state: saved copies of fmu_state, and their serialization ---- */

fmu_status fmu_get_state(fmu_instance *in, const char *fn, void **state);
fmu_status fmu_set_state(fmu_instance *in, const char *fn, const void *state);
fmu_status fmu_free_state(fmu_instance *in, const char *fn, void **state);
fmu_status fmu_serialized_size(fmu_instance *in, const char *fn, const void *state, size_t *size);
fmu_status fmu_serialize(fmu_instance *in, const char *fn, const void *state, unsigned char *bytes, size_t size);
/* Refuses bytes of another size, format version, model or build layout, a wrong checksum, and
 * contents that could make the wrapper or the model misbehave; a refused call leaves *state as it was. */
fmu_status fmu_deserialize(fmu_instance *in, const char *fn, const unsigned char *bytes, size_t size, void **state);

/* ---- derivatives and stepping ---- */

/* First-order input derivatives (canInterpolateInputs), validated in full before any is stored. */
fmu_status fmu_set_input_derivatives(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const int order[],
                                     const double value[]);
/* First-order output derivatives of Real outputs (maxOutputDerivativeOrder = 1). */
fmu_status fmu_output_derivatives(fmu_instance *in, const char *fn, const fmu_vr vr[], size_t nvr, const int order[],
                                  double value[]);
/* One communication step from t over H. On FMU_DISCARD the instance is step failed and
 * s.last_successful_time the model's last good time; FMU_ERROR for bad arguments or a model failure. */
fmu_status fmu_do_step(fmu_instance *in, const char *fn, double t, double H);

#endif
