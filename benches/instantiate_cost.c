/* The cost of instantiating an FMU: fmi2Instantiate + fmi2FreeInstance (and the FMI 3.0
 * pair) of one library, N times, as a host that makes an instance per run does.
 *
 *   instantiate_cost <library.so> <GUID> <token> <N> <runs>
 *
 * Prints the median over <runs> of the wall-clock time per pair, in microseconds. Under
 * callgrind, run with two N and divide the difference in instructions by their difference
 * (scripts/bench_instantiate.sh). No FMI header needed: the few types are declared here.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void *Component;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *componentEnvironment;
} Callbacks2;
typedef Component (*Instantiate2)(const char *, int, const char *, const char *, const Callbacks2 *, int, int);
typedef void (*Free)(Component);
typedef Component (*Instantiate3)(const char *, const char *, const char *, _Bool, _Bool, _Bool, _Bool,
                                  const unsigned *, size_t, void *, void *, void *);

static void logger(void *env, const char *name, int status, const char *category, const char *format, ...) {
    (void)env; (void)name; (void)status; (void)category; (void)format;
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv) {
    if (argc != 6) {
        fprintf(stderr, "usage: %s library GUID token N runs\n", argv[0]);
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 1; }
    Instantiate2 inst2 = (Instantiate2)dlsym(lib, "fmi2Instantiate");
    Free free2 = (Free)dlsym(lib, "fmi2FreeInstance");
    Instantiate3 inst3 = (Instantiate3)dlsym(lib, "fmi3InstantiateCoSimulation");
    Free free3 = (Free)dlsym(lib, "fmi3FreeInstance");
    int n = atoi(argv[4]), runs = atoi(argv[5]);
    Callbacks2 cb = {logger, NULL, NULL, NULL, NULL};
    double t2[64], t3[64];
    if (runs > 64) runs = 64;
    for (int r = 0; r < runs; r++) {
        double start = now();
        for (int k = 0; k < n; k++) {
            Component c = inst2("bench", 1, argv[2], "", &cb, 0, 0);
            if (!c) { fprintf(stderr, "fmi2Instantiate failed\n"); return 1; }
            free2(c);
        }
        t2[r] = (now() - start) / n * 1e6;
        start = now();
        for (int k = 0; k < n; k++) {
            Component c = inst3("bench", argv[3], "", 0, 0, 0, 0, NULL, 0, NULL, NULL, NULL);
            if (!c) { fprintf(stderr, "fmi3InstantiateCoSimulation failed\n"); return 1; }
            free3(c);
        }
        t3[r] = (now() - start) / n * 1e6;
    }
    qsort(t2, runs, sizeof t2[0], cmp);
    qsort(t3, runs, sizeof t3[0], cmp);
    printf("fmi2Instantiate+Free: median %.1f us, fmi3InstantiateCoSimulation+Free: median %.1f us (%d runs of %d)\n",
           t2[runs / 2], t3[runs / 2], runs, n);
    dlclose(lib);
    return 0;
}
