#include "tipover/render/scene_renderer.hpp"

#include <GL/gl.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <vector>

namespace tipover::studio {

namespace {

// GL 2.0 names that <GL/gl.h> may leave out.
using GLchar = char;
using GLsizeiptr = std::ptrdiff_t;
constexpr GLenum kArrayBuffer = 0x8892;
constexpr GLenum kStaticDraw = 0x88E4;
constexpr GLenum kFragmentShader = 0x8B30;
constexpr GLenum kVertexShader = 0x8B31;
constexpr GLenum kCompileStatus = 0x8B81;
constexpr GLenum kLinkStatus = 0x8B82;

// Every GL function the renderer calls, looked up through the resolver.
#define TIPOVER_GL_FUNCTIONS(X)                                                          \
  X(void, Clear, (GLbitfield))                                                           \
  X(void, ClearColor, (GLfloat, GLfloat, GLfloat, GLfloat))                              \
  X(void, Enable, (GLenum))                                                              \
  X(void, Disable, (GLenum))                                                             \
  X(void, Viewport, (GLint, GLint, GLsizei, GLsizei))                                    \
  X(void, BlendFuncSeparate, (GLenum, GLenum, GLenum, GLenum))                           \
  X(void, DepthMask, (GLboolean))                                                        \
  X(void, LineWidth, (GLfloat))                                                          \
  X(void, PolygonOffset, (GLfloat, GLfloat))                                             \
  X(void, DrawArrays, (GLenum, GLint, GLsizei))                                          \
  X(const GLubyte*, GetString, (GLenum))                                                 \
  X(GLuint, CreateShader, (GLenum))                                                      \
  X(void, ShaderSource, (GLuint, GLsizei, const GLchar* const*, const GLint*))           \
  X(void, CompileShader, (GLuint))                                                       \
  X(void, GetShaderiv, (GLuint, GLenum, GLint*))                                         \
  X(void, GetShaderInfoLog, (GLuint, GLsizei, GLsizei*, GLchar*))                        \
  X(void, DeleteShader, (GLuint))                                                        \
  X(GLuint, CreateProgram, ())                                                           \
  X(void, AttachShader, (GLuint, GLuint))                                                \
  X(void, BindAttribLocation, (GLuint, GLuint, const GLchar*))                           \
  X(void, LinkProgram, (GLuint))                                                         \
  X(void, GetProgramiv, (GLuint, GLenum, GLint*))                                        \
  X(void, GetProgramInfoLog, (GLuint, GLsizei, GLsizei*, GLchar*))                       \
  X(void, UseProgram, (GLuint))                                                          \
  X(void, DeleteProgram, (GLuint))                                                       \
  X(GLint, GetUniformLocation, (GLuint, const GLchar*))                                  \
  X(void, UniformMatrix4fv, (GLint, GLsizei, GLboolean, const GLfloat*))                 \
  X(void, UniformMatrix3fv, (GLint, GLsizei, GLboolean, const GLfloat*))                 \
  X(void, Uniform4fv, (GLint, GLsizei, const GLfloat*))                                  \
  X(void, Uniform1f, (GLint, GLfloat))                                                   \
  X(void, GenBuffers, (GLsizei, GLuint*))                                                \
  X(void, BindBuffer, (GLenum, GLuint))                                                  \
  X(void, BufferData, (GLenum, GLsizeiptr, const void*, GLenum))                         \
  X(void, DeleteBuffers, (GLsizei, const GLuint*))                                       \
  X(void, VertexAttribPointer, (GLuint, GLint, GLenum, GLboolean, GLsizei, const void*)) \
  X(void, EnableVertexAttribArray, (GLuint))                                             \
  X(void, DisableVertexAttribArray, (GLuint))                                            \
  X(void, VertexAttrib4f, (GLuint, GLfloat, GLfloat, GLfloat, GLfloat))

struct GlApi {
#define TIPOVER_GL_MEMBER(ret, name, args) ret(*name) args = nullptr;
  TIPOVER_GL_FUNCTIONS(TIPOVER_GL_MEMBER)
#undef TIPOVER_GL_MEMBER

