#include "render/gl_renderer.h"

#include <stdexcept>

#ifdef SEATSIM_HAVE_OSMESA
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <cstddef>
#endif

namespace render {

#ifndef SEATSIM_HAVE_OSMESA

bool gl_compiled_in() { return false; }

struct GlRenderer::Impl {};

std::unique_ptr<GlRenderer> GlRenderer::create(int, std::string* why_not) {
  if (why_not) *why_not = "seatsim was built without OSMesa (libosmesa6-dev not found at configure time)";
  return nullptr;
}

Image GlRenderer::draw(const DrawList&, const Camera&, Rgba) {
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

}  // namespace

struct GlRenderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer;  // an OSMesa colour buffer for when no frame is drawn (create, renderer_name)
  int width = 0, height = 0;
  int samples = 4;
  GLuint program = 0, vao = 0, vbo = 0, ebo = 0;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0;
  GLint u_view_projection = -1, u_to_eye = -1, u_key = -1, u_fill = -1, u_lit = -1;

  ~Impl() {
    if (!context) return;
    if (width > 0) OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height);
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (colour_rb) glDeleteRenderbuffers(1, &colour_rb);
    if (depth_rb) glDeleteRenderbuffers(1, &depth_rb);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ebo) glDeleteBuffers(1, &ebo);
    if (vao) glDeleteVertexArrays(1, &vao);
    if (program) glDeleteProgram(program);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
  }

  // Current on this thread, drawing into `target` (w x h RGBA) or, without one, into `buffer`.
  void make_current(int w, int h, uint8_t* target = nullptr) {
    const bool resized = w != width || h != height;
    if (resized) buffer.assign(static_cast<size_t>(w) * h * 4, 0);
    if (!OSMesaMakeCurrent(context, target ? target : buffer.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("GlRenderer: OSMesaMakeCurrent failed");
    width = w, height = h;
    if (resized && samples > 1) make_multisampled_target();
  }

  // Leaves no thread holding the context: it may be made current on another thread next.
  static void release() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

  void make_multisampled_target() {
    if (!fbo) {
      glGenFramebuffers(1, &fbo);
      glGenRenderbuffers(1, &colour_rb);
      glGenRenderbuffers(1, &depth_rb);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("GlRenderer: multisampled framebuffer incomplete");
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
}

std::string GlRenderer::renderer_name() const {
  impl_->make_current(impl_->width, impl_->height);
  const GLubyte* s = glGetString(GL_RENDERER);
  std::string name = s ? reinterpret_cast<const char*>(s) : "unknown";
  Impl::release();
  return name;
}

Image GlRenderer::draw(const DrawList& list, const Camera& camera, Rgba background) {
  Impl& g = *impl_;
  const int w = camera.width, h = camera.height;
  // OSMesa copies the finished frame into the image itself, row 0 at the top (OSMESA_Y_UP = 0):
  // no buffer of our own to copy and flip.
  Image image(w, h);
  g.make_current(w, h, image.rgba.data());
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, g.samples > 1 ? g.fbo : 0);
  glViewport(0, 0, w, h);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);  // ribbons and surfaces are seen from both sides

  glUseProgram(g.program);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  const Eigen::Matrix4f view_projection = (camera.projection_matrix() * camera.view_matrix()).cast<float>();
  glUniformMatrix4fv(g.u_view_projection, 1, GL_FALSE, view_projection.data());  // Eigen is column-major, as GL
  const Eigen::Vector3d to_eye = -camera.forward(), up = camera.image_up(), right = camera.right();
  const Eigen::Vector3f key = (0.75 * to_eye + 0.55 * up - 0.35 * right).normalized().cast<float>();
  const Eigen::Vector3f fill = (0.8 * to_eye + 0.6 * right - 0.2 * up).normalized().cast<float>();
  const Eigen::Vector3f eye = to_eye.cast<float>();
  glUniform3fv(g.u_to_eye, 1, eye.data());
  glUniform3fv(g.u_key, 1, key.data());
  glUniform3fv(g.u_fill, 1, fill.data());

  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glUniform1i(g.u_lit, 0);
  g.draw_lines(list.lines);
  glUniform1i(g.u_lit, 1);
  glEnable(GL_CULL_FACE);  // closed and wound counter-clockwise from outside (draw_list.h)
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  g.draw_triangles(list.solid);
  glDisable(GL_CULL_FACE);
  g.draw_triangles(list.opaque);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  g.draw_triangles(list.translucent);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  if (g.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  const GLenum err = glGetError();
  Impl::release();
  if (err != GL_NO_ERROR) throw std::runtime_error("GlRenderer::draw: GL error " + std::to_string(err));

  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

#endif

GlRenderer::GlRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlRenderer::~GlRenderer() = default;

}  // namespace render
