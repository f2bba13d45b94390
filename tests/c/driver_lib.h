/* What both C drivers (fmi_driver.c, fmi3_driver.c) share: the check that ends the run with a
 * message, and loading a shared library on POSIX or Windows (nothing to load when the FMUs are
 * linked in, DRIVER_LINKED). Include after the system headers (stdio.h, stdlib.h, string.h, and
 * windows.h or dlfcn.h). */
#ifndef DRIVER_LIB_H
#define DRIVER_LIB_H

#define CHECK(cond, ...)                                                             \
    do {                                                                             \
        if (!(cond)) {                                                               \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                                            \
            fprintf(stderr, "\n");                                                   \
            exit(1);                                                                 \
        }                                                                            \
    } while (0)

typedef void (*any_fn)(void);
#if defined(DRIVER_LINKED)
typedef void *lib_handle; /* nothing to load */
static void lib_close(lib_handle lib) { (void)lib; }
#elif defined(_WIN32)
typedef HMODULE lib_handle;
static lib_handle lib_open(const char *path) { return LoadLibraryA(path); }
static any_fn lib_symbol(lib_handle lib, const char *name)
{
    FARPROC f = GetProcAddress(lib, name);
    any_fn g;
    memcpy(&g, &f, sizeof g);
    return g;
}
static void lib_close(lib_handle lib) { FreeLibrary(lib); }
static const char *lib_error(void) { return "LoadLibrary failed"; }
#else
typedef void *lib_handle;
static lib_handle lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static any_fn lib_symbol(lib_handle lib, const char *name)
{
    void *sym = dlsym(lib, name); /* an object pointer; POSIX guarantees the copy into a function pointer works */
    any_fn g;
    memcpy(&g, &sym, sizeof g);
    return g;
}
static void lib_close(lib_handle lib) { dlclose(lib); }
static const char *lib_error(void) { return dlerror(); }
#endif

#endif