  explicit GlApi(const GlFunctionResolver& resolve) {
#define TIPOVER_GL_RESOLVE(ret, name, args)                  \
  name = reinterpret_cast<ret(*) args>(resolve("gl" #name)); \
  if (name == nullptr) throw std::runtime_error("OpenGL function gl" #name " is not available");
    TIPOVER_GL_FUNCTIONS(TIPOVER_GL_RESOLVE)
#undef TIPOVER_GL_RESOLVE
  }
};

constexpr GLuint kPositionAttribute = 0;
constexpr GLuint kNormalAttribute = 1;
constexpr GLuint kColorAttribute = 2;

// GLSL 1.20: Lambert shading with a head light, or flat colour when uLit is 0.
const char* const kVertexShaderSource = R"(#version 120
attribute vec3 aPosition;
attribute vec3 aNormal;
attribute vec4 aColor;
uniform mat4 uModelViewProjection;
uniform mat4 uModelView;
uniform mat3 uNormalMatrix;
uniform vec4 uColor;
uniform float uUseVertexColor;
varying vec3 vNormal;
varying vec4 vColor;
void main() {
  vNormal = normalize(uNormalMatrix * aNormal);
  vColor = mix(uColor, aColor, uUseVertexColor);
  gl_Position = uModelViewProjection * vec4(aPosition, 1.0);
}
)";

const char* const kFragmentShaderSource = R"(#version 120
uniform float uLit;
varying vec3 vNormal;
varying vec4 vColor;
void main() {
  vec3 n = normalize(vNormal);
  float diffuse = abs(dot(n, normalize(vec3(0.3, 0.5, 1.0))));
  vec3 shaded = vColor.rgb * (0.38 + 0.62 * diffuse);
  gl_FragColor = vec4(mix(vColor.rgb, shaded, uLit), vColor.a);
}
)";

// Position and normal, 6 floats a vertex, triangles.
using Triangles = std::vector<float>;

void addVertex(Triangles& t, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  t.insert(t.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
}

Triangles unitBox() {
  Triangles t;
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      Eigen::Vector3f u = Eigen::Vector3f::Zero();
      Eigen::Vector3f v = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 0.5f;
      v[(axis + 2) % 3] = 0.5f * sign;
      const Eigen::Vector3f c = 0.5f * n;
      for (const Eigen::Vector3f& p : std::initializer_list<Eigen::Vector3f>{
               c - u - v, c + u - v, c + u + v, c - u - v, c + u + v, c - u + v}) {
        addVertex(t, p, n);
      }
    }
  }
  return t;
}

Triangles unitCylinder(int segments) {
  Triangles t;
  const float step = 2.0f * static_cast<float>(M_PI) / segments;
  for (int i = 0; i < segments; ++i) {
    const float a0 = i * step;
    const float a1 = (i + 1) * step;
    const Eigen::Vector3f r0(std::cos(a0), std::sin(a0), 0.0f);
    const Eigen::Vector3f r1(std::cos(a1), std::sin(a1), 0.0f);
    const Eigen::Vector3f top(0, 0, 0.5f);
    const Eigen::Vector3f bottom(0, 0, -0.5f);
    for (const auto& [p, n] :
         std::initializer_list<std::pair<Eigen::Vector3f, Eigen::Vector3f>>{{r0 + bottom, r0},
                                                                            {r1 + bottom, r1},
                                                                            {r1 + top, r1},
                                                                            {r0 + bottom, r0},
                                                                            {r1 + top, r1},
                                                                            {r0 + top, r0}}) {
      addVertex(t, p, n);
    }
    for (const Eigen::Vector3f& p : std::initializer_list<Eigen::Vector3f>{top, r0 + top, r1 + top})
      addVertex(t, p, Eigen::Vector3f::UnitZ());
    for (const Eigen::Vector3f& p :
         std::initializer_list<Eigen::Vector3f>{bottom, r1 + bottom, r0 + bottom})
      addVertex(t, p, -Eigen::Vector3f::UnitZ());
  }
  return t;
}

Triangles unitSphere(int rings, int segments) {
  Triangles t;
  auto point = [&](int ring, int segment) {
    const float polar = static_cast<float>(M_PI) * ring / rings;
    const float azimuth = 2.0f * static_cast<float>(M_PI) * segment / segments;
    return Eigen::Vector3f(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                           std::cos(polar));
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const Eigen::Vector3f a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1),
                            d = point(r, s + 1);
      for (const Eigen::Vector3f& p : std::initializer_list<Eigen::Vector3f>{a, b, c, a, c, d})
        addVertex(t, p, p);
    }
  }
  return t;
}

// A mesh that cannot be read is drawn as a small magenta box where it would be.
const Color kPlaceholderColor(0.85f, 0.2f, 0.75f, 1.0f);
constexpr float kPlaceholderEdge = 0.08f;  // m

