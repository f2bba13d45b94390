/* A small FMI 3.0 Co-Simulation master in C, for comparing two binaries of the same FMI 3.0 FMU
 * bit for bit (the win64 DLL under wine against the x86_64-linux .so): the Windows build of this
 * same file drives the DLL.
 *
 *   fmi3_driver trace  SO PLAN T1 T2 STATE OUT   run to T1, write the serialized state to the
 *                                       file STATE, run on to T2 writing every Float64 value
 *                                       (arrays whole, in the plan's order) after each step to
 *                                       OUT (raw doubles)
 *   fmi3_driver resume SO PLAN STATE T1 T2 OUT   a fresh instance from the serialized STATE
 *                                       (saved at T1), run on to T2 writing OUT as `trace` does
 *
 * SO is the FMU's shared library, PLAN the file tests/c/fmu_plan.py (plan3_text) writes from the
 * FMI 3.0 model description, one record per line:
 *   token <instantiationToken>
 *   step <s>
 *   float64 <vr> <n>               a Float64 variable of n elements (n = 1: a scalar)
 *   start <vr> <n> <x1> .. <xn>    a whole variable set in Initialization Mode
 *   input <vr> <a> <b>             a scalar Float64 input set to a + b t before every step
 * Every call is checked: a failed check prints what failed and exits 1; an error message from the
 * FMU's logger counts as a failure too.
 *
 * Built with -DDRIVER_LINKED='X(RailVehicle) X(Bridge)' and linked with those FMUs' sources, each
 * compiled with -DFMI3_FUNCTION_PREFIX=<identifier>_, the driver takes an identifier for SO and
 * calls the prefixed functions linked into it. */
#if defined(__MINGW32__) && !defined(__USE_MINGW_ANSI_STDIO)
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf (%zu) */
#endif
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif

#include "fmi3FunctionTypes.h"

#include "driver_lib.h"

/* ------------------------------------------------------------------------ the FMU's API ---- */

/* the functions the driver calls, X(a, name) for fmi3<name> */
#define API_FUNCTIONS(X, a)                                                                                 \
    X(a, InstantiateCoSimulation) X(a, FreeInstance) X(a, EnterInitializationMode)                          \
    X(a, ExitInitializationMode) X(a, GetFloat64) X(a, SetFloat64) X(a, DoStep) X(a, GetFMUState)            \
    X(a, SetFMUState) X(a, FreeFMUState) X(a, SerializedFMUStateSize) X(a, SerializeFMUState)                \
    X(a, DeserializeFMUState)

#define MEMBER(a, name) fmi3##name##TYPE *name;
typedef struct {
    lib_handle lib;
    API_FUNCTIONS(MEMBER, unused)
} api;

