#include "dynamics/util/temp_files.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <mutex>

namespace glint {
namespace {

// Fixed slots so the handler never allocates or locks: a slot is published by storing its
// `used` flag after the path bytes are written.
constexpr std::size_t kSlots = 64, kPathMax = 4096;
struct Slot {
  std::atomic<bool> used{false};
  char path[kPathMax];
};
std::array<Slot, kSlots> g_slots;
std::mutex g_mutex;  // registration only

void cleanup_on_signal(int sig) {
  for (auto& s : g_slots)
    if (s.used.load(std::memory_order_acquire)) ::unlink(s.path);
  const char* msg = sig == SIGINT ? "glint: interrupted (SIGINT); temporary files removed\n"
                    : sig == SIGTERM ? "glint: terminated (SIGTERM); temporary files removed\n"
                                     : "glint: hang-up (SIGHUP); temporary files removed\n";
  ssize_t w = ::write(STDERR_FILENO, msg, std::strlen(msg));
  (void)w;
  ::_exit(128 + sig);
}

}  // namespace

void install_signal_cleanup() {
  struct sigaction sa {};
  sa.sa_handler = cleanup_on_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, sig);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

void register_temp_file(const std::string& path) {
  if (path.size() >= kPathMax) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  for (auto& s : g_slots)
    if (!s.used.load(std::memory_order_relaxed)) {
      std::memcpy(s.path, path.c_str(), path.size() + 1);
      s.used.store(true, std::memory_order_release);
      return;
    }
}

void unregister_temp_file(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (auto& s : g_slots)
    if (s.used.load(std::memory_order_relaxed) && path == s.path) {
      s.used.store(false, std::memory_order_release);
      return;
    }
}

}  // namespace glint
