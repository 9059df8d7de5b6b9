/* A minimal FMI 3.0 Co-Simulation master in C, built three times from this one source:
 * with gcc for this x86_64 Linux host, with aarch64-linux-gnu-gcc (run under qemu-aarch64
 * against binaries/aarch64-linux) and with mingw-w64 (run under wine against
 * binaries/x86_64-windows). The runs' rows are compared (tests/python/
 * test_fmi3_platforms.py). Plain C on the C ABI, through dlopen/dlsym or
 * LoadLibrary/GetProcAddress, as a tool on that platform imports the FMUs; the few FMI
 * 3.0 types are declared here (their C types are fixed by the standard: fmi3Status an
 * enum, fmi3Boolean a bool, fmi3Float64 a double).
 *
 *   harness3 PLAN OUT
 *
 * PLAN (written by the test from the FMUs' modelDescription.xml), one item per line:
 *   fmu ID TOKEN LIBRARY          an instance of each FMU, in order (index 0, 1, ...)
 *   set I VR VALUE...             values set before initialization (all of one variable)
 *   link I VR J VR N              each step: N values of I's VR into J's VR (in order)
 *   record I VR N                 each step, after the links: N values into OUT
 *   steps N H                     N communication steps of H seconds
 * Then the FMU-state round trip: the state serialized at mid-run and deserialized, the
 * second half must repeat bit for bit. Exit status 0 when every check holds.
 */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *symbol(void *lib, const char *name) { return (void *)GetProcAddress((HMODULE)lib, name); }
static const char *load_error(void) { return "LoadLibrary failed"; }
#else
#include <dlfcn.h>
static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(void *lib, const char *name) { return dlsym(lib, name); }
static const char *load_error(void) { return dlerror(); }
#endif

typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef int fmi3Status; /* fmi3OK = 0 ... fmi3Fatal = 4 */
typedef void (*fmi3LogMessageCallback)(void *env, fmi3Status status, const char *category, const char *message);

typedef fmi3Instance (*InstantiateCS)(const char *, const char *, const char *, bool, bool, bool, bool,
                                      const uint32_t *, size_t, void *, fmi3LogMessageCallback, void *);
typedef fmi3Status (*EnterInit)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*Simple)(fmi3Instance);
typedef fmi3Status (*GetF64)(fmi3Instance, const uint32_t *, size_t, double *, size_t);
typedef fmi3Status (*SetF64)(fmi3Instance, const uint32_t *, size_t, const double *, size_t);
typedef fmi3Status (*DoStep)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *);
typedef fmi3Status (*GetState)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SetState)(fmi3Instance, fmi3FMUState);
typedef fmi3Status (*StateSize)(fmi3Instance, fmi3FMUState, size_t *);
typedef fmi3Status (*Serialize)(fmi3Instance, fmi3FMUState, uint8_t *, size_t);
typedef fmi3Status (*Deserialize)(fmi3Instance, const uint8_t *, size_t, fmi3FMUState *);
typedef void (*FreeInstance)(fmi3Instance);

typedef struct {
    char id[64];
    fmi3Instance c;
    EnterInit enter_init;
    Simple exit_init, terminate;
    GetF64 get;
    SetF64 set;
    DoStep step;
    GetState get_state;
    SetState set_state;
    StateSize state_size;
    Serialize serialize;
    Deserialize deserialize;
    FreeInstance free_instance;
} Fmu;

typedef struct { int from, to; uint32_t vr_from, vr_to; int n; } Link;
typedef struct { int fmu; uint32_t vr; int n; } Record;

static int failures = 0;

static void log_message(void *env, fmi3Status status, const char *category, const char *message) {
    (void)env;
    if (status > 1) fprintf(stderr, "FMU [%d] %s: %s\n", status, category, message);
}

static void check(fmi3Status status, const char *what, const char *id) {
    if (status != 0) {
        fprintf(stderr, "FAIL %s: %s returned %d\n", id, what, status);
        failures++;
    }
}

