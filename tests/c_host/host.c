/* A minimal FMI 2.0 Co-Simulation host in C: compiled against the standard fmi2Functions.h (fmpy's
 * copy) plus the FMU's own header, linked with libfullcar.so, and run through a full lifecycle.
 * Usage: host GUID [SEAT_GUID TIRE_GUID]. Exit status 0 when every call behaved as the standard
 * says. With the companions' GUIDs their lifecycles run too (each: steps, states, a corrupted
 * state refused, an instance freed from the Error state), so valgrind sees every model. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "fullcar_fmi2.h"
#include "host_common.h"

static int errors_logged = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char buf[2048];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap); /* messages are printf formats: '%' comes escaped */
    va_end(ap);
    if (env != (void *)&errors_logged) {
        fprintf(stderr, "componentEnvironment not passed back\n");
        exit(2);
    }
    if (status == fmi2Error) errors_logged++;
    printf("[%s] %s %d: %s\n", category, name, (int)status, buf);
}

/* Serialized state with its FMI state code (the first f64 after the 24-byte header) set to 8
 * (StepInProgress, never entered): must be refused, and nothing may leak. */
static int corrupt_state_code_refused(fmi2Component c, fmi2FMUstate s) {
    size_t n = 0;
    CHECK(fmi2SerializedFMUstateSize(c, s, &n) == fmi2OK && n > 32);
    fmi2Byte *bytes = malloc(n);
    CHECK(fmi2SerializeFMUstate(c, s, bytes, n) == fmi2OK);
    set_state_code(bytes, 8.0);
    fmi2FMUstate bad = NULL;
    CHECK(fmi2DeSerializeFMUstate(c, bytes, n, &bad) == fmi2Error && bad == NULL);
    free(bytes);
    return 0;
}

/* A companion (Seat or Tire: input 10 = base.z / hub.z, output 20 = base.f_z / hub.f_z). */
static int companion(const char *guid, fmi2CallbackFunctions *cb) {
    fmi2Component c = fmi2Instantiate("companion", fmi2CoSimulation, guid, NULL, cb, fmi2False, fmi2False);
    CHECK(c != NULL);
    const fmi2ValueReference in = 10, out = 20;
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK);
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK);
    double t = 0, h = 0.01;
    fmi2FMUstate s = NULL;
    for (int k = 0; k < 50; k++) {
        fmi2Real z = 0.01 * sin(7.0 * t);
        CHECK(fmi2SetReal(c, &in, 1, &z) == fmi2OK);
        if (k == 25) CHECK(fmi2GetFMUstate(c, &s) == fmi2OK);
        CHECK(fmi2DoStep(c, t, h, fmi2True) == fmi2OK);
        t += h;
        fmi2Real f;
        CHECK(fmi2GetReal(c, &out, 1, &f) == fmi2OK && isfinite(f));
    }
    CHECK(fmi2SetFMUstate(c, s) == fmi2OK);
    CHECK(corrupt_state_code_refused(c, s) == 0);
    CHECK(fmi2FreeFMUstate(c, &s) == fmi2OK && s == NULL);
    CHECK(fmi2Terminate(c) == fmi2OK);
    fmi2FreeInstance(c);
    return 0;
}

/* FullCar under Model Exchange: the host integrates the 59 states (explicit Euler, 0.1 ms, 0.5 s)
   through the whole ME state machine; one illegal call (fmi2DoStep) is refused. */
static int model_exchange(const char *guid, const fmi2CallbackFunctions *cb) {
    enum { NX = 59 };
    fmi2Component c = fmi2Instantiate("me", fmi2ModelExchange, guid, NULL, cb, fmi2False, fmi2False);
    CHECK(c != NULL);
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    fmi2Real x[NX], dx[NX], nominal[NX];
    CHECK(fmi2GetNominalsOfContinuousStates(c, nominal, NX) == fmi2OK && nominal[16] == 100.0);
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK);
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK);
    fmi2EventInfo info;
    CHECK(fmi2NewDiscreteStates(c, &info) == fmi2OK && !info.newDiscreteStatesNeeded);
    CHECK(fmi2EnterContinuousTimeMode(c) == fmi2OK);
    CHECK(fmi2DoStep(c, 0.0, 0.01, fmi2True) == fmi2Error); /* Co-Simulation only */
    double t = 0, h = 1e-4;
    for (int k = 0; k < 5000; k++) {
        CHECK(fmi2GetContinuousStates(c, x, NX) == fmi2OK);
        CHECK(fmi2GetDerivatives(c, dx, NX) == fmi2OK);
        for (int i = 0; i < NX; i++) x[i] += h * dx[i];
        t += h;
        CHECK(fmi2SetTime(c, t) == fmi2OK);
        CHECK(fmi2SetContinuousStates(c, x, NX) == fmi2OK);
        fmi2Boolean enter = fmi2True, stop = fmi2True;
        CHECK(fmi2CompletedIntegratorStep(c, fmi2True, &enter, &stop) == fmi2OK);
        CHECK(!enter && !stop);
    }
    const fmi2ValueReference aw = 129, distance = 316, der_distance = 356, speed = 60;
    fmi2Real v = 0, d = 0, jv = 0, one = 1.0;
    CHECK(fmi2GetReal(c, &aw, 1, &v) == fmi2OK && isfinite(v) && v > 0);
    CHECK(fmi2GetReal(c, &distance, 1, &d) == fmi2OK && fabs(d - 5.0) < 1e-9);
    CHECK(fmi2GetDirectionalDerivative(c, &der_distance, 1, &speed, 1, &one, &jv) == fmi2OK);
    CHECK(jv == 1.0);
    printf("Model Exchange: comfort.aw over 0.5 s = %.6g m/s2 (explicit Euler, 0.1 ms)\n", v);
    CHECK(fmi2EnterEventMode(c) == fmi2OK);
    CHECK(fmi2Terminate(c) == fmi2OK);
    fmi2FreeInstance(c);
    return 0;
}

