/* A small FMI 2.0 Co-Simulation master for what the Python tests cannot reach: NULL callbacks
 * and missing memory functions, instances in threads, FMU state round trips in plain C (also
 * under AddressSanitizer and Valgrind), counting allocations inside fmi2DoStep, and runs whose
 * outputs and serialized states are compared across platforms (the win64 build under wine).
 *
 *   fmi_driver callbacks SO PLAN          NULL / partial callback structs, NULL arguments
 *   fmi_driver threads   SO PLAN N STEPS  N instances in N threads == the same run sequentially
 *   fmi_driver state     SO PLAN          get/set/free, serialize/deserialize, refused bytes
 *   fmi_driver run       SO PLAN [T]      one full simulation to T (default: the plan's stop)
 *   fmi_driver noalloc   SO PLAN STEPS    allocations during STEPS fmi2DoStep calls (built
 *                                         with -DDRIVER_COUNT_ALLOC only, glibc)
 *   fmi_driver trace     SO PLAN T1 T2 STATE OUT   run to T1, write the serialized state to the
 *                                         file STATE, run on to T2 writing every Real after each
 *                                         step to OUT (raw doubles)
 *   fmi_driver resume    SO PLAN STATE T1 T2 OUT   a fresh instance from the serialized STATE
 *                                         (saved at T1), run on to T2 writing OUT as `trace` does
 *   fmi_driver couple    SO1 PLAN1 SO2 PLAN2 LINKS T OUT   two FMUs in one process, coupled
 *                                         (Gauss-Seidel: SO2 steps first) through LINKS, to T,
 *                                         writing every Real of both after each step to OUT
 *
 * Built with -DDRIVER_LINKED='X(RailVehicle) X(Bridge)' and linked with those FMUs' sources, each
 * compiled with -DFMI2_FUNCTION_PREFIX=<identifier>_, the driver takes an identifier for SO and
 * calls the prefixed functions linked into it.
 *
 * SO is the FMU's shared library (.so, or .dll in the Windows build of this same file), PLAN
 * the file tests/c/fmu_plan.py writes from its model description, with optional start values
 * and inputs linear in time. Each subcommand prints "<name>: ok"-style lines and exits non-zero
 * on the first failed check, saying which. */
#if defined(__MINGW32__) && !defined(__USE_MINGW_ANSI_STDIO)
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf (%zu) */
#endif
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#include <pthread.h>
#endif

#include "fmi2FunctionTypes.h"

#include "driver_lib.h"

/* ------------------------------------------------------------------ allocation counting ---- */
#ifdef DRIVER_COUNT_ALLOC
/* glibc's own entry points: the driver's malloc family interposes the whole process, the
 * FMU's shared library included, and counts while `counting` is set. */
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);
static unsigned long n_alloc;
static int counting;
void *malloc(size_t n)
{
    if (__atomic_load_n(&counting, __ATOMIC_RELAXED)) __atomic_add_fetch(&n_alloc, 1, __ATOMIC_RELAXED);
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t k)
{
    if (__atomic_load_n(&counting, __ATOMIC_RELAXED)) __atomic_add_fetch(&n_alloc, 1, __ATOMIC_RELAXED);
    return __libc_calloc(n, k);
}
void *realloc(void *p, size_t n)
{
    if (__atomic_load_n(&counting, __ATOMIC_RELAXED)) __atomic_add_fetch(&n_alloc, 1, __ATOMIC_RELAXED);
    return __libc_realloc(p, n);
}
void free(void *p) { __libc_free(p); }
#endif

/* ------------------------------------------------------------------------ the FMU's API ---- */

typedef struct {
    lib_handle lib;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetDebugLoggingTYPE *SetDebugLogging;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2ResetTYPE *Reset;
    fmi2GetRealTYPE *GetReal;
    fmi2GetIntegerTYPE *GetInteger;
    fmi2GetBooleanTYPE *GetBoolean;
    fmi2GetStringTYPE *GetString;
    fmi2SetRealTYPE *SetReal;
    fmi2SetIntegerTYPE *SetInteger;
    fmi2SetBooleanTYPE *SetBoolean;
    fmi2SetStringTYPE *SetString;
    fmi2GetFMUstateTYPE *GetFMUstate;
    fmi2SetFMUstateTYPE *SetFMUstate;
    fmi2FreeFMUstateTYPE *FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE *SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE *SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE *DeSerializeFMUstate;
    fmi2DoStepTYPE *DoStep;
    fmi2CancelStepTYPE *CancelStep;
    fmi2GetStatusTYPE *GetStatus;
    fmi2GetRealStatusTYPE *GetRealStatus;
    fmi2GetBooleanStatusTYPE *GetBooleanStatus;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2GetVersionTYPE *GetVersion;
} api;

/* the functions the driver calls, X(a, name) for fmi2<name> */
#define API_FUNCTIONS(X, a)                                                                                   \
    X(a, Instantiate) X(a, FreeInstance) X(a, SetDebugLogging) X(a, SetupExperiment)                          \
    X(a, EnterInitializationMode) X(a, ExitInitializationMode) X(a, Terminate) X(a, Reset) X(a, GetReal)      \
    X(a, GetInteger) X(a, GetBoolean) X(a, GetString) X(a, SetReal) X(a, SetInteger) X(a, SetBoolean)         \
    X(a, SetString) X(a, GetFMUstate) X(a, SetFMUstate) X(a, FreeFMUstate) X(a, SerializedFMUstateSize)       \
    X(a, SerializeFMUstate) X(a, DeSerializeFMUstate) X(a, DoStep) X(a, CancelStep) X(a, GetStatus)           \
    X(a, GetRealStatus) X(a, GetBooleanStatus) X(a, GetTypesPlatform) X(a, GetVersion)

