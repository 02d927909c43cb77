#define GL_GLEXT_PROTOTYPES 1
#include "osmesa_peer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "coons/render/camera.h"

namespace coons::bench {

namespace {

const char* kLighting = R"(
uniform vec3 uAlbedo; uniform vec3 uAmbient; uniform float uSpecular; uniform float uShininess;
uniform vec3 uToLight; uniform vec3 uEye; uniform float uOrtho; uniform vec3 uViewDir;
vec3 Shade(vec3 p, vec3 n) {
  vec3 toEye = uOrtho > 0.5 ? -uViewDir : normalize(uEye - p);
  vec3 c = uAlbedo * uAmbient;
  float ndl = dot(n, uToLight);
  if (ndl > 0.0) {
    c += uAlbedo * ndl;
    vec3 h = normalize(uToLight + toEye);
    c += uSpecular * vec3(pow(max(dot(n, h), 0.0), uShininess));
  }
  return c;
}
vec3 Srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
)";

const char* kGouraudVs = R"(
attribute vec3 aPos; attribute vec3 aNormal; uniform mat4 uMvp; varying vec3 vColor;
void main() { vColor = Shade(aPos, normalize(aNormal)); gl_Position = uMvp * vec4(aPos, 1.0); }
)";
const char* kGouraudFs = R"(
varying vec3 vColor;
void main() { gl_FragColor = vec4(Srgb(vColor), 1.0); }
)";
const char* kPhongVs = R"(
attribute vec3 aPos; attribute vec3 aNormal; uniform mat4 uMvp; varying vec3 vPos; varying vec3 vN;
void main() { vPos = aPos; vN = aNormal; gl_Position = uMvp * vec4(aPos, 1.0); }
)";
const char* kPhongFs = R"(
varying vec3 vPos; varying vec3 vN;
void main() {
  vec3 n = normalize(vN);
  if (!gl_FrontFacing) n = -n;
  gl_FragColor = vec4(Srgb(Shade(vPos, n)), 1.0);
}
)";

GLuint Compile(GLenum type, const std::string& src) {
  GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  return s;
}

GLuint Program(const char* vs, const char* fs) {
  const std::string head = "#version 120\n";
  GLuint p = glCreateProgram();
  glAttachShader(p, Compile(GL_VERTEX_SHADER, head + kLighting + vs));
  glAttachShader(p, Compile(GL_FRAGMENT_SHADER, head + kLighting + fs));
  glBindAttribLocation(p, 0, "aPos");
  glBindAttribLocation(p, 1, "aNormal");
  glLinkProgram(p);
  return p;
}

}  // namespace

struct OsMesaPeer::Impl {
  OSMesaContext ctx = nullptr;
  int width = 0, height = 0;
  std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer.
  GLuint vbo[3] = {0, 0, 0};
  GLsizei indexCount = 0;
  GLuint gouraud = 0, phong = 0;
  GLuint fbo = 0, rb[2] = {0, 0};
  int fboScale = 0;
};

