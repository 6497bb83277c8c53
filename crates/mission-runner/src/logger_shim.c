/*
 * The runner's fmi2CallbackLogger (FMI 2.0, section 2.1.5):
 *
 *   void logger(fmi2ComponentEnvironment env, fmi2String instanceName, fmi2Status status,
 *               fmi2String category, fmi2String message, ...);
 *
 * `message` is a printf format with the variadic arguments (FMI 2.0 adds the #<type><vr>#
 * escapes for variable names, which pass through vsnprintf unchanged as they contain no
 * '%'). The shim formats it with vsnprintf, on the stack up to LOGGER_STACK_BYTES and in
 * one heap buffer beyond, and calls the Rust side through the function pointer at the start
 * of `env` (fmu.rs's LoggerEnv), with `env` itself, so that this object file needs no Rust
 * symbol at link time.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*mission_runner_log_forward)(const void *env, const char *instance, int status,
                                           const char *category, const char *message);

/* The start of fmu.rs's #[repr(C)] LoggerEnv (the rest is Rust's). */
struct mission_runner_logger_env {
    mission_runner_log_forward forward;
};

enum { LOGGER_STACK_BYTES = 1024 };

void mission_runner_fmi2_logger(void *env, const char *instance, int status, const char *category,
                                const char *message, ...) {
    const struct mission_runner_logger_env *e = env;
    if (e == NULL || e->forward == NULL) {
        return;
    }
    if (message == NULL) {
        e->forward(env, instance, status, category, "");
        return;
    }
    char stack[LOGGER_STACK_BYTES];
    va_list args;
    va_start(args, message);
    va_list again;
    va_copy(again, args);
    int n = vsnprintf(stack, sizeof stack, message, args);
    va_end(args);
    if (n < 0) {
        /* An encoding error in the conversion: the format itself is the best there is. */
        e->forward(env, instance, status, category, message);
    } else if ((size_t)n < sizeof stack) {
        e->forward(env, instance, status, category, stack);
    } else {
        char *heap = malloc((size_t)n + 1);
        if (heap != NULL && vsnprintf(heap, (size_t)n + 1, message, again) >= 0) {
            e->forward(env, instance, status, category, heap);
        } else {
            /* No memory for the whole text: the first LOGGER_STACK_BYTES - 1 bytes. */
            e->forward(env, instance, status, category, stack);
        }
        free(heap);
    }
    va_end(again);
}
