#include "cancel.h"

#include <atomic>
#include <csignal>

namespace agrimap::cli {
namespace {

std::atomic<pipeline::Context*> g_context{nullptr};
std::atomic<bool> g_requested{false};

void on_signal(int sig) {
  // Only async-signal-safe work here: atomics and signal().
  if (g_requested.exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  if (auto* c = g_context.load()) c->cancel();
}

}  // namespace

void cancel_on_signals(pipeline::Context& context) {
  g_context.store(&context);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool cancel_requested() { return g_requested.load(); }

}  // namespace agrimap::cli