#define LOAD(a, name)                                                       \
    do {                                                                    \
        any_fn sym_ = lib_symbol((a)->lib, "fmi2" #name);                   \
        CHECK(sym_ != NULL, "symbol fmi2%s missing", #name);                \
        memcpy(&(a)->name, &sym_, sizeof sym_);                             \
    } while (0);

#ifdef DRIVER_LINKED
/* the prefixed functions of the FMUs linked in */
#define DECLARE_ONE(id, name) fmi2##name##TYPE id##_fmi2##name;
#define DECLARE_FMU(id) API_FUNCTIONS(DECLARE_ONE, id)
#define X DECLARE_FMU
DRIVER_LINKED
#undef X
#define LINK_ONE(id, name) a->name = id##_fmi2##name;
#define LINK_FMU(id)                                \
    if (strcmp(so, #id) == 0) {                     \
        API_FUNCTIONS(LINK_ONE, id)                 \
        a->lib = NULL;                              \
        return;                                     \
    }
#endif

static void load_api(api *a, const char *so)
{
#ifdef DRIVER_LINKED
#define X LINK_FMU
    DRIVER_LINKED
#undef X
    CHECK(0, "%s is not linked into this driver", so);
#else
    a->lib = lib_open(so);
    CHECK(a->lib != NULL, "loading %s: %s", so, lib_error());
    API_FUNCTIONS(LOAD, a)
#endif
}

/* ---------------------------------------------------------------------------- the plan ---- */
#define MAX_VARS 4096
typedef struct {
    char guid[128];
    int memory_functions;
    double step, stop;
    int n;
    char type[MAX_VARS];            /* 'R', 'I', 'B' */
    char causality[MAX_VARS][24];
    char variability[MAX_VARS][24];
    double start[MAX_VARS];
    int n_real;
    fmi2ValueReference real_vr[MAX_VARS];
    int input_vr;                   /* first Real input, or -1 */
    /* scenario: Real start values set in initialization mode, and Real inputs a + b t set
     * before every step (and at initialization) */
    int n_start, n_input;
    fmi2ValueReference start_vr[MAX_VARS], in_vr[MAX_VARS];
    double start_value[MAX_VARS], in_a[MAX_VARS], in_b[MAX_VARS];
} plan;

static void read_plan(plan *p, const char *path)
{
    FILE *f = fopen(path, "r");
    char line[512];
    CHECK(f != NULL, "cannot open plan %s", path);
    memset(p, 0, sizeof *p);
    p->step = 1e-3;
    p->stop = 1.0;
    p->input_vr = -1;
    while (fgets(line, sizeof line, f)) {
        unsigned vr;
        char t, caus[24], var[24];
        double x;
        if (sscanf(line, "guid %127s", p->guid) == 1) continue;
        if (sscanf(line, "memory_functions %d", &p->memory_functions) == 1) continue;
        if (sscanf(line, "step %lf", &p->step) == 1) continue;
        if (sscanf(line, "stop %lf", &p->stop) == 1) continue;
        double b;
        if (sscanf(line, "start %u %lf", &vr, &x) == 2) {
            CHECK(p->n_start < MAX_VARS, "too many start values");
            p->start_vr[p->n_start] = vr;
            p->start_value[p->n_start++] = x;
            continue;
        }
        if (sscanf(line, "input %u %lf %lf", &vr, &x, &b) == 3) {
            CHECK(p->n_input < MAX_VARS, "too many inputs");
            p->in_vr[p->n_input] = vr;
            p->in_a[p->n_input] = x;
            p->in_b[p->n_input++] = b;
            continue;
        }
        if (sscanf(line, "var %u %c %23s %23s %lf", &vr, &t, caus, var, &x) == 5) {
            CHECK(vr < MAX_VARS, "value reference %u too large for the driver", vr);
            p->type[vr] = t;
            strcpy(p->causality[vr], caus);
            strcpy(p->variability[vr], var);
            p->start[vr] = x;
            if ((int)vr + 1 > p->n) p->n = (int)vr + 1;
        }
    }
    fclose(f);
    CHECK(p->guid[0] && p->n > 0, "plan %s has no guid or no variables", path);
    for (int k = 0; k < p->n; k++) {
        if (p->type[k] == 'R') p->real_vr[p->n_real++] = (fmi2ValueReference)k;
        if (p->type[k] == 'R' && p->input_vr < 0 && strcmp(p->causality[k], "input") == 0) p->input_vr = k;
    }
}

/* ---------------------------------------------------------------------------- logging ---- */
typedef struct {
    int verbose;
    unsigned long messages, errors;
} log_sink;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    log_sink *sink = (log_sink *)env;
    if (!sink) return;
    sink->messages++;
    if (status >= fmi2Error) sink->errors++;
    if (sink->verbose) {
        va_list ap;
        va_start(ap, message);
        fprintf(stderr, "[%s %s %d] ", name ? name : "?", category ? category : "?", (int)status);
        vfprintf(stderr, message, ap);
        fprintf(stderr, "\n");
        va_end(ap);
    }
}

/* A counting allocator handed to the FMU (thread-safe counters). */
typedef struct {
    unsigned long allocs, frees;
} alloc_count;
static alloc_count *counter_of(void);
static void *count_alloc(size_t n, size_t size)
{
    __atomic_add_fetch(&counter_of()->allocs, 1, __ATOMIC_RELAXED);
    return calloc(n, size);
}
static void count_free(void *p)
{
    if (p) __atomic_add_fetch(&counter_of()->frees, 1, __ATOMIC_RELAXED);
    free(p);
}
/* The allocator callbacks carry no context in FMI 2.0, so their counters live in one place. */
static alloc_count *counter_of(void)
{
    static alloc_count c;
    return &c;
}

/* --------------------------------------------------------------------------- one run ---- */
typedef struct {
    const api *a;
    const plan *p;
    const fmi2CallbackFunctions *cb; /* may be NULL */
    double input;                    /* value for the first Real input (if any) */
    int steps;
    double *out;                     /* steps * n_real values, or NULL */
    const char *name;
} run_args;

/* the scenario's inputs at time t */
static void set_inputs(const api *a, const plan *p, fmi2Component c, double t)
{
    double x[MAX_VARS];
    if (p->n_input == 0) return;
    for (int k = 0; k < p->n_input; k++) x[k] = p->in_a[k] + p->in_b[k] * t;
    CHECK(a->SetReal(c, p->in_vr, (size_t)p->n_input, x) == fmi2OK, "set inputs at t = %g", t);
}

static fmi2Component start(const api *a, const plan *p, const fmi2CallbackFunctions *cb, const char *name,
                           double input)
{
    fmi2Component c = a->Instantiate(name, fmi2CoSimulation, p->guid, NULL, cb, fmi2False, fmi2False);
    CHECK(c != NULL, "fmi2Instantiate failed (%s)", name);
    CHECK(a->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK, "setup");
    CHECK(a->EnterInitializationMode(c) == fmi2OK, "enter initialization");
    if (p->input_vr >= 0) {
        const fmi2ValueReference vr = (fmi2ValueReference)p->input_vr;
        CHECK(a->SetReal(c, &vr, 1, &input) == fmi2OK, "set input");
    }
    if (p->n_start > 0)
        CHECK(a->SetReal(c, p->start_vr, (size_t)p->n_start, p->start_value) == fmi2OK, "set start values");
    set_inputs(a, p, c, 0.0);
    CHECK(a->ExitInitializationMode(c) == fmi2OK, "exit initialization (%s)", name);
    return c;
}

static void steps(const api *a, const plan *p, fmi2Component c, double *t, int n, double *out)
{
    for (int k = 0; k < n; k++) {
        set_inputs(a, p, c, *t);
        CHECK(a->DoStep(c, *t, p->step, fmi2True) == fmi2OK, "fmi2DoStep at t = %g", *t);
        *t += p->step;
        if (out) CHECK(a->GetReal(c, p->real_vr, (size_t)p->n_real, out + (size_t)k * (size_t)p->n_real) == fmi2OK, "get");
    }
}

static void *run_thread(void *arg)
{
    run_args *r = (run_args *)arg;
    const api *a = r->a;
    fmi2Component c = start(a, r->p, r->cb, r->name, r->input);
    double t = 0.0;
    const int half = r->steps / 2;
    steps(a, r->p, c, &t, half, r->out);
    /* halfway, a round trip through bytes (these calls too may run in a small thread stack) */
    fmi2FMUstate st = NULL, back = NULL;
    size_t size;
    CHECK(a->GetFMUstate(c, &st) == fmi2OK && a->SerializedFMUstateSize(c, st, &size) == fmi2OK, "state");
    fmi2Byte *buf = (fmi2Byte *)malloc(size);
    CHECK(buf != NULL, "out of memory");
    CHECK(a->SerializeFMUstate(c, st, buf, size) == fmi2OK && a->DeSerializeFMUstate(c, buf, size, &back) == fmi2OK &&
          a->SetFMUstate(c, back) == fmi2OK, "state round trip");
    CHECK(a->FreeFMUstate(c, &st) == fmi2OK && a->FreeFMUstate(c, &back) == fmi2OK, "free states");
    free(buf);
    steps(a, r->p, c, &t, r->steps - half, r->out ? r->out + (size_t)half * (size_t)r->p->n_real : NULL);
    CHECK(r->a->Terminate(c) == fmi2OK, "terminate");
    r->a->FreeInstance(c);
    return NULL;
}

/* one instance's run in a thread with a stack of `stack` bytes: POSIX or Windows threads */
#ifdef _WIN32
typedef HANDLE thread_handle;
static DWORD WINAPI thread_main(LPVOID arg)
{
    run_thread(arg);
    return 0;
}
static int thread_start(thread_handle *th, run_args *r, size_t stack)
{
    *th = CreateThread(NULL, stack, thread_main, r, STACK_SIZE_PARAM_IS_A_RESERVATION, NULL);
    return *th != NULL ? 0 : -1;
}
static void thread_join(thread_handle th)
{
    WaitForSingleObject(th, INFINITE);
    CloseHandle(th);
}
#else
typedef pthread_t thread_handle;
static int thread_start(thread_handle *th, run_args *r, size_t stack)
{
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0 || pthread_attr_setstacksize(&attr, stack) != 0) return -1;
    const int rc = pthread_create(th, &attr, run_thread, r);
    pthread_attr_destroy(&attr);
    return rc;
}
static void thread_join(thread_handle th) { pthread_join(th, NULL); }
#endif

static double *new_out(const plan *p, int n)
{
    double *o = (double *)calloc((size_t)n * (size_t)p->n_real, sizeof(double));
    CHECK(o != NULL, "out of memory");
    return o;
}

/* ------------------------------------------------------------------------ subcommands ---- */

static void one_run(const api *a, const plan *p, const fmi2CallbackFunctions *cb, double *out, int n)
{
    run_args r = {a, p, cb, 0.0, n, out, "driver"};
    run_thread(&r);
}

static int cmd_callbacks(const api *a, const plan *p)
{
    const int n = 20;
    const size_t bytes = (size_t)n * (size_t)p->n_real * sizeof(double);
    log_sink sink = {0, 0, 0};
    double *ref = new_out(p, n), *o = new_out(p, n);
    alloc_count *cnt = counter_of();

    one_run(a, p, NULL, ref, n); /* no callback struct at all */
    fmi2CallbackFunctions empty;
    memset(&empty, 0, sizeof empty);
    one_run(a, p, &empty, o, n);
    CHECK(memcmp(ref, o, bytes) == 0, "all-NULL callbacks changed the results");
    fmi2CallbackFunctions log_only = {logger, NULL, NULL, NULL, &sink};
    one_run(a, p, &log_only, o, n);
    CHECK(memcmp(ref, o, bytes) == 0, "a logger changed the results");

    fmi2CallbackFunctions both = {logger, count_alloc, count_free, NULL, &sink};
    memset(cnt, 0, sizeof *cnt);
    one_run(a, p, &both, o, n);
    CHECK(memcmp(ref, o, bytes) == 0, "memory functions changed the results");
    if (p->memory_functions) CHECK(cnt->allocs > 0, "memory functions allowed but not used");
    else CHECK(cnt->allocs == 0, "canNotUseMemoryManagementFunctions=true, yet allocateMemory was called %lu times", cnt->allocs);
    CHECK(cnt->allocs == cnt->frees, "%lu allocations, %lu frees", cnt->allocs, cnt->frees);
    printf("callbacks: memory functions used %lu times (allowed: %d), all freed\n", cnt->allocs, p->memory_functions);

    fmi2CallbackFunctions alloc_only = {logger, count_alloc, NULL, NULL, &sink};
    memset(cnt, 0, sizeof *cnt);
    one_run(a, p, &alloc_only, o, n); /* must not allocate with a function it cannot free with */
    CHECK(cnt->allocs == 0, "allocateMemory without freeMemory was used");
    CHECK(memcmp(ref, o, bytes) == 0, "allocate-only callbacks changed the results");
    CHECK(sink.errors == 0, "%lu error messages in clean runs", sink.errors);

    /* NULL everywhere it may come: the NULL instance, NULL pointers for results */
    a->FreeInstance(NULL);
    CHECK(a->DoStep(NULL, 0.0, 0.1, fmi2False) == fmi2Error, "DoStep(NULL)");
    CHECK(a->Reset(NULL) == fmi2Error && a->Terminate(NULL) == fmi2Error, "NULL instance");
    CHECK(a->GetReal(NULL, NULL, 0, NULL) == fmi2Error, "GetReal(NULL)");
    CHECK(a->SetDebugLogging(NULL, fmi2True, 0, NULL) == fmi2Error, "SetDebugLogging(NULL)");
    CHECK(a->GetFMUstate(NULL, NULL) == fmi2Error, "GetFMUstate(NULL)");
    CHECK(a->CancelStep(NULL) == fmi2Error, "CancelStep(NULL)");
    CHECK(strcmp(a->GetVersion(), "2.0") == 0 && strcmp(a->GetTypesPlatform(), "default") == 0, "inquiry");
    CHECK(a->Instantiate("x", fmi2CoSimulation, NULL, NULL, NULL, fmi2False, fmi2False) == NULL, "NULL GUID");
    CHECK(a->Instantiate(NULL, fmi2CoSimulation, p->guid, NULL, NULL, fmi2False, fmi2False) == NULL, "NULL name");
    char longname[600];
    memset(longname, 'n', sizeof longname - 1);
    longname[sizeof longname - 1] = '\0';
    fmi2Component c = a->Instantiate(longname, fmi2CoSimulation, p->guid, NULL, &log_only, fmi2True, fmi2True);
    CHECK(c != NULL, "a long instance name");
    fmi2Status s;
    fmi2Real r;
    size_t size;
    fmi2FMUstate st = NULL;
    CHECK(a->GetFMUstate(c, NULL) == fmi2Error && a->Reset(c) == fmi2OK, "GetFMUstate(c, NULL)");
    CHECK(a->SerializedFMUstateSize(c, NULL, &size) == fmi2Error && a->Reset(c) == fmi2OK, "size of NULL state");
    CHECK(a->DeSerializeFMUstate(c, NULL, 10, &st) == fmi2Error && st == NULL && a->Reset(c) == fmi2OK, "NULL bytes");
    CHECK(a->SetFMUstate(c, NULL) == fmi2Error && a->Reset(c) == fmi2OK, "SetFMUstate(NULL)");
    CHECK(a->FreeFMUstate(c, NULL) == fmi2OK && a->FreeFMUstate(c, &st) == fmi2OK, "FreeFMUstate of nothing");
    CHECK(a->SetDebugLogging(c, fmi2True, 2, NULL) == fmi2Error && a->Reset(c) == fmi2OK, "NULL categories");
    CHECK(a->SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK && a->EnterInitializationMode(c) == fmi2OK &&
          a->ExitInitializationMode(c) == fmi2OK, "init after refusals");
    CHECK(a->GetStatus(c, fmi2DoStepStatus, NULL) == fmi2Error && a->Reset(c) == fmi2OK, "GetStatus(NULL)");
    CHECK(a->SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK && a->EnterInitializationMode(c) == fmi2OK &&
          a->ExitInitializationMode(c) == fmi2OK, "init");
    CHECK(a->GetRealStatus(c, fmi2LastSuccessfulTime, &r) == fmi2OK && r == 0.0, "last successful time");
    CHECK(a->GetString(c, NULL, 0, NULL) == fmi2OK && a->SetString(c, NULL, 0, NULL) == fmi2OK, "no strings");
    CHECK(a->GetStatus(c, fmi2DoStepStatus, &s) == fmi2OK && s == fmi2OK, "status");
    a->FreeInstance(c);
    free(ref);
    free(o);
    printf("callbacks: ok\n");
    return 0;
}

static int cmd_threads(const api *a, const plan *p, int n, int nsteps)
{
    CHECK(n >= 1 && n <= 64 && nsteps >= 1, "bad thread or step count");
    const size_t bytes = (size_t)nsteps * (size_t)p->n_real * sizeof(double);
    run_args seq[64], par[64];
    thread_handle th[64];
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    char names[64][16];
    for (int i = 0; i < n; i++) {
        snprintf(names[i], sizeof names[i], "inst%d", i);
        /* a different input per instance (when there is one), so that cross-talk would show */
        run_args r = {a, p, &cb, 1e-4 * (double)i, nsteps, new_out(p, nsteps), names[i]};
        seq[i] = r;
        r.out = new_out(p, nsteps);
        par[i] = r;
    }
    for (int i = 0; i < n; i++) run_thread(&seq[i]);
    /* 512 KiB stacks, as an importer's worker threads may have (macOS's default for them) */
    for (int i = 0; i < n; i++) CHECK(thread_start(&th[i], &par[i], 512 * 1024) == 0, "starting thread %d", i);
    for (int i = 0; i < n; i++) thread_join(th[i]);
    int distinct = 0;
    for (int i = 0; i < n; i++) {
        CHECK(memcmp(seq[i].out, par[i].out, bytes) == 0, "instance %d differs between threaded and sequential runs", i);
        if (i > 0 && memcmp(seq[i].out, seq[0].out, bytes) != 0) distinct++;
    }
    if (p->input_vr >= 0) CHECK(distinct == n - 1, "the per-instance inputs did not change the results");
    for (int i = 0; i < n; i++) {
        free(seq[i].out);
        free(par[i].out);
    }
    printf("threads: %d instances bit-identical to sequential (%d steps each, %d with distinct inputs, 512 KiB stacks)\n",
           n, nsteps, distinct + 1);
    return 0;
}

static unsigned char *serialize(const api *a, fmi2Component c, fmi2FMUstate st, size_t *size)
{
    CHECK(a->SerializedFMUstateSize(c, st, size) == fmi2OK && *size > 0, "serialized size");
    unsigned char *buf = (unsigned char *)malloc(*size);
    CHECK(buf != NULL, "out of memory");
    CHECK(a->SerializeFMUstate(c, st, (fmi2Byte *)buf, *size) == fmi2OK, "serialize");
    return buf;
}

static int cmd_state(const api *a, const plan *p)
{
    const int n1 = 30, n2 = 40;
    const size_t bytes = (size_t)n2 * (size_t)p->n_real * sizeof(double);
    double *r1 = new_out(p, n2), *r2 = new_out(p, n2), *r3 = new_out(p, n2);
    log_sink sink = {0, 0, 0};
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, &sink};
    fmi2Component c = start(a, p, &cb, "a", 0.0);
    double t = 0.0, t1;
    steps(a, p, c, &t, n1, NULL);
    t1 = t;
    fmi2FMUstate s1 = NULL, again;
    CHECK(a->GetFMUstate(c, &s1) == fmi2OK && s1 != NULL, "get state");
    steps(a, p, c, &t, n2, r1);
    CHECK(a->SetFMUstate(c, s1) == fmi2OK, "set state");
    t = t1;
    steps(a, p, c, &t, n2, r2);
    CHECK(memcmp(r1, r2, bytes) == 0, "restore in the same instance is not bit-identical");
    printf("state: save at t1, run to t2, restore, run to t2: bit-identical\n");

    size_t size, size2;
    unsigned char *buf = serialize(a, c, s1, &size);
    fmi2Component b = a->Instantiate("b", fmi2CoSimulation, p->guid, NULL, &cb, fmi2False, fmi2False);
    CHECK(b != NULL, "instantiate b");
    fmi2FMUstate s2 = NULL;
    CHECK(a->DeSerializeFMUstate(b, (const fmi2Byte *)buf, size, &s2) == fmi2OK && s2 != NULL, "deserialize");
    unsigned char *buf2 = serialize(a, b, s2, &size2);
    CHECK(size2 == size && memcmp(buf, buf2, size) == 0, "bytes -> state -> bytes differ");
    CHECK(a->SetFMUstate(b, s2) == fmi2OK, "set deserialized state");
    t = t1;
    steps(a, p, b, &t, n2, r3);
    CHECK(memcmp(r1, r3, bytes) == 0, "a fresh instance from the bytes is not bit-identical");
    printf("state: the same through %zu bytes and a fresh instance: bit-identical\n", size);

    again = s1;
    CHECK(a->GetFMUstate(c, &again) == fmi2OK && again == s1, "GetFMUstate reuses the given state");

    /* refused bytes: truncated, extended, altered; *FMUstate stays as it was */
    fmi2Component v = a->Instantiate("victim", fmi2CoSimulation, p->guid, NULL, &cb, fmi2False, fmi2False);
    CHECK(v != NULL, "instantiate victim");
    unsigned char *bad = (unsigned char *)malloc(size + 1);
    CHECK(bad != NULL, "out of memory");
    const size_t lengths[] = {0, 1, 8, 24, size / 2, size - 1, size + 1};
    int refused = 0;
    for (size_t k = 0; k < sizeof lengths / sizeof lengths[0]; k++) {
        fmi2FMUstate none = NULL;
        memcpy(bad, buf, size < lengths[k] ? size : lengths[k]);
        if (lengths[k] > size) bad[size] = 0;
        CHECK(a->DeSerializeFMUstate(v, (const fmi2Byte *)bad, lengths[k], &none) == fmi2Error && none == NULL,
              "%zu bytes accepted", lengths[k]);
        CHECK(a->Reset(v) == fmi2OK, "reset");
        refused++;
    }
    const size_t stride = size / 97 + 1;
    for (size_t pos = 0; pos < size; pos += (pos < 32 || pos + 16 > size) ? 1 : stride) {
        memcpy(bad, buf, size);
        bad[pos] ^= (unsigned char)(1u << (pos % 8));
        fmi2FMUstate keep = s2;
        CHECK(a->DeSerializeFMUstate(v, (const fmi2Byte *)bad, size, &keep) == fmi2Error && keep == s2,
              "altered byte %zu accepted", pos);
        CHECK(a->Reset(v) == fmi2OK, "reset");
        refused++;
    }
    free(buf2);
    buf2 = serialize(a, b, s2, &size2);
    CHECK(memcmp(buf, buf2, size) == 0, "a refused deserialization changed the existing state");
    CHECK(a->SerializeFMUstate(v, s2, (fmi2Byte *)bad, size - 1) == fmi2Error && a->Reset(v) == fmi2OK, "short buffer");
    CHECK(a->SerializeFMUstate(v, s2, NULL, size) == fmi2Error && a->Reset(v) == fmi2OK, "NULL buffer");
    printf("state: %d truncated, extended or altered byte strings refused\n", refused);

    /* many states at once, freed in another order */
    fmi2FMUstate many[5] = {NULL, NULL, NULL, NULL, NULL};
    for (int k = 0; k < 5; k++) {
        CHECK(a->GetFMUstate(c, &many[k]) == fmi2OK, "get state %d", k);
        steps(a, p, c, &t, 1, NULL);
    }
    const int order[5] = {3, 0, 4, 1, 2};
    for (int k = 0; k < 5; k++)
        CHECK(a->FreeFMUstate(c, &many[order[k]]) == fmi2OK && many[order[k]] == NULL, "free state");
    CHECK(a->FreeFMUstate(c, &s1) == fmi2OK && s1 == NULL, "free s1");
    CHECK(a->FreeFMUstate(b, &s2) == fmi2OK && s2 == NULL, "free s2");
    CHECK(sink.errors == (unsigned long)refused + 2, "%lu error messages for %d refusals", sink.errors, refused + 2);
    a->FreeInstance(v);
    a->FreeInstance(b);
    a->FreeInstance(c);
    free(bad);
    free(buf);
    free(buf2);
    free(r1);
    free(r2);
    free(r3);
    printf("state: ok\n");
    return 0;
}

