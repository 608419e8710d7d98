#include "render/gl_renderer.h"

#include <stdexcept>

#ifdef SEATSIM_HAVE_OSMESA
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#endif

namespace render {

#ifndef SEATSIM_HAVE_OSMESA

bool gl_compiled_in() { return false; }

struct GlRenderer::Impl {};

std::unique_ptr<GlRenderer> GlRenderer::create(int, std::string* why_not) {
  if (why_not) *why_not = "seatsim was built without OSMesa (libosmesa6-dev not found at configure time)";
  return nullptr;
}

Image GlRenderer::draw(const DrawList&, const Camera&, Rgba, const StaticLayer*) {
  throw std::runtime_error("GlRenderer::draw: built without OSMesa");
}

std::string GlRenderer::renderer_name() const { return "none"; }

void GlRenderer::prepare(int, int) {}

#else

bool gl_compiled_in() { return true; }

namespace {

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_view_projection;
out vec3 v_normal;
out vec4 v_colour;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_normal = a_normal;
  v_colour = a_colour;
}
)";

// Two-sided Blinn-Phong with a key light from the camera's upper left and a fill from its right,
// both fixed to the camera so every view is lit alike.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_normal;
in vec4 v_colour;
uniform vec3 u_to_eye;
uniform vec3 u_key;
uniform vec3 u_fill;
uniform int u_lit;
out vec4 frag_colour;
void main() {
  if (u_lit == 0) { frag_colour = v_colour; return; }
  vec3 n = normalize(v_normal);
  if (dot(n, u_to_eye) < 0.0) n = -n;
  float diffuse = 0.62 * max(dot(n, u_key), 0.0) + 0.22 * max(dot(n, u_fill), 0.0);
  float specular = 0.22 * pow(max(dot(n, normalize(u_key + u_to_eye)), 0.0), 32.0);
  vec3 c = v_colour.rgb * (0.30 + diffuse) + vec3(specular);
  frag_colour = vec4(min(c, vec3(1.0)), v_colour.a);
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GlRenderer: shader compile failed: ") + log);
  }
  return s;
}

// One line and one triangle of each batch, drawn by prepare() so that llvmpipe compiles the
// shader variants of every state a frame uses.
DrawList warm_up_list() {
  DrawList list;
  const Eigen::Vector3d a(-2, 0, -2), b(2, 0, -2), c(-2, 0, 2), d(2, 0, 2);  // covers the view: whole tiles too
  const Eigen::Vector3d corners[4] = {a, b, d, c}, reversed[4] = {a, c, d, b};  // one of them faces the camera
  add_quad(list.solid, corners, Rgba{200, 0, 0, 255});
  add_quad(list.solid, reversed, Rgba{200, 0, 0, 255});
  add_quad(list.opaque, corners, Rgba{0, 200, 0, 255});
  add_quad(list.translucent, corners, Rgba{0, 0, 200, 100});
  add_line(list.lines, a, d, Rgba{90, 90, 90, 255});
  return list;
}

Camera warm_up_camera() {
  Camera camera;
  camera.eye = Eigen::Vector3d(0.3, 3, 0.2);
  camera.target = Eigen::Vector3d(0.3, 0, 0.2);
  return camera;
}

Eigen::Matrix4f view_projection(const Camera& camera) {
  return (camera.projection_matrix() * camera.view_matrix()).cast<float>();
}

// A rectangle of the framebuffer in GL window coordinates (x right, y up from the bottom row),
// [x0, x1) x [y0, y1); empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// Margin round the projected vertices' box, px: a 1 px line reaches half a pixel beyond its end
// points across its length, and a sample is never outside its primitive, so 2 px leave room for
// the float rounding of the projection too.
constexpr double kRectMarginPx = 2.0;

