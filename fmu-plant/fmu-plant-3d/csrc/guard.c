// Guarded MuJoCo calls: MuJoCo reports a fatal error (mju_error) through its log handler and
// must not continue after it, and its default handler ends the process. An FMU must not end
// the master's process, so every engine call this crate makes runs inside one of the wrappers
// below: the handler records the message and longjmps back to the wrapper, which returns 1.
// The mjData of such a call is then inconsistent (its stack marks were not released); the
// Rust side marks the plant failed, and an FMU continues only through fmi2SetFMUstate (which
// replaces the data by a clean copy) or fmi2Reset.
//
// The routing is per thread (the jump buffer and the messages are thread-local), so instances
// on different threads never see each other's messages. The handler itself is process-global
// (MuJoCo has one); it is installed once and only reacts inside a guarded call, or while the
// thread captures (around the model parsing and compiling this crate does through mujoco-rs,
// whose errors MuJoCo returns instead of raising: there warnings are recorded). Otherwise it
// forwards to the handler it replaced (messages of another MuJoCo user in the same process,
// e.g. the Python bindings; MuJoCo's default handler if there was none), so this crate's calls
// never reach the default handler, which would write MUJOCO_LOG.TXT into the master's working
// directory.
//
// The engine is C (no destructors skipped by the longjmp), and no Rust frame lies between
// setjmp and longjmp: the Rust side calls a wrapper, which calls MuJoCo, which calls the
// handler.

#include <setjmp.h>
#include <stddef.h>
#include <string.h>

#include <mujoco/mujoco.h>

#define A1P3D_MESSAGE_LEN 1024

static _Thread_local jmp_buf* a1p3d_jump = NULL;
static _Thread_local char a1p3d_error[A1P3D_MESSAGE_LEN];
static _Thread_local char a1p3d_warning[A1P3D_MESSAGE_LEN];
static _Thread_local int a1p3d_warnings = 0;
static _Thread_local int a1p3d_capturing = 0;
static mjfLogHandler a1p3d_previous = NULL;

static void a1p3d_copy(char* dst, const mjLogMessage* msg) {
  size_t n = strlen(msg->subject);
  if (n >= A1P3D_MESSAGE_LEN) n = A1P3D_MESSAGE_LEN - 1;
  memcpy(dst, msg->subject, n);
  dst[n] = '\0';
}

static void a1p3d_handler(const mjLogMessage* msg) {
  // An error with no way back must not return into MuJoCo: the replaced handler deals with it.
  if (a1p3d_jump == NULL && (!a1p3d_capturing || msg->level == mjLOG_ERROR)) {
    if (a1p3d_previous != NULL) a1p3d_previous(msg);
    return;
  }
  if (msg->level == mjLOG_ERROR) {
    a1p3d_copy(a1p3d_error, msg);
    jmp_buf* target = a1p3d_jump;
    a1p3d_jump = NULL;
    longjmp(*target, 1);
  }
  if (msg->level == mjLOG_WARNING) {
    a1p3d_copy(a1p3d_warning, msg);
    a1p3d_warnings++;
  }
}

// Installs the handler; the Rust side calls it once per process (std::sync::Once).
void a1p3d_install_handler(void) {
  a1p3d_previous = mju_setLogHandler(a1p3d_handler);
  // Installing twice (a second copy of this library) must not make the handler call itself.
  if (a1p3d_previous == a1p3d_handler) a1p3d_previous = NULL;
}

// Records (1) or forwards (0) this thread's warnings outside guarded calls.
void a1p3d_set_capture(int on) { a1p3d_capturing = on; }

const char* a1p3d_last_error(void) { return a1p3d_error; }

// The last warning of this thread and how many arrived since the previous call; resets the
// count.
int a1p3d_take_warnings(const char** last) {
  int n = a1p3d_warnings;
  a1p3d_warnings = 0;
  *last = a1p3d_warning;
  return n;
}

// GUARD(body): runs `body` with the jump target armed; 0 on success, 1 after an error.
#define GUARD(body)                      \
  jmp_buf here;                          \
  jmp_buf* volatile outer = a1p3d_jump;  \
  if (setjmp(here) != 0) {               \
    a1p3d_jump = outer;                  \
    return 1;                            \
  }                                      \
  a1p3d_jump = &here;                    \
  body;                                  \
  a1p3d_jump = outer;                    \
  return 0;

int a1p3d_step(const mjModel* m, mjData* d) { GUARD(mj_step(m, d)) }

int a1p3d_step1(const mjModel* m, mjData* d) { GUARD(mj_step1(m, d)) }

int a1p3d_step2(const mjModel* m, mjData* d) { GUARD(mj_step2(m, d)) }

int a1p3d_forward(const mjModel* m, mjData* d) { GUARD(mj_forward(m, d)) }

int a1p3d_subtree_vel(const mjModel* m, mjData* d) { GUARD(mj_subtreeVel(m, d)) }

// Position kinematics, CoM quantities and body velocities of the current qpos/qvel, without
// collision detection or dynamics: what the outputs need at a communication point.
int a1p3d_kinematics(const mjModel* m, mjData* d) {
  GUARD(mj_kinematics(m, d); mj_comPos(m, d); mj_comVel(m, d); mj_subtreeVel(m, d))
}

int a1p3d_reset(const mjModel* m, mjData* d) { GUARD(mj_resetData(m, d)) }

int a1p3d_set_state(const mjModel* m, mjData* d, const mjtNum* state, int spec) {
  GUARD(mj_setState(m, d, state, spec))
}

int a1p3d_get_state(const mjModel* m, const mjData* d, mjtNum* state, int spec) {
  GUARD(mj_getState(m, d, state, spec))
}

int a1p3d_copy_data(mjData* dst, const mjModel* m, const mjData* src) {
  GUARD(mj_copyData(dst, m, src))
}
