#include "carrot/learn/stored_tensors.h"

#include <c10/core/CPUAllocator.h>
#include <malloc.h>

#include <stdexcept>

namespace carrot::learn {

bool StorageIsBacked(const c10::Storage& storage) {
  if (storage.nbytes() == 0) return true;
  const c10::DataPtr& data = storage.data_ptr();
  if (data.get() == nullptr) return false;
  // Only a block of LibTorch's CPU allocator (posix_memalign) has a usable size to ask for.
  if (data.get_deleter() != c10::GetCPUAllocator()->raw_deleter() || data.get_context() != data.get()) return true;
  return malloc_usable_size(data.get()) >= storage.nbytes();
}

bool FitsItsStorage(const torch::Tensor& tensor) {
  if (!tensor.defined() || !tensor.has_storage()) return false;
  if (tensor.numel() == 0) return true;
  if (!StorageIsBacked(tensor.storage())) return false;
  // The lowest and highest element offsets the strides reach, in elements, without overflow.
  int64_t low = tensor.storage_offset(), high = tensor.storage_offset();
  for (int64_t d = 0; d < tensor.dim(); ++d) {
    int64_t reach = 0;
    if (__builtin_mul_overflow(tensor.size(d) - 1, tensor.stride(d), &reach)) return false;
    if (__builtin_add_overflow(reach < 0 ? low : high, reach, reach < 0 ? &low : &high)) return false;
  }
  int64_t end_bytes = 0;
  if (low < 0 || __builtin_mul_overflow(high + 1, static_cast<int64_t>(tensor.element_size()), &end_bytes)) return false;
  return end_bytes <= static_cast<int64_t>(tensor.storage().nbytes());
}

TensorShapes ShapesOf(const torch::nn::Module& module) {
  TensorShapes shapes;
  for (const auto& parameter : module.named_parameters()) shapes[parameter.key()] = parameter.value().sizes().vec();
  for (const auto& buffer : module.named_buffers()) shapes[buffer.key()] = buffer.value().sizes().vec();
  return shapes;
}

std::string ShapeOrStorageProblem(const torch::Tensor& value, const std::vector<int64_t>& shape) {
  if (!value.defined() || value.scalar_type() != torch::kFloat32 || value.sizes().vec() != shape) {
    std::string dims;
    for (const int64_t d : shape) dims += (dims.empty() ? "" : ", ") + std::to_string(d);
    return "does not have the type and shape its network needs (float32 [" + dims + "])";
  }
  if (!FitsItsStorage(value)) return "does not fit in its stored data";
  return "";
}

void CheckLoadedTensor(const torch::Tensor& value, const std::vector<int64_t>& shape, const std::string& what) {
  std::string problem = ShapeOrStorageProblem(value, shape);
  if (problem.empty() && !torch::isfinite(value).all().item<bool>()) problem = "holds a non-finite number";
  if (!problem.empty()) throw std::runtime_error(what + " " + problem);
}

namespace {

void CheckModule(const torch::nn::Module& module, const TensorShapes& before, const std::string& what) {
  const auto check = [&](const torch::OrderedDict<std::string, torch::Tensor>& tensors, const char* kind) {
    for (const auto& tensor : tensors) {
      const auto shape = before.find(tensor.key());
      if (shape == before.end()) throw std::runtime_error(what + " has an unexpected " + kind + " '" + tensor.key() + "'");
      CheckLoadedTensor(tensor.value(), shape->second, what + " " + kind + " '" + tensor.key() + "'");
    }
  };
  check(module.named_parameters(), "parameter");
  check(module.named_buffers(), "buffer");
}

void CheckAdam(const torch::optim::Adam& optimizer, const std::string& what) {
  int index = 0;
  for (const auto& group : optimizer.param_groups()) {
    for (const auto& parameter : group.params()) {
      const std::string field = what + " state of parameter " + std::to_string(index++);
      const auto found = optimizer.state().find(c10::guts::to_string(parameter.unsafeGetTensorImpl()));
      if (found == optimizer.state().end()) continue;  // no step taken yet: Adam starts it afresh
      const auto* state = dynamic_cast<const torch::optim::AdamParamState*>(found->second.get());
      if (state == nullptr) throw std::runtime_error(field + " is not an Adam state");
      if (state->step() < 0) throw std::runtime_error(field + " has a negative step count");
      const std::vector<int64_t> shape = parameter.sizes().vec();
      CheckLoadedTensor(state->exp_avg(), shape, field + " (first moment)");
      CheckLoadedTensor(state->exp_avg_sq(), shape, field + " (second moment)");
      if ((state->exp_avg_sq() < 0).any().item<bool>())
        throw std::runtime_error(field + " (second moment) holds a negative number");
      if (state->max_exp_avg_sq().defined())
        CheckLoadedTensor(state->max_exp_avg_sq(), shape, field + " (largest second moment)");
    }
  }
}

torch::Tensor GeneratorState(const torch::Tensor& state, const std::string& what) {
  if (!state.defined() || state.scalar_type() != torch::kUInt8 || state.dim() != 1 || !FitsItsStorage(state))
    throw std::runtime_error(what + " is not a generator state");
  return state.contiguous();
}

}  // namespace

void LoadCheckedModule(torch::serialize::InputArchive& archive, const std::string& name, torch::nn::Module& module) {
  const TensorShapes shapes = ShapesOf(module);
  torch::serialize::InputArchive sub;
  archive.read(name, sub);
  module.load(sub);
  CheckModule(module, shapes, "network '" + name + "'");
}

void LoadCheckedAdam(torch::serialize::InputArchive& archive, const std::string& name, torch::optim::Adam& optimizer) {
  torch::serialize::InputArchive sub;
  archive.read(name, sub);
  optimizer.load(sub);
  CheckAdam(optimizer, "'" + name + "'");
}

void LoadCheckedGeneratorState(torch::serialize::InputArchive& archive, const std::string& name,
                               at::Generator& generator) {
  torch::Tensor state;
  archive.read(name, state);
  generator.set_state(GeneratorState(state, "'" + name + "'"));
}

}  // namespace carrot::learn
