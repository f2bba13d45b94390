/* libFuzzer target for the FMI 3.0 layer: random fmi3 call sequences with random values, array
 * sizes, value references and serialized states against one FMU, linked statically with its
 * sources and fmi3_cs.c (one binary per FMU; the tables come from its generated model_vars.h and
 * model_vars3.h, so the harness is the same for every FMU). The input is a little program as in
 * fuzz_fmi.c: each op one byte, its arguments the following bytes; op 0-4 ("advance") takes the
 * next step of a normal run.
 *
 * Besides the sanitizers, the harness abort()s when a promise of the wrapper is broken: statuses
 * are valid and never fmi3Fatal; fmi3Error leaves the instance in the error state; a refused set
 * changes no value; a successful step lands on t + H with every Float64 value finite and
 * lastSuccessfulTime = t + H; a discarded one is in Step Discarded with lastSuccessfulTime inside
 * the step; bytes -> state -> bytes is the identity; the logger gets a category and a message.
 *
 * Built with -DFUZZ3_MAIN instead of libFuzzer, main() runs a fixed set of programs (a normal
 * run, states, refusals, discards, every unsupported function): `make valgrind` runs that under
 * memcheck. */
#include "fmi3Functions.h"
#include "fmu_core.h"
#include "model_vars3.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_OPS 256
#define MAX_STEPS 40
#define N_SLOTS 3
#define SER_HEADER_BYTES 24 /* magic, version, layout id, payload size (fmu_core.c) */

#define FUZZ_NAME "fuzz_fmi3"
#include "fuzz_bytes.h"

typedef struct {
    fmi3Instance c;
    fmi3FMUState slot[N_SLOTS];
    unsigned char ser[sizeof(fmu_state) + 64];
    size_t ser_len;
    int steps;
} harness;

static void h_logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message)
{
    (void)env;
    REQUIRE(category != NULL && message != NULL);
    REQUIRE(status >= fmi3OK && status <= fmi3Fatal);
    if (getenv("FUZZ_VERBOSE")) fprintf(stderr, "[%s] %s\n", category, message);
}

static fmu_instance *inst(const harness *h) { return (fmu_instance *)h->c; }

static void status_ok(const harness *h, fmi3Status st)
{
    REQUIRE(st >= fmi3OK && st <= fmi3Error); /* never fmi3Fatal */
    if (st == fmi3Error && h->c) REQUIRE(inst(h)->s.fsm == FMU_ST_ERROR);
}

static void drop_instance(harness *h)
{
    if (!h->c) return;
    for (int k = 0; k < N_SLOTS; k++)
        if (h->slot[k]) {
            REQUIRE(fmi3FreeFMUState(h->c, &h->slot[k]) == fmi3OK);
            REQUIRE(h->slot[k] == NULL);
        }
    fmi3FreeInstance(h->c);
    h->c = NULL;
}

static fmi3ValueReference pick_vr(bytes_in *b)
{
    const uint32_t x = u32(b);
    if ((x >> 24) == 0xFF) return 0xFFFFFFFFu;
    return (fmi3ValueReference)(x % (N_VARS + 4)); /* array elements and a few unknown ones too */
}

static size_t len3(fmi3ValueReference vr) { return vr < N_VARS ? FMU3_LEN[vr] : 0; }

static double pick_value(bytes_in *b, unsigned vr)
{
    const fmu_var *v = vr < N_VARS ? &FMU_VARS[vr] : NULL;
    const double start = v ? v->start : 1.0;
    switch (u8(b) % 10) {
    case 0: return start;
    case 1: return start * (0.5 + (double)u8(b) / 170.0);
    case 2: return v && v->has_min ? v->min - 1.0 : -1e300;
    case 3: return v && v->has_max ? v->max + 1.0 : 1e300;
    case 4: return 0.0;
    case 5: return NAN;
    case 6: return INFINITY;
    case 7: return start + (double)(int8_t)u8(b) * 1e-3;
    case 8: return (double)u8(b);
    default: return raw_double(b);
    }
}

/* ------------------------------------------------------------------------ the ops ---- */

static void op_instantiate(harness *h, bytes_in *b)
{
    drop_instance(h);
    const uint8_t how = u8(b);
    const int bad = (how & 0x30) == 0x30, event = (how & 0xC0) == 0xC0, noname = (how & 0x0F) == 0x0F;
    h->c = fmi3InstantiateCoSimulation(noname ? NULL : "fuzz", bad ? "{not-the-token}" : MODEL_GUID, NULL, fmi3False,
                                       (how & 1) != 0, event, (how & 2) != 0, NULL, 0, NULL,
                                       (how & 4) ? h_logger : NULL, NULL);
    if (bad || event || noname) REQUIRE(h->c == NULL);
    else REQUIRE(h->c != NULL && inst(h)->s.fsm == FMU_ST_INSTANTIATED);
}

