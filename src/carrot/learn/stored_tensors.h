#pragma once
// What LibTorch does not check when it loads tensors. torch::nn::Module::load, Optimizer::load
// and InputArchive::read take each tensor as the file stores it: its type, shape, storage offset
// and strides all come from the file, and a tensor that reaches past its storage fails, or reads
// out of bounds, only where it is first used. The loaders of policy files and checkpoints check
// what they loaded with these before anything runs on it.
#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace carrot::learn {

// Whether the memory behind a storage is as long as the storage says. LibTorch's unpickler takes
// a storage's length from the pickle and its bytes from the record the pickle names, without
// comparing the two, so a corrupt file can give a storage of 336 bytes a record of 12 (a fuzz
// finding, 2026-12-25). Every record LibTorch reads is a block of its CPU allocator, whose
// usable size bounds what may be read; memory from elsewhere cannot be asked and counts as
// backed.
bool StorageIsBacked(const c10::Storage& storage);

// Whether every element that the tensor's offset and strides address lies inside its storage,
// and the storage inside its memory (StorageIsBacked).
bool FitsItsStorage(const torch::Tensor& tensor);

// The shapes of a module's parameters and buffers by name (submodules included), taken before
// loading.
using TensorShapes = std::map<std::string, std::vector<int64_t>>;
TensorShapes ShapesOf(const torch::nn::Module& module);

// Empty when `value` is float32 of `shape` and inside its storage; else what is wrong, as the
// end of a sentence ("does not fit in its stored data", "does not have the type and shape its
// network needs (float32 [64, 130])").
std::string ShapeOrStorageProblem(const torch::Tensor& value, const std::vector<int64_t>& shape);

// A loaded tensor that must be float32 of `shape`, inside its storage and finite; throws
// std::runtime_error naming `what` otherwise.
void CheckLoadedTensor(const torch::Tensor& value, const std::vector<int64_t>& shape, const std::string& what);

// The loaders of a learner checkpoint's parts. Each reads `name` from `archive` into its target
// and checks what it loaded, throwing std::runtime_error that names the part and the tensor:
// - a module (Module::load): every parameter and buffer has the shape it had before loading, is
//   float32, lies inside its storage and is finite ("network 'q1' parameter 'fc1.weight' holds a
//   non-finite number");
// - an Adam (Optimizer::load): each moment it holds is float32 of its parameter's shape, inside
//   its storage and finite, the second moment >= 0 and the step count >= 0;
// - a generator state (Generator::get_state's byte tensor): one dimension of bytes inside its
//   storage (Generator::set_state checks its length).
void LoadCheckedModule(torch::serialize::InputArchive& archive, const std::string& name, torch::nn::Module& module);
void LoadCheckedAdam(torch::serialize::InputArchive& archive, const std::string& name, torch::optim::Adam& optimizer);
void LoadCheckedGeneratorState(torch::serialize::InputArchive& archive, const std::string& name,
                               at::Generator& generator);

}  // namespace carrot::learn
