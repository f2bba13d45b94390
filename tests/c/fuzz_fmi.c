/* libFuzzer target: random FMI 2.0 call sequences with random values, buffers and serialized
 * states against one FMU, linked statically with its sources (one binary per FMU; the variable
 * table comes from its generated model_vars.h, so the harness is the same for every FMU).
 *
 * The input is a little program: each op takes one byte, its arguments the following bytes.
 * Op 0 ("advance") takes the next step of a normal run, so that the fuzzer reaches deep states
 * quickly; the others call any function in any state, with values near the start values, at
 * and beyond min/max, non-finite, or raw bytes, and with serialized states that are intact,
 * truncated, altered, or altered with a forged checksum.
 *
 * Besides the sanitizers, the harness checks the wrapper's promises and abort()s when one is
 * broken: statuses are valid and never fmi2Fatal; fmi2Error leaves the instance in the error
 * state; a refused set changes no value; a successful step lands on t + H with every Real value
 * finite; a discarded one reports a last successful time inside the step; bytes -> state ->
 * bytes is the identity; logged messages are safe printf formats; the importer's allocator
 * sees as many frees as allocations.
 *
 * Work per input is bounded so that a slow input means a real problem: at most 40 steps,
 * communication steps of at most 100 internal steps where a parameter `h` sets them, and
 * tunable Integer parameters (iteration limits) clamped to 1000 before each step. */
#include "fmi2Functions.h"
#include "fmu_model.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_OPS 256
#define MAX_STEPS 40
#define N_SLOTS 3
#define SER_HEADER_BYTES 24 /* magic, version, layout id, payload size (fmi2_cs.c) */

#define FUZZ_NAME "fuzz_fmi"
#include "fuzz_bytes.h"

/* ------------------------------------------------------------------ harness state ---- */
typedef struct {
    fmi2Component c;
    fmi2FMUstate slot[N_SLOTS];
    unsigned char ser[sizeof(fmu_state) + 64];
    size_t ser_len;
    int steps;
    int setup_done;
    unsigned long allocs, frees; /* the importer's allocator, when handed over */
    fmi2CallbackFunctions cb;
} harness;

static harness *current; /* the allocator callbacks carry no context in FMI 2.0 */

static void *h_alloc(size_t n, size_t size)
{
    current->allocs++;
    return calloc(n, size);
}
static void h_free(void *p)
{
    if (p) current->frees++;
    free(p);
}

/* The wrapper escapes '%' so that the message is a format without arguments. */
static void h_logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                     fmi2String message, ...)
{
    (void)env;
    REQUIRE(name != NULL && category != NULL && message != NULL);
    REQUIRE(status >= fmi2OK && status <= fmi2Fatal);
    for (const char *c = message; *c; c++)
        if (*c == '%') {
            REQUIRE(c[1] == '%');
            c++;
        }
    char buf[64];
    va_list ap; /* the message is a format without arguments: use it as one */
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    if (getenv("FUZZ_VERBOSE")) fprintf(stderr, "[%s] %s\n", category, message); /* reproducing a finding */
}

static fmu_instance *inst(const harness *h) { return (fmu_instance *)h->c; }

static void status_ok(const harness *h, fmi2Status st)
{
    REQUIRE(st >= fmi2OK && st <= fmi2Error); /* never fmi2Fatal, never fmi2Pending */
    if (st == fmi2Error && h->c) REQUIRE(inst(h)->s.fsm == FMU_ST_ERROR);
}

static void drop_instance(harness *h)
{
    if (!h->c) return;
    for (int k = 0; k < N_SLOTS; k++)
        if (h->slot[k]) {
            REQUIRE(fmi2FreeFMUstate(h->c, &h->slot[k]) == fmi2OK || inst(h)->s.fsm == FMU_ST_ERROR);
            if (h->slot[k]) { /* refused in a state that forbids it: reset, then free */
                REQUIRE(fmi2Reset(h->c) == fmi2OK);
                REQUIRE(fmi2FreeFMUstate(h->c, &h->slot[k]) == fmi2OK);
            }
            REQUIRE(h->slot[k] == NULL);
        }
    fmi2FreeInstance(h->c);
    h->c = NULL;
    h->setup_done = 0;
}

