/* A minimal FMI 2.0 Co-Simulation master in C, built twice from this one source: with
 * gcc for Linux (loads binaries/linux64/<id>.so) and with mingw-w64 for Windows (loads
 * binaries/win64/<id>.dll, run under wine). The Linux run is the reference the Windows
 * run is compared with (tests/windows/compare.py). Written in C, not Rust, so the DLLs
 * are driven through the plain C ABI exactly as a Windows tool imports them, with the
 * standard's own headers, and the harness needs no cross-compiled Rust of its own.
 *
 *   harness loop PLAN OUT   closed loop described by PLAN (tests/windows/plan.py), one
 *                           row per communication point to OUT; then the FMU-state
 *                           round trip: from the states saved at mid-run, by
 *                           fmi2SetFMUstate and by serialize/deserialize, the second
 *                           half must repeat bit for bit
 *   harness bad-guid ID     fmi2Instantiate with a wrong GUID must give NULL and log why
 *   harness bad-call ID GUID  an illegal call (fmi2DoStep before initialization) and an
 *                           unknown value reference must each give fmi2Error (not
 *                           fmi2Fatal: no panic) with a logged message, and leave the
 *                           instance usable
 *
 * Libraries are looked up as fmus/<id>/binaries/<platform>/<id><ext> under the working
 * directory (the extracted FMUs). Exit status 0 when every check holds.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

#ifdef _WIN32
#include <windows.h>
#define PLATFORM "win64"
#define LIBRARY_SUFFIX ".dll"
#define SEP "\\"
static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *symbol(void *lib, const char *name) { return (void *)GetProcAddress((HMODULE)lib, name); }
#else
#include <dlfcn.h>
#define PLATFORM "linux64"
#define LIBRARY_SUFFIX ".so"
#define SEP "/"
static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(void *lib, const char *name) { return dlsym(lib, name); }
#endif

#define MAX_FMUS 4
#define MAX_LINKS 128
#define MAX_SETS 64
#define MAX_RECORDS 128

static int failures = 0;
#define CHECK(cond, ...)                                                       \
    do {                                                                       \
        if (!(cond)) {                                                         \
            fprintf(stderr, "FAIL: " __VA_ARGS__);                             \
            fprintf(stderr, "\n");                                             \
            failures++;                                                        \
        }                                                                      \
    } while (0)

/* ------------------------------------------------------------------ logging */

static int logged_count = 0;
static int logged_worst = fmi2OK;
static char last_message[1024] = "";

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    logged_count++;
    if ((int)status > logged_worst) logged_worst = status;
    fprintf(stderr, "  [%s] %s (status %d): %s\n", instance ? instance : "?",
            category ? category : "", (int)status, last_message);
}