static int cmd_run(const api *a, const plan *p, double T)
{
    log_sink sink = {getenv("DRIVER_VERBOSE") != NULL, 0, 0};
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, &sink};
    fmi2Component c = a->Instantiate("run", fmi2CoSimulation, p->guid, NULL, &cb, fmi2False, fmi2True);
    CHECK(c != NULL, "instantiate");
    CHECK(a->SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, T) == fmi2OK, "setup");
    CHECK(a->EnterInitializationMode(c) == fmi2OK && a->ExitInitializationMode(c) == fmi2OK, "initialization");
    const long n = (long)floor(T / p->step + 0.5);
    double t = 0.0, sum = 0.0;
    double *vals = new_out(p, 1);
    for (long k = 0; k < n; k++) {
        const double H = (k == n - 1) ? T - t : p->step;
        CHECK(a->DoStep(c, t, H, fmi2True) == fmi2OK, "fmi2DoStep at t = %g", t);
        t += H;
        CHECK(a->GetReal(c, p->real_vr, (size_t)p->n_real, vals) == fmi2OK, "get");
        for (int i = 0; i < p->n_real; i++) sum += fabs(vals[i]);
    }
    fmi2FMUstate st = NULL;
    size_t size;
    CHECK(a->GetFMUstate(c, &st) == fmi2OK, "get state");
    unsigned char *buf = serialize(a, c, st, &size);
    CHECK(a->FreeFMUstate(c, &st) == fmi2OK, "free state");
    CHECK(a->Terminate(c) == fmi2OK, "terminate");
    a->FreeInstance(c);
    free(buf);
    free(vals);
    CHECK(isfinite(sum), "non-finite outputs");
    printf("run: %ld steps to t = %g s, %lu log messages, sum |outputs| = %.6g\n", n, t, sink.messages, sum);
    return 0;
}