/* A value for variable vr: near its start, at or beyond its limits, special, or raw. */
static double pick_value(bytes_in *b, fmi2ValueReference vr)
{
    const fmu_var *v = vr < N_VARS ? &FMU_VARS[vr] : NULL;
    const double start = v ? v->start : 1.0;
    const uint8_t kind = u8(b);
    switch (kind % 14) {
    case 0: return start;
    case 1: return start * (0.5 + (double)u8(b) / 170.0);
    case 2: return v && v->has_min ? v->min : -1.0;
    case 3: return v && v->has_max ? v->max : 1e6;
    case 4: return v && v->has_min ? v->min - 1.0 : -1e300;
    case 5: return v && v->has_max ? v->max + 1.0 : 1e300;
    case 6: return 0.0;
    case 7: return -1.0;
    case 8: return NAN;
    case 9: return (kind & 0x80) ? INFINITY : -INFINITY;
    case 10: return 1e-300;
    case 11: return start + (double)(int8_t)u8(b) * 1e-3;
    case 12: return (double)u8(b);
    default: return raw_double(b);
    }
}

/* saturating: the table's doubles (a Real's start, say) need not fit an int */
static int sat_int(double x)
{
    if (!(x == x)) return 0;
    if (x >= 2147483647.0) return 2147483647;
    if (x <= -2147483647.0) return -2147483647;
    return (int)x;
}

static int pick_int(bytes_in *b, fmi2ValueReference vr)
{
    const fmu_var *v = vr < N_VARS ? &FMU_VARS[vr] : NULL;
    switch (u8(b) % 8) {
    case 0: return v ? sat_int(v->start) : 0;
    case 1: return v && v->has_min ? sat_int(v->min) : 0;
    case 2: return v && v->has_min && v->min > -2147483646.0 ? sat_int(v->min) - 1 : -1;
    case 3: return v && v->has_max && v->max < 2147483646.0 ? sat_int(v->max) + 1 : 2147483647;
    case 4: return (int)u8(b) + 1;
    case 5: return -2147483647 - 1;
    case 6: return 2147483647;
    default: return (int)(u32(b) % 3000);
    }
}

static fmi2ValueReference pick_vr(bytes_in *b)
{
    const uint32_t x = u32(b);
    if ((x >> 24) == 0xFF) return 0xFFFFFFFFu;        /* far out */
    return (fmi2ValueReference)(x % (N_VARS + 4)); /* a few unknown ones */
}

/* ------------------------------------------------------------------------ the ops ---- */

static void op_instantiate(harness *h, bytes_in *b)
{
    drop_instance(h);
    const uint8_t how = u8(b);
    memset(&h->cb, 0, sizeof h->cb);
    if (how & 1) h->cb.logger = h_logger;
    if (how & 2) h->cb.allocateMemory = h_alloc;
    if (how & 4) h->cb.freeMemory = h_free;
    const int bad_guid = (how & 0x30) == 0x30;
    const char *guid = bad_guid ? "{not-the-guid}" : MODEL_GUID;
    const fmi2Type type = (how & 0xC0) == 0xC0 ? fmi2ModelExchange : fmi2CoSimulation;
    const char *name = (how & 0x08) && (how & 0x30) == 0x10 ? NULL : "fuzz";
    h->c = fmi2Instantiate(name, type, guid, (how & 0x40) ? "file:///nonexistent" : NULL,
                           (how & 0x38) == 0x28 ? NULL : &h->cb, fmi2False, (fmi2Boolean)((how >> 3) & 1));
    if (bad_guid || type != fmi2CoSimulation || !name) REQUIRE(h->c == NULL);
    else REQUIRE(h->c != NULL && inst(h)->s.fsm == FMU_ST_INSTANTIATED);
}

