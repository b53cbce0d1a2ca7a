/*
 * The master's fmi2CallbackLogger.
 *
 * fmi2CallbackLogger is C-variadic (printf-style), which stable Rust cannot define. This shim
 * is the variadic entry point: it formats the message with vsnprintf and hands the finished
 * text to a Rust sink, so no va_list ever crosses into Rust.
 *
 * componentEnvironment points at the Rust logger state, whose first field is the sink (see
 * LoggerEnv in src/import/logger.rs, #[repr(C)]). The sink is reached through that pointer
 * rather than by symbol name so this archive has no link-time dependency back on the Rust
 * crate.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Longest formatted message kept. Beyond that the text is cut and flagged as truncated: an
   FMU formatting a gigabyte into one log line is broken, and must not take the master with
   it. */
#define A1_MAX_MESSAGE ((size_t)1 << 20)

/* Most messages fit here, so the common case allocates nothing. */
#define A1_STACK_BUFFER 1024

typedef void (*a1_fmi2_sink)(void *env, const char *instance, int status, const char *category,
                             const char *message, size_t len, int truncated);

/* Must match the head of LoggerEnv on the Rust side. */
struct fmi_master_logger_env {
    a1_fmi2_sink sink;
};

static void deliver(void *env, const char *instance, int status, const char *category,
                    const char *message, size_t len, int truncated) {
    struct fmi_master_logger_env *e = env;
    if (e != NULL && e->sink != NULL) {
        e->sink(env, instance, status, category, message, len, truncated);
        return;
    }
    /* An FMU that passes back a NULL componentEnvironment has lost its way, but what it
       says may be exactly why; stderr is the only place left to put it. */
    fprintf(stderr, "[%s] fmi2Status %d %s: %.*s%s\n", instance != NULL ? instance : "?", status,
            category != NULL ? category : "", (int)len, message, truncated ? " [truncated]" : "");
}

void fmi_master_logger(void *env, const char *instance, int status, const char *category,
                    const char *message, ...) {
    char stack[A1_STACK_BUFFER];
    va_list args;
    int n;

    if (message == NULL) {
        deliver(env, instance, status, category, "", 0, 0);
        return;
    }

    va_start(args, message);
    n = vsnprintf(stack, sizeof stack, message, args);
    va_end(args);

    if (n < 0) {
        /* The C library rejected the format: the unformatted text beats nothing. */
        size_t len = strnlen(message, A1_MAX_MESSAGE);
        deliver(env, instance, status, category, message, len, len == A1_MAX_MESSAGE);
        return;
    }
    if ((size_t)n < sizeof stack) {
        deliver(env, instance, status, category, stack, (size_t)n, 0);
        return;
    }

    size_t want = (size_t)n < A1_MAX_MESSAGE ? (size_t)n : A1_MAX_MESSAGE;
    char *heap = malloc(want + 1);
    if (heap == NULL) {
        deliver(env, instance, status, category, stack, sizeof stack - 1, 1);
        return;
    }
    va_start(args, message);
    n = vsnprintf(heap, want + 1, message, args);
    va_end(args);
    if (n < 0) {
        /* Only a format that changed its mind between two calls lands here; keep what the
           first pass produced. */
        deliver(env, instance, status, category, stack, sizeof stack - 1, 1);
    } else {
        size_t len = (size_t)n < want ? (size_t)n : want;
        deliver(env, instance, status, category, heap, len, (size_t)n > want);
    }
    free(heap);
}
