#pragma once
/// \file
/// A fixed set of threads that run one function in parts: `run(fn)` calls fn(p) for every part
/// p in [0, threads()), part 0 on the calling thread and part p on worker p, and returns when all
/// are done. For data-parallel loops whose parts touch disjoint data (a batch of environments cut
/// into contiguous ranges), so results do not depend on the thread count as long as each part's
/// work does not depend on how the work is cut. Between runs a worker spins briefly (200 µs),
/// then sleeps on a futex (C++20 atomic wait); one run costs a hand-over, not a thread start.

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>
#include <type_traits>
#include <vector>

namespace coral::core {

class WorkerPool {
 public:
  /// `threads` ≥ 1 in all, the caller included (threads − 1 workers are started).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }
  /// Runs fn(0) … fn(threads() − 1) at once and waits for all; rethrows the first part's
  /// exception (in part order) after every part has finished. Not reentrant. Allocates nothing:
  /// `fn` is called through a reference to it.
  template <class F>
  void run(F&& fn) {
    using Fn = std::remove_reference_t<F>;
    run_parts([](void* f, int part) { (*static_cast<Fn*>(f))(part); },
              const_cast<void*>(static_cast<const void*>(&fn)));
  }

  /// Calls fn(c) once for every chunk c in [0, chunks), in parallel. Thread p first takes the
  /// chunks of its own contiguous share (range(chunks, threads(), p)) front to back, so the
  /// same thread touches the same data run after run; a thread done with its share then takes
  /// the others' remaining chunks from their back ends, so one slowed by others on the machine
  /// holds nobody up. Each chunk is claimed by one thread (an atomic flag on a cache line of
  /// its own). Allocates only when `chunks` exceeds every earlier call's.
  template <class F>
  void for_each_chunk(int chunks, F&& fn) {
    if (threads_ == 1) {
      for (int c = 0; c < chunks; ++c) fn(c);
      return;
    }
    prepare_claims(chunks);
    run([&](int part) {
      const auto [begin, end] = range(chunks, threads_, part);
      for (int c = begin; c < end; ++c)
        if (claim(c)) fn(c);
      for (int k = 1; k < threads_; ++k) {
        const auto [first, last] = range(chunks, threads_, (part + k) % threads_);
        for (int c = last - 1; c >= first; --c)
          if (claim(c)) fn(c);
      }
    });
  }

  /// [begin, end) of part p when n items are cut into `parts` contiguous ranges.
  static std::pair<int, int> range(int n, int parts, int p) {
    const auto begin = static_cast<int>(static_cast<std::int64_t>(n) * p / parts);
    const auto end = static_cast<int>(static_cast<std::int64_t>(n) * (p + 1) / parts);
    return {begin, end};
  }

 private:
  void run_parts(void (*call)(void*, int), void* fn);
  void prepare_claims(int chunks);
  bool claim(int chunk) {
    return !claims_[static_cast<std::size_t>(chunk)].taken.exchange(true,
                                                                    std::memory_order_acq_rel);
  }
  void work(int part);

  int threads_;
  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;
  void (*call_)(void*, int) = nullptr;
  void* fn_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  std::atomic<int> sleeping_workers_{0}, caller_sleeps_{0};  // threads in a futex wait
  struct alignas(64) Claim {
    std::atomic<bool> taken{false};
  };
  std::unique_ptr<Claim[]> claims_;
  int claim_capacity_ = 0;
};

}  // namespace coral::core