static void op_setup(harness *h, bytes_in *b)
{
    const uint8_t k = u8(b);
    const double start = (k & 1) ? 0.0 : (k & 2) ? NAN : (double)u8(b) * 0.01;
    const double stop = (k & 4) ? start + (double)u8(b) * 0.01 : start - 1.0;
    fmi2Status st = fmi2SetupExperiment(h->c, (fmi2Boolean)((k >> 3) & 1), 1e-6, start, (fmi2Boolean)((k >> 4) & 1), stop);
    if (h->c) status_ok(h, st);
    if (st == fmi2OK) h->setup_done = 1;
}

static void snapshot(const harness *h, double *out) { memcpy(out, inst(h)->s.val, sizeof(double) * N_VARS); }

static void op_set(harness *h, bytes_in *b, fmu_type t)
{
    fmi2ValueReference vr[4];
    double rv[4];
    fmi2Integer iv[4];
    fmi2Boolean bv[4];
    size_t n = u8(b) % 5;
    for (size_t k = 0; k < n; k++) {
        vr[k] = pick_vr(b);
        rv[k] = pick_value(b, vr[k]);
        iv[k] = pick_int(b, vr[k]);
        bv[k] = (fmi2Boolean)(u8(b) & 1);
    }
    static double before[N_VARS]; /* single-threaded harness */
    const int have = h->c != NULL;
    if (have) snapshot(h, before);
    const int null_arrays = (u8(b) & 7) == 0;
    fmi2Status st;
    if (t == FMU_REAL) st = fmi2SetReal(h->c, null_arrays ? NULL : vr, n, null_arrays ? NULL : rv);
    else if (t == FMU_INTEGER) st = fmi2SetInteger(h->c, null_arrays ? NULL : vr, n, null_arrays ? NULL : iv);
    else st = fmi2SetBoolean(h->c, null_arrays ? NULL : vr, n, null_arrays ? NULL : bv);
    if (!have) return;
    status_ok(h, st);
    if (st == fmi2Error) REQUIRE(memcmp(before, inst(h)->s.val, sizeof before) == 0); /* nothing changed */
}

static void op_get(harness *h, bytes_in *b)
{
    fmi2ValueReference vr[4];
    size_t n = u8(b) % 5;
    for (size_t k = 0; k < n; k++) vr[k] = pick_vr(b);
    const uint8_t which = u8(b) % 4;
    fmi2Real r[4];
    fmi2Integer i[4];
    fmi2Boolean bo[4];
    fmi2String s[4];
    fmi2Status st;
    switch (which) {
    case 0:
        st = fmi2GetReal(h->c, vr, n, r);
        if (h->c && st == fmi2OK)
            for (size_t k = 0; k < n; k++) REQUIRE(memcmp(&r[k], &inst(h)->s.val[vr[k]], sizeof r[k]) == 0);
        break;
    case 1: st = fmi2GetInteger(h->c, vr, n, i); break;
    case 2: st = fmi2GetBoolean(h->c, vr, n, bo); break;
    default: st = fmi2GetString(h->c, vr, n, s); break;
    }
    if (h->c) status_ok(h, st);
}

static int find_var(const char *name)
{
    for (int k = 0; k < N_VARS; k++)
        if (strcmp(FMU_VARS[k].name, name) == 0) return k;
    return -1;
}

/* Bounds the work of the next step (see the header comment); returns the step size to use. */
static double bound_work(harness *h, double H)
{
    fmu_instance *in = inst(h);
    if (in->s.fsm != FMU_ST_STEP_COMPLETE) return H;
    for (int k = 0; k < N_VARS; k++) {
        const fmu_var *v = &FMU_VARS[k];
        if (v->type == FMU_INTEGER && v->causality == FMU_PARAMETER && v->variability == FMU_TUNABLE) {
            const fmi2ValueReference vr = (fmi2ValueReference)k;
            const double x = in->s.val[k];
            fmi2Integer nv = sat_int(x > 1000.0 ? 1000.0 : x);
            if (v->has_min && nv < v->min) nv = (fmi2Integer)v->min;
            /* setting it also makes the model re-read its tunables, forged ones included */
            if (fmi2SetInteger(h->c, &vr, 1, &nv) != fmi2OK) return H;
        }
    }
    const int ih = find_var("h");
    if (ih >= 0 && isfinite(H) && H > 100.0 * in->s.val[ih]) H = 100.0 * in->s.val[ih];
    return H;
}

