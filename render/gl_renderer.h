#pragma once
// DrawList + Camera -> Image with OSMesa (GL 3.3 core, GLSL 330), 4x MSAA through a multisampled
// framebuffer blitted onto the OSMesa buffer (TOOLCHAIN.md: OSMesa has no sample setting).
// One GlRenderer per thread; it may move between threads but is used by one at a time.
// Without OSMesa (SEATSIM_HAVE_OSMESA undefined) create() returns nullptr and says why.
#include <memory>
#include <string>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/image.h"

namespace render {

// True when this build can draw frames (OSMesa found at configure time).
bool gl_compiled_in();

class GlRenderer {
 public:
  // samples: 0 or 1 for none, else 2 or 4. nullptr, with `why_not` set, when GL is unavailable.
  static std::unique_ptr<GlRenderer> create(int samples, std::string* why_not);

  // Draws a frame of every kind of primitive at width x height, so that what llvmpipe does once
  // (compiling the shader variants: about 60 ms; and the first frame of a size: 20 ms at
  // 80 x 60, 60-90 ms at 800 x 600) is done now, not in the first real frame. A caller may do it
  // while it does something else (seatsim render: while it reads the recording).
  void prepare(int width, int height);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // (draw list, camera) -> camera.width x camera.height image, rows top-down, alpha 255.
  // Grid lines first, then solids (back faces culled), two-sided opaque triangles, then
  // translucent ones blended without depth writes.
  // Throws std::runtime_error on a GL failure.
  Image draw(const DrawList& list, const Camera& camera, Rgba background);

  std::string renderer_name() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  struct Impl;
  explicit GlRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