static void *need(void *lib, const char *name) {
    void *f = symbol(lib, name);
    if (!f) {
        fprintf(stderr, "FAIL: %s not exported\n", name);
        exit(2);
    }
    return f;
}

static void load(Fmu *f, const char *id, const char *token, const char *library) {
    void *lib = open_library(library);
    if (!lib) {
        fprintf(stderr, "FAIL: loading %s: %s\n", library, load_error());
        exit(2);
    }
    snprintf(f->id, sizeof f->id, "%s", id);
    InstantiateCS instantiate = (InstantiateCS)need(lib, "fmi3InstantiateCoSimulation");
    f->enter_init = (EnterInit)need(lib, "fmi3EnterInitializationMode");
    f->exit_init = (Simple)need(lib, "fmi3ExitInitializationMode");
    f->terminate = (Simple)need(lib, "fmi3Terminate");
    f->get = (GetF64)need(lib, "fmi3GetFloat64");
    f->set = (SetF64)need(lib, "fmi3SetFloat64");
    f->step = (DoStep)need(lib, "fmi3DoStep");
    f->get_state = (GetState)need(lib, "fmi3GetFMUState");
    f->set_state = (SetState)need(lib, "fmi3SetFMUState");
    f->state_size = (StateSize)need(lib, "fmi3SerializedFMUStateSize");
    f->serialize = (Serialize)need(lib, "fmi3SerializeFMUState");
    f->deserialize = (Deserialize)need(lib, "fmi3DeserializeFMUState");
    f->free_instance = (FreeInstance)need(lib, "fmi3FreeInstance");
    f->c = instantiate(id, token, "", false, false, false, false, NULL, 0, NULL, log_message, NULL);
    if (!f->c) {
        fprintf(stderr, "FAIL: fmi3InstantiateCoSimulation(%s) returned NULL\n", id);
        exit(2);
    }
}

#define MAX 16
static Fmu fmus[MAX];
static Link links[64];
static Record records[64];
static int n_fmus, n_links, n_records, n_steps;
static double h;

