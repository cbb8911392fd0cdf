#include "core/worker_pool.h"

#include <chrono>

#include "core/error.h"

namespace coral::core {

namespace {

// Spins a while before sleeping on the futex: back-to-back runs (a batch stepped in a loop) then
// hand over in about a microsecond instead of a wake-up's tens. The bound is in time, not in
// spins: a pause instruction lasts from a few to a hundred cycles depending on the processor.
constexpr auto kSpin = std::chrono::microseconds(200);

// Spins, then sleeps counted in `sleepers`, so that a notifier makes the futex system call only
// when someone sleeps (seq_cst on both sides: either the sleeper sees the new value or the
// notifier sees the sleeper).
template <class T>
void wait_while_equal(const std::atomic<T>& value, T old, std::atomic<int>& sleepers) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int k = 1;; ++k) {
    if (value.load(std::memory_order_acquire) != old) return;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if (k % 64 == 0 && std::chrono::steady_clock::now() >= until) break;
  }
  sleepers.fetch_add(1);
  value.wait(old);
  sleepers.fetch_sub(1);
}

}  // namespace

WorkerPool::WorkerPool(int threads) : threads_(threads) {
  require(threads >= 1 && threads <= 1024,
          "worker pool: threads must be 1 to 1024, not " + std::to_string(threads));
  errors_.resize(static_cast<std::size_t>(threads));
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int p = 1; p < threads; ++p) workers_.emplace_back([this, p] { work(p); });
}

WorkerPool::~WorkerPool() {
  stop_.store(true);
  generation_.fetch_add(1);
  generation_.notify_all();
  for (auto& worker : workers_) worker.join();
}

void WorkerPool::work(int part) {
  std::uint64_t seen = 0;
  for (;;) {
    wait_while_equal(generation_, seen, sleeping_workers_);
    const std::uint64_t now = generation_.load();
    if (now == seen) continue;  // spurious wake-up
    seen = now;
    if (stop_.load()) return;
    try {
      call_(fn_, part);
    } catch (...) {
      errors_[static_cast<std::size_t>(part)] = std::current_exception();
    }
    if (pending_.fetch_sub(1) == 1 && caller_sleeps_.load() > 0) pending_.notify_one();
  }
}

void WorkerPool::prepare_claims(int chunks) {
  if (chunks > claim_capacity_) {
    claims_ = std::make_unique<Claim[]>(static_cast<std::size_t>(chunks));
    claim_capacity_ = chunks;
  }
  for (int c = 0; c < chunks; ++c)
    claims_[static_cast<std::size_t>(c)].taken.store(false, std::memory_order_relaxed);
}

void WorkerPool::run_parts(void (*call)(void*, int), void* fn) {
  if (threads_ == 1) {
    call(fn, 0);
    return;
  }
  call_ = call;
  fn_ = fn;
  pending_.store(threads_ - 1);
  generation_.fetch_add(1);
  if (sleeping_workers_.load() > 0) generation_.notify_all();
  try {
    call(fn, 0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  for (int p = pending_.load(); p != 0; p = pending_.load())
    wait_while_equal(pending_, p, caller_sleeps_);
  call_ = nullptr;
  fn_ = nullptr;
  for (auto& error : errors_) {
    if (!error) continue;
    const std::exception_ptr first = error;
    for (auto& e : errors_) e = nullptr;
    std::rethrow_exception(first);
  }
}

}  // namespace coral::core