std::unique_ptr<OsMesaPeer> OsMesaPeer::Create(int width, int height, std::string& err) {
  std::unique_ptr<OsMesaPeer> p(new OsMesaPeer());
  p->impl_ = std::make_unique<Impl>();
  Impl& m = *p->impl_;
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         0,
                         0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!m.ctx) {
    err = "OSMesaCreateContextAttribs failed";
    return nullptr;
  }
  m.width = width;
  m.height = height;
  m.buffer.resize(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(m.ctx, m.buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    err = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  m.gouraud = Program(kGouraudVs, kGouraudFs);
  m.phong = Program(kPhongVs, kPhongFs);
  glGenBuffers(3, m.vbo);
  return p;
}

OsMesaPeer::~OsMesaPeer() {
  if (impl_ && impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OsMesaPeer::Upload(const render::NormalMesh& mesh) {
  Impl& m = *impl_;
  std::vector<float> pos, nor;
  for (const auto& p : mesh.positions) pos.insert(pos.end(), {float(p.x), float(p.y), float(p.z)});
  for (const auto& n : mesh.normals) nor.insert(nor.end(), {float(n.x), float(n.y), float(n.z)});
  std::vector<std::uint32_t> idx;
  for (const auto& t : mesh.triangles) idx.insert(idx.end(), {t[0], t[1], t[2]});
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo[0]);
  glBufferData(GL_ARRAY_BUFFER, pos.size() * 4, pos.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo[1]);
  glBufferData(GL_ARRAY_BUFFER, nor.size() * 4, nor.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.vbo[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, idx.size() * 4, idx.data(), GL_STATIC_DRAW);
  m.indexCount = static_cast<GLsizei>(idx.size());
}

double OsMesaPeer::Draw(const render::Camera& cam, const Look& look, bool phong, int ssaa,
                        bool cull, bool ortho2d) {
  Impl& m = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  const int W = m.width * ssaa, H = m.height * ssaa;
  if (ssaa > 1 && m.fboScale != ssaa) {
    if (m.fbo) {
      glDeleteFramebuffers(1, &m.fbo);
      glDeleteRenderbuffers(2, m.rb);
    }
    glGenFramebuffers(1, &m.fbo);
    glGenRenderbuffers(2, m.rb);
    glBindRenderbuffer(GL_RENDERBUFFER, m.rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
    glBindRenderbuffer(GL_RENDERBUFFER, m.rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, W, H);
    glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.rb[1]);
    m.fboScale = ssaa;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, ssaa > 1 ? m.fbo : 0);
  glViewport(0, 0, W, H);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (cull) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  } else {
    glDisable(GL_CULL_FACE);
  }
  const double aspect = static_cast<double>(m.width) / m.height;
  glm::dmat4 proj;
  if (cam.projection == render::Projection::kOrthographic) {
    const double h = 0.5 * cam.orthoHeight, w = h * aspect;
    proj = glm::ortho(-w, w, -h, h, cam.nearPlane, cam.farPlane);
  } else {
    proj = glm::perspective(cam.fovYDegrees * kernel::kPi / 180.0, aspect, cam.nearPlane,
                            cam.farPlane);
  }
  const glm::mat4 mvp(proj * render::ViewMatrix(cam));
  const GLuint prog = phong ? m.phong : m.gouraud;
  glUseProgram(prog);
  glUniformMatrix4fv(glGetUniformLocation(prog, "uMvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  const glm::vec3 albedo(look.albedo), amb(look.ambient), toLight(-glm::normalize(look.lightDir));
  const glm::vec3 eye(cam.eye), viewDir(glm::normalize(cam.center - cam.eye));
  glUniform3fv(glGetUniformLocation(prog, "uAlbedo"), 1, glm::value_ptr(albedo));
  glUniform3fv(glGetUniformLocation(prog, "uAmbient"), 1, glm::value_ptr(amb));
  glUniform1f(glGetUniformLocation(prog, "uSpecular"), static_cast<float>(look.specular));
  glUniform1f(glGetUniformLocation(prog, "uShininess"), static_cast<float>(look.shininess));
  glUniform3fv(glGetUniformLocation(prog, "uToLight"), 1, glm::value_ptr(toLight));
  glUniform3fv(glGetUniformLocation(prog, "uEye"), 1, glm::value_ptr(eye));
  glUniform3fv(glGetUniformLocation(prog, "uViewDir"), 1, glm::value_ptr(viewDir));
  glUniform1f(glGetUniformLocation(prog, "uOrtho"),
              ortho2d || cam.projection == render::Projection::kOrthographic ? 1.0f : 0.0f);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo[0]);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo[1]);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.vbo[2]);
  glDrawElements(GL_TRIANGLES, m.indexCount, GL_UNSIGNED_INT, nullptr);
  if (ssaa > 1) {
    // Box filter of the n x n samples: one blit per halving would need n = 2^k; a linear
    // blit from n x size to 1 x size averages exactly 2 x 2 for n = 2.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, W, H, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

kernel::Image OsMesaPeer::Frame() const {
  const Impl& m = *impl_;
  kernel::Image img(m.width, m.height, 4);
  for (int y = 0; y < m.height; ++y)
    std::copy_n(&m.buffer[static_cast<std::size_t>(m.height - 1 - y) * m.width * 4], m.width * 4,
                &img.pixels[static_cast<std::size_t>(y) * m.width * 4]);
  return img;
}

}  // namespace coons::bench