static void reset_log(void) {
    logged_count = 0;
    logged_worst = fmi2OK;
    last_message[0] = '\0';
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* ------------------------------------------------------------------ one FMU */

typedef struct {
    char id[64];
    char guid[64];
    void *lib;
    fmi2Component c;
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup_experiment;
    fmi2EnterInitializationModeTYPE *enter_initialization;
    fmi2ExitInitializationModeTYPE *exit_initialization;
    fmi2TerminateTYPE *terminate;
    fmi2GetRealTYPE *get_real;
    fmi2SetRealTYPE *set_real;
    fmi2DoStepTYPE *do_step;
    fmi2GetFMUstateTYPE *get_state;
    fmi2SetFMUstateTYPE *set_state;
    fmi2FreeFMUstateTYPE *free_state;
    fmi2SerializedFMUstateSizeTYPE *serialized_size;
    fmi2SerializeFMUstateTYPE *serialize;
    fmi2DeSerializeFMUstateTYPE *deserialize;
} Fmu;

static void *need(Fmu *f, const char *name) {
    void *p = symbol(f->lib, name);
    if (!p) {
        fprintf(stderr, "FAIL: %s: no export %s\n", f->id, name);
        exit(2);
    }
    return p;
}

static void load(Fmu *f, const char *id) {
    char path[512];
    snprintf(f->id, sizeof f->id, "%s", id);
    snprintf(path, sizeof path, "fmus" SEP "%s" SEP "binaries" SEP PLATFORM SEP "%s" LIBRARY_SUFFIX, id, id);
    f->lib = open_library(path);
    if (!f->lib) {
        fprintf(stderr, "FAIL: cannot load %s\n", path);
        exit(2);
    }
    f->instantiate = (fmi2InstantiateTYPE *)need(f, "fmi2Instantiate");
    f->free_instance = (fmi2FreeInstanceTYPE *)need(f, "fmi2FreeInstance");
    f->setup_experiment = (fmi2SetupExperimentTYPE *)need(f, "fmi2SetupExperiment");
    f->enter_initialization = (fmi2EnterInitializationModeTYPE *)need(f, "fmi2EnterInitializationMode");
    f->exit_initialization = (fmi2ExitInitializationModeTYPE *)need(f, "fmi2ExitInitializationMode");
    f->terminate = (fmi2TerminateTYPE *)need(f, "fmi2Terminate");
    f->get_real = (fmi2GetRealTYPE *)need(f, "fmi2GetReal");
    f->set_real = (fmi2SetRealTYPE *)need(f, "fmi2SetReal");
    f->do_step = (fmi2DoStepTYPE *)need(f, "fmi2DoStep");
    f->get_state = (fmi2GetFMUstateTYPE *)need(f, "fmi2GetFMUstate");
    f->set_state = (fmi2SetFMUstateTYPE *)need(f, "fmi2SetFMUstate");
    f->free_state = (fmi2FreeFMUstateTYPE *)need(f, "fmi2FreeFMUstate");
    f->serialized_size = (fmi2SerializedFMUstateSizeTYPE *)need(f, "fmi2SerializedFMUstateSize");
    f->serialize = (fmi2SerializeFMUstateTYPE *)need(f, "fmi2SerializeFMUstate");
    f->deserialize = (fmi2DeSerializeFMUstateTYPE *)need(f, "fmi2DeSerializeFMUstate");
}

static void ok(fmi2Status s, const Fmu *f, const char *what) {
    if (s != fmi2OK) {
        fprintf(stderr, "FAIL: %s: %s returned status %d\n", f->id, what, (int)s);
        exit(1);
    }
}

/* ------------------------------------------------------------------ closed loop */

typedef struct { int fmu; fmi2ValueReference vr; double value; } Set;
typedef struct { int from; fmi2ValueReference from_vr; int to; fmi2ValueReference to_vr; } Link;
typedef struct { int fmu; fmi2ValueReference vr; char name[64]; } Record;

typedef struct {
    int n_fmus, n_sets, n_links, n_records;
    Fmu fmus[MAX_FMUS];
    Set sets[MAX_SETS];
    Link links[MAX_LINKS];
    Record records[MAX_RECORDS];
    double step, stop, save_at;
} Plan;

static void read_plan(Plan *p, const char *path) {
    FILE *in = fopen(path, "r");
    char line[512], word[32], text[64];
    memset(p, 0, sizeof *p);
    if (!in) {
        fprintf(stderr, "FAIL: cannot read %s\n", path);
        exit(2);
    }
    while (fgets(line, sizeof line, in)) {
        if (sscanf(line, "%31s", word) != 1 || word[0] == '#') continue;
        if (!strcmp(word, "fmu") && p->n_fmus < MAX_FMUS) {
            Fmu *f = &p->fmus[p->n_fmus++];
            if (sscanf(line, "fmu %63s %63s", text, f->guid) != 2) goto bad;
            load(f, text);
        } else if (!strcmp(word, "set") && p->n_sets < MAX_SETS) {
            Set *s = &p->sets[p->n_sets++];
            if (sscanf(line, "set %d %u %lf", &s->fmu, &s->vr, &s->value) != 3) goto bad;
        } else if (!strcmp(word, "link") && p->n_links < MAX_LINKS) {
            Link *l = &p->links[p->n_links++];
            if (sscanf(line, "link %d %u %d %u", &l->from, &l->from_vr, &l->to, &l->to_vr) != 4) goto bad;
        } else if (!strcmp(word, "record") && p->n_records < MAX_RECORDS) {
            Record *r = &p->records[p->n_records++];
            if (sscanf(line, "record %d %u %63s", &r->fmu, &r->vr, r->name) != 3) goto bad;
        } else if (!strcmp(word, "time")) {
            if (sscanf(line, "time %lf %lf %lf", &p->step, &p->stop, &p->save_at) != 3) goto bad;
        } else {
            goto bad;
        }
    }
    fclose(in);
    return;
bad:
    fprintf(stderr, "FAIL: %s: cannot read plan line: %s", path, line);
    exit(2);
}

/* Gauss–Seidel exchange at one communication point: links in plan order (so a
 * controller's inputs are set before its command is read and passed on). */
static void exchange(Plan *p) {
    for (int i = 0; i < p->n_links; i++) {
        Link *l = &p->links[i];
        double v;
        ok(p->fmus[l->from].get_real(p->fmus[l->from].c, &l->from_vr, 1, &v), &p->fmus[l->from], "fmi2GetReal");
        ok(p->fmus[l->to].set_real(p->fmus[l->to].c, &l->to_vr, 1, &v), &p->fmus[l->to], "fmi2SetReal");
    }
}

/* Steps k = first .. n-1; row k of `rows` gets the recorded values at t_k. */
static void run(Plan *p, long first, long n, double *rows) {
    for (long k = first; k < n; k++) {
        double t = (double)k * p->step;
        exchange(p);
        for (int r = 0; r < p->n_records; r++) {
            Record *rec = &p->records[r];
            ok(p->fmus[rec->fmu].get_real(p->fmus[rec->fmu].c, &rec->vr, 1, &rows[k * p->n_records + r]),
               &p->fmus[rec->fmu], "fmi2GetReal");
        }
        for (int i = 0; i < p->n_fmus; i++) {
            /* A warning (a leg at its end stop) is a completed step. */
            fmi2Status s = p->fmus[i].do_step(p->fmus[i].c, t, p->step, fmi2True);
            ok(s == fmi2Warning ? fmi2OK : s, &p->fmus[i], "fmi2DoStep");
        }
    }
}

static int same_rows(const double *a, const double *b, long first, long n, int width) {
    return memcmp(a + first * width, b + first * width, (size_t)((n - first) * width) * sizeof(double)) == 0;
}

static int loop(const char *plan_path, const char *out_path) {
    static Plan plan;
    Plan *p = &plan;
    read_plan(p, plan_path);
    long n = lround(p->stop / p->step), mid = lround(p->save_at / p->step);
    int width = p->n_records;
    double *rows = calloc((size_t)(n * width), sizeof(double));
    double *again = calloc((size_t)(n * width), sizeof(double));

    for (int i = 0; i < p->n_fmus; i++) {
        Fmu *f = &p->fmus[i];
        f->c = f->instantiate(f->id, fmi2CoSimulation, f->guid, "file:///", &callbacks, fmi2False, fmi2False);
        if (!f->c) {
            fprintf(stderr, "FAIL: %s: fmi2Instantiate returned NULL\n", f->id);
            return 1;
        }
        ok(f->setup_experiment(f->c, fmi2False, 0.0, 0.0, fmi2True, p->stop), f, "fmi2SetupExperiment");
    }
    for (int i = 0; i < p->n_sets; i++) {
        Set *s = &p->sets[i];
        ok(p->fmus[s->fmu].set_real(p->fmus[s->fmu].c, &s->vr, 1, &s->value), &p->fmus[s->fmu], "fmi2SetReal");
    }
    for (int i = 0; i < p->n_fmus; i++) ok(p->fmus[i].enter_initialization(p->fmus[i].c), &p->fmus[i], "fmi2EnterInitializationMode");
    exchange(p);
    for (int i = 0; i < p->n_fmus; i++) ok(p->fmus[i].exit_initialization(p->fmus[i].c), &p->fmus[i], "fmi2ExitInitializationMode");

    /* First half, save every FMU's state (also serialized), second half. */
    fmi2FMUstate saved[MAX_FMUS] = {0};
    char *bytes[MAX_FMUS];
    size_t sizes[MAX_FMUS];
    run(p, 0, mid, rows);
    for (int i = 0; i < p->n_fmus; i++) {
        Fmu *f = &p->fmus[i];
        ok(f->get_state(f->c, &saved[i]), f, "fmi2GetFMUstate");
        ok(f->serialized_size(f->c, saved[i], &sizes[i]), f, "fmi2SerializedFMUstateSize");
        bytes[i] = malloc(sizes[i]);
        ok(f->serialize(f->c, saved[i], bytes[i], sizes[i]), f, "fmi2SerializeFMUstate");
    }
    run(p, mid, n, rows);

    /* Round trip 1: back to the saved states, the second half again. */
    for (int i = 0; i < p->n_fmus; i++) ok(p->fmus[i].set_state(p->fmus[i].c, saved[i]), &p->fmus[i], "fmi2SetFMUstate");
    run(p, mid, n, again);
    CHECK(same_rows(rows, again, mid, n, width), "after fmi2SetFMUstate the second half differs");

    /* Round trip 2: states rebuilt from their bytes only. */
    for (int i = 0; i < p->n_fmus; i++) {
        Fmu *f = &p->fmus[i];
        fmi2FMUstate restored = NULL;
        ok(f->free_state(f->c, &saved[i]), f, "fmi2FreeFMUstate");
        ok(f->deserialize(f->c, bytes[i], sizes[i], &restored), f, "fmi2DeSerializeFMUstate");
        ok(f->set_state(f->c, restored), f, "fmi2SetFMUstate (deserialized)");
        ok(f->free_state(f->c, &restored), f, "fmi2FreeFMUstate");
        free(bytes[i]);
    }
    memset(again, 0, (size_t)(n * width) * sizeof(double));
    run(p, mid, n, again);
    CHECK(same_rows(rows, again, mid, n, width), "after fmi2DeSerializeFMUstate the second half differs");

    for (int i = 0; i < p->n_fmus; i++) {
        ok(p->fmus[i].terminate(p->fmus[i].c), &p->fmus[i], "fmi2Terminate");
        p->fmus[i].free_instance(p->fmus[i].c);
    }

    FILE *out = fopen(out_path, "w");
    if (!out) {
        fprintf(stderr, "FAIL: cannot write %s\n", out_path);
        return 1;
    }
    fprintf(out, "time");
    for (int r = 0; r < width; r++) fprintf(out, " %d:%s", p->records[r].fmu, p->records[r].name);
    fprintf(out, "\n");
    for (long k = 0; k < n; k++) {
        fprintf(out, "%.17g", (double)k * p->step);
        for (int r = 0; r < width; r++) fprintf(out, " %.17g", rows[k * width + r]);
        fprintf(out, "\n");
    }
    fclose(out);
    free(rows);
    free(again);
    printf(PLATFORM " loop %s: %ld steps, %d values each; state round trips %s\n", plan_path, n, width,
           failures ? "FAILED" : "bitwise equal");
    return failures ? 1 : 0;
}

/* ------------------------------------------------------------------ bad input */

static int bad_guid(const char *id) {
    Fmu f;
    memset(&f, 0, sizeof f);
    load(&f, id);
    reset_log();
    fmi2Component c = f.instantiate(id, fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", "file:///",
                                    &callbacks, fmi2False, fmi2False);
    CHECK(c == NULL, "%s: fmi2Instantiate accepted a wrong GUID", id);
    CHECK(logged_count > 0 && logged_worst >= fmi2Error, "%s: wrong GUID refused without an error message", id);
    CHECK(strstr(last_message, "anic") == NULL, "%s: the message reports a panic", id);
    if (c) f.free_instance(c);
    printf(PLATFORM " bad-guid %s: %s\n", id, failures ? "FAILED" : "NULL with a logged message");
    return failures ? 1 : 0;
}

static int bad_call(const char *id, const char *guid) {
    Fmu f;
    memset(&f, 0, sizeof f);
    load(&f, id);
    fmi2Component c = f.instantiate(id, fmi2CoSimulation, guid, "file:///", &callbacks, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "FAIL: %s: fmi2Instantiate returned NULL\n", id);
        return 1;
    }

    reset_log();
    fmi2Status s = f.do_step(c, 0.0, 1e-3, fmi2True); /* illegal: not initialized */
    CHECK(s == fmi2Error, "%s: fmi2DoStep before initialization returned %d, not fmi2Error", id, (int)s);
    CHECK(logged_count > 0 && strstr(last_message, "anic") == NULL, "%s: no message, or a panic, for fmi2DoStep", id);

    reset_log();
    fmi2ValueReference unknown = 999999;
    double value = 1.0;
    s = f.set_real(c, &unknown, 1, &value);
    CHECK(s == fmi2Error, "%s: fmi2SetReal of an unknown value reference returned %d, not fmi2Error", id, (int)s);
    CHECK(logged_count > 0 && strstr(last_message, "anic") == NULL, "%s: no message, or a panic, for fmi2SetReal", id);

    /* Refused calls change nothing: the instance still initializes and steps. */
    CHECK(f.setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 1.0) == fmi2OK, "%s: unusable after errors", id);
    CHECK(f.enter_initialization(c) == fmi2OK && f.exit_initialization(c) == fmi2OK, "%s: cannot initialize", id);
    CHECK(f.do_step(c, 0.0, 1e-3, fmi2True) == fmi2OK, "%s: cannot step after the refused calls", id);
    f.terminate(c);
    f.free_instance(c);
    printf(PLATFORM " bad-call %s: %s\n", id, failures ? "FAILED" : "fmi2Error with a logged message, instance still usable");
    return failures ? 1 : 0;
}

int main(int argc, char **argv) {
    if (argc == 4 && !strcmp(argv[1], "loop")) return loop(argv[2], argv[3]);
    if (argc == 3 && !strcmp(argv[1], "bad-guid")) return bad_guid(argv[2]);
    if (argc == 4 && !strcmp(argv[1], "bad-call")) return bad_call(argv[2], argv[3]);
    fprintf(stderr, "usage: harness loop PLAN OUT | bad-guid ID | bad-call ID GUID\n");
    return 2;
}
