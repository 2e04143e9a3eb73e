// The seed's immediate-mode, fixed-function renderer on an OSMesa
// compatibility context: the per-frame baseline phongview is measured against.
// Deliberately free of glad: it calls libOSMesa's own GL entry points.
#include "gl_legacy.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "geometry/face_normals.hpp"

namespace pv::bench {

struct LegacyRenderer::State {
  OSMesaContext ctx = nullptr;
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  std::vector<std::vector<FaceNormal>> normals;
  bool local_viewer = true;  // per object, computed once like the seed's load step
};

LegacyRenderer::LegacyRenderer(int width, int height) : state_(std::make_unique<State>()) {
  state_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);  // compatibility profile
  if (!state_->ctx) throw std::runtime_error("OSMesaCreateContextExt failed");
  state_->width = width;
  state_->height = height;
  state_->pixels.resize(std::size_t(width) * height * 4);
}

LegacyRenderer::~LegacyRenderer() { OSMesaDestroyContext(state_->ctx); }

static void set_colour(GLenum face, GLenum what, const rgb& c) {
  const GLfloat v[4] = {GLfloat(c.r), GLfloat(c.g), GLfloat(c.b), 1.0f};
  glMaterialfv(face, what, v);
}

static void set_lights(const Scene& scene, bool local_viewer) {
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer ? GL_TRUE : GL_FALSE);
  const GLfloat g_a[4] = {GLfloat(scene.ambient.r), GLfloat(scene.ambient.g), GLfloat(scene.ambient.b), 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, g_a);  // GL's default is 0.2; the scene's g_a is 0 unless set
  for (std::size_t i = 0; i < scene.lights.size() && i < 8; ++i) {
    const PhongLight& l = scene.lights[i];
    const GLenum id = GLenum(GL_LIGHT0 + i);
    const GLfloat pos[4] = {GLfloat(l.position.x), GLfloat(l.position.y), GLfloat(l.position.z), 1.0f};
    const GLfloat a[4] = {GLfloat(l.ambient.r), GLfloat(l.ambient.g), GLfloat(l.ambient.b), 1.0f};
    const GLfloat d[4] = {GLfloat(l.diffuse.r), GLfloat(l.diffuse.g), GLfloat(l.diffuse.b), 1.0f};
    const GLfloat s[4] = {GLfloat(l.specular.r), GLfloat(l.specular.g), GLfloat(l.specular.b), 1.0f};
    glEnable(id);
    glLightfv(id, GL_POSITION, pos);  // transformed by the current (view) matrix
    glLightfv(id, GL_AMBIENT, a);
    glLightfv(id, GL_DIFFUSE, d);
    glLightfv(id, GL_SPECULAR, s);
  }
}

const std::vector<unsigned char>& LegacyRenderer::rgba() const { return state_->pixels; }

void LegacyRenderer::set_local_viewer(bool local) { state_->local_viewer = local; }

double LegacyRenderer::draw(const Scene& scene) {
  State& st = *state_;
  if (!OSMesaMakeCurrent(st.ctx, st.pixels.data(), GL_UNSIGNED_BYTE, st.width, st.height))
    throw std::runtime_error("OSMesaMakeCurrent failed");
  if (st.normals.size() != scene.objects.size()) {
    st.normals.clear();
    for (const auto& o : scene.objects) st.normals.push_back(face_normals(o.mesh));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Camera cam = effective_camera(scene);
  glViewport(0, 0, st.width, st.height);
  glClearColor(GLfloat(scene.background.r), GLfloat(scene.background.g), GLfloat(scene.background.b), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);  // one normal per triangle: the lecture's flat per-vertex lighting
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(glm::value_ptr(projection_matrix(cam, double(st.width) / st.height)));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(glm::value_ptr(view_matrix(cam, glm::dvec3(0.0))));
  set_lights(scene, st.local_viewer);
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& o = scene.objects[k];
    set_colour(GL_FRONT_AND_BACK, GL_AMBIENT, o.material.ambient);
    set_colour(GL_FRONT_AND_BACK, GL_DIFFUSE, o.material.diffuse);
    set_colour(GL_FRONT_AND_BACK, GL_SPECULAR, o.material.specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, GLfloat(std::clamp(o.material.shininess, 0.0, 128.0)));
    glBegin(GL_TRIANGLES);
    for (std::size_t f = 0; f < o.mesh.face_count(); ++f) {
      const glm::dvec3& n = st.normals[k][f].normal;
      glNormal3d(n.x, n.y, n.z);
      const auto idx = o.mesh.face(f);
      for (std::size_t c = 1; c + 1 < idx.size(); ++c)  // a fan; the sphere has triangles only
        for (auto i : {idx[0], idx[c], idx[c + 1]}) {
          const glm::dvec3& p = o.mesh.positions[i];
          glVertex3d(p.x, p.y, p.z);
        }
    }
    glEnd();
  }
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace pv::bench