Eigen::Matrix4f placeholderTransform(const Eigen::Matrix4f& meshTransform) {
  Eigen::Matrix4f box = Eigen::Matrix4f::Identity();
  box.topLeftCorner<3, 3>() =
      meshTransform.topLeftCorner<3, 3>().colwise().normalized() * kPlaceholderEdge;
  box.topRightCorner<3, 1>() = meshTransform.topRightCorner<3, 1>();
  return box;
}

}  // namespace

struct SceneRenderer::Impl {
  GlApi gl;
  GLuint program = 0;
  GLint uModelViewProjection = -1, uModelView = -1, uNormalMatrix = -1, uColor = -1,
        uUseVertexColor = -1, uLit = -1;

  struct Buffer {
    GLuint id = 0;
    GLsizei vertexCount = 0;
  };
  Buffer box, cylinder, sphere;
  std::vector<Buffer> meshes;  // by MeshLibrary index
  GLuint scratch = 0;          // per-frame lines and the polygon fill
  bool released = false;

  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();

  explicit Impl(const GlFunctionResolver& resolve) : gl(resolve) {
    program = linkProgram();
    uModelViewProjection = gl.GetUniformLocation(program, "uModelViewProjection");
    uModelView = gl.GetUniformLocation(program, "uModelView");
    uNormalMatrix = gl.GetUniformLocation(program, "uNormalMatrix");
    uColor = gl.GetUniformLocation(program, "uColor");
    uUseVertexColor = gl.GetUniformLocation(program, "uUseVertexColor");
    uLit = gl.GetUniformLocation(program, "uLit");
    box = upload(unitBox(), 6);
    cylinder = upload(unitCylinder(40), 6);
    sphere = upload(unitSphere(14, 24), 6);
    gl.GenBuffers(1, &scratch);
  }