// Grows `box` (min x, min y, max x, max y in window coordinates) by the vertices as `vp` projects
// them; false when one is at or behind the eye plane (its projection is unbounded).
bool extend_box(const Vertex* v, size_t n, const Eigen::Matrix4d& vp, double w, double h, double (&box)[4]) {
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector4d clip = vp * Eigen::Vector4d(v[i].p[0], v[i].p[1], v[i].p[2], 1.0);
    if (!(clip.w() > 1e-9)) return false;
    const double x = (clip.x() / clip.w() + 1.0) * 0.5 * w, y = (clip.y() / clip.w() + 1.0) * 0.5 * h;
    box[0] = std::min(box[0], x), box[1] = std::min(box[1], y);
    box[2] = std::max(box[2], x), box[3] = std::max(box[3], y);
  }
  return true;
}

// The part of a w x h frame that the list's lines and triangles can touch: their vertices' box
// in window coordinates, widened by kRectMarginPx and clamped to the frame; the whole frame when
// a vertex is at or behind the eye plane. A primitive lies inside the hull of its projected
// vertices (also after clipping at the near and far planes when all are in front of the eye).
PixelRect touched_rect(const DrawList& list, const Eigen::Matrix4f& vp_f, int w, int h) {
  const Eigen::Matrix4d vp = vp_f.cast<double>();
  double box[4] = {HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  const bool bounded = extend_box(list.lines.data(), list.lines.size(), vp, w, h, box) &&
                       extend_box(list.solid.vertices.data(), list.solid.vertices.size(), vp, w, h, box) &&
                       extend_box(list.opaque.vertices.data(), list.opaque.vertices.size(), vp, w, h, box) &&
                       extend_box(list.translucent.vertices.data(), list.translucent.vertices.size(), vp, w, h, box);
  if (!bounded) return {0, 0, w, h};
  if (box[0] > box[2]) return {};  // nothing to draw
  auto clamp = [](double v, int hi) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi))); };
  return {clamp(std::floor(box[0] - kRectMarginPx), w), clamp(std::floor(box[1] - kRectMarginPx), h),
          clamp(std::ceil(box[2] + kRectMarginPx), w), clamp(std::ceil(box[3] + kRectMarginPx), h)};
}

}  // namespace

