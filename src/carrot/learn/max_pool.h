#pragma once
// 2x2 max-pooling with stride 2 for the grid encoder (include only inside the learn module).
//
// It gives exactly torch::max_pool2d(x, 2): the same values and, where a window holds ties, the
// whole gradient to the first maximum in row-major order (the rule of LibTorch's CPU kernel).
// LibTorch 1.13's kernel spends about 5 ns per input element on these small maps and was the
// largest single cost of a SAC update (docs/training.md); this one keeps the argmax of each
// window as one byte and runs several times faster, forward and backward.
#include <torch/torch.h>

namespace carrot::learn {

// x: [B, C, H, W] float, H and W even -> [B, C, H/2, W/2]. Differentiable.
torch::Tensor MaxPool2x2(const torch::Tensor& x);

}  // namespace carrot::learn