/* number of plan steps from 0 to T */
static int steps_to(const plan *p, double T)
{
    const double n = floor(T / p->step + 0.5);
    CHECK(n >= 0.0 && n < 1e8, "T = %g is not a sane end time for steps of %g", T, p->step);
    return (int)n;
}

static void write_file(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL, "cannot write %s", path);
    CHECK(fwrite(data, 1, size, f) == size && fclose(f) == 0, "writing %s", path);
}

/* outputs of the steps from t to T2 (every Real after each step) into the file `out` */
static void run_to_file(const api *a, const plan *p, fmi2Component c, double t, int n, const char *out)
{
    double *o = new_out(p, n > 0 ? n : 1);
    steps(a, p, c, &t, n, o);
    write_file(out, o, (size_t)n * (size_t)p->n_real * sizeof(double));
    free(o);
}

static int cmd_trace(const api *a, const plan *p, double T1, double T2, const char *state_file, const char *out)
{
    log_sink sink = {getenv("DRIVER_VERBOSE") != NULL, 0, 0};
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, &sink};
    fmi2Component c = start(a, p, &cb, "trace", 0.0);
    const int n1 = steps_to(p, T1), n2 = steps_to(p, T2) - n1;
    double t = 0.0;
    steps(a, p, c, &t, n1, NULL);
    fmi2FMUstate st = NULL;
    size_t size;
    CHECK(a->GetFMUstate(c, &st) == fmi2OK, "get state");
    unsigned char *buf = serialize(a, c, st, &size);
    write_file(state_file, buf, size);
    run_to_file(a, p, c, t, n2, out);
    CHECK(a->FreeFMUstate(c, &st) == fmi2OK, "free state");
    a->FreeInstance(c);
    free(buf);
    CHECK(sink.errors == 0, "%lu error messages", sink.errors);
    printf("trace: state at t = %g s (%zu bytes), %d steps to t = %g s\n", t, size, n2, T2);
    return 0;
}

