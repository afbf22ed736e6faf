#pragma once
// Offscreen rendering of a MuJoCo scene with OSMesa (software GL, no display needed): PNG frames
// from a camera that tracks one body. Private to the body module.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "carrot/core/status.h"

namespace carrot {

// A decoration drawn into every frame (not part of the physics): an obstacle, the goal, a
// planned footstep.
struct SceneMarker {
  int type = mjGEOM_BOX;                        // mjtGeom
  std::array<double, 3> position{};             // m, world frame
  std::array<double, 3> size{};                 // MuJoCo's geom size for `type`
  double yaw = 0.0;                             // rad, about the vertical
  std::array<float, 4> rgba{0.8f, 0.3f, 0.2f, 1.0f};
};

class OffscreenRenderer {
 public:
  // Makes the GL context and MuJoCo's render context; fails with a message when this machine
  // cannot (no OSMesa, or MuJoCo cannot load GL through it). Frames go to folder/frame-NNNNN.png;
  // with an empty folder they are only kept in memory (last_frame).
  static StatusOr<std::unique_ptr<OffscreenRenderer>> Create(const mjModel* model, const std::string& folder,
                                                             int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders the current state, the camera following `track_body`, with the fixed markers and
  // `extra` ones, and writes the next frame.
  Status Capture(const mjModel* model, mjData* data, int track_body, const std::vector<SceneMarker>& extra = {});
  // Markers drawn in every frame from now on.
  void set_markers(std::vector<SceneMarker> markers) { markers_ = std::move(markers); }
  int frames() const { return frames_; }
  // The last captured frame: width() x height() RGB, rows top-down.
  const std::vector<unsigned char>& last_frame() const { return flipped_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OffscreenRenderer() = default;
  struct Gl;
  std::unique_ptr<Gl> gl_;
  std::string folder_;
  int width_ = 0, height_ = 0;
  int frames_ = 0;
  std::vector<unsigned char> rgb_, flipped_;
  std::vector<SceneMarker> markers_;
};

}  // namespace carrot