static void op_step(harness *h, bytes_in *b, int advance)
{
    if (!h->c || h->steps >= MAX_STEPS) return;
    const fmu_instance *in = inst(h);
    const uint8_t k = advance ? 0 : u8(b);
    static const double Hs[] = {1e-3, 3e-4, 1e-2, 0.0, -1e-3, NAN, 1e-12, 0.05};
    double H = Hs[k % 8];
    double t = in->s.time;
    if ((k & 0x38) == 0x38) t += 1e-3;
    if ((k & 0x38) == 0x30) t = NAN;
    H = bound_work(h, H);
    if (inst(h)->s.fsm == FMU_ST_ERROR) return; /* the bound's own set was refused */
    h->steps++;
    const unsigned before_fsm = in->s.fsm;
    fmi2Status st = fmi2DoStep(h->c, t, H, fmi2False);
    status_ok(h, st);
    if (st <= fmi2Warning) {
        REQUIRE(before_fsm == FMU_ST_STEP_COMPLETE && in->s.fsm == FMU_ST_STEP_COMPLETE);
        REQUIRE(in->s.time == t + H && in->s.last_successful_time == in->s.time);
        for (int v = 0; v < N_VARS; v++)
            if (FMU_VARS[v].type == FMU_REAL) REQUIRE(isfinite(in->s.val[v]));
    } else if (st == fmi2Discard) {
        REQUIRE(in->s.fsm == FMU_ST_STEP_FAILED);
        REQUIRE(in->s.last_successful_time >= t && in->s.last_successful_time <= t + H);
        fmi2Real last;
        REQUIRE(fmi2GetRealStatus(h->c, fmi2LastSuccessfulTime, &last) == fmi2OK && last == in->s.last_successful_time);
    }
}

static void op_state(harness *h, bytes_in *b, int which)
{
    if (!h->c) return;
    const int k = u8(b) % N_SLOTS;
    fmi2Status st;
    switch (which) {
    case 0: st = fmi2GetFMUstate(h->c, &h->slot[k]); break;
    case 1: st = fmi2SetFMUstate(h->c, (u8(b) & 7) == 0 ? NULL : h->slot[k]); break;
    default: st = fmi2FreeFMUstate(h->c, (u8(b) & 7) == 0 ? NULL : &h->slot[k]); break;
    }
    status_ok(h, st);
}

static void op_serialize(harness *h, bytes_in *b)
{
    if (!h->c) return;
    const int k = u8(b) % N_SLOTS;
    size_t size = 0;
    fmi2Status st = fmi2SerializedFMUstateSize(h->c, h->slot[k], (u8(b) & 7) == 0 ? NULL : &size);
    status_ok(h, st);
    if (st != fmi2OK) return;
    REQUIRE(size <= sizeof h->ser);
    const uint8_t how = u8(b);
    const size_t give = (how & 3) == 0 ? size - 1 : size;
    st = fmi2SerializeFMUstate(h->c, h->slot[k], (how & 0x1C) == 0 ? NULL : (fmi2Byte *)h->ser, give);
    status_ok(h, st);
    if (st != fmi2OK) return;
    h->ser_len = size;
    /* bytes -> state -> bytes is the identity */
    fmi2FMUstate tmp = NULL;
    static unsigned char again[sizeof h->ser];
    REQUIRE(fmi2DeSerializeFMUstate(h->c, (const fmi2Byte *)h->ser, size, &tmp) == fmi2OK && tmp);
    REQUIRE(fmi2SerializeFMUstate(h->c, tmp, (fmi2Byte *)again, size) == fmi2OK);
    REQUIRE(memcmp(again, h->ser, size) == 0);
    REQUIRE(fmi2FreeFMUstate(h->c, &tmp) == fmi2OK && tmp == NULL);
}

