#pragma once
/// @file A fixed set of threads that run numbered blocks of work, for the problem's per-point loops.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace spacetime {

/// Runs `work(block)` for block = 0 .. size() - 1 at once: block 0 on the calling thread, the
/// others on threads started once by the constructor and kept until destruction.
///
/// Why not a thread per call (what the problem did before): an Ipopt iteration runs the per-point
/// loops four to eight times, and starting and joining a thread each time made two threads
/// slower than one on small problems (Tests/Benchmarks/RESULTS.md).
/// Why not OpenMP: its runtime would be a dependency of every plugin that includes the core, and
/// the problem needs only this one pattern (blocks fixed per thread, so that results do not depend
/// on timing).
///
/// A worker waits on a condition variable between calls (after a short spin, which keeps the
/// hand-over cheap when calls come in quick succession). run() is not reentrant and must be called
/// from one thread at a time.
class WorkerPool {
 public:
  /// `size` threads of work in all, the caller included (size - 1 are started). size < 1 is 1.
  explicit WorkerPool(int size);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs work(b) for every block b in [0, size()) and returns when all are done. If blocks throw,
  /// rethrows the exception of the lowest-numbered one (after every block has finished).
  void run(const std::function<void(int block)>& work);

 private:
  void workerLoop(int block);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* work_ = nullptr;
  unsigned long generation_ = 0;  // incremented per run(); workers run once per generation
  int pending_ = 0;               // workers still running the current generation
  bool stopping_ = false;
  std::vector<std::exception_ptr> failures_;
};

}  // namespace spacetime