static int cmd_resume(const api *a, const plan *p, const char *state_file, double T1, double T2, const char *out)
{
    log_sink sink = {getenv("DRIVER_VERBOSE") != NULL, 0, 0};
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, &sink};
    FILE *f = fopen(state_file, "rb");
    CHECK(f != NULL, "cannot open %s", state_file);
    static unsigned char buf[1 << 24];
    const size_t size = fread(buf, 1, sizeof buf, f);
    fclose(f);
    CHECK(size > 0 && size < sizeof buf, "%s: %zu bytes", state_file, size);
    fmi2Component c = a->Instantiate("resume", fmi2CoSimulation, p->guid, NULL, &cb, fmi2False, fmi2False);
    CHECK(c != NULL, "instantiate");
    fmi2FMUstate st = NULL;
    CHECK(a->DeSerializeFMUstate(c, (const fmi2Byte *)buf, size, &st) == fmi2OK && a->SetFMUstate(c, st) == fmi2OK,
          "restoring the state of %s", state_file);
    const int n1 = steps_to(p, T1), n2 = steps_to(p, T2) - n1;
    double t = 0.0;
    for (int k = 0; k < n1; k++) t += p->step; /* the trace's time, to the bit */
    run_to_file(a, p, c, t, n2, out);
    CHECK(a->FreeFMUstate(c, &st) == fmi2OK, "free state");
    a->FreeInstance(c);
    CHECK(sink.errors == 0, "%lu error messages", sink.errors);
    printf("resume: from t = %g s, %d steps to t = %g s\n", t, n2, T2);
    return 0;
}