  GLuint compile(GLenum kind, const char* source) {
    const GLuint shader = gl.CreateShader(kind);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, kCompileStatus, &ok);
    if (!ok) {
      std::array<char, 2048> log{};
      gl.GetShaderInfoLog(shader, log.size(), nullptr, log.data());
      throw std::runtime_error(std::string(kind == kVertexShader ? "vertex" : "fragment") +
                               " shader does not compile: " + log.data());
    }
    return shader;
  }

  GLuint linkProgram() {
    const GLuint vertex = compile(kVertexShader, kVertexShaderSource);
    const GLuint fragment = compile(kFragmentShader, kFragmentShaderSource);
    const GLuint linked = gl.CreateProgram();
    gl.AttachShader(linked, vertex);
    gl.AttachShader(linked, fragment);
    gl.BindAttribLocation(linked, kPositionAttribute, "aPosition");
    gl.BindAttribLocation(linked, kNormalAttribute, "aNormal");
    gl.BindAttribLocation(linked, kColorAttribute, "aColor");
    gl.LinkProgram(linked);
    gl.DeleteShader(vertex);
    gl.DeleteShader(fragment);
    GLint ok = 0;
    gl.GetProgramiv(linked, kLinkStatus, &ok);
    if (!ok) {
      std::array<char, 2048> log{};
      gl.GetProgramInfoLog(linked, log.size(), nullptr, log.data());
      throw std::runtime_error(std::string("shader program does not link: ") + log.data());
    }
    return linked;
  }

  Buffer upload(const std::vector<float>& data, int floatsPerVertex) {
    Buffer buffer;
    gl.GenBuffers(1, &buffer.id);
    gl.BindBuffer(kArrayBuffer, buffer.id);
    gl.BufferData(kArrayBuffer, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                  kStaticDraw);
    buffer.vertexCount = static_cast<GLsizei>(data.size() / floatsPerVertex);
    return buffer;
  }

  void setTransform(const Eigen::Matrix4f& model) {
    const Eigen::Matrix4f modelView = view * model;
    const Eigen::Matrix4f mvp = projection * modelView;
    const Eigen::Matrix3f normal = modelView.topLeftCorner<3, 3>().inverse().transpose();
    gl.UniformMatrix4fv(uModelViewProjection, 1, GL_FALSE, mvp.data());
    gl.UniformMatrix4fv(uModelView, 1, GL_FALSE, modelView.data());
    gl.UniformMatrix3fv(uNormalMatrix, 1, GL_FALSE, normal.data());
  }

  // Draws a buffer of position+normal (6 floats) or position+normal+colour (10 floats).
  void draw(const Buffer& buffer, GLenum mode, int floatsPerVertex, const Eigen::Matrix4f& model,
            const Color& color, bool lit, bool useVertexColor = false) {
    setTransform(model);
    gl.Uniform4fv(uColor, 1, color.data());
    gl.Uniform1f(uLit, lit ? 1.0f : 0.0f);
    gl.BindBuffer(kArrayBuffer, buffer.id);
    const GLsizei stride = floatsPerVertex * sizeof(float);
    gl.EnableVertexAttribArray(kPositionAttribute);
    gl.VertexAttribPointer(kPositionAttribute, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(kNormalAttribute);
    gl.VertexAttribPointer(kNormalAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<void*>(3 * sizeof(float)));
    if (useVertexColor) {
      gl.EnableVertexAttribArray(kColorAttribute);
      gl.VertexAttribPointer(kColorAttribute, 4, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<void*>(6 * sizeof(float)));
      gl.Uniform1f(uUseVertexColor, 1.0f);
    } else {
      gl.DisableVertexAttribArray(kColorAttribute);
      gl.VertexAttrib4f(kColorAttribute, 1, 1, 1, 1);
      gl.Uniform1f(uUseVertexColor, 0.0f);
    }
    gl.DrawArrays(mode, 0, buffer.vertexCount);
  }

  // Per-frame geometry (lines, polygon fill) through the scratch buffer, position+normal.
  void drawScratch(const std::vector<float>& data, GLenum mode, const Color& color) {
    if (data.empty()) return;
    gl.BindBuffer(kArrayBuffer, scratch);
    gl.BufferData(kArrayBuffer, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                  0x88E8 /* STREAM_DRAW */);
    draw({scratch, static_cast<GLsizei>(data.size() / 6)}, mode, 6, Eigen::Matrix4f::Identity(),
         color, false);
  }

  void uploadNewMeshes(const MeshLibrary& library) {
    while (static_cast<int>(meshes.size()) < library.size()) {
      meshes.push_back(upload(library.mesh(static_cast<int>(meshes.size())).vertices,
                              MeshData::kFloatsPerVertex));
    }
  }

  void drawGround(const Scene& scene) {
    const float half = scene.groundHalfSize;
    Eigen::Matrix4f plate = scene.ground;
    plate.block<3, 3>(0, 0) *= Eigen::Vector3f(2 * half, 2 * half, 0.004f).asDiagonal();
    plate.topRightCorner<3, 1>() =
        scene.ground.topLeftCorner<3, 3>() * Eigen::Vector3f(0, 0, -0.0025f);
    draw(box, GL_TRIANGLES, 6, plate, Color(0.80f, 0.82f, 0.84f, 1.0f), true);

    // A 0.25 m grid on the ground, in frame S, moved back by the platform's travel.
    constexpr float kSpacing = 0.25f;
    std::vector<float> grid;
    const Eigen::Matrix3f r = scene.ground.topLeftCorner<3, 3>();
    const Eigen::Vector3f up = r.col(2);
    const Eigen::Vector2f shift(-std::fmod(scene.groundScroll.x(), kSpacing),
                                -std::fmod(scene.groundScroll.y(), kSpacing));
    const int lines = static_cast<int>(std::ceil(half / kSpacing)) + 1;
    for (int k = -lines; k <= lines; ++k) {
      const float x = static_cast<float>(k) * kSpacing + shift.x();
      const float y = static_cast<float>(k) * kSpacing + shift.y();
      if (std::abs(x) <= half + 1e-4f) {
        addVertex(grid, r * Eigen::Vector3f(x, -half, 0.0005f), up);
        addVertex(grid, r * Eigen::Vector3f(x, half, 0.0005f), up);
      }
      if (std::abs(y) <= half + 1e-4f) {
        addVertex(grid, r * Eigen::Vector3f(-half, y, 0.0005f), up);
        addVertex(grid, r * Eigen::Vector3f(half, y, 0.0005f), up);
      }
    }
    gl.LineWidth(1.0f);
    drawScratch(grid, GL_LINES, Color(0.62f, 0.64f, 0.67f, 1.0f));
  }

  // Translucent ground overlays blend their colour over what lies below but leave the
  // framebuffer's alpha at 1: the window composes the picture as premultiplied alpha, and a
  // pixel with alpha < 1 under a bright colour came out in pure red, blue, magenta or black.
  void beginTranslucent() {
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl.DepthMask(GL_FALSE);
  }
  void endTranslucent() {
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
  }

  // The ground map's cells, each quad in its own colour, just above the ground.
  void drawGroundMap(const Scene& scene) {
    const std::size_t cells = scene.groundMapColors.size();
    if (cells == 0 || scene.groundMapCorners.size() < 4 * cells) return;
    const Eigen::Vector3f up = scene.ground.topLeftCorner<3, 3>().col(2);
    const Eigen::Vector3f lift = 0.001f * up;
    std::vector<float> data;
    data.reserve(cells * 6 * 10);
    for (std::size_t k = 0; k < cells; ++k) {
      const Color& c = scene.groundMapColors[k];
      for (const int corner : {0, 1, 2, 0, 2, 3}) {
        const Eigen::Vector3f p = scene.groundMapCorners[4 * k + corner] + lift;
        data.insert(data.end(),
                    {p.x(), p.y(), p.z(), up.x(), up.y(), up.z(), c[0], c[1], c[2], c[3]});
      }
    }
    gl.BindBuffer(kArrayBuffer, scratch);
    gl.BufferData(kArrayBuffer, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
                  0x88E8 /* STREAM_DRAW */);
    beginTranslucent();
    draw({scratch, static_cast<GLsizei>(data.size() / 10)}, GL_TRIANGLES, 10,
         Eigen::Matrix4f::Identity(), Color(1, 1, 1, 1), false, true);
    endTranslucent();
  }

  void drawPolygon(const Scene& scene) {
    const int n = static_cast<int>(scene.polygon.size());
    if (n < 3) return;
    const Eigen::Vector3f up = scene.ground.topLeftCorner<3, 3>().col(2);
    const Eigen::Vector3f lift = 0.002f * up;

    // Translucent fill, a fan from vertex 0 (the polygon is convex).
    std::vector<float> fill;
    for (int i = 1; i + 1 < n; ++i) {
      for (const int k : {0, i, i + 1}) addVertex(fill, scene.polygon[k] + lift, up);
    }
    beginTranslucent();
    drawScratch(fill, GL_TRIANGLES, Color(0.25f, 0.45f, 0.85f, 0.22f));
    endTranslucent();

    // Each axis as a flat ribbon 2.4 cm wide, coloured by its margin.
    for (int i = 0; i < n && i < static_cast<int>(scene.axisColors.size()); ++i) {
      const Eigen::Vector3f a = scene.polygon[i];
      const Eigen::Vector3f b = scene.polygon[(i + 1) % n];
      const Eigen::Vector3f along = (b - a).normalized();
      const Eigen::Vector3f across = up.cross(along) * 0.012f;
      std::vector<float> ribbon;
      for (const Eigen::Vector3f& p : std::initializer_list<Eigen::Vector3f>{
               a - across, b - across, b + across, a - across, b + across, a + across}) {
        addVertex(ribbon, p + 2.0f * lift, up);
      }
      drawScratch(ribbon, GL_TRIANGLES, scene.axisColors[i]);
    }
  }

  void drawMarkers(const Scene& scene) {
    const Eigen::Matrix3f groundRotation = scene.ground.topLeftCorner<3, 3>();
    auto placed = [](const Eigen::Matrix3f& rotation, const Eigen::Vector3f& at,
                     const Eigen::Vector3f& size) {
      Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
      m.topLeftCorner<3, 3>() = rotation * size.asDiagonal();
      m.topRightCorner<3, 1>() = at;
      return m;
    };
    // COM: a dark sphere; its plumb line's foot and the ZMP as discs on the ground.
    draw(sphere, GL_TRIANGLES, 6,
         placed(Eigen::Matrix3f::Identity(), scene.com, Eigen::Vector3f::Constant(0.03f)),
         Color(0.12f, 0.12f, 0.15f, 1.0f), true);
    draw(cylinder, GL_TRIANGLES, 6,
         placed(groundRotation, scene.comOnGround, Eigen::Vector3f(0.025f, 0.025f, 0.006f)),
         Color(0.12f, 0.12f, 0.15f, 1.0f), false);
    draw(cylinder, GL_TRIANGLES, 6,
         placed(groundRotation, scene.zmp, Eigen::Vector3f(0.03f, 0.03f, 0.008f)),
         Color(0.85f, 0.15f, 0.75f, 1.0f), false);

    drawLines(scene.lines);
  }

  void drawLines(const std::vector<SceneLine>& lines) {
    for (const SceneLine& line : lines) {
      std::vector<float> segment;
      addVertex(segment, line.from, Eigen::Vector3f::UnitZ());
      addVertex(segment, line.to, Eigen::Vector3f::UnitZ());
      gl.LineWidth(line.width);
      drawScratch(segment, GL_LINES, line.color);
    }
    gl.LineWidth(1.0f);
  }

  // One shape; a mesh in its file's material colours where it has them and `ownColors` is
  // set, else in the shape's colour.
  void drawShape(const SceneShape& shape, MeshLibrary& library, bool ownColors) {
    switch (shape.kind) {
      case SceneShape::Kind::Box:
        draw(box, GL_TRIANGLES, 6, shape.transform, shape.color, true);
        break;
      case SceneShape::Kind::Cylinder:
        draw(cylinder, GL_TRIANGLES, 6, shape.transform, shape.color, true);
        break;
      case SceneShape::Kind::Sphere:
        draw(sphere, GL_TRIANGLES, 6, shape.transform, shape.color, true);
        break;
      case SceneShape::Kind::Mesh: {
        const int mesh = library.load(shape.meshPath, shape.meshUri);
        if (mesh < 0) {
          draw(box, GL_TRIANGLES, 6, placeholderTransform(shape.transform),
               ownColors ? kPlaceholderColor : shape.color, true);
          break;
        }
        uploadNewMeshes(library);
        draw(meshes[mesh], GL_TRIANGLES, MeshData::kFloatsPerVertex, shape.transform, shape.color,
             true, ownColors && library.mesh(mesh).hasMaterialColor);
        break;
      }
    }
  }

  void releaseAll() {
    if (released) return;
    std::vector<GLuint> ids{box.id, cylinder.id, sphere.id, scratch};
    for (const Buffer& mesh : meshes) ids.push_back(mesh.id);
    gl.DeleteBuffers(static_cast<GLsizei>(ids.size()), ids.data());
    gl.DeleteProgram(program);
    meshes.clear();
    released = true;
  }
};

