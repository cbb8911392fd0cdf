#include "core/worker_pool.h"

#include "core/error.h"

namespace coral::core {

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
    generation_.wait(seen);
    const std::uint64_t now = generation_.load();
    if (now == seen) continue;  // spurious wake-up
    seen = now;
    if (stop_.load()) return;
    try {
      call_(fn_, part);
    } catch (...) {
      errors_[static_cast<std::size_t>(part)] = std::current_exception();
    }
    if (pending_.fetch_sub(1) == 1) pending_.notify_one();
  }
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
  generation_.notify_all();
  try {
    call(fn, 0);
  } catch (...) {
    errors_[0] = std::current_exception();
  }
  for (int p = pending_.load(); p != 0; p = pending_.load()) pending_.wait(p);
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
