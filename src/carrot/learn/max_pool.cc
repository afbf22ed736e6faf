#include "carrot/learn/max_pool.h"

#include <cstdint>
#include <stdexcept>

namespace carrot::learn {
namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

class MaxPool2x2Function : public torch::autograd::Function<MaxPool2x2Function> {
 public:
  static torch::Tensor forward(AutogradContext* context, const torch::Tensor& input) {
    const torch::Tensor x = input.contiguous();
    const int64_t planes = x.size(0) * x.size(1), height = x.size(2), width = x.size(3);
    const int64_t out_h = height / 2, out_w = width / 2;
    torch::Tensor out = torch::empty({x.size(0), x.size(1), out_h, out_w}, x.options());
    torch::Tensor argmax = torch::empty({x.size(0), x.size(1), out_h, out_w}, x.options().dtype(torch::kUInt8));
    const float* in = x.data_ptr<float>();
    float* o = out.data_ptr<float>();
    uint8_t* arg = argmax.data_ptr<uint8_t>();
    for (int64_t p = 0; p < planes; ++p) {
      const float* plane = in + p * height * width;
      for (int64_t i = 0; i < out_h; ++i) {
        const float* top = plane + 2 * i * width;
        const float* bottom = top + width;
        for (int64_t j = 0; j < out_w; ++j) {
          // Row-major window order 0 1 / 2 3; a later cell wins only if strictly larger (or NaN),
          // as in LibTorch's kernel.
          float best = top[2 * j];
          uint8_t index = 0;
          const float candidates[3] = {top[2 * j + 1], bottom[2 * j], bottom[2 * j + 1]};
          for (uint8_t k = 0; k < 3; ++k) {
            const float v = candidates[k];
            if (v > best || v != v) {
              best = v;
              index = static_cast<uint8_t>(k + 1);
            }
          }
          *o++ = best;
          *arg++ = index;
        }
      }
    }
    context->save_for_backward({argmax});
    context->saved_data["height"] = height;
    context->saved_data["width"] = width;
    return out;
  }

  static tensor_list backward(AutogradContext* context, tensor_list grad_outputs) {
    const torch::Tensor argmax = context->get_saved_variables()[0];
    const int64_t height = context->saved_data["height"].toInt(), width = context->saved_data["width"].toInt();
    const torch::Tensor grad = grad_outputs[0].contiguous();
    const int64_t planes = argmax.size(0) * argmax.size(1), out_h = argmax.size(2), out_w = argmax.size(3);
    torch::Tensor grad_input = torch::zeros({argmax.size(0), argmax.size(1), height, width}, grad.options());
    const float* g = grad.data_ptr<float>();
    const uint8_t* arg = argmax.data_ptr<uint8_t>();
    float* gi = grad_input.data_ptr<float>();
    for (int64_t p = 0; p < planes; ++p) {
      float* plane = gi + p * height * width;
      for (int64_t i = 0; i < out_h; ++i) {
        for (int64_t j = 0; j < out_w; ++j) {
          const uint8_t k = *arg++;
          plane[(2 * i + (k >> 1)) * width + 2 * j + (k & 1)] = *g++;
        }
      }
    }
    return {grad_input};
  }
};

}  // namespace

torch::Tensor MaxPool2x2(const torch::Tensor& x) {
  if (x.dim() != 4 || x.size(2) % 2 != 0 || x.size(3) % 2 != 0 || x.scalar_type() != torch::kFloat) {
    throw std::invalid_argument("MaxPool2x2: needs a float [B, C, H, W] tensor with even H and W");
  }
  return MaxPool2x2Function::apply(x);
}

}  // namespace carrot::learn
