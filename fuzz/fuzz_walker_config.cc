// Walker settings files (body/walker_config.h): LoadMujocoWalkerConfig on arbitrary bytes. What
// it accepts must read back unchanged from MujocoWalkerConfigYaml.
#include <cstdint>
#include <string>

#include "carrot/body/walker_config.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using carrot::fuzz::Accepted;
  static carrot::fuzz::InputFile input("walker.yaml"), again("again.yaml");
  const carrot::MujocoWalkerParams defaults;
  const auto loaded = carrot::LoadMujocoWalkerConfig(input.Write(data, size), defaults);
  if (!loaded.ok()) {
    if (loaded.status().message().find(input.path()) == std::string::npos) Accepted("error without the file name");
    return 0;
  }
  const std::string text = carrot::MujocoWalkerConfigYaml(loaded.value());
  const auto back = carrot::LoadMujocoWalkerConfig(again.Write(text), defaults);
  if (!back.ok()) Accepted("settings whose written form does not read back: " + back.status().message());
  if (back->model_path != loaded->model_path) Accepted("model path that reads back different");
  if (carrot::MujocoWalkerConfigYaml(back.value()) != text) Accepted("settings that read back different");
  return 0;
}