static uint64_t fnv1a(const unsigned char *p, size_t n)
{
    uint64_t x = 14695981039346656037ull;
    for (size_t k = 0; k < n; k++) {
        x ^= p[k];
        x *= 1099511628211ull;
    }
    return x;
}

static void op_deserialize(harness *h, bytes_in *b)
{
    if (!h->c || h->ser_len < SER_HEADER_BYTES + 8) return;
    static unsigned char buf[sizeof h->ser];
    size_t len = h->ser_len;
    memcpy(buf, h->ser, len);
    const uint8_t how = u8(b);
    const int k = u8(b) % N_SLOTS;
    switch (how % 5) {
    case 0: break; /* intact */
    case 1: len = u32(b) % (len + 2); break; /* truncated or one byte longer */
    case 2:                                  /* altered */
    case 3: {                                /* altered with a forged checksum */
        const int n = 1 + u8(b) % 8;
        for (int j = 0; j < n; j++) {
            const size_t pos = u32(b) % len;
            buf[pos] = (how & 0x80) ? u8(b) : (unsigned char)(buf[pos] ^ (1u << (u8(b) % 8)));
        }
        if (how % 5 == 3) {
            const uint64_t sum = fnv1a(buf, len - 8);
            memcpy(buf + len - 8, &sum, 8);
        }
        break;
    }
    default: /* a run of the fuzzer's own bytes as the payload, with a valid header and sum */
        for (size_t pos = SER_HEADER_BYTES; pos < len - 8 && b->n; pos++) buf[pos] = u8(b);
        {
            const uint64_t sum = fnv1a(buf, len - 8);
            memcpy(buf + len - 8, &sum, 8);
        }
        break;
    }
    const fmi2FMUstate before = h->slot[k];
    fmi2Status st = fmi2DeSerializeFMUstate(h->c, (const fmi2Byte *)buf, len, &h->slot[k]);
    status_ok(h, st);
    if (st != fmi2OK) REQUIRE(h->slot[k] == before);
    if (how % 5 == 1 && len != h->ser_len) REQUIRE(st == fmi2Error);
    if (how % 5 == 2 && memcmp(buf, h->ser, len) != 0) REQUIRE(st == fmi2Error); /* the checksum catches it */
}

static void op_logging(harness *h, bytes_in *b)
{
    static const char *names[] = {"logStatusError", "logStatusWarning", "logEvents", "logAll", "bogus", NULL};
    fmi2String cats[3];
    const uint8_t k = u8(b);
    size_t n = k % 4;
    for (size_t j = 0; j < n; j++) cats[j] = names[u8(b) % 6];
    fmi2Status st = fmi2SetDebugLogging(h->c, (fmi2Boolean)((k >> 2) & 1), n, (k & 0x80) ? NULL : cats);
    if (h->c) status_ok(h, st);
}

static void op_status(harness *h, bytes_in *b)
{
    const uint8_t k = u8(b);
    const fmi2StatusKind kind = (fmi2StatusKind)((k >> 3) % 5);
    const int null_out = (k & 0x80) != 0;
    fmi2Status s, st;
    fmi2Real r;
    fmi2Integer i;
    fmi2Boolean bo;
    fmi2String str;
    switch (k % 5) {
    case 0: st = fmi2GetStatus(h->c, kind, null_out ? NULL : &s); break;
    case 1: st = fmi2GetRealStatus(h->c, kind, null_out ? NULL : &r); break;
    case 2: st = fmi2GetIntegerStatus(h->c, kind, null_out ? NULL : &i); break;
    case 3: st = fmi2GetBooleanStatus(h->c, kind, null_out ? NULL : &bo); break;
    default: st = fmi2GetStringStatus(h->c, kind, null_out ? NULL : &str); break;
    }
    if (h->c) status_ok(h, st);
}

