// The second half of a large frame: a shared context on a helper thread, and
// the merge by depth (render/second_half.hpp).
#include "render/second_half.hpp"

#include <algorithm>
#include <exception>
#include <system_error>

#include "gl/framebuffer.hpp"
#include "gl/gl.hpp"
#include "gl/handles.hpp"
#include "render/gpu_mesh.hpp"

namespace pv {
namespace {

// Measured whole-process, alternating with one context (README "Speed"): at
// 4M and 6M triangles the helper's start and the two contexts' competition for
// two cores took what it saved; at 10M it saved 4-25%.
std::size_t g_min_triangles = 8'000'000;
// What the helper's start costs in triangles drawn: the main context draws this many more than half.
constexpr std::size_t kStartTriangles = 262'144;

}  // namespace

std::size_t SecondHalf::min_triangles() { return g_min_triangles; }
void SecondHalf::set_min_triangles(std::size_t n) { g_min_triangles = n; }

std::size_t SecondHalf::split_point(std::size_t n, std::size_t chunk) {
  if (n < g_min_triangles || chunk == 0) return n;
  const std::size_t mine = std::min(n / 2 + kStartTriangles, n - n / 4);
  return std::min(n, (mine + chunk - 1) / chunk * chunk);
}

// The state of the main context's pass that decides which fragments land
// where: everything Renderer::set_state and choose_depth set, and the clear.
struct SecondHalf::State {
  GLint viewport[4] = {0, 0, 0, 0};
  bool clip_control = false;
  GLint clip_origin = GL_LOWER_LEFT, clip_depth = GL_NEGATIVE_ONE_TO_ONE;
  GLint depth_func = GL_LESS;
  bool cull = false;
  GLint cull_mode = GL_BACK, front_face = GL_CCW;
  GLfloat clear_colour[4] = {0, 0, 0, 0};
  GLfloat clear_depth = 1;
  GLint width = 0, height = 0;  // the target's
  DepthFormat depth_format = DepthFormat::Float32;
};

SecondHalf::~SecondHalf() {
  if (helper_.joinable()) helper_.join();
  context_.reset();
}

bool SecondHalf::start(const PulledDraw& d) {
  if (no_context_ || helper_.joinable() || d.count == 0) return false;
  State s;
  const gl::BoundDepth depth = gl::bound_depth();
  GLboolean masks[4] = {GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE};
  GLboolean depth_mask = GL_FALSE;
  glGetBooleanv(GL_COLOR_WRITEMASK, masks);
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
  glGetIntegerv(GL_DEPTH_FUNC, &s.depth_func);
  if (!depth.present || depth.framebuffer == 0 || depth.samples > 0 || !glIsEnabled(GL_DEPTH_TEST) ||
      (s.depth_func != GL_LESS && s.depth_func != GL_GREATER) || !depth_mask || glIsEnabled(GL_BLEND) ||
      glIsEnabled(GL_STENCIL_TEST) || glIsEnabled(GL_SCISSOR_TEST) || glIsEnabled(GL_POLYGON_OFFSET_FILL) ||
      !std::all_of(masks, masks + 4, [](GLboolean m) { return m == GL_TRUE; }))
    return false;
  glGetIntegerv(GL_VIEWPORT, s.viewport);
  // The target's size and kind: an RGBA8 renderbuffer, as the helper's is.
  GLint object = GL_NONE, colour = 0;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &object);
  if (object != GL_RENDERBUFFER) return false;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &colour);
  GLint bound = 0, format = 0;
  glGetIntegerv(GL_RENDERBUFFER_BINDING, &bound);
  glBindRenderbuffer(GL_RENDERBUFFER, GLuint(colour));
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &s.width);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_HEIGHT, &s.height);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &format);
  glBindRenderbuffer(GL_RENDERBUFFER, GLuint(bound));
  if (format != GL_RGBA8 || s.width <= 0 || s.height <= 0) return false;
  s.depth_format = depth.format;
  s.clip_control = gl::has_clip_control();
  if (s.clip_control) {
    glGetIntegerv(GL_CLIP_ORIGIN, &s.clip_origin);
    glGetIntegerv(GL_CLIP_DEPTH_MODE, &s.clip_depth);
  }
  s.cull = glIsEnabled(GL_CULL_FACE);
  glGetIntegerv(GL_CULL_FACE_MODE, &s.cull_mode);
  glGetIntegerv(GL_FRONT_FACE, &s.front_face);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, s.clear_colour);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &s.clear_depth);
  if (!context_) {
    try {
      context_ = main_.create_shared();
    } catch (const GlContextError&) {
      context_.reset();
    }
    if (!context_) {
      no_context_ = true;
      return false;
    }
  }
  greater_ = s.depth_func == GL_GREATER;
  failed_ = false;
  rgb8_.clear();
  depth_.clear();
  try {
    helper_ = std::thread([this, d, s] { draw(d, s); });
  } catch (const std::system_error&) {
    return false;  // no thread: the main context draws it all
  }
  return true;
}

void SecondHalf::draw(const PulledDraw& d, const State& s) {
  try {
    context_->make_current();
    {
      gl::OffscreenFramebuffer fb(s.width, s.height, 0, false, s.depth_format);
      fb.bind_for_drawing();
      glViewport(s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]);
      if (s.clip_control) glClipControl(GLenum(s.clip_origin), GLenum(s.clip_depth));
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GLenum(s.depth_func));
      if (s.cull) glEnable(GL_CULL_FACE);
      glCullFace(GLenum(s.cull_mode));
      glFrontFace(GLenum(s.front_face));
      glClearColor(s.clear_colour[0], s.clear_colour[1], s.clear_colour[2], s.clear_colour[3]);
      glClearDepth(s.clear_depth);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      glUseProgram(d.program);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_BUFFER, d.normals);
      glActiveTexture(GL_TEXTURE0 + GLenum(d.corner_unit));
      glBindTexture(GL_TEXTURE_BUFFER, d.corners);
      glActiveTexture(GL_TEXTURE0 + GLenum(d.vertex_unit));
      glBindTexture(GL_TEXTURE_BUFFER, d.vertices);
      glActiveTexture(GL_TEXTURE0);
      const gl::VertexArray vao = gl::make_vertex_array();  // vertex arrays are not shared
      glBindVertexArray(vao.get());
      draw_triangle_chunks(d.first, d.first + d.count, d.chunk, true);
      glBindVertexArray(0);
      glUseProgram(0);
      rgb8_ = fb.read_rgb8();
      depth_ = fb.read_depth();
      failed_ = glGetError() != GL_NO_ERROR;
    }
    context_->release_current();
  } catch (const std::exception&) {
    failed_ = true;
    context_->release_current();
  }
  if (failed_) rgb8_.clear(), depth_.clear();
}

bool SecondHalf::finish() {
  if (helper_.joinable()) helper_.join();
  return !failed_ && !depth_.empty();
}

std::size_t SecondHalf::merge_into(std::vector<std::uint8_t>& rgb8, const std::vector<float>& depth) {
  std::size_t taken = 0;
  const std::size_t n = depth.size();
  if (depth_.size() == n && rgb8_.size() == 3 * n && rgb8.size() == 3 * n)
    for (std::size_t i = 0; i < n; ++i)
      if (greater_ ? depth_[i] > depth[i] : depth_[i] < depth[i]) {
        std::copy_n(&rgb8_[3 * i], 3, &rgb8[3 * i]);
        ++taken;
      }
  std::vector<std::uint8_t>().swap(rgb8_);
  std::vector<float>().swap(depth_);
  return taken;
}

}  // namespace pv
