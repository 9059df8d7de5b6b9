/* Latency of the plant FMU's 1 ms fmi2DoStep, timed one call at a time through the C
 * API, as a real-time host (a test rig, a motion simulator) calls it.
 *
 *   latency_host <unzipped StewartPlatform FMU dir> <scenario> <integrator 0|1> [h_fixed s] [seconds] [repeats]
 *
 * Scenarios (1 ms communication steps; t = step start):
 *   k100, k400         P loop on the six leg lengths, u = K (l_ref - l) clamped to +-10 V,
 *                      l_ref = l_home + 6 mm sin(2 pi f_i t + i), f_i = 0.7 + 0.32 i Hz
 *                      (0.7 ... 2.3 Hz), plus +-4 mm square steps every 2.5 s;
 *   k100slam, k400slam the same, and the valves at +10 V (legs 1, 3, 5) / -10 V (2, 4, 6)
 *                      for 1 s in every 20 s (from t = 2 s);
 *   drift              open loop, u_i = 0.3 V sin(2 pi (2 + 0.6 i) t + i): the legs drift
 *                      into their extended stops;
 *   forces             force mode, holding forces + 300 N sin(2 pi (2 + 0.6 i) t + i);
 *   sines, slam, force the project's own (benches/common): 2 V sines at 2-5 Hz, every valve
 *                      at +10 V, force mode with +50 N at 5 Hz.
 *
 * Prints one line: scenario, mode, median, mean, p99, p99.9, p99.99 and max of the
 * per-call time (us), first over all calls of all repeats, then over the per-step minimum
 * across repeats (the same deterministic work, with the machine's interruptions filtered
 * out where another repeat ran that step undisturbed); on stderr, the three slowest
 * per-step minima and when they were. Exits 1 if a call fails.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef void *fmi2Component;
typedef int fmi2Status;
typedef unsigned int fmi2ValueReference;

typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *format, ...) {
    char text[1024];
    va_list args;
    (void)env;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    if (status > 1) fprintf(stderr, "[%d] %s %s: %s\n", status, category, name, text);
}

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
typedef fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
typedef fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const int *);
typedef void (*FreeInstance)(fmi2Component);

static char *xml;

/* The value reference of variable `name` in modelDescription.xml (exits if absent). */
static fmi2ValueReference vr(const char *name) {
    char key[128];
    snprintf(key, sizeof key, "name=\"%s\"", name);
    const char *at = strstr(xml, key);
    const char *ref = at ? strstr(at, "valueReference=\"") : NULL;
    if (!ref) {
        fprintf(stderr, "no variable %s\n", name);
        exit(1);
    }
    return (fmi2ValueReference)strtoul(ref + 16, NULL, 10);
}