static void op_set(harness *h, bytes_in *b)
{
    fmi3ValueReference vr[3];
    size_t nvr = u8(b) % 4, total = 0;
    double values[80];
    for (size_t k = 0; k < nvr; k++) {
        vr[k] = pick_vr(b);
        total += len3(vr[k]);
    }
    size_t n = total;
    const uint8_t how = u8(b);
    if ((how & 7) == 1) n = total + 1; /* wrong nValues */
    if ((how & 7) == 2 && n > 0) n = total - 1;
    if (n > 80) n = 80;
    size_t j = 0;
    for (size_t k = 0; k < nvr && j < n; k++)
        for (size_t e = 0; e < (len3(vr[k]) ? len3(vr[k]) : 1) && j < n; e++) values[j++] = pick_value(b, vr[k] + (unsigned)e);
    while (j < n) values[j++] = 0.0;
    static double before[N_VARS];
    if (!h->c) return;
    memcpy(before, inst(h)->s.val, sizeof before);
    fmi3Status st;
    if ((how & 0x30) == 0x10) {
        fmi3Int32 iv[80];
        for (size_t k = 0; k < n; k++) iv[k] = (fmi3Int32)(isfinite(values[k]) && fabs(values[k]) < 2e9 ? values[k] : 0);
        st = fmi3SetInt32(h->c, vr, nvr, iv, n);
    } else if ((how & 0x30) == 0x20) {
        fmi3Boolean bv[80];
        for (size_t k = 0; k < n; k++) bv[k] = values[k] > 0.5;
        st = fmi3SetBoolean(h->c, vr, nvr, bv, n);
    } else {
        st = fmi3SetFloat64(h->c, (how & 0xC0) == 0xC0 ? NULL : vr, nvr, values, n);
    }
    status_ok(h, st);
    if (st == fmi3Error) REQUIRE(memcmp(before, inst(h)->s.val, sizeof before) == 0); /* nothing changed */
}

static void op_get(harness *h, bytes_in *b)
{
    fmi3ValueReference vr[3];
    size_t nvr = u8(b) % 4, total = 0;
    for (size_t k = 0; k < nvr; k++) {
        vr[k] = pick_vr(b);
        total += len3(vr[k]);
    }
    const uint8_t how = u8(b);
    size_t n = (how & 3) == 1 ? total + 1 : total;
    if (n > 80) return;
    double r[81];
    fmi3Int32 i[81];
    fmi3Status st;
    switch ((how >> 2) % 3) {
    case 0:
        st = fmi3GetFloat64(h->c, vr, nvr, r, n);
        if (h->c && st == fmi3OK) {
            size_t j = 0;
            for (size_t k = 0; k < nvr; k++)
                for (size_t e = 0; e < len3(vr[k]); e++, j++)
                    REQUIRE(memcmp(&r[j], &inst(h)->s.val[vr[k] + e], sizeof r[j]) == 0);
        }
        break;
    case 1: st = fmi3GetInt32(h->c, vr, nvr, i, n); break;
    default: {
        fmi3Float32 f[81];
        st = fmi3GetFloat32(h->c, vr, nvr, f, n);
        break;
    }
    }
    if (h->c) status_ok(h, st);
}

static void op_step(harness *h, bytes_in *b, int advance)
{
    if (!h->c || h->steps >= MAX_STEPS) return;
    const fmu_instance *in = inst(h);
    const uint8_t k = advance ? 0 : u8(b);
    static const double Hs[] = {1e-3, 3e-4, 1e-2, 0.0, -1e-3, NAN, 1e-12, 0.05};
    double H = Hs[k % 8], t = in->s.time;
    if ((k & 0x38) == 0x38) t += 1e-3;
    h->steps++;
    const unsigned before_fsm = in->s.fsm;
    fmi3Boolean ev = fmi3True, term = fmi3True, early = fmi3True;
    fmi3Float64 last = -1.0;
    fmi3Status st = fmi3DoStep(h->c, t, H, fmi3False, &ev, &term, &early, &last);
    status_ok(h, st);
    if (st <= fmi3Warning) {
        REQUIRE(before_fsm == FMU_ST_STEP_COMPLETE && in->s.fsm == FMU_ST_STEP_COMPLETE);
        REQUIRE(in->s.time == t + H && last == in->s.time && !ev && !term && !early);
        for (int v = 0; v < N_VARS; v++)
            if (FMU_VARS[v].type == FMU_REAL) REQUIRE(isfinite(in->s.val[v]));
    } else if (st == fmi3Discard) {
        REQUIRE(in->s.fsm == FMU_ST_STEP_FAILED);
        REQUIRE(last == in->s.last_successful_time && last >= t && last <= t + H);
    }
}

