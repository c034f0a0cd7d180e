#include "robot/mujoco_error.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

#include <mujoco/mujoco.h>

namespace odori {
namespace {

std::mutex g_mutex;                       // guards the two globals below and the hook
int g_active_scopes = 0;                  // scopes alive on all threads
void (*g_previous_hook)(const char*) = nullptr;
thread_local int t_scopes_on_thread = 0;  // scopes alive on this thread

void ThrowingHook(const char* msg) {
  // armed on this thread: unwind to the scope's owner
  if (t_scopes_on_thread > 0) throw MujocoError(std::string("MuJoCo error: ") + msg);
  // another thread: behave as before the scope existed
  if (g_previous_hook != nullptr) {
    g_previous_hook(msg);
    return;
  }
  std::fprintf(stderr, "MuJoCo error: %s\n", msg);
  std::abort();
}

}  // namespace

MujocoErrorScope::MujocoErrorScope() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_active_scopes++ == 0) {
    g_previous_hook = mju_user_error;
    mju_user_error = ThrowingHook;
  }
  ++t_scopes_on_thread;
}

MujocoErrorScope::~MujocoErrorScope() {
  std::lock_guard<std::mutex> lock(g_mutex);
  --t_scopes_on_thread;
  if (--g_active_scopes == 0) {
    mju_user_error = g_previous_hook;
    g_previous_hook = nullptr;
  }
}

}  // namespace odori