struct GlRenderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer;   // OSMesa's colour buffer when frames are read back (make_current)
  std::vector<uint8_t> scratch;  // rows read back, bottom-up
  int width = 0, height = 0;
  int samples = 4;
  GLuint program = 0, vao = 0, vbo = 0, ebo = 0;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0;
  // The static layer as drawn (multisampled colour and depth, like fbo), and a one-sample target
  // that frames are resolved into and read back from (the layer too, into layer_image).
  // `layer_*` say what it holds; layer_valid is false until drawn at this size.
  GLuint layer_fbo = 0, layer_colour_rb = 0, layer_depth_rb = 0;
  GLuint resolved_fbo = 0, resolved_rb = 0;
  bool layer_valid = false;
  std::vector<Vertex> layer_lines;
  Image layer_image;  // the layer resolved, as a frame: rows top-down, alpha 255
  Eigen::Matrix4f layer_view_projection = Eigen::Matrix4f::Zero();
  Rgba layer_background{};
  GLint u_view_projection = -1, u_to_eye = -1, u_key = -1, u_fill = -1, u_lit = -1;

  ~Impl() {
    if (!context) return;
    if (!buffer.empty()) OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kOwnBufferSize, kOwnBufferSize);
    for (GLuint f : {fbo, layer_fbo, resolved_fbo})
      if (f) glDeleteFramebuffers(1, &f);
    for (GLuint r : {colour_rb, depth_rb, layer_colour_rb, layer_depth_rb, resolved_rb})
      if (r) glDeleteRenderbuffers(1, &r);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ebo) glDeleteBuffers(1, &ebo);
    if (vao) glDeleteVertexArrays(1, &vao);
    if (program) glDeleteProgram(program);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
  }

  // Current on this thread for frames of w x h (the framebuffers' size), OSMesa's colour buffer
  // being `target` (w x h RGBA) or, without one, a kOwnBufferSize² one of ours: frames read back
  // with glReadPixels need no OSMesa buffer of their size (it would be copied out whole on every
  // glFinish).
  static constexpr int kOwnBufferSize = 16;
  void make_current(int w, int h, uint8_t* target = nullptr) {
    if (buffer.empty()) buffer.assign(kOwnBufferSize * kOwnBufferSize * 4, 0);
    const bool own = target == nullptr;
    if (!OSMesaMakeCurrent(context, own ? buffer.data() : target, GL_UNSIGNED_BYTE, own ? kOwnBufferSize : w,
                           own ? kOwnBufferSize : h))
      throw std::runtime_error("GlRenderer: OSMesaMakeCurrent failed");
    if (w == width && h == height) return;
    width = w, height = h;
    if (samples > 1) make_multisampled_target();
  }

  // Rows [r.y0, r.y1) x columns [r.x0, r.x1) of the bound read framebuffer into `image` (rows
  // top-down: GL's row y is the image's row height - 1 - y), alpha 255.
  void read_rect(const PixelRect& r, Image& image) {
    const int rw = r.x1 - r.x0, rh = r.y1 - r.y0;
    scratch.resize(static_cast<size_t>(rw) * rh * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(r.x0, r.y0, rw, rh, GL_RGBA, GL_UNSIGNED_BYTE, scratch.data());
    const size_t row_bytes = static_cast<size_t>(rw) * 4;
    for (int y = 0; y < rh; ++y) {
      uint8_t* dst = &image.rgba[(static_cast<size_t>(image.height - 1 - (r.y0 + y)) * image.width + r.x0) * 4];
      std::memcpy(dst, &scratch[y * row_bytes], row_bytes);
      for (size_t i = 3; i < row_bytes; i += 4) dst[i] = 255;
    }
  }

  // Leaves no thread holding the context: it may be made current on another thread next.
  static void release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

  void make_multisampled_target() {
    attach(fbo, colour_rb, &depth_rb, samples);
    if (layer_fbo) attach_layer();
    layer_valid = false;
  }

  // (Re)allocates framebuffer `f` at width x height with `samples_` (0: one): colour renderbuffer
  // `c`, and depth renderbuffer `*d` unless d is null (the resolved layer needs no depth).
  void attach(GLuint& f, GLuint& c, GLuint* d, int samples_) {
    if (!f) {
      glGenFramebuffers(1, &f);
      glGenRenderbuffers(1, &c);
      if (d) glGenRenderbuffers(1, d);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, c);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c);
    if (d) {
      glBindRenderbuffer(GL_RENDERBUFFER, *d);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, *d);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("GlRenderer: framebuffer incomplete");
  }

  void attach_layer() {
    attach(layer_fbo, layer_colour_rb, &layer_depth_rb, samples);
    attach(resolved_fbo, resolved_rb, nullptr, 0);
  }

  // Starts drawing a frame into the bound framebuffer: the program, its vertex array and the
  // camera's uniforms (the view-projection `vp` and the lights fixed to the camera).
  void use_camera(const Camera& camera, const Eigen::Matrix4f& vp) {
    glUseProgram(program);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glUniformMatrix4fv(u_view_projection, 1, GL_FALSE, vp.data());  // Eigen is column-major, as GL
    const Eigen::Vector3d to_eye = -camera.forward(), up = camera.image_up(), right = camera.right();
    const Eigen::Vector3f key = (0.75 * to_eye + 0.55 * up - 0.35 * right).normalized().cast<float>();
    const Eigen::Vector3f fill = (0.8 * to_eye + 0.6 * right - 0.2 * up).normalized().cast<float>();
    const Eigen::Vector3f eye = to_eye.cast<float>();
    glUniform3fv(u_to_eye, 1, eye.data());
    glUniform3fv(u_key, 1, key.data());
    glUniform3fv(u_fill, 1, fill.data());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);  // ribbons and surfaces are seen from both sides
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
  }

  void clear(Rgba background) {
    glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // Lines unlit, solids with back faces culled, two-sided opaque triangles, then translucent
  // ones blended without depth writes; leaves blending off and depth writes on.
  void draw_batches(const DrawList& list) {
    glUniform1i(u_lit, 0);
    draw_lines(list.lines);
    glUniform1i(u_lit, 1);
    glEnable(GL_CULL_FACE);  // closed and wound counter-clockwise from outside (draw_list.h)
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    draw_triangles(list.solid);
    glDisable(GL_CULL_FACE);
    draw_triangles(list.opaque);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    draw_triangles(list.translucent);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  static void blit(GLuint from, GLuint to, const PixelRect& r, GLbitfield what) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, what, GL_NEAREST);
  }

  bool layer_holds(const StaticLayer& layer, const Eigen::Matrix4f& vp, Rgba background) const {
    return layer_valid && layer_lines.size() == layer.lines.size() &&
           // An empty vector's data() may be null, which memcmp must not get even for 0 bytes.
           (layer.lines.empty() ||
            std::memcmp(layer_lines.data(), layer.lines.data(), layer.lines.size() * sizeof(Vertex)) == 0) &&
           layer_view_projection == vp && std::memcmp(&layer_background, &background, sizeof background) == 0;
  }

  // The static layer drawn into layer_fbo and resolved into resolved_fbo, unless they hold it.
  void ensure_layer(const StaticLayer& layer, Rgba background) {
    const Eigen::Matrix4f vp = view_projection(layer.camera_F);
    if (layer_holds(layer, vp, background)) return;
    if (!layer_fbo) attach_layer();
    glBindFramebuffer(GL_FRAMEBUFFER, layer_fbo);
    clear(background);
    use_camera(layer.camera_F, vp);
    glUniform1i(u_lit, 0);
    draw_lines(layer.lines);
    const PixelRect whole{0, 0, width, height};
    blit(layer_fbo, resolved_fbo, whole, GL_COLOR_BUFFER_BIT);
    layer_image = Image(width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo);
    read_rect(whole, layer_image);
    layer_lines = layer.lines;
    layer_view_projection = vp;
    layer_background = background;
    layer_valid = true;
  }

  void build_pipeline() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("GlRenderer: shader link failed");
    u_view_projection = glGetUniformLocation(program, "u_view_projection");
    u_to_eye = glGetUniformLocation(program, "u_to_eye");
    u_key = glGetUniformLocation(program, "u_key");
    u_fill = glGetUniformLocation(program, "u_fill");
    u_lit = glGetUniformLocation(program, "u_lit");
    glGenVertexArrays(1, &vao);  // the core profile draws nothing without a VAO
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ebo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, p)));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, n)));
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, rgba)));
  }

  void draw_triangles(const TriangleBatch& batch) {
    if (batch.indices.empty()) return;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(batch.vertices.size() * sizeof(Vertex)), batch.vertices.data(),
                 GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(batch.indices.size() * sizeof(uint32_t)),
                 batch.indices.data(), GL_STREAM_DRAW);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(batch.indices.size()), GL_UNSIGNED_INT, nullptr);
  }

  void draw_lines(const std::vector<Vertex>& lines) {
    if (lines.empty()) return;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(Vertex)), lines.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
  }
};