static void op_state(harness *h, bytes_in *b, int which)
{
    if (!h->c) return;
    const int k = u8(b) % N_SLOTS;
    fmi3Status st;
    switch (which) {
    case 0: st = fmi3GetFMUState(h->c, &h->slot[k]); break;
    case 1: st = fmi3SetFMUState(h->c, (u8(b) & 7) == 0 ? NULL : h->slot[k]); break;
    default: st = fmi3FreeFMUState(h->c, (u8(b) & 7) == 0 ? NULL : &h->slot[k]); break;
    }
    status_ok(h, st);
}

static void op_serialize(harness *h, bytes_in *b)
{
    if (!h->c) return;
    const int k = u8(b) % N_SLOTS;
    size_t size = 0;
    fmi3Status st = fmi3SerializedFMUStateSize(h->c, h->slot[k], &size);
    status_ok(h, st);
    if (st != fmi3OK) return;
    REQUIRE(size <= sizeof h->ser);
    const size_t give = (u8(b) & 3) == 0 ? size - 1 : size;
    st = fmi3SerializeFMUState(h->c, h->slot[k], h->ser, give);
    status_ok(h, st);
    if (st != fmi3OK) return;
    h->ser_len = size;
    fmi3FMUState tmp = NULL;
    static unsigned char again[sizeof h->ser];
    REQUIRE(fmi3DeserializeFMUState(h->c, h->ser, size, &tmp) == fmi3OK && tmp);
    REQUIRE(fmi3SerializeFMUState(h->c, tmp, again, size) == fmi3OK && memcmp(again, h->ser, size) == 0);
    REQUIRE(fmi3FreeFMUState(h->c, &tmp) == fmi3OK && tmp == NULL);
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
    if (how % 4 == 1) len = u32(b) % (len + 2);
    if (how % 4 >= 2) {
        const int n = 1 + u8(b) % 8;
        for (int j = 0; j < n; j++) {
            const size_t pos = u32(b) % len;
            buf[pos] = (unsigned char)(buf[pos] ^ (1u << (u8(b) % 8)));
        }
        if (how % 4 == 3) {
            const uint64_t sum = fnv1a(buf, len - 8);
            memcpy(buf + len - 8, &sum, 8);
        }
    }
    const fmi3FMUState before = h->slot[k];
    fmi3Status st = fmi3DeserializeFMUState(h->c, buf, len, &h->slot[k]);
    status_ok(h, st);
    if (st != fmi3OK) REQUIRE(h->slot[k] == before);
    if (how % 4 == 1 && len != h->ser_len) REQUIRE(st == fmi3Error);
    if (how % 4 == 2 && memcmp(buf, h->ser, len) != 0) REQUIRE(st == fmi3Error);
}

/* Every function the FMU refuses or answers without running the model. */
static void op_misc(harness *h, bytes_in *b)
{
    fmi3ValueReference vr[2] = {pick_vr(b), pick_vr(b)};
    fmi3Float64 d[2] = {1.0, 2.0}, out[64];
    fmi3Int32 order[2] = {1, (fmi3Int32)(u8(b) % 3)};
    size_t n = 0, e[8], ei[8];
    fmi3ValueReference ind[8];
    fmi3DependencyKind kinds[8];
    fmi3Boolean flags[4];
    fmi3Status st;
    switch (u8(b) % 16) {
    case 0: st = fmi3EnterEventMode(h->c); break;
    case 1: st = fmi3EnterStepMode(h->c); break;
    case 2: st = fmi3GetDirectionalDerivative(h->c, vr, 2, vr, 2, d, 2, out, 2); break;
    case 3: st = fmi3GetOutputDerivatives(h->c, vr, 1, order, out, len3(vr[0]) <= 64 ? len3(vr[0]) : 0); break;
    case 4: st = fmi3Terminate(h->c); break;
    case 5: st = fmi3Reset(h->c); break;
    case 6:
        st = fmi3GetNumberOfVariableDependencies(h->c, vr[0], &n);
        if (st == fmi3OK && n <= 8 && h->c) st = fmi3GetVariableDependencies(h->c, vr[0], e, ind, ei, kinds, n);
        break;
    case 7: st = fmi3EnterConfigurationMode(h->c); break;
    case 8: st = fmi3GetNumberOfContinuousStates(h->c, &n); break;
    case 9: st = fmi3UpdateDiscreteStates(h->c, &flags[0], &flags[1], &flags[2], &flags[3], &flags[0], out); break;
    case 10: st = fmi3SetTime(h->c, 1.0); break;
    case 11: st = fmi3GetClock(h->c, vr, 1, flags); break;
    case 12: st = fmi3ExitInitializationMode(h->c); break;
    case 13: st = fmi3EnterInitializationMode(h->c, fmi3False, 0.0, (u8(b) & 1) ? NAN : 0.0, (u8(b) & 1) != 0, -1.0); break;
    case 14: {
        const char *cats[2] = {"logAll", (u8(b) & 1) ? "bogus%s" : "logEvents"};
        st = fmi3SetDebugLogging(h->c, (u8(b) & 1) != 0, u8(b) % 3, cats);
        break;
    }
    default: st = fmi3ActivateModelPartition(h->c, vr[0], 0.0); break;
    }
    if (h->c) status_ok(h, st);
    REQUIRE(strcmp(fmi3GetVersion(), "3.0") == 0);
}

