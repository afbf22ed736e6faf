#pragma once
// The learner/actor split of `carrot train --async` (internal to the train module).
//
// The calling thread steps the environment and acts with its own copy of the policy; one
// learner thread runs the gradient updates. Env steps earn updates at the same rate as in the
// synchronous loop (--updates-per-step); the calling thread blocks while more than `max_lag`
// earned updates wait to start. Before each action the acting copy takes the newest weights the
// learner published (after every update). So the policy that acts lacks at most max_lag + 1 of
// the updates earned so far (those waiting and the one running); the synchronous loop lacks none.
// What it does not guarantee: repeatable runs. How far the learner gets between two actions
// depends on timing, so runs with the same seed differ; a resumed run continues, not bit for bit.
#include <torch/torch.h>

#include <array>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "carrot/core/status.h"
#include "carrot/learn/sac.h"

namespace carrot::train {

class AsyncLearner {
 public:
  // `update(rho)` runs one gradient step on the learner thread; it must take `mutex()` while it
  // touches what the calling thread also touches (the replay buffer, the counters).
  AsyncLearner(learn::SacLearner& agent, int max_lag, uint64_t acting_seed, std::function<void(double)> update);
  ~AsyncLearner();
  AsyncLearner(const AsyncLearner&) = delete;
  AsyncLearner& operator=(const AsyncLearner&) = delete;

  // Calling thread: `count` more updates at demonstration share `rho`; blocks while more than
  // max_lag wait to start. Returns the learner thread's error, if it failed.
  Status Earn(int count, double rho);
  // Waits until every earned update has run (before a checkpoint, and at the end).
  Status Drain();
  // An action from the acting copy, refreshed to the newest published weights first.
  std::array<float, 2> Act(const torch::Tensor& grid, const torch::Tensor& scalars, bool deterministic);

  std::mutex& mutex() { return mutex_; }
  // The largest number of earned updates missing from the acting weights at any action.
  int64_t max_observed_lag() const { return max_observed_lag_; }
  int max_lag() const { return max_lag_; }

 private:
  void Run();
  void Publish();  // learner thread, after an update

  learn::SacLearner& agent_;
  const int max_lag_;
  std::function<void(double)> update_;

  std::mutex mutex_;
  std::condition_variable changed_;
  int waiting_ = 0;        // earned, not started
  bool running_ = false;   // one update in progress
  double rho_ = 0.0;
  bool stop_ = false;
  std::exception_ptr error_;

  std::mutex weights_mutex_;
  learn::Actor published_{nullptr}, acting_{nullptr};
  int64_t published_version_ = 0;  // updates in the published weights
  int64_t acting_version_ = 0;     // updates in the acting weights
  int64_t earned_ = 0;             // updates earned so far (calling thread)
  int64_t max_observed_lag_ = 0;
  at::Generator acting_generator_;

  std::thread thread_;
};

}  // namespace carrot::train