/* two FMUs in one process: before each step of FMU m (the second first, then the first), its
 * linked inputs get the other's current outputs */
typedef struct {
    int from, to; /* 0: the first FMU, 1: the second */
    fmi2ValueReference from_vr, to_vr;
} coupling;

static int cmd_couple(const char *so1, const char *plan1, const char *so2, const char *plan2, const char *links,
                      double T, const char *out)
{
    static plan p[2];
    static coupling link[MAX_VARS];
    api a[2];
    read_plan(&p[0], plan1);
    read_plan(&p[1], plan2);
    load_api(&a[0], so1);
    load_api(&a[1], so2);
    CHECK(p[0].step == p[1].step, "the plans' steps differ");
    FILE *f = fopen(links, "r");
    CHECK(f != NULL, "cannot open %s", links);
    char line[256];
    int n_links = 0;
    while (fgets(line, sizeof line, f)) {
        unsigned fv, tv;
        int from, to;
        if (sscanf(line, "link %d %u %d %u", &from, &fv, &to, &tv) != 4) continue;
        CHECK(n_links < MAX_VARS && from >= 1 && from <= 2 && to >= 1 && to <= 2 && from != to, "bad link: %s", line);
        coupling l = {from - 1, to - 1, (fmi2ValueReference)fv, (fmi2ValueReference)tv};
        link[n_links++] = l;
    }
    fclose(f);
    log_sink sink = {getenv("DRIVER_VERBOSE") != NULL, 0, 0};
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, &sink};
    fmi2Component c[2] = {start(&a[0], &p[0], &cb, "first", 0.0), start(&a[1], &p[1], &cb, "second", 0.0)};
    const int n = steps_to(&p[0], T), row = p[0].n_real + p[1].n_real;
    double *o = (double *)calloc((size_t)(n > 0 ? n : 1) * (size_t)row, sizeof(double));
    CHECK(o != NULL, "out of memory");
    double t = 0.0;
    for (int k = 0; k < n; k++) {
        for (int m = 1; m >= 0; m--) {
            set_inputs(&a[m], &p[m], c[m], t);
            for (int l = 0; l < n_links; l++) {
                if (link[l].to != m) continue;
                double x;
                CHECK(a[link[l].from].GetReal(c[link[l].from], &link[l].from_vr, 1, &x) == fmi2OK, "get linked output");
                CHECK(a[m].SetReal(c[m], &link[l].to_vr, 1, &x) == fmi2OK, "set linked input");
            }
            CHECK(a[m].DoStep(c[m], t, p[m].step, fmi2True) == fmi2OK, "fmi2DoStep of FMU %d at t = %g", m + 1, t);
        }
        t += p[0].step;
        double *r = o + (size_t)k * (size_t)row;
        CHECK(a[0].GetReal(c[0], p[0].real_vr, (size_t)p[0].n_real, r) == fmi2OK &&
              a[1].GetReal(c[1], p[1].real_vr, (size_t)p[1].n_real, r + p[0].n_real) == fmi2OK, "get");
    }
    write_file(out, o, (size_t)n * (size_t)row * sizeof(double));
    for (int m = 0; m < 2; m++) {
        CHECK(a[m].Terminate(c[m]) == fmi2OK, "terminate");
        a[m].FreeInstance(c[m]);
        if (a[m].lib) lib_close(a[m].lib);
    }
    free(o);
    CHECK(sink.errors == 0, "%lu error messages", sink.errors);
    printf("couple: %d steps to t = %g s, %d links\n", n, t, n_links);
    return 0;
}