static void op_advance(harness *h, bytes_in *b)
{
    if (!h->c) {
        h->c = fmi3InstantiateCoSimulation("fuzz", MODEL_GUID, NULL, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                           NULL, h_logger, NULL);
        REQUIRE(h->c != NULL);
        return;
    }
    fmi3Status st = fmi3OK;
    switch (inst(h)->s.fsm) {
    case FMU_ST_INSTANTIATED: st = fmi3EnterInitializationMode(h->c, fmi3False, 0.0, 0.0, fmi3False, 0.0); break;
    case FMU_ST_INIT_MODE: st = fmi3ExitInitializationMode(h->c); break;
    case FMU_ST_STEP_COMPLETE: op_step(h, b, 1); return;
    case FMU_ST_STEP_FAILED:
        for (int k = 0; k < N_SLOTS; k++)
            if (h->slot[k]) {
                status_ok(h, fmi3SetFMUState(h->c, h->slot[k]));
                return;
            }
        st = fmi3Terminate(h->c);
        break;
    default: st = fmi3Reset(h->c); break;
    }
    status_ok(h, st);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static harness h;
    memset(&h, 0, sizeof h);
    bytes_in b = {data, size};
    for (int op = 0; op < MAX_OPS && b.n; op++) {
        const uint8_t code = u8(&b);
        switch (code % 16) {
        case 0: case 1: case 2: case 3: case 4: op_advance(&h, &b); break;
        case 5: op_instantiate(&h, &b); break;
        case 6: op_set(&h, &b); break;
        case 7: op_get(&h, &b); break;
        case 8: op_step(&h, &b, 0); break;
        case 9: op_state(&h, &b, (code >> 5) % 3); break;
        case 10: op_serialize(&h, &b); break;
        case 11: op_deserialize(&h, &b); break;
        case 12: case 13: op_misc(&h, &b); break;
        default:
            REQUIRE(fmi3DoStep(NULL, 0.0, 1e-3, fmi3False, NULL, NULL, NULL, NULL) == fmi3Error);
            REQUIRE(fmi3GetFloat64(NULL, NULL, 0, NULL, 0) == fmi3Error);
            fmi3FreeInstance(NULL);
            break;
        }
    }
    drop_instance(&h);
    return 0;
}

#ifdef FUZZ3_MAIN
/* Fixed programs for memcheck: a normal run of 200 steps with states and serialization, then
 * programs of pseudo-random ops (a fixed linear congruential sequence), each from scratch. */
int main(void)
{
    static uint8_t prog[4096];
    size_t n = 0;
    for (int k = 0; k < 3; k++) prog[n++] = 0; /* instantiate, enter, exit initialization */
    for (int k = 0; k < 30; k++) {
        prog[n++] = 0;                       /* a step */
        if (k % 10 == 5) {
            prog[n++] = 9; prog[n++] = 0;    /* get state into slot 0 */
            prog[n++] = 10; prog[n++] = 0; prog[n++] = 1;  /* serialize it, round trip */
            prog[n++] = 11; prog[n++] = 1; prog[n++] = 1; prog[n++] = 0; prog[n++] = 0; prog[n++] = 0; prog[n++] = 7;
        }
    }
    LLVMFuzzerTestOneInput(prog, n);
    uint32_t x = 12345u;
    for (int run = 0; run < 200; run++) {
        const size_t len = 64 + (size_t)(run % 8) * 200;
        for (size_t k = 0; k < len; k++) {
            x = x * 1664525u + 1013904223u;
            prog[k] = (uint8_t)(x >> 24);
        }
        LLVMFuzzerTestOneInput(prog, len);
    }
    printf("fuzz_fmi3: %d programs passed\n", 201);
    return 0;
}
#endif
