/* What both fuzz targets (fuzz_fmi.c, fuzz_fmi3.c) share: the promise check, and the fuzzer's
 * input read as a stream of bytes (past its end every byte reads as 0). Include after stdio.h,
 * stdlib.h, stdint.h and string.h; define FUZZ_NAME (the target's name in its messages) first. */
#ifndef FUZZ_BYTES_H
#define FUZZ_BYTES_H

#define REQUIRE(cond)                                                                         \
    do {                                                                                      \
        if (!(cond)) {                                                                        \
            fprintf(stderr, FUZZ_NAME ": promise broken at line %d: %s\n", __LINE__, #cond);  \
            abort();                                                                          \
        }                                                                                     \
    } while (0)

typedef struct {
    const uint8_t *p;
    size_t n;
} bytes_in;

static uint8_t u8(bytes_in *b)
{
    if (!b->n) return 0;
    b->n--;
    return *b->p++;
}
static uint32_t u32(bytes_in *b)
{
    uint32_t x = 0;
    for (int k = 0; k < 4; k++) x = (x << 8) | u8(b);
    return x;
}
static double raw_double(bytes_in *b)
{
    uint64_t x = 0;
    double d;
    for (int k = 0; k < 8; k++) x = (x << 8) | u8(b);
    memcpy(&d, &x, sizeof d);
    return d;
}

#endif