int main(int argc, char **argv) {
    /* FullCar's GUID, then optionally the Seat's and the Tire's, then optionally Comfort's (all
       companions read input 10 and output 20). */
    CHECK(argc == 2 || argc == 4 || argc == 5);
    const char *guid = argv[1];
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, &errors_logged};
    CHECK(strcmp(fmi2GetVersion(), "2.0") == 0);
    CHECK(strcmp(fmi2GetTypesPlatform(), fmi2TypesPlatform) == 0);

    CHECK(fmi2Instantiate("bad", fmi2CoSimulation, "{wrong}", NULL, &cb, fmi2False, fmi2False) == NULL);
    CHECK(errors_logged == 1);

    fmi2Component c = fmi2Instantiate("car", fmi2CoSimulation, guid, "file:///tmp", &cb, fmi2False, fmi2False);
    CHECK(c != NULL);
    /* value references from the generated modelDescription.xml: geometry.lf = 9, seat.a = 102,
       modal.f2 = 201; the Integers' come from the variable table (-D by the test) */
    const fmi2ValueReference lf = 9, seat_a = 102, f2 = 201, solver = VR_SOLVER;
    fmi2Real v = 1.5;
    CHECK(fmi2SetReal(c, &lf, 1, &v) == fmi2OK);
    fmi2Integer bad_solver = 9;
    CHECK(fmi2SetInteger(c, &solver, 1, &bad_solver) == fmi2Error);
    CHECK(fmi2DoStep(c, 0.0, 0.01, fmi2True) == fmi2Error); /* illegal before initialization */
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0) == fmi2OK);
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK);
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK);
    fmi2Real f = 0;
    CHECK(fmi2GetReal(c, &f2, 1, &f) == fmi2OK);
    printf("modal.f2 = %.6f Hz\n", f);

    double t = 0, h = 0.01, sum2 = 0;
    fmi2FMUstate s = NULL;
    double a_at_half = 0;
    for (int k = 0; k < 100; k++) {
        if (k == 50) CHECK(fmi2GetFMUstate(c, &s) == fmi2OK);
        CHECK(fmi2DoStep(c, t, h, fmi2True) == fmi2OK);
        t += h;
        fmi2Real a;
        CHECK(fmi2GetReal(c, &seat_a, 1, &a) == fmi2OK);
        CHECK(isfinite(a));
        if (k == 50) a_at_half = a;
        sum2 += a * a;
    }
    printf("seat.a rms over 1 s = %.6g m/s2\n", sqrt(sum2 / 100));
    CHECK(sum2 > 0);

    /* roll back to t = 0.5 and redo one step: identical */
    CHECK(fmi2SetFMUstate(c, s) == fmi2OK);
    CHECK(fmi2DoStep(c, 0.5, h, fmi2False) == fmi2OK);
    fmi2Real a2;
    CHECK(fmi2GetReal(c, &seat_a, 1, &a2) == fmi2OK);
    CHECK(memcmp(&a2, &a_at_half, sizeof a2) == 0);

    size_t n = 0;
    CHECK(fmi2SerializedFMUstateSize(c, s, &n) == fmi2OK && n > 0);
    fmi2Byte *bytes = malloc(n);
    CHECK(fmi2SerializeFMUstate(c, s, bytes, n) == fmi2OK);
    fmi2FMUstate s2 = NULL;
    CHECK(fmi2DeSerializeFMUstate(c, bytes, n, &s2) == fmi2OK);
    free(bytes);
    CHECK(corrupt_state_code_refused(c, s) == 0);
    CHECK(fmi2FreeFMUstate(c, &s) == fmi2OK && s == NULL);
    CHECK(fmi2FreeFMUstate(c, &s2) == fmi2OK && s2 == NULL);

    fmi2Real last = 0;
    CHECK(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &last) == fmi2OK);
    CHECK(fabs(last - 0.51) < 1e-12);
    CHECK(fmi2Terminate(c) == fmi2OK);
    CHECK(fmi2Reset(c) == fmi2OK);
    fmi2FreeInstance(c);

    /* An instance in the Error state (a step whose motion is not finite) is freed all the same. */
    c = fmi2Instantiate("err", fmi2CoSimulation, guid, NULL, &cb, fmi2False, fmi2False);
    CHECK(c != NULL);
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK);
    /* Road inputs (road.source = 0) with a height whose tire force overflows. */
    const fmi2ValueReference road_source = VR_ROAD_SOURCE, road_z_fr = 61;
    const fmi2Integer external = 0;
    CHECK(fmi2SetInteger(c, &road_source, 1, &external) == fmi2OK);
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK);
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK);
    fmi2Real huge = 1e307;
    CHECK(fmi2SetReal(c, &road_z_fr, 1, &huge) == fmi2OK);
    CHECK(fmi2DoStep(c, 0.0, h, fmi2True) == fmi2Error);
    CHECK(fmi2DoStep(c, 0.0, h, fmi2True) == fmi2Error); /* Error state */
    fmi2FreeInstance(c);
    int expected = 6;
    CHECK(model_exchange(guid, &cb) == 0);
    expected += 1;
    for (int i = 2; i < argc; i++) {
        CHECK(companion(argv[i], &cb) == 0);
        expected += 1;
    }
    printf("C host: full lifecycle OK (%d errors logged as expected)\n", errors_logged);
    return errors_logged == expected ? 0 : 1;
}
