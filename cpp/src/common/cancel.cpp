// harmonav: cancellation scopes (harmonav/cancel.hpp).
#include "harmonav/cancel.hpp"

namespace harmonav::cancel {
namespace {

std::atomic<unsigned long> g_generation{0};
static_assert(std::atomic<unsigned long>::is_always_lock_free, "request_all() must be async-signal-safe");

thread_local const Scope* t_current = nullptr;

}  // namespace

void request_all() noexcept { g_generation.fetch_add(1, std::memory_order_relaxed); }

Scope::Scope() noexcept : generation_(g_generation.load(std::memory_order_relaxed)), outer_(t_current) {
  t_current = this;
}

Scope::~Scope() { t_current = outer_; }

bool Scope::cancelled() const noexcept {
  for (const Scope* s = this; s; s = s->outer_)
    if (s->flag_.load(std::memory_order_relaxed) || g_generation.load(std::memory_order_relaxed) != s->generation_)
      return true;
  return false;
}

bool requested() noexcept {
  const Scope* s = t_current;
  return s && s->cancelled();
}

void check() {
  if (requested()) throw Cancelled();
}

const Scope* current() noexcept { return t_current; }

Adopt::Adopt(const Scope* scope) noexcept : previous_(t_current) { t_current = scope; }
Adopt::~Adopt() { t_current = previous_; }

}  // namespace harmonav::cancel
