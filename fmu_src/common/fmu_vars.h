/* Variable attributes shared by the generated tables (gen_vr.py) and the FMI wrapper. */
#ifndef FMU_VARS_H
#define FMU_VARS_H

/* FMU_UNUSED: a value reference the model description leaves free (refused by every get and set) */
typedef enum { FMU_REAL, FMU_INTEGER, FMU_BOOLEAN, FMU_UNUSED } fmu_type;
typedef enum {
    FMU_PARAMETER, FMU_CALCULATED, FMU_INPUT, FMU_OUTPUT, FMU_LOCAL, FMU_INDEPENDENT
} fmu_causality;
typedef enum { FMU_CONSTANT, FMU_FIXED, FMU_TUNABLE, FMU_DISCRETE, FMU_CONTINUOUS } fmu_variability;

typedef struct {
    fmu_type type;
    fmu_causality causality;
    fmu_variability variability;
    double start;
    int has_min;
    double min;
    int has_max;
    double max;
    const char *name;
} fmu_var;

#endif