#ifdef DRIVER_LINKED
/* the prefixed functions of the FMUs linked in */
#define DECLARE_ONE(id, name) fmi3##name##TYPE id##_fmi3##name;
#define DECLARE_FMU(id) API_FUNCTIONS(DECLARE_ONE, id)
#define X DECLARE_FMU
DRIVER_LINKED
#undef X
#define LINK_ONE(id, name) a->name = id##_fmi3##name;
#define LINK_FMU(id)                                \
    if (strcmp(so, #id) == 0) {                     \
        API_FUNCTIONS(LINK_ONE, id)                 \
        return;                                     \
    }
#else
#define LOAD(a, name)                                                       \
    do {                                                                    \
        any_fn f_ = lib_symbol((a)->lib, "fmi3" #name);                     \
        CHECK(f_ != NULL, "fmi3" #name " is not exported");                 \
        memcpy(&(a)->name, &f_, sizeof f_);                                 \
    } while (0);
#endif

static void load_api(api *a, const char *so)
{
    memset(a, 0, sizeof *a);
#ifdef DRIVER_LINKED
#define X LINK_FMU
    DRIVER_LINKED
#undef X
    CHECK(0, "%s is not linked into this driver", so);
#else
    a->lib = lib_open(so);
    CHECK(a->lib != NULL, "cannot load %s: %s", so, lib_error());
    API_FUNCTIONS(LOAD, a)
#endif
}

/* ----------------------------------------------------------------------------- the plan ---- */
#define MAX_VARS 2048
#define MAX_VALUES 8192

typedef struct {
    char token[128];
    double step;
    int n_var;              /* Float64 variables */
    fmi3ValueReference vr[MAX_VARS];
    size_t n_values;        /* their elements, all together */
    int n_start;            /* whole variables set in Initialization Mode */
    fmi3ValueReference start_vr[MAX_VARS];
    size_t start_n[MAX_VARS];
    size_t n_start_values;
    double start_value[MAX_VALUES];
    int n_input;
    fmi3ValueReference in_vr[MAX_VARS];
    double in_a[MAX_VARS], in_b[MAX_VARS];
} plan;

static void read_plan(plan *p, const char *path)
{
    FILE *f = fopen(path, "r");
    static char line[1 << 16];
    CHECK(f != NULL, "cannot open plan %s", path);
    memset(p, 0, sizeof *p);
    p->step = 1e-3;
    while (fgets(line, sizeof line, f)) {
        unsigned vr;
        size_t n;
        double a, b;
        int used;
        CHECK(strchr(line, '\n') != NULL || feof(f), "plan %s: a line longer than %zu characters", path, sizeof line);
        if (sscanf(line, "token %127s", p->token) == 1) continue;
        if (sscanf(line, "step %lf", &p->step) == 1) continue;
        if (sscanf(line, "float64 %u %zu", &vr, &n) == 2) {
            CHECK(p->n_var < MAX_VARS && p->n_values + n <= MAX_VALUES && n > 0, "float64 %u %zu: too many", vr, n);
            p->vr[p->n_var++] = vr;
            p->n_values += n;
            continue;
        }
        if (sscanf(line, "start %u %zu%n", &vr, &n, &used) == 2) {
            CHECK(p->n_start < MAX_VARS && p->n_start_values + n <= MAX_VALUES, "too many start values");
            const char *s = line + used;
            for (size_t k = 0; k < n; k++) {
                char *end;
                p->start_value[p->n_start_values + k] = strtod(s, &end);
                CHECK(end != s, "start %u: %zu values expected", vr, n);
                s = end;
            }
            p->start_vr[p->n_start] = vr;
            p->start_n[p->n_start++] = n;
            p->n_start_values += n;
            continue;
        }
        if (sscanf(line, "input %u %lf %lf", &vr, &a, &b) == 3) {
            CHECK(p->n_input < MAX_VARS, "too many inputs");
            p->in_vr[p->n_input] = vr;
            p->in_a[p->n_input] = a;
            p->in_b[p->n_input++] = b;
        }
    }
    fclose(f);
    CHECK(p->token[0] && p->n_var > 0 && p->step > 0, "plan %s has no token, no Float64 variable or no step", path);
}

/* ---------------------------------------------------------------------------- logging ---- */
typedef struct {
    int verbose;
    unsigned long errors;
} log_sink;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message)
{
    log_sink *s = (log_sink *)env;
    if (status >= fmi3Error) s->errors++;
    if (s->verbose || status >= fmi3Error) fprintf(stderr, "[%d %s] %s\n", (int)status, category, message);
}

/* ------------------------------------------------------------------------------ a run ---- */
static void set_inputs(const api *a, const plan *p, fmi3Instance c, double t)
{
    double x[MAX_VARS];
    if (p->n_input == 0) return;
    for (int k = 0; k < p->n_input; k++) x[k] = p->in_a[k] + p->in_b[k] * t;
    CHECK(a->SetFloat64(c, p->in_vr, (size_t)p->n_input, x, (size_t)p->n_input) == fmi3OK, "set inputs at t = %g", t);
}

static fmi3Instance instantiate(const api *a, const plan *p, const char *name, log_sink *sink)
{
    fmi3Instance c = a->InstantiateCoSimulation(name, p->token, NULL, false, false, false, false, NULL, 0, sink,
                                                logger, NULL);
    CHECK(c != NULL, "fmi3InstantiateCoSimulation failed (%s)", name);
    return c;
}

static fmi3Instance start(const api *a, const plan *p, log_sink *sink)
{
    fmi3Instance c = instantiate(a, p, "trace", sink);
    CHECK(a->EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) == fmi3OK, "enter initialization");
    if (p->n_start > 0)
        CHECK(a->SetFloat64(c, p->start_vr, (size_t)p->n_start, p->start_value, p->n_start_values) == fmi3OK,
              "set start values");
    set_inputs(a, p, c, 0.0);
    CHECK(a->ExitInitializationMode(c) == fmi3OK, "exit initialization");
    return c;
}

static void steps(const api *a, const plan *p, fmi3Instance c, double *t, int n, double *out)
{
    for (int k = 0; k < n; k++) {
        bool event = true, terminate = true, early = true;
        double last = NAN;
        set_inputs(a, p, c, *t);
        CHECK(a->DoStep(c, *t, p->step, true, &event, &terminate, &early, &last) == fmi3OK, "fmi3DoStep at t = %g", *t);
        CHECK(!event && !terminate && !early && last == *t + p->step, "fmi3DoStep at t = %g: flags or time %g", *t, last);
        *t += p->step;
        if (out)
            CHECK(a->GetFloat64(c, p->vr, (size_t)p->n_var, out + (size_t)k * p->n_values, p->n_values) == fmi3OK,
                  "get at t = %g", *t);
    }
}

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

/* every Float64 value after each of n steps from t, into the file `out` */
static void run_to_file(const api *a, const plan *p, fmi3Instance c, double t, int n, const char *out)
{
    const size_t count = (size_t)(n > 0 ? n : 1) * p->n_values;
    double *o = (double *)malloc(count * sizeof(double));
    CHECK(o != NULL, "out of memory");
    steps(a, p, c, &t, n, o);
    write_file(out, o, (size_t)n * p->n_values * sizeof(double));
    free(o);
}

static int cmd_trace(const api *a, const plan *p, double T1, double T2, const char *state_file, const char *out)
{
    log_sink sink = {getenv("DRIVER_VERBOSE") != NULL, 0};
    fmi3Instance c = start(a, p, &sink);
    const int n1 = steps_to(p, T1), n2 = steps_to(p, T2) - n1;
    double t = 0.0;
    steps(a, p, c, &t, n1, NULL);
    fmi3FMUState st = NULL;
    size_t size = 0;
    CHECK(a->GetFMUState(c, &st) == fmi3OK && st != NULL, "get state");
    CHECK(a->SerializedFMUStateSize(c, st, &size) == fmi3OK && size > 0, "state size");
    fmi3Byte *buf = (fmi3Byte *)malloc(size);
    CHECK(buf != NULL, "out of memory");
    CHECK(a->SerializeFMUState(c, st, buf, size) == fmi3OK, "serialize");
    write_file(state_file, buf, size);
    run_to_file(a, p, c, t, n2, out);
    CHECK(a->FreeFMUState(c, &st) == fmi3OK && st == NULL, "free state");
    a->FreeInstance(c);
    free(buf);
    CHECK(sink.errors == 0, "%lu error messages", sink.errors);
    printf("trace: state at t = %g s (%zu bytes), %d steps to t = %g s, %zu values a step\n", t, size, n2, T2,
           p->n_values);
    return 0;
}

static int cmd_resume(const api *a, const plan *p, const char *state_file, double T1, double T2, const char *out)
{
    log_sink sink = {getenv("DRIVER_VERBOSE") != NULL, 0};
    FILE *f = fopen(state_file, "rb");
    CHECK(f != NULL, "cannot open %s", state_file);
    static fmi3Byte buf[1 << 24];
    const size_t size = fread(buf, 1, sizeof buf, f);
    fclose(f);
    CHECK(size > 0 && size < sizeof buf, "%s: %zu bytes", state_file, size);
    fmi3Instance c = instantiate(a, p, "resume", &sink);
    fmi3FMUState st = NULL;
    CHECK(a->DeserializeFMUState(c, buf, size, &st) == fmi3OK && a->SetFMUState(c, st) == fmi3OK,
          "restoring the state of %s", state_file);
    const int n1 = steps_to(p, T1), n2 = steps_to(p, T2) - n1;
    double t = 0.0;
    for (int k = 0; k < n1; k++) t += p->step; /* the trace's time, to the bit */
    run_to_file(a, p, c, t, n2, out);
    CHECK(a->FreeFMUState(c, &st) == fmi3OK, "free state");
    a->FreeInstance(c);
    CHECK(sink.errors == 0, "%lu error messages", sink.errors);
    printf("resume: from t = %g s, %d steps to t = %g s\n", t, n2, T2);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 8 || (strcmp(argv[1], "trace") != 0 && strcmp(argv[1], "resume") != 0)) {
        fprintf(stderr, "usage: %s trace SO PLAN T1 T2 STATE OUT | resume SO PLAN STATE T1 T2 OUT\n", argv[0]);
        return 2;
    }
    static plan p;
    api a;
    read_plan(&p, argv[3]);
    load_api(&a, argv[2]);
    const int rc = strcmp(argv[1], "trace") == 0
                       ? cmd_trace(&a, &p, atof(argv[4]), atof(argv[5]), argv[6], argv[7])
                       : cmd_resume(&a, &p, argv[4], atof(argv[5]), atof(argv[6]), argv[7]);
    lib_close(a.lib);
    return rc;
}
