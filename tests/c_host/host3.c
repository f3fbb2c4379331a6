/* A minimal FMI 3.0 host in C: compiled against the standard fmi3Functions.h (fmpy's copy; plus the
 * FMU's own include/fullcar_fmi3.h when it exists, -DHAVE_FULLCAR_FMI3_H), linked with
 * libfullcar.so, and run through the FullCar's Co-Simulation and Model Exchange lifecycles and a
 * companion's. Usage: host3 TOKEN [COMPANION_TOKEN,IN_VR,OUT_VR ...]. Value references come from the
 * variable table (-D by tests/fmi_c_host.rs), never from this file. Exit status 0 when every call
 * behaved as the standard says. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#ifdef HAVE_FULLCAR_FMI3_H
#include "fullcar_fmi3.h"
#endif
#include "host_common.h"

static int errors_logged = 0;
static char last_error[2048];

/* fmi3LogMessageCallback: the message is plain text, not a printf format. */
static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    if (env != (void *)&errors_logged) {
        fprintf(stderr, "instanceEnvironment not passed back\n");
        exit(2);
    }
    if (status == fmi3Error) {
        errors_logged++;
        snprintf(last_error, sizeof last_error, "%s", message);
    }
    printf("[%s] %d: %s\n", category, (int)status, message);
}

/* A call refused with fmi3Error and a logged reason. */
#define REFUSED(call) do { int e0_ = errors_logged; CHECK((call) == fmi3Error); CHECK(errors_logged > e0_); } while (0)

static fmi3Instance cs(const char *name, const char *token) {
    return fmi3InstantiateCoSimulation(name, token, NULL, fmi3False, fmi3False, fmi3False, fmi3False,
                                       NULL, 0, &errors_logged, logger, NULL);
}

/* fmi3DoStep from t over h; when OK, the out arguments say: no event, no termination, no early
 * return, and the step reached t + h. */
static int step(fmi3Instance c, double t, double h, fmi3Status *status) {
    fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
    fmi3Float64 last = NAN;
    *status = fmi3DoStep(c, t, h, fmi3True, &event, &terminate, &early, &last);
    if (*status == fmi3OK) {
        CHECK(!event && !terminate && !early);
        CHECK(fabs(last - (t + h)) <= 1e-9 * fmax(1.0, fabs(t)));
    }
    return 0;
}

#define STEP_OK(c, t, h) do { fmi3Status s_; CHECK(step(c, t, h, &s_) == 0 && s_ == fmi3OK); } while (0)

/* The serialized state `s` of `c` (malloc'd; *n its size). */
static fmi3Byte *serialize(fmi3Instance c, fmi3FMUState s, size_t *n) {
    *n = 0;
    if (fmi3SerializedFMUStateSize(c, s, n) != fmi3OK || *n <= 32) return NULL;
    fmi3Byte *b = malloc(*n);
    if (fmi3SerializeFMUState(c, s, b, *n) != fmi3OK) {
        free(b);
        return NULL;
    }
    return b;
}

/* A companion through its Co-Simulation lifecycle: steps with a sine input, a state saved at step
 * 25, serialized, deserialized into a second instance, and the next step redone on both from it:
 * bit-identical; a corrupted state code refused. */