SceneRenderer::SceneRenderer(const GlFunctionResolver& resolve)
    : impl_(std::make_unique<Impl>(resolve)) {}

SceneRenderer::~SceneRenderer() { release(); }

void SceneRenderer::release() {
  if (impl_) impl_->releaseAll();
}

std::string SceneRenderer::glVersion() const {
  const GLubyte* version = impl_->gl.GetString(GL_VERSION);
  const GLubyte* renderer = impl_->gl.GetString(GL_RENDERER);
  return std::string(version ? reinterpret_cast<const char*>(version) : "?") + ", " +
         (renderer ? reinterpret_cast<const char*>(renderer) : "?");
}

void SceneRenderer::render(const Scene& scene, MeshLibrary& meshes, const Camera& camera, int width,
                           int height) {
  Impl& r = *impl_;
  if (r.released) return;
  r.view = camera.view();
  r.projection = camera.projection(static_cast<float>(width) / std::max(1, height));

  r.gl.Viewport(0, 0, width, height);
  r.gl.ClearColor(0.93f, 0.94f, 0.96f, 1.0f);
  r.gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  r.gl.Enable(GL_DEPTH_TEST);
  r.gl.Disable(GL_CULL_FACE);
  r.gl.UseProgram(r.program);

  r.drawGround(scene);
  r.drawGroundMap(scene);
  r.drawPolygon(scene);
  for (const SceneShape& shape : scene.shapes) r.drawShape(shape, meshes, true);
  r.drawLines(scene.trail);
  if (scene.ghost) {
    // The other run: in its one translucent colour, behind nothing it does not cover.
    r.drawLines(scene.ghost->lines);
    r.beginTranslucent();
    for (const SceneShape& shape : scene.ghost->shapes) r.drawShape(shape, meshes, false);
    r.endTranslucent();
  }
  // Markers stay visible through the robot: drawn last, the COM over everything.
  r.gl.Disable(GL_DEPTH_TEST);
  r.drawMarkers(scene);
  r.gl.Enable(GL_DEPTH_TEST);
  // Leave the state QPainter's GL engine expects: no buffer bound, no attribute arrays on.
  for (GLuint attribute : {kPositionAttribute, kNormalAttribute, kColorAttribute})
    r.gl.DisableVertexAttribArray(attribute);
  r.gl.BindBuffer(kArrayBuffer, 0);
  r.gl.Disable(GL_DEPTH_TEST);
  r.gl.UseProgram(0);
}

}  // namespace tipover::studio
