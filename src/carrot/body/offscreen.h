#pragma once
// Offscreen rendering of a MuJoCo scene with OSMesa (software GL, no display needed): PNG frames
// from a camera that tracks one body. Private to the body module.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "carrot/core/status.h"

namespace carrot {

class OffscreenRenderer {
 public:
  // Makes the GL context and MuJoCo's render context; fails with a message when this machine
  // cannot (no OSMesa, or MuJoCo cannot load GL through it). Frames go to folder/frame-NNNNN.png.
  static StatusOr<std::unique_ptr<OffscreenRenderer>> Create(const mjModel* model, const std::string& folder,
                                                             int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders the current state, the camera following `track_body`, and writes the next frame.
  Status Capture(const mjModel* model, mjData* data, int track_body);
  int frames() const { return frames_; }

 private:
  OffscreenRenderer() = default;
  struct Gl;
  std::unique_ptr<Gl> gl_;
  std::string folder_;
  int width_ = 0, height_ = 0;
  int frames_ = 0;
  std::vector<unsigned char> rgb_, flipped_;
};

}  // namespace carrot
