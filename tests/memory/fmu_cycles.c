/* A minimal FMI 2.0 Co-Simulation host for the memory tests, run under valgrind.
 *
 * Each cycle does what fmpy does per run: dlopen the FMU's library, instantiate,
 * set up, initialize, take 5 steps of 1 ms, get two FMU states and free only one of
 * them (fmi2FreeInstance must release the other, FMI 2.0 section 2.1.8), terminate,
 * free the instance and dlclose the library. Memory the FMU keeps past dlclose
 * (a static never dropped, a state never freed) shows as "definitely lost".
 *
 *   fmu_cycles <library.so> <GUID> <cycles>
 *
 * Exits 1 if a call returns worse than fmi2Warning or the library cannot be loaded.
 * The few FMI 2.0 types needed are declared here, so no header is required.
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef int fmi2Status; /* fmi2OK = 0, fmi2Warning = 1, ... */
typedef int fmi2Boolean;

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static int messages;

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *format, ...) {
    char text[1024];
    va_list args;
    (void)env;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    messages++;
    if (status > 1) fprintf(stderr, "[%d] %s %s: %s\n", status, category, name, text);
}

static int fails;

static void check(fmi2Status status, const char *call, int cycle) {
    if (status > 1) {
        fprintf(stderr, "cycle %d: %s returned %d\n", cycle, call, status);
        fails++;
    }
}

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *,
                                     fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, double, double, fmi2Boolean, double);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, fmi2Boolean);
typedef fmi2Status (*StateCall)(fmi2Component, fmi2FMUstate *);
typedef void (*FreeInstance)(fmi2Component);

#define SYMBOL(type, name)                                                                                             \
    type name = (type)dlsym(lib, #name);                                                                               \
    if (!name) {                                                                                                       \
        fprintf(stderr, "no %s\n", #name);                                                                             \
        return 1;                                                                                                      \
    }

int main(int argc, char **argv) {
    if (argc != 4) {
        fprintf(stderr, "usage: %s <library.so> <GUID> <cycles>\n", argv[0]);
        return 2;
    }
    const char *path = argv[1], *guid = argv[2];
    int cycles = atoi(argv[3]);
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    for (int cycle = 0; cycle < cycles; cycle++) {
        void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (!lib) {
            fprintf(stderr, "dlopen: %s\n", dlerror());
            return 1;
        }
        SYMBOL(Instantiate, fmi2Instantiate)
        SYMBOL(SetupExperiment, fmi2SetupExperiment)
        SYMBOL(Simple, fmi2EnterInitializationMode)
        SYMBOL(Simple, fmi2ExitInitializationMode)
        SYMBOL(DoStep, fmi2DoStep)
        SYMBOL(StateCall, fmi2GetFMUstate)
        SYMBOL(StateCall, fmi2FreeFMUstate)
        SYMBOL(Simple, fmi2Terminate)
        SYMBOL(FreeInstance, fmi2FreeInstance)

        /* loggingOn = 1: the message-building paths run too. */
        fmi2Component c = fmi2Instantiate("cycle", 1 /* fmi2CoSimulation */, guid, "", &callbacks, 0, 1);
        if (!c) {
            fprintf(stderr, "cycle %d: fmi2Instantiate returned NULL\n", cycle);
            return 1;
        }
        check(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment", cycle);
        check(fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode", cycle);
        check(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode", cycle);
        for (int k = 0; k < 5; k++) check(fmi2DoStep(c, k * 1e-3, 1e-3, 1), "fmi2DoStep", cycle);
        fmi2FMUstate kept = NULL, freed = NULL;
        check(fmi2GetFMUstate(c, &kept), "fmi2GetFMUstate", cycle);
        check(fmi2GetFMUstate(c, &freed), "fmi2GetFMUstate", cycle);
        check(fmi2FreeFMUstate(c, &freed), "fmi2FreeFMUstate", cycle);
        check(fmi2Terminate(c), "fmi2Terminate", cycle);
        fmi2FreeInstance(c); /* must free `kept` too */
        if (dlclose(lib) != 0) {
            fprintf(stderr, "dlclose: %s\n", dlerror());
            return 1;
        }
    }
    printf("%d cycles, %d log messages, %d failed calls\n", cycles, messages, fails);
    return fails ? 1 : 0;
}
