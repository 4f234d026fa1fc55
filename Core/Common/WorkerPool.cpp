#include "Core/Common/WorkerPool.h"

#include <chrono>

namespace spacetime {

namespace {
/// How long a worker polls for the next call before it sleeps on the condition variable. Ipopt's
/// callbacks for one iteration come within a few hundred microseconds of each other; the linear
/// solve between iterations takes longer, so a worker sleeps through it instead of taking a core.
constexpr auto kSpin = std::chrono::microseconds(200);
}  // namespace

WorkerPool::WorkerPool(int size) {
  if (size < 1) size = 1;
  failures_.resize(size);
  for (int b = 1; b < size; ++b) workers_.emplace_back([this, b] { workerLoop(b); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::run(const std::function<void(int)>& work) {
  for (auto& f : failures_) f = nullptr;
  if (!workers_.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      work_ = &work;
      pending_ = static_cast<int>(workers_.size());
      ++generation_;
    }
    start_.notify_all();
  }
  try {
    work(0);
  } catch (...) {
    failures_[0] = std::current_exception();
  }
  if (!workers_.empty()) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    work_ = nullptr;
  }
  for (auto& f : failures_)
    if (f) std::rethrow_exception(f);
}

void WorkerPool::workerLoop(int block) {
  unsigned long seen = 0;
  for (;;) {
    const std::function<void(int)>* work = nullptr;
    {
      // Poll briefly without sleeping, then wait.
      const auto until = std::chrono::steady_clock::now() + kSpin;
      std::unique_lock<std::mutex> lock(mutex_);
      while (!stopping_ && generation_ == seen && std::chrono::steady_clock::now() < until) {
        lock.unlock();
        std::this_thread::yield();
        lock.lock();
      }
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      work = work_;
    }
    try {
      (*work)(block);
    } catch (...) {
      failures_[block] = std::current_exception();
    }
    bool last = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last = --pending_ == 0;
    }
    if (last) done_.notify_one();
  }
}

}  // namespace spacetime
