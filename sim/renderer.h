// Off-screen RGB-D rendering through OSMesa (software GL, no display, no GPU).
// One Renderer owns one OSMesa context; it is current on the calling thread.
#pragma once

#include <memory>

#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::sim {

class Renderer {
 public:
  // Creates the GL context and MuJoCo's rendering context for world's model. Throws SimError.
  explicit Renderer(const World& world);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders camera_id (a fixed camera of the model) from the state's current kinematics
  // (call RefreshKinematics after stepping). RGB uint8 and metric depth along the optical
  // axis (m), row 0 at the top; depth 0 where nothing was hit within the far plane.
  io::RgbdFrame Render(const SimState& state, int camera_id, const char* camera_name);
  // The same into an existing frame, reusing its buffers (no allocation after the first).
  void RenderInto(const SimState& state, int camera_id, const char* camera_name, io::RgbdFrame* frame);

  // Raw access for the benchmark: mjr_render + mjr_readPixels only, bottom-up rows.
  void RenderRaw(const SimState& state, int camera_id, unsigned char* rgb, float* depth);

 private:
  struct Impl;
  const World& world_;
  std::unique_ptr<Impl> impl_;
};

// Depth-buffer value (OpenGL, non-reversed, MuJoCo 2.2.2) → distance along the optical axis.
double DepthBufferToMetres(double d, double znear_m, double zfar_m);

}  // namespace irl::sim
