#pragma once
// How core algorithms run independent iterations on several cores without owning threads:
// the caller injects a ParallelFor (server/runtime has a thread pool); core ships only the
// serial one. Work split never changes results: iterations must be independent.

#include <cstddef>
#include <functional>

namespace intent {

class ParallelFor {
 public:
  // body(worker, begin, end) handles iterations [begin, end); worker < workerCount() names the
  // caller's per-worker buffers, so no two concurrent calls share one.
  using Body = std::function<void(std::size_t worker, std::size_t begin, std::size_t end)>;

  virtual ~ParallelFor() = default;
  virtual std::size_t workerCount() const = 0;
  virtual void run(std::size_t iterations, const Body& body) = 0;
};

class SerialFor final : public ParallelFor {
 public:
  std::size_t workerCount() const override { return 1; }
  void run(std::size_t iterations, const Body& body) override {
    if (iterations > 0) body(0, 0, iterations);
  }
};

}  // namespace intent
