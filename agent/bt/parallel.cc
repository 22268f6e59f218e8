#include "agent/bt/parallel.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace irl::agent::bt {

namespace {
int Resolve(int threshold, std::size_t children) {
  return threshold < 0 ? static_cast<int>(children) + 1 + threshold : threshold;
}
}  // namespace

Parallel::Parallel(std::string name, int success_threshold, int failure_threshold)
    : ControlNode(std::move(name)),
      success_threshold_(success_threshold),
      failure_threshold_(failure_threshold) {
  if (success_threshold_ == 0 || failure_threshold_ == 0) {
    throw std::invalid_argument("Parallel '" + this->name() +
                                "': thresholds must be non-zero (got success " +
                                std::to_string(success_threshold_) + ", failure " +
                                std::to_string(failure_threshold_) + ")");
  }
}

nlohmann::json Parallel::parameters() const {
  return {{"success_threshold", success_threshold_}, {"failure_threshold", failure_threshold_}};
}

int Parallel::ResolvedSuccessThreshold() const { return Resolve(success_threshold_, child_count()); }
int Parallel::ResolvedFailureThreshold() const { return Resolve(failure_threshold_, child_count()); }

void Parallel::CheckThresholds() const {
  const int n = static_cast<int>(child_count());
  const int m_success = ResolvedSuccessThreshold();
  const int m_failure = ResolvedFailureThreshold();
  if (m_success < 1 || m_success > n) {
    throw std::logic_error("Parallel '" + path() + "': success threshold " +
                           std::to_string(success_threshold_) + " resolves to " +
                           std::to_string(m_success) + " with " + std::to_string(n) +
                           " children: it can never succeed (expected 1.." +
                           std::to_string(n) + ")");
  }
  if (m_failure < 1 || m_failure > n) {
    throw std::logic_error("Parallel '" + path() + "': failure threshold " +
                           std::to_string(failure_threshold_) + " resolves to " +
                           std::to_string(m_failure) + " with " + std::to_string(n) +
                           " children: it can never fail (expected 1.." + std::to_string(n) +
                           ")");
  }
}

Status Parallel::DoTick(double now_s) {
  CheckThresholds();
  const std::size_t n = child_count();
  const auto m_success = static_cast<std::size_t>(ResolvedSuccessThreshold());
  const auto m_failure = static_cast<std::size_t>(ResolvedFailureThreshold());
  if (completed_.size() != n) {  // first tick of a run (memory is cleared on completion)
    completed_.assign(n, Status::kIdle);
    success_count_ = 0;
    failure_count_ = 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (completed_[i] == Status::kIdle) {
      const Status s = mutable_child(i).Tick(now_s);
      if (s == Status::kSuccess) {
        completed_[i] = s;
        ++success_count_;
      } else if (s == Status::kFailure) {
        completed_[i] = s;
        ++failure_count_;
      }
    }
    if (success_count_ >= m_success) {
      HaltChildren(0, now_s);
      ResetMemory();
      return Status::kSuccess;
    }
    if (failure_count_ >= m_failure || n - failure_count_ < m_success) {
      HaltChildren(0, now_s);
      ResetMemory();
      return Status::kFailure;
    }
  }
  return Status::kRunning;
}

void Parallel::ResetMemory() {
  completed_.clear();
  success_count_ = 0;
  failure_count_ = 0;
}

}  // namespace irl::agent::bt
