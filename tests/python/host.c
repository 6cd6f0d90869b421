/* A minimal FMI 2.0 host for the leak check: loads the FMU binary, runs the short scenario
   through instantiate / initialize / step / free a few times. Usage: host <so> <resources-uri> <scenario> <guid> */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void *C;
typedef struct {
  void (*logger)(void *, const char *, int, const char *, const char *, ...);
  void *(*alloc)(size_t, size_t);
  void (*free)(void *);
  void (*step_finished)(void *, int);
  void *env;
} Callbacks;

static void logger(void *env, const char *name, int status, const char *cat, const char *msg, ...) {
  (void)env; (void)cat;
  if (status >= 3) fprintf(stderr, "[%s %d] %s\n", name, status, msg);
}

#define LOAD(T, f) __typeof__(T) f = (__typeof__(T))dlsym(lib, #f); if (!f) { fprintf(stderr, "missing %s\n", #f); return 2; }

int main(int argc, char **argv) {
  if (argc < 5) return 2;
  void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
  LOAD(C (*)(const char *, int, const char *, const char *, const Callbacks *, int, int), fmi2Instantiate)
  LOAD(int (*)(C, int, double, double, int, double), fmi2SetupExperiment)
  LOAD(int (*)(C, const unsigned *, size_t, const char **), fmi2SetString)
  LOAD(int (*)(C), fmi2EnterInitializationMode)
  LOAD(int (*)(C), fmi2ExitInitializationMode)
  LOAD(int (*)(C, double, double, int), fmi2DoStep)
  LOAD(int (*)(C, const unsigned *, size_t, double *), fmi2GetReal)
  LOAD(int (*)(C, void **), fmi2GetFMUstate)
  LOAD(int (*)(C, void **), fmi2FreeFMUstate)
  LOAD(int (*)(C), fmi2Terminate)
  LOAD(void (*)(C), fmi2FreeInstance)
  Callbacks cb = {logger, calloc, free, NULL, NULL};
  const char *guid = argv[4];
  for (int cycle = 0; cycle < 3; cycle++) {
    C c = fmi2Instantiate("leak", 1, guid, argv[2], &cb, 0, 0);
    if (!c) return 3;
    unsigned cf = 200, out = 20;
    const char *scenario = argv[3];
    double t = 0.0, hook = 0.0;
    void *state = NULL;
    if (fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) || fmi2SetString(c, &cf, 1, &scenario) ||
        fmi2EnterInitializationMode(c) || fmi2ExitInitializationMode(c)) return 4;
    for (int k = 0; k < 10; k++, t += 0.005)
      if (fmi2DoStep(c, t, 0.005, 1)) return 5;
    if (fmi2GetFMUstate(c, &state) || fmi2FreeFMUstate(c, &state)) return 6;
    if (fmi2GetReal(c, &out, 1, &hook)) return 7;
    /* a bad call too: its logged message must not leak */
    unsigned unknown = 9999;
    if (fmi2GetReal(c, &unknown, 1, &t) != 3) return 8;
    fmi2Terminate(c);
    fmi2FreeInstance(c);
    printf("cycle %d hook load %.1f N\n", cycle, hook);
  }
  dlclose(lib);
  return 0;
}