static void op_misc(harness *h, bytes_in *b)
{
    fmi2ValueReference vr[2] = {pick_vr(b), pick_vr(b)};
    fmi2Real dv[2] = {1.0, 2.0}, out[2];
    fmi2Integer order[2] = {1, 1};
    fmi2Status st;
    switch (u8(b) % 6) {
    case 0: st = fmi2CancelStep(h->c); break;
    case 1: st = fmi2GetDirectionalDerivative(h->c, vr, 2, vr, 2, dv, out); break;
    case 2: st = fmi2SetRealInputDerivatives(h->c, vr, 2, order, dv); break;
    case 3: st = fmi2GetRealOutputDerivatives(h->c, vr, 2, order, out); break;
    case 4: st = fmi2Terminate(h->c); break;
    default: st = fmi2Reset(h->c); break;
    }
    if (h->c) status_ok(h, st);
    REQUIRE(strcmp(fmi2GetVersion(), "2.0") == 0 && strcmp(fmi2GetTypesPlatform(), "default") == 0);
}

/* The next step of a normal run, from whatever state the instance is in. */
static void op_advance(harness *h, bytes_in *b)
{
    if (!h->c) {
        memset(&h->cb, 0, sizeof h->cb);
        h->cb.logger = h_logger;
        h->c = fmi2Instantiate("fuzz", fmi2CoSimulation, MODEL_GUID, NULL, &h->cb, fmi2False, fmi2False);
        REQUIRE(h->c != NULL);
        return;
    }
    fmi2Status st = fmi2OK;
    switch (inst(h)->s.fsm) {
    case FMU_ST_INSTANTIATED:
        if (!h->setup_done) {
            st = fmi2SetupExperiment(h->c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
            h->setup_done = 1;
        } else {
            st = fmi2EnterInitializationMode(h->c);
        }
        break;
    case FMU_ST_INIT_MODE: st = fmi2ExitInitializationMode(h->c); break;
    case FMU_ST_STEP_COMPLETE: op_step(h, b, 1); return;
    case FMU_ST_STEP_FAILED:
        for (int k = 0; k < N_SLOTS; k++)
            if (h->slot[k]) {
                st = fmi2SetFMUstate(h->c, h->slot[k]);
                status_ok(h, st);
                return;
            }
        st = fmi2Terminate(h->c);
        break;
    default:
        st = fmi2Reset(h->c);
        h->setup_done = 0;
        break;
    }
    status_ok(h, st);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static harness h; /* reset below for every input */
    memset(&h, 0, sizeof h);
    current = &h;
    bytes_in b = {data, size};
    for (int op = 0; op < MAX_OPS && b.n; op++) {
        const uint8_t code = u8(&b);
        switch (code % 20) {
        case 0: case 1: case 2: case 3: case 4: op_advance(&h, &b); break;
        case 5: op_instantiate(&h, &b); break;
        case 6: op_setup(&h, &b); break;
        case 7: if (h.c) status_ok(&h, fmi2EnterInitializationMode(h.c)); break;
        case 8: if (h.c) status_ok(&h, fmi2ExitInitializationMode(h.c)); break;
        case 9: op_set(&h, &b, FMU_REAL); break;
        case 10: op_set(&h, &b, (code & 0x80) ? FMU_BOOLEAN : FMU_INTEGER); break;
        case 11: op_get(&h, &b); break;
        case 12: op_step(&h, &b, 0); break;
        case 13: op_state(&h, &b, (code >> 5) % 3); break;
        case 14: op_serialize(&h, &b); break;
        case 15: op_deserialize(&h, &b); break;
        case 16: op_logging(&h, &b); break;
        case 17: op_status(&h, &b); break;
        case 18: op_misc(&h, &b); break;
        default: /* the NULL instance, everywhere */
            REQUIRE(fmi2DoStep(NULL, 0.0, 1e-3, fmi2False) == fmi2Error);
            REQUIRE(fmi2GetReal(NULL, NULL, 0, NULL) == fmi2Error);
            REQUIRE(fmi2SetFMUstate(NULL, NULL) == fmi2Error);
            fmi2FreeInstance(NULL);
            break;
        }
    }
    drop_instance(&h);
    REQUIRE(h.allocs == h.frees);
    current = NULL;
    return 0;
}
