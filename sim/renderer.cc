#include "sim/renderer.h"

#include <GL/osmesa.h>

#include <cstring>
#include <string>
#include <vector>

#include "sim/sim_error.h"

namespace irl::sim {

struct Renderer::Impl {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;  // OSMesa's default framebuffer (unused: we draw off-screen)
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  mjrRect viewport{0, 0, 0, 0};
  std::vector<unsigned char> rgb;  // bottom-up, as glReadPixels returns it
  std::vector<float> depth;
  double znear = 0.0, zfar = 0.0;
};

double DepthBufferToMetres(double d, double znear_m, double zfar_m) {
  return znear_m * zfar_m / (zfar_m - d * (zfar_m - znear_m));
}

Renderer::Renderer(const World& world) : world_(world), impl_(std::make_unique<Impl>()) {
  const mjModel* m = world.model();
  const int w = world.image_width(), h = world.image_height();
  impl_->gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!impl_->gl) throw SimError("OSMesa: cannot create a GL context");
  impl_->gl_buffer.assign(static_cast<std::size_t>(w) * h * 4, 0);
  if (!OSMesaMakeCurrent(impl_->gl, impl_->gl_buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
    OSMesaDestroyContext(impl_->gl);
    throw SimError("OSMesa: cannot make the GL context current");
  }
  mjv_defaultScene(&impl_->scene);
  mjr_defaultContext(&impl_->context);
  mjv_defaultOption(&impl_->option);
  mjv_defaultCamera(&impl_->camera);
  // Only what a camera would see: no tendons, sites, contact markers or lights drawn.
  impl_->option.flags[mjVIS_TENDON] = 0;
  impl_->option.flags[mjVIS_LIGHT] = 0;
  impl_->option.flags[mjVIS_CAMERA] = 0;
  impl_->option.flags[mjVIS_CONTACTPOINT] = 0;
  impl_->option.flags[mjVIS_CONTACTFORCE] = 0;
  impl_->option.geomgroup[4] = 0;  // markers (flange, tcp sites are group 4)
  impl_->option.sitegroup[4] = 0;
  mjv_makeScene(m, &impl_->scene, 2000);
  mjr_makeContext(m, &impl_->context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    throw SimError("OSMesa: MuJoCo's off-screen buffer is not available");
  }
  impl_->viewport = mjrRect{0, 0, w, h};
  const mjrRect max = mjr_maxViewport(&impl_->context);
  if (max.width < w || max.height < h) throw SimError("off-screen buffer smaller than the image");
  impl_->rgb.resize(static_cast<std::size_t>(w) * h * 3);
  impl_->depth.resize(static_cast<std::size_t>(w) * h);
  impl_->znear = m->vis.map.znear * m->stat.extent;
  impl_->zfar = m->vis.map.zfar * m->stat.extent;
}

Renderer::~Renderer() {
  mjr_freeContext(&impl_->context);
  mjv_freeScene(&impl_->scene);
  if (impl_->gl) OSMesaDestroyContext(impl_->gl);
}

void Renderer::RenderRaw(const SimState& state, int camera_id, unsigned char* rgb, float* depth) {
  const mjModel* m = world_.model();
  impl_->camera.type = mjCAMERA_FIXED;
  impl_->camera.fixedcamid = camera_id;
  // mjv_updateScene takes a non-const mjData but only reads positions from it.
  mjv_updateScene(m, const_cast<mjData*>(state.data()), &impl_->option, nullptr, &impl_->camera,
                  mjCAT_ALL, &impl_->scene);
  mjr_render(impl_->viewport, &impl_->scene, &impl_->context);
  mjr_readPixels(rgb, depth, impl_->viewport, &impl_->context);
}

io::RgbdFrame Renderer::Render(const SimState& state, int camera_id, const char* camera_name) {
  io::RgbdFrame f;
  RenderInto(state, camera_id, camera_name, &f);
  return f;
}

void Renderer::RenderInto(const SimState& state, int camera_id, const char* camera_name,
                          io::RgbdFrame* frame) {
  RenderRaw(state, camera_id, impl_->rgb.data(), impl_->depth.data());
  const int w = world_.image_width(), h = world_.image_height();
  io::RgbdFrame& f = *frame;
  f.camera = camera_name;
  f.intrinsics = world_.CameraIntrinsics(camera_id);
  f.rgb.resize(impl_->rgb.size());
  f.depth.resize(impl_->depth.size());
  // z = zn zf / (zf - d (zf - zn)), in float: its 24-bit mantissa is ~0.1 um at 1 m.
  const float a = static_cast<float>(impl_->znear * impl_->zfar);
  const float b = static_cast<float>(impl_->zfar);
  const float c = static_cast<float>(impl_->zfar - impl_->znear);
  const std::size_t row_rgb = static_cast<std::size_t>(w) * 3;
  for (int r = 0; r < h; ++r) {
    const int src = h - 1 - r;  // glReadPixels: row 0 is the bottom row
    std::memcpy(&f.rgb[r * row_rgb], &impl_->rgb[src * row_rgb], row_rgb);
    const float* __restrict din = &impl_->depth[static_cast<std::size_t>(src) * w];
    float* __restrict dout = &f.depth[static_cast<std::size_t>(r) * w];
    for (int col = 0; col < w; ++col) {
      const float d = din[col];
      // Branch-free (a select would be control flow under -ftrapping-math and keep the loop
      // scalar): d is in [0, 1], so z is finite, and d = 1 (nothing hit) maps to 0.
      dout[col] = (a / (b - d * c)) * static_cast<float>(d < 1.0f);
    }
  }
}

}  // namespace irl::sim