static int companion(const char *arg) {
    char token[256];
    unsigned in = 0, out = 0;
    CHECK(sscanf(arg, "%255[^,],%u,%u", token, &in, &out) == 3);
    const fmi3ValueReference vin = in, vout = out;
    fmi3Instance c = cs("companion", token);
    CHECK(c != NULL);
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK);
    double t = 0, h = 0.01, at25 = 0, t25 = 0;
    fmi3FMUState s = NULL;
    for (int k = 0; k < 50; k++) {
        fmi3Float64 z = 0.01 * sin(7.0 * t);
        CHECK(fmi3SetFloat64(c, &vin, 1, &z, 1) == fmi3OK);
        if (k == 25) {
            CHECK(fmi3GetFMUState(c, &s) == fmi3OK);
            t25 = t;
        }
        STEP_OK(c, t, h);
        t += h;
        fmi3Float64 f;
        CHECK(fmi3GetFloat64(c, &vout, 1, &f, 1) == fmi3OK && isfinite(f));
        if (k == 25) at25 = f;
    }
    size_t n;
    fmi3Byte *bytes = serialize(c, s, &n);
    CHECK(bytes != NULL);
    fmi3Instance c2 = cs("companion2", token);
    CHECK(c2 != NULL);
    fmi3FMUState s2 = NULL;
    CHECK(fmi3DeserializeFMUState(c2, bytes, n, &s2) == fmi3OK);
    CHECK(fmi3SetFMUState(c2, s2) == fmi3OK);
    CHECK(fmi3SetFMUState(c, s) == fmi3OK);
    for (fmi3Instance i = c; i != NULL; i = (i == c ? c2 : NULL)) {
        fmi3Float64 z = 0.01 * sin(7.0 * t25), f;
        CHECK(fmi3SetFloat64(i, &vin, 1, &z, 1) == fmi3OK);
        STEP_OK(i, t25, h);
        CHECK(fmi3GetFloat64(i, &vout, 1, &f, 1) == fmi3OK);
        CHECK(memcmp(&f, &at25, sizeof f) == 0);
    }
    set_state_code(bytes, 8.0);
    fmi3FMUState bad = NULL;
    REFUSED(fmi3DeserializeFMUState(c, bytes, n, &bad));
    CHECK(bad == NULL);
    free(bytes);
    CHECK(fmi3FreeFMUState(c, &s) == fmi3OK && s == NULL);
    CHECK(fmi3FreeFMUState(c2, &s2) == fmi3OK && s2 == NULL);
    CHECK(fmi3Terminate(c) == fmi3OK);
    fmi3FreeInstance(c);
    fmi3FreeInstance(c2);
    return 0;
}

/* FullCar under Model Exchange: the host integrates the continuous states (explicit Euler, 0.1 ms,
 * 0.5 s) through the FMI 3.0 ME state machine; one illegal call (fmi3DoStep) is refused; the
 * directional and the adjoint derivative of der(state.distance) by speed are both 1. */
static int model_exchange(const char *token) {
    fmi3Instance c = fmi3InstantiateModelExchange("me", token, NULL, fmi3False, fmi3False,
                                                  &errors_logged, logger);
    CHECK(c != NULL);
    size_t nx = 0, nz = 99;
    CHECK(fmi3GetNumberOfContinuousStates(c, &nx) == fmi3OK && nx > 0 && nx <= 64);
    /* Five nonlinear elements (seat, four suspensions) of 18 switching slots each; the paper's
     * linear car uses none, and an unused slot reads 1: no event to locate. */
    CHECK(fmi3GetNumberOfEventIndicators(c, &nz) == fmi3OK && nz == 90);
    fmi3Float64 x[64], dx[64], nominal[64], z[90];
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK); /* -> Event Mode */
    CHECK(fmi3GetEventIndicators(c, z, nz) == fmi3OK);
    for (size_t i = 0; i < nz; i++) CHECK(z[i] == 1.0);
    fmi3Boolean need = fmi3True, term = fmi3True, nominals = fmi3True, values = fmi3True, next = fmi3True;
    fmi3Float64 tnext = 0;
    CHECK(fmi3UpdateDiscreteStates(c, &need, &term, &nominals, &values, &next, &tnext) == fmi3OK);
    CHECK(!need && !term && !next);
    CHECK(fmi3EnterContinuousTimeMode(c) == fmi3OK);
    CHECK(fmi3GetNominalsOfContinuousStates(c, nominal, nx) == fmi3OK);
    for (size_t i = 0; i < nx; i++) CHECK(isfinite(nominal[i]) && nominal[i] > 0);
    {
        fmi3Boolean e = 0, t2 = 0, r = 0;
        fmi3Float64 l = 0;
        REFUSED(fmi3DoStep(c, 0.0, 0.01, fmi3True, &e, &t2, &r, &l)); /* Co-Simulation only */
    }
    double t = 0, h = 1e-4;
    for (int k = 0; k < 5000; k++) {
        CHECK(fmi3GetContinuousStates(c, x, nx) == fmi3OK);
        CHECK(fmi3GetContinuousStateDerivatives(c, dx, nx) == fmi3OK);
        for (size_t i = 0; i < nx; i++) x[i] += h * dx[i];
        t += h;
        CHECK(fmi3SetTime(c, t) == fmi3OK);
        CHECK(fmi3SetContinuousStates(c, x, nx) == fmi3OK);
        fmi3Boolean enter = fmi3True, stop = fmi3True;
        CHECK(fmi3CompletedIntegratorStep(c, fmi3True, &enter, &stop) == fmi3OK);
        CHECK(!enter && !stop);
    }
    const fmi3ValueReference aw = VR_COMFORT_AW, distance = VR_DISTANCE,
                             der_distance = VR_DER_DISTANCE, speed = VR_SPEED, time = 0;
    fmi3Float64 v = 0, d = 0, jv = 0, ja = 0, one = 1.0, now = 0;
    CHECK(fmi3GetFloat64(c, &aw, 1, &v, 1) == fmi3OK && isfinite(v) && v > 0);
    CHECK(fmi3GetFloat64(c, &distance, 1, &d, 1) == fmi3OK && fabs(d - 5.0) < 1e-9);
    CHECK(fmi3GetFloat64(c, &time, 1, &now, 1) == fmi3OK && now == t);
    CHECK(fmi3GetDirectionalDerivative(c, &der_distance, 1, &speed, 1, &one, 1, &jv, 1) == fmi3OK);
    CHECK(fmi3GetAdjointDerivative(c, &der_distance, 1, &speed, 1, &one, 1, &ja, 1) == fmi3OK);
    CHECK(jv == 1.0 && ja == 1.0);
    printf("Model Exchange: comfort.aw over 0.5 s = %.6g m/s2 (explicit Euler, 0.1 ms, %zu states)\n",
           v, nx);
    CHECK(fmi3EnterEventMode(c) == fmi3OK);
    CHECK(fmi3Terminate(c) == fmi3OK);
    fmi3FreeInstance(c);
    return 0;
}

