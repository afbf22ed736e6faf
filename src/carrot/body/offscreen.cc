#include "carrot/body/offscreen.h"

#include <GL/osmesa.h>
#include <lodepng.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <utility>

namespace carrot {

struct OffscreenRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's colour buffer (RGBA)
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext render;
  bool scene_made = false, render_made = false;

  ~Gl() {
    if (render_made) mjr_freeContext(&render);
    if (scene_made) mjv_freeScene(&scene);
    if (context != nullptr) OSMesaDestroyContext(context);
  }
};

StatusOr<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::Create(const mjModel* model, const std::string& folder,
                                                                         int width, int height) {
  std::unique_ptr<OffscreenRenderer> renderer(new OffscreenRenderer());
  renderer->gl_ = std::make_unique<Gl>();
  Gl& gl = *renderer->gl_;
  width = std::min(width, model->vis.global.offwidth);
  height = std::min(height, model->vis.global.offheight);
  renderer->width_ = width;
  renderer->height_ = height;
  renderer->folder_ = folder;
  if (!folder.empty()) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) return Status::Error(folder + ": cannot create the frame folder: " + error.message());
  }

  gl.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (gl.context == nullptr) return Status::Error("offscreen rendering: OSMesaCreateContextExt failed");
  gl.buffer.resize(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(gl.context, gl.buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    return Status::Error("offscreen rendering: OSMesaMakeCurrent failed");
  }
  mjv_defaultScene(&gl.scene);
  mjv_makeScene(model, &gl.scene, 2000);
  gl.scene_made = true;
  mjv_defaultOption(&gl.option);
  mjv_defaultCamera(&gl.camera);
  gl.camera.type = mjCAMERA_TRACKING;
  gl.camera.distance = 6.0;
  gl.camera.elevation = -30.0;
  gl.camera.azimuth = 135.0;
  mjr_defaultContext(&gl.render);
  mjr_makeContext(model, &gl.render, mjFONTSCALE_100);
  gl.render_made = true;
  if (gl.render.offWidth <= 0) return Status::Error("offscreen rendering: MuJoCo made no offscreen buffer");
  mjr_setBuffer(mjFB_OFFSCREEN, &gl.render);
  if (gl.render.currentBuffer != mjFB_OFFSCREEN) return Status::Error("offscreen rendering: no offscreen framebuffer");
  renderer->rgb_.resize(static_cast<size_t>(width) * height * 3);
  renderer->flipped_.resize(renderer->rgb_.size());
  return renderer;
}

OffscreenRenderer::~OffscreenRenderer() = default;

Status OffscreenRenderer::Capture(const mjModel* model, mjData* data, int track_body,
                                  const std::vector<SceneMarker>& extra) {
  Gl& gl = *gl_;
  // Several renderers may live in one process (one per env): draw into this one's buffer.
  if (!OSMesaMakeCurrent(gl.context, gl.buffer.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    return Status::Error("offscreen rendering: OSMesaMakeCurrent failed");
  }
  gl.camera.trackbodyid = track_body;
  const mjrRect viewport = {0, 0, width_, height_};
  mjv_updateScene(model, data, &gl.option, nullptr, &gl.camera, mjCAT_ALL, &gl.scene);
  for (const std::vector<SceneMarker>* list : {&std::as_const(markers_), &extra}) {
    for (const SceneMarker& marker : *list) {
      if (gl.scene.ngeom >= gl.scene.maxgeom) break;
      const double c = std::cos(marker.yaw), s = std::sin(marker.yaw);
      const mjtNum rotation[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
      mjvGeom* geom = gl.scene.geoms + gl.scene.ngeom++;
      mjv_initGeom(geom, marker.type, marker.size.data(), marker.position.data(), rotation, marker.rgba.data());
      geom->category = mjCAT_DECOR;
    }
  }
  mjr_render(viewport, &gl.scene, &gl.render);
  mjr_readPixels(rgb_.data(), nullptr, viewport, &gl.render);
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {  // GL rows run bottom-up
    std::memcpy(flipped_.data() + row * y, rgb_.data() + row * (height_ - 1 - y), row);
  }
  if (folder_.empty()) {  // frames kept in memory only (last_frame)
    ++frames_;
    return Status::Ok();
  }
  char name[32];
  std::snprintf(name, sizeof(name), "frame-%05d.png", frames_);
  const std::string path = (std::filesystem::path(folder_) / name).string();
  const unsigned code = lodepng_encode24_file(path.c_str(), flipped_.data(), width_, height_);
  if (code != 0) return Status::Error(path + ": " + lodepng_error_text(code));
  ++frames_;
  return Status::Ok();
}

}  // namespace carrot