std::unique_ptr<GlRenderer> GlRenderer::create(int samples, std::string* why_not) {
  if (samples != 0 && samples != 1 && samples != 2 && samples != 4)
    throw std::invalid_argument("GlRenderer: samples must be 0, 1, 2 or 4, got " + std::to_string(samples));
  const int attribs[] = {OSMESA_FORMAT,  OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  auto impl = std::make_unique<Impl>();
  impl->samples = samples;
  impl->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl->context) {
    if (why_not) *why_not = "OSMesaCreateContextAttribs failed to create a GL 3.3 core context";
    return nullptr;
  }
  impl->make_current(16, 16);
  const GLubyte* version = glGetString(GL_VERSION);
  if (!version) {  // TOOLCHAIN.md: libGL linked before libOSMesa gives NULL here
    if (why_not) *why_not = "GL context has no GL_VERSION (is libGL linked before libOSMesa?)";
    return nullptr;
  }
  impl->build_pipeline();
  Impl::release();
  return std::unique_ptr<GlRenderer>(new GlRenderer(std::move(impl)));
}

void GlRenderer::prepare(int width, int height) {
  Camera camera = warm_up_camera();
  camera.width = width;
  camera.height = height;
  draw(warm_up_list(), camera, Rgba{});
  // The static-layer path too: its copies and the resolve of a part of the frame.
  StaticLayer layer;
  layer.camera_F = camera;
  add_line(layer.lines, Eigen::Vector3d(-2, 0, 2), Eigen::Vector3d(2, 0, -2), Rgba{90, 90, 90, 255});
  draw(warm_up_list(), camera, Rgba{}, &layer);
}