static void refs(const char *base, fmi2ValueReference out[6]) {
    char name[64];
    for (int i = 0; i < 6; i++) {
        snprintf(name, sizeof name, "%s[%d]", base, i + 1);
        out[i] = vr(name);
    }
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int compare(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Percentile q (0..1) of sorted v[n], nearest rank. */
static double pct(const double *v, size_t n, double q) {
    size_t k = (size_t)ceil(q * n);
    return v[k == 0 ? 0 : k - 1];
}

static void summary(double *v, size_t n) {
    double sum = 0;
    for (size_t i = 0; i < n; i++) sum += v[i];
    qsort(v, n, sizeof *v, compare);
    printf(" | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f", 1e6 * pct(v, n, 0.5), 1e6 * sum / n, 1e6 * pct(v, n, 0.99), 1e6 * pct(v, n, 0.999),
           1e6 * pct(v, n, 0.9999), 1e6 * v[n - 1]);
}

#define SYMBOL(type, name)                                                                                             \
    type name = (type)dlsym(lib, #name);                                                                               \
    if (!name) {                                                                                                       \
        fprintf(stderr, "no %s\n", #name);                                                                             \
        return 1;                                                                                                      \
    }

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s <fmu dir> <scenario> <integrator 0|1> [h_fixed] [seconds] [repeats]\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1], *scenario = argv[2];
    int integrator = atoi(argv[3]);
    double h_fixed = argc > 4 ? atof(argv[4]) : 5e-4;
    double seconds = argc > 5 ? atof(argv[5]) : 20.0;
    int repeats = argc > 6 ? atoi(argv[6]) : 1;
    const double dt = 1e-3;
    size_t steps = (size_t)(seconds / dt + 0.5);

    int loop = !strncmp(scenario, "k100", 4) || !strncmp(scenario, "k400", 4);
    double gain = !strncmp(scenario, "k400", 4) ? 400.0 : 100.0;
    int slams = loop && strstr(scenario, "slam") != NULL;
    int force = !strcmp(scenario, "forces") || !strcmp(scenario, "force");
    if (!loop && !force && strcmp(scenario, "drift") && strcmp(scenario, "sines") && strcmp(scenario, "slam")) {
        fprintf(stderr, "unknown scenario %s\n", scenario);
        return 2;
    }

    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "cannot open %s\n", path);
        return 1;
    }
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    xml = malloc(size + 1);
    if (fread(xml, 1, size, f) != (size_t)size) return 1;
    xml[size] = 0;
    fclose(f);
    char guid[128] = {0};
    const char *g = strstr(xml, "guid=\"");
    if (!g) return 1;
    sscanf(g + 6, "%127[^\"]", guid);

    snprintf(path, sizeof path, "%s/binaries/linux64/StewartPlatform.so", dir);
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
    SYMBOL(GetReal, fmi2GetReal)
    SYMBOL(SetReal, fmi2SetReal)
    SYMBOL(SetInteger, fmi2SetInteger)
    SYMBOL(Simple, fmi2Terminate)
    SYMBOL(FreeInstance, fmi2FreeInstance)

    fmi2ValueReference u_ref[6], force_ref[6], length_ref[6];
    refs("u", u_ref);
    refs("force_cmd", force_ref);
    refs("length", length_ref);
    fmi2ValueReference actuation_ref = vr("actuation"), integrator_ref = vr("integrator"), h_ref = vr("h_fixed");

    double *all = malloc(sizeof(double) * steps * repeats), *best = malloc(sizeof(double) * steps);
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    for (int r = 0; r < repeats; r++) {
        fmi2Component c = fmi2Instantiate("latency", 1, guid, "", &callbacks, 0, 0);
        if (!c) return 1;
        int actuation = force;
        fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2SetInteger(c, &actuation_ref, 1, &actuation);
        fmi2SetInteger(c, &integrator_ref, 1, &integrator);
        fmi2SetReal(c, &h_ref, 1, &h_fixed);
        if (fmi2EnterInitializationMode(c) > 1 || fmi2ExitInitializationMode(c) > 1) return 1;
        double home[6], l[6], cmd[6];
        fmi2GetReal(c, length_ref, 6, home);
        /* The holding forces: force mode starts holding home, so its force outputs are them. */
        double holding[6] = {0};
        if (force) {
            fmi2ValueReference fo[6];
            refs("force", fo);
            fmi2GetReal(c, fo, 6, holding);
        }
        for (size_t k = 0; k < steps; k++) {
            double t = k * dt;
            fmi2GetReal(c, length_ref, 6, l);
            for (int i = 0; i < 6; i++) {
                double w = 2 * M_PI * (2.0 + 0.6 * i) * t + i;
                if (loop) {
                    double square = fmod(t, 5.0) < 2.5 ? 4e-3 : -4e-3;
                    double ref = home[i] + 6e-3 * sin(2 * M_PI * (0.7 + 0.32 * i) * t + i) + square;
                    double u = gain * (ref - l[i]);
                    cmd[i] = u > 10 ? 10 : u < -10 ? -10 : u;
                    if (slams && fmod(t, 20.0) >= 2.0 && fmod(t, 20.0) < 3.0) cmd[i] = i % 2 == 0 ? 10.0 : -10.0;
                } else if (!strcmp(scenario, "drift")) {
                    cmd[i] = 0.3 * sin(w);
                } else if (!strcmp(scenario, "forces")) {
                    cmd[i] = holding[i] + 300.0 * sin(w);
                } else if (!strcmp(scenario, "force")) {
                    cmd[i] = holding[i] + 50.0 * cos(2 * M_PI * 5.0 * t + i);
                } else if (!strcmp(scenario, "sines")) {
                    cmd[i] = 2.0 * sin(w);
                } else {
                    cmd[i] = 10.0;
                }
            }
            fmi2SetReal(c, force ? force_ref : u_ref, 6, cmd);
            double start = now();
            fmi2Status s = fmi2DoStep(c, t, dt, 1);
            double took = now() - start;
            if (s > 1) {
                fprintf(stderr, "%s: fmi2DoStep at t = %g returned %d\n", scenario, t, s);
                return 1;
            }
            all[r * steps + k] = took;
            best[k] = r == 0 || took < best[k] ? took : best[k];
        }
        fmi2Terminate(c);
        fmi2FreeInstance(c);
    }
    /* Where the worst per-step minima lie (stderr): the same work every repeat, so a step
     * that stays slow in all of them does more work (a first step, a logged message). */
    if (repeats > 1) {
        fprintf(stderr, "%s %s slowest steps (per-step minimum):", scenario, integrator ? "fixed" : "adaptive");
        for (int j = 0; j < 3; j++) {
            size_t at = 0;
            for (size_t k = 0; k < steps; k++)
                if (best[k] > best[at]) at = k;
            fprintf(stderr, " t = %.3f s %.2f us;", at * dt, 1e6 * best[at]);
            best[at] = -best[at];
        }
        fprintf(stderr, "\n");
        for (size_t k = 0; k < steps; k++) best[k] = fabs(best[k]);
    }
    printf("| %s | %s", scenario, integrator ? "fixed" : "adaptive");
    summary(all, steps * repeats);
    if (repeats > 1) summary(best, steps);
    printf(" |\n");
    return 0;
}