static int cmd_noalloc(const api *a, const plan *p, int nsteps)
{
#ifdef DRIVER_COUNT_ALLOC
    fmi2Component c = start(a, p, NULL, "noalloc", 0.0);
    double t = 0.0;
    double *vals = new_out(p, 1);
    steps(a, p, c, &t, 5, NULL); /* warm-up: lazy initialisation anywhere is not our concern */
    __atomic_store_n(&counting, 1, __ATOMIC_SEQ_CST);
    for (int k = 0; k < nsteps; k++) {
        /* a master's loop: inputs in, one step, outputs out */
        if (p->input_vr >= 0) {
            const fmi2ValueReference vr = (fmi2ValueReference)p->input_vr;
            const double x = 1e-6 * (double)k;
            CHECK(a->SetReal(c, &vr, 1, &x) == fmi2OK, "set input");
        }
        CHECK(a->DoStep(c, t, p->step, fmi2True) == fmi2OK, "fmi2DoStep");
        t += p->step;
        CHECK(a->GetReal(c, p->real_vr, (size_t)p->n_real, vals) == fmi2OK, "get");
    }
    __atomic_store_n(&counting, 0, __ATOMIC_SEQ_CST);
    const unsigned long n = __atomic_load_n(&n_alloc, __ATOMIC_SEQ_CST);
    /* the counter itself works: fmi2Instantiate allocates */
    __atomic_store_n(&counting, 1, __ATOMIC_SEQ_CST);
    fmi2Component other = a->Instantiate("other", fmi2CoSimulation, p->guid, NULL, NULL, fmi2False, fmi2False);
    __atomic_store_n(&counting, 0, __ATOMIC_SEQ_CST);
    CHECK(other != NULL && __atomic_load_n(&n_alloc, __ATOMIC_SEQ_CST) > n, "the allocation counter counts nothing");
    a->FreeInstance(other);
    a->FreeInstance(c);
    free(vals);
    printf("noalloc: %lu allocations in %d steps\n", n, nsteps);
    return n == 0 ? 0 : 1;
#else
    (void)a; (void)p; (void)nsteps;
    fprintf(stderr, "noalloc: this driver was built without -DDRIVER_COUNT_ALLOC\n");
    return 2;
#endif
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: %s callbacks|threads|state|run|noalloc|trace|resume|couple SO PLAN [args]\n", argv[0]);
        return 2;
    }
    if (strcmp(argv[1], "couple") == 0) {
        if (argc != 9) {
            fprintf(stderr, "usage: %s couple SO1 PLAN1 SO2 PLAN2 LINKS T OUT\n", argv[0]);
            return 2;
        }
        return cmd_couple(argv[2], argv[3], argv[4], argv[5], argv[6], atof(argv[7]), argv[8]);
    }
    static plan p; /* large; the driver is single-use, not library code */
    api a;
    read_plan(&p, argv[3]);
    load_api(&a, argv[2]);
    int rc;
    if (strcmp(argv[1], "callbacks") == 0) rc = cmd_callbacks(&a, &p);
    else if (strcmp(argv[1], "threads") == 0) rc = cmd_threads(&a, &p, argc > 4 ? atoi(argv[4]) : 4, argc > 5 ? atoi(argv[5]) : 200);
    else if (strcmp(argv[1], "state") == 0) rc = cmd_state(&a, &p);
    else if (strcmp(argv[1], "run") == 0) rc = cmd_run(&a, &p, argc > 4 ? atof(argv[4]) : p.stop);
    else if (strcmp(argv[1], "noalloc") == 0) rc = cmd_noalloc(&a, &p, argc > 4 ? atoi(argv[4]) : 200);
    else if (strcmp(argv[1], "trace") == 0 && argc == 8) rc = cmd_trace(&a, &p, atof(argv[4]), atof(argv[5]), argv[6], argv[7]);
    else if (strcmp(argv[1], "resume") == 0 && argc == 8) rc = cmd_resume(&a, &p, argv[4], atof(argv[5]), atof(argv[6]), argv[7]);
    else {
        fprintf(stderr, "unknown subcommand %s\n", argv[1]);
        return 2;
    }
    if (a.lib) lib_close(a.lib);
    return rc;
}