std::string GlRenderer::renderer_name() const {
  impl_->make_current(impl_->width, impl_->height);
  const GLubyte* s = glGetString(GL_RENDERER);
  std::string name = s ? reinterpret_cast<const char*>(s) : "unknown";
  Impl::release();
  return name;
}

Image GlRenderer::draw(const DrawList& list, const Camera& camera, Rgba background, const StaticLayer* fixed) {
  Impl& g = *impl_;
  const int w = camera.width, h = camera.height;
  if (fixed && (fixed->camera_F.width != w || fixed->camera_F.height != h))
    throw std::invalid_argument("GlRenderer::draw: the static layer is of another size than the frame");
  const Eigen::Matrix4f vp = view_projection(camera);
  const PixelRect frame{0, 0, w, h};
  Image image;

  if (g.samples > 1 && fixed) {
    // The frame starts as the layer's resolved pixels; only the rectangle the list can touch is
    // copied from the multisampled layer, drawn, resolved and read back (the resolve is per
    // pixel, so a part of it gives the pixels of the whole).
    g.make_current(w, h);
    glViewport(0, 0, w, h);
    g.ensure_layer(*fixed, background);
    image = g.layer_image;
    const PixelRect touched = touched_rect(list, vp, w, h);
    if (!touched.empty()) {
      Impl::blit(g.layer_fbo, g.fbo, touched, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
      g.use_camera(camera, vp);
      glEnable(GL_SCISSOR_TEST);  // nothing is drawn outside (the rectangle is conservative)
      glScissor(touched.x0, touched.y0, touched.x1 - touched.x0, touched.y1 - touched.y0);
      g.draw_batches(list);
      glDisable(GL_SCISSOR_TEST);
      Impl::blit(g.fbo, g.resolved_fbo, touched, GL_COLOR_BUFFER_BIT);
      glBindFramebuffer(GL_READ_FRAMEBUFFER, g.resolved_fbo);
      g.read_rect(touched, image);
    }
  } else {
    // OSMesa copies the finished frame into the image itself, row 0 at the top (OSMESA_Y_UP =
    // 0): no buffer of our own to copy and flip.
    image = Image(w, h);
    g.make_current(w, h, image.rgba.data());
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glViewport(0, 0, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, g.samples > 1 ? g.fbo : 0);
    g.clear(background);
    if (fixed) {  // no multisampling: the layer's lines drawn first, with its own camera
      g.use_camera(fixed->camera_F, view_projection(fixed->camera_F));
      glUniform1i(g.u_lit, 0);
      g.draw_lines(fixed->lines);
    }
    g.use_camera(camera, vp);
    g.draw_batches(list);
    if (g.samples > 1) Impl::blit(g.fbo, 0, frame, GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glFinish();
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  }
  const GLenum err = glGetError();
  Impl::release();
  if (err != GL_NO_ERROR) throw std::runtime_error("GlRenderer::draw: GL error " + std::to_string(err));
  return image;
}

#endif

GlRenderer::GlRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlRenderer::~GlRenderer() = default;

}  // namespace render
