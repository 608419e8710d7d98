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

// What a view shows that stays put in its image for all of its frames: the grid, fixed in the
// camera's frame F (W for a ground-fixed camera, S for a sled-riding one), with the camera in F.
// GlRenderer::draw renders it once into a multisampled layer and starts each frame of the view
// from a copy of it instead of clearing and redrawing it (docs/rendering.md, "Static layer").
struct StaticLayer {
  std::vector<Vertex> lines;  // pairs of vertices, in F
  Camera camera_F;            // the view's camera in F (its size is the frame's)
};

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
  // With `fixed` (and MSAA): the frame starts from the static layer (drawn first, as if its lines
  // led list.lines), rendered once and kept while the next frames bring the same layer, size and
  // background; only the rectangle the list's geometry can touch is copied, drawn and resolved,
  // the rest of the image is the layer's resolved pixels. The same pixels as draw() of the layer's
  // lines followed by the list, where both are drawn with one camera (ground-fixed views).
  // Throws std::runtime_error on a GL failure.
  Image draw(const DrawList& list, const Camera& camera, Rgba background, const StaticLayer* fixed = nullptr);

  std::string renderer_name() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  struct Impl;
  explicit GlRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
