#include "carrot/train/async_learner.h"

#include <algorithm>

namespace carrot::train {
namespace {

void CopyParameters(torch::nn::Module& to, const torch::nn::Module& from) {
  torch::NoGradGuard no_grad;
  auto target = to.parameters();
  const auto source = from.parameters();
  for (std::size_t i = 0; i < target.size(); ++i) target[i].copy_(source[i]);
}

}  // namespace

AsyncLearner::AsyncLearner(learn::SacLearner& agent, int max_lag, uint64_t acting_seed,
                           std::function<void(double)> update)
    : agent_(agent),
      max_lag_(std::max(0, max_lag)),
      update_(std::move(update)),
      acting_generator_(at::detail::createCPUGenerator(acting_seed)) {
  const learn::NetworkConfig& network = agent.config().network;
  published_ = learn::Actor(network);
  acting_ = learn::Actor(network);
  CopyParameters(*published_, *agent_.actor());
  CopyParameters(*acting_, *agent_.actor());
  thread_ = std::thread([this] { Run(); });
}

AsyncLearner::~AsyncLearner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void AsyncLearner::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stop_ || (waiting_ > 0 && !error_); });
    if (stop_) return;
    --waiting_;
    running_ = true;
    const double rho = rho_;
    lock.unlock();
    try {
      update_(rho);
      Publish();
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      running_ = false;
      changed_.notify_all();
      continue;
    }
    lock.lock();
    running_ = false;
    changed_.notify_all();
  }
}

void AsyncLearner::Publish() {
  std::lock_guard<std::mutex> lock(weights_mutex_);
  CopyParameters(*published_, *agent_.actor());
  ++published_version_;
}

Status AsyncLearner::Earn(int count, double rho) {
  std::unique_lock<std::mutex> lock(mutex_);
  waiting_ += count;
  earned_ += count;
  rho_ = rho;
  changed_.notify_all();
  changed_.wait(lock, [&] { return waiting_ <= max_lag_ || error_; });
  if (error_) return Status::Error("train: the learner thread failed");
  return Status::Ok();
}

Status AsyncLearner::Drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (waiting_ == 0 && !running_) || error_; });
  if (error_) {
    try {
      std::rethrow_exception(error_);
    } catch (const std::exception& e) {
      return Status::Error(std::string("train: the learner thread failed (") + e.what() + ")");
    } catch (...) {
      return Status::Error("train: the learner thread failed");
    }
  }
  return Status::Ok();
}

std::array<float, 2> AsyncLearner::Act(const torch::Tensor& grid, const torch::Tensor& scalars, bool deterministic) {
  {
    std::lock_guard<std::mutex> lock(weights_mutex_);
    if (published_version_ != acting_version_) {
      CopyParameters(*acting_, *published_);
      acting_version_ = published_version_;
    }
  }
  max_observed_lag_ = std::max(max_observed_lag_, earned_ - acting_version_);
  return learn::ActWith(acting_, grid, scalars, deterministic, acting_generator_);
}

}  // namespace carrot::train