/* One step of the loop at step k: links, record into row, step every FMU. */
static int run_step(int k, double *row) {
    double buffer[64];
    int at = 0;
    for (int l = 0; l < n_links; l++) {
        Link *L = &links[l];
        check(fmus[L->from].get(fmus[L->from].c, &L->vr_from, 1, buffer, L->n), "fmi3GetFloat64", fmus[L->from].id);
        check(fmus[L->to].set(fmus[L->to].c, &L->vr_to, 1, buffer, L->n), "fmi3SetFloat64", fmus[L->to].id);
    }
    for (int r = 0; r < n_records; r++) {
        Record *R = &records[r];
        check(fmus[R->fmu].get(fmus[R->fmu].c, &R->vr, 1, row + at, R->n), "fmi3GetFloat64", fmus[R->fmu].id);
        at += R->n;
    }
    for (int i = 0; i < n_fmus; i++) {
        bool event = true, terminate = true, early = true;
        double last = -1;
        check(fmus[i].step(fmus[i].c, k * h, h, true, &event, &terminate, &early, &last), "fmi3DoStep", fmus[i].id);
        if (event || terminate || early) {
            fprintf(stderr, "FAIL %s: fmi3DoStep flags %d %d %d\n", fmus[i].id, event, terminate, early);
            failures++;
        }
    }
    return at;
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: harness3 PLAN OUT\n");
        return 2;
    }
    FILE *plan = fopen(argv[1], "r");
    if (!plan) {
        perror(argv[1]);
        return 2;
    }
    char word[32];
    while (fscanf(plan, "%31s", word) == 1) {
        if (!strcmp(word, "fmu")) {
            char id[64], token[128], library[1024];
            if (fscanf(plan, "%63s %127s %1023s", id, token, library) != 3) goto bad;
            load(&fmus[n_fmus++], id, token, library);
        } else if (!strcmp(word, "set")) {
            int i, n;
            uint32_t vr;
            double values[64];
            if (fscanf(plan, "%d %u %d", &i, &vr, &n) != 3 || n > 64) goto bad;
            for (int k = 0; k < n; k++)
                if (fscanf(plan, "%lf", &values[k]) != 1) goto bad;
            check(fmus[i].set(fmus[i].c, &vr, 1, values, n), "fmi3SetFloat64 (parameter)", fmus[i].id);
        } else if (!strcmp(word, "link")) {
            Link *L = &links[n_links++];
            if (fscanf(plan, "%d %u %d %u %d", &L->from, &L->vr_from, &L->to, &L->vr_to, &L->n) != 5) goto bad;
        } else if (!strcmp(word, "record")) {
            Record *R = &records[n_records++];
            if (fscanf(plan, "%d %u %d", &R->fmu, &R->vr, &R->n) != 3) goto bad;
        } else if (!strcmp(word, "steps")) {
            if (fscanf(plan, "%d %lf", &n_steps, &h) != 2 || n_steps > 20000) goto bad;
        } else {
            fprintf(stderr, "plan: unknown item %s\n", word);
            return 2;
        }
        continue;
    bad:
        fprintf(stderr, "plan: malformed %s item\n", word);
        return 2;
    }
    fclose(plan);
    for (int i = 0; i < n_fmus; i++) {
        check(fmus[i].enter_init(fmus[i].c, false, 0.0, 0.0, false, 0.0), "fmi3EnterInitializationMode", fmus[i].id);
        check(fmus[i].exit_init(fmus[i].c), "fmi3ExitInitializationMode", fmus[i].id);
    }
    FILE *out = fopen(argv[2], "w");
    if (!out) {
        perror(argv[2]);
        return 2;
    }
    static double rows[20000][64];
    int width = 0, half = n_steps / 2;
    uint8_t *saved[MAX];
    size_t saved_size[MAX];
    for (int k = 0; k < n_steps; k++) {
        if (k == half) {
            for (int i = 0; i < n_fmus; i++) { /* serialize every FMU's state at mid-run */
                fmi3FMUState s = NULL;
                check(fmus[i].get_state(fmus[i].c, &s), "fmi3GetFMUState", fmus[i].id);
                check(fmus[i].state_size(fmus[i].c, s, &saved_size[i]), "fmi3SerializedFMUStateSize", fmus[i].id);
                saved[i] = malloc(saved_size[i]);
                check(fmus[i].serialize(fmus[i].c, s, saved[i], saved_size[i]), "fmi3SerializeFMUState", fmus[i].id);
            }
        }
        width = run_step(k, rows[k]);
        for (int j = 0; j < width; j++) fprintf(out, j ? ",%.17g" : "%.17g", rows[k][j]);
        fprintf(out, "\n");
    }
    fclose(out);
    /* The second half again, from the deserialized states: bit for bit. */
    for (int i = 0; i < n_fmus; i++) {
        fmi3FMUState s = NULL;
        check(fmus[i].deserialize(fmus[i].c, saved[i], saved_size[i], &s), "fmi3DeserializeFMUState", fmus[i].id);
        check(fmus[i].set_state(fmus[i].c, s), "fmi3SetFMUState", fmus[i].id);
        free(saved[i]);
    }
    for (int k = half; k < n_steps; k++) {
        double again[64];
        run_step(k, again);
        if (memcmp(again, rows[k], width * sizeof(double)) != 0) {
            fprintf(stderr, "FAIL: step %d after the restored state differs\n", k);
            failures++;
            break;
        }
    }
    for (int i = 0; i < n_fmus; i++) {
        check(fmus[i].terminate(fmus[i].c), "fmi3Terminate", fmus[i].id);
        fmus[i].free_instance(fmus[i].c);
    }
    printf("harness3: %d FMUs, %d steps, %d values per row, %d failures\n", n_fmus, n_steps, width, failures);
    return failures ? 1 : 0;
}