int main(int argc, char **argv) {
    CHECK(argc >= 2);
    const char *token = argv[1];
    CHECK(strcmp(fmi3GetVersion(), fmi3Version) == 0);

    CHECK(cs("bad", "{wrong}") == NULL);
    CHECK(errors_logged == 1);
    CHECK(fmi3InstantiateScheduledExecution("se", token, NULL, fmi3False, fmi3False, &errors_logged,
                                            logger, NULL, NULL, NULL) == NULL);

    fmi3Instance c = cs("car", token);
    CHECK(c != NULL);
    const fmi3ValueReference lf = VR_GEOMETRY_LF, seat_a = VR_SEAT_A, f2 = VR_MODAL_F2,
                             solver = VR_SOLVER, speed = VR_SPEED, time = 0;
    fmi3Float64 v = 1.5;
    CHECK(fmi3SetFloat64(c, &lf, 1, &v, 1) == fmi3OK);
    fmi3Int32 bad_solver = 9;
    REFUSED(fmi3SetInt32(c, &solver, 1, &bad_solver, 1));
    /* A bad value: refused, the log naming the variable and the value. */
    fmi3Float64 nan = NAN;
    REFUSED(fmi3SetFloat64(c, &speed, 1, &nan, 1));
    CHECK(strstr(last_error, "speed") != NULL && strstr(last_error, "NaN") != NULL);
    {
        fmi3Status s;
        CHECK(step(c, 0.0, 0.01, &s) == 0 && s == fmi3Error); /* illegal before initialization */
    }
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, 1.0) == fmi3OK);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK);
    fmi3Float64 f = 0, now = -1;
    CHECK(fmi3GetFloat64(c, &f2, 1, &f, 1) == fmi3OK);
    printf("modal.f2 = %.6f Hz\n", f);
    CHECK(fmi3GetFloat64(c, &time, 1, &now, 1) == fmi3OK && now == 0.0);
    REFUSED(fmi3SetFloat64(c, &time, 1, &v, 1)); /* the independent variable is not settable */

    double t = 0, h = 0.01, sum2 = 0, a_at_half = 0;
    fmi3FMUState s = NULL;
    for (int k = 0; k < 100; k++) {
        if (k == 50) CHECK(fmi3GetFMUState(c, &s) == fmi3OK);
        STEP_OK(c, t, h);
        t += h;
        fmi3Float64 a;
        CHECK(fmi3GetFloat64(c, &seat_a, 1, &a, 1) == fmi3OK && isfinite(a));
        if (k == 50) a_at_half = a;
        sum2 += a * a;
    }
    printf("seat.a rms over 1 s = %.6g m/s2\n", sqrt(sum2 / 100));
    CHECK(sum2 > 0);
    CHECK(fmi3GetFloat64(c, &time, 1, &now, 1) == fmi3OK && fabs(now - 1.0) < 1e-12);

    /* An array and its elements are one storage; a wrong nValues is refused. */
    const fmi3ValueReference arr = VR_ARRAY, first = VR_ARRAY_FIRST;
    fmi3Float64 elems[ARRAY_N + 1], scalar = NAN;
    CHECK(fmi3GetFloat64(c, &arr, 1, elems, ARRAY_N) == fmi3OK);
    CHECK(fmi3GetFloat64(c, &first, 1, &scalar, 1) == fmi3OK);
    CHECK(memcmp(&elems[0], &scalar, sizeof scalar) == 0);
    REFUSED(fmi3GetFloat64(c, &arr, 1, elems, ARRAY_N + 1));
    /* Types the model does not have: refused naming the value reference. */
    fmi3Float32 f32 = 0;
    REFUSED(fmi3GetFloat32(c, &lf, 1, &f32, 1));

    /* Roll back to t = 0.5 and redo one step: identical; the same from the serialized state on a
     * second instance. */
    CHECK(fmi3SetFMUState(c, s) == fmi3OK);
    STEP_OK(c, 0.5, h);
    fmi3Float64 a2;
    CHECK(fmi3GetFloat64(c, &seat_a, 1, &a2, 1) == fmi3OK);
    CHECK(memcmp(&a2, &a_at_half, sizeof a2) == 0);
    size_t n = 0;
    fmi3Byte *bytes = serialize(c, s, &n);
    CHECK(bytes != NULL);
    fmi3Instance c2 = cs("car2", token);
    CHECK(c2 != NULL);
    fmi3FMUState s2 = NULL;
    CHECK(fmi3DeserializeFMUState(c2, bytes, n, &s2) == fmi3OK);
    CHECK(fmi3SetFMUState(c2, s2) == fmi3OK);
    STEP_OK(c2, 0.5, h);
    fmi3Float64 a3;
    CHECK(fmi3GetFloat64(c2, &seat_a, 1, &a3, 1) == fmi3OK);
    CHECK(memcmp(&a3, &a_at_half, sizeof a3) == 0);
    size_t n2 = 0;
    fmi3Byte *bytes2 = serialize(c2, s2, &n2);
    CHECK(bytes2 != NULL && n2 == n && memcmp(bytes, bytes2, n) == 0);
    free(bytes2);
    set_state_code(bytes, 8.0);
    fmi3FMUState bad = NULL;
    REFUSED(fmi3DeserializeFMUState(c, bytes, n, &bad));
    CHECK(bad == NULL);
    free(bytes);
    CHECK(fmi3FreeFMUState(c, &s) == fmi3OK && s == NULL);
    CHECK(fmi3FreeFMUState(c2, &s2) == fmi3OK && s2 == NULL);
    fmi3FreeInstance(c2);
    CHECK(fmi3Terminate(c) == fmi3OK);
    CHECK(fmi3Reset(c) == fmi3OK);
    fmi3FreeInstance(c);

    /* An instance in the Error state (a step whose motion is not finite) is freed all the same. */
    c = cs("err", token);
    CHECK(c != NULL);
    const fmi3ValueReference road_source = VR_ROAD_SOURCE, road_z_fr = VR_ROAD_Z_FR;
    const fmi3Int32 external = 0;
    CHECK(fmi3SetInt32(c, &road_source, 1, &external, 1) == fmi3OK);
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK);
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK);
    fmi3Float64 huge = 1e307;
    CHECK(fmi3SetFloat64(c, &road_z_fr, 1, &huge, 1) == fmi3OK);
    {
        fmi3Status st;
        CHECK(step(c, 0.0, h, &st) == 0 && st == fmi3Error);
        CHECK(step(c, 0.0, h, &st) == 0 && st == fmi3Error); /* Error state */
    }
    fmi3FreeInstance(c);

    CHECK(model_exchange(token) == 0);
    for (int i = 2; i < argc; i++) CHECK(companion(argv[i]) == 0);
    printf("C host (FMI 3.0): full lifecycle OK (%d errors logged, each by a refused call)\n",
           errors_logged);
    return 0;
}
