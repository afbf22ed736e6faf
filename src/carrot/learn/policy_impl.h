#pragma once
// Policy's insides, shared by policy.cc and policy_export.cc only (LibTorch stays behind them).
#include <torch/torch.h>

#include <string>

#include "carrot/learn/networks.h"
#include "carrot/learn/policy.h"

namespace carrot::learn {

struct Policy::Impl {
  Actor actor{nullptr};
  NetworkConfig config;
  std::string metadata;
  at::Generator generator = at::detail::createCPUGenerator(1);
};

}  // namespace carrot::learn
