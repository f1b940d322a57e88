// Draws a Scene with OpenGL 2.1 / GLSL 1.20, which Mesa's llvmpipe gives both through a
// QOpenGLWidget and through OSMesa. It needs only a current context and a way to look up GL
// functions, so tests can drive it without Qt. Create, render and release with the same
// context current.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "tipover/render/mesh_library.hpp"
#include "tipover/scene/camera.hpp"
#include "tipover/scene/scene.hpp"

namespace tipover::studio {

// Returns the address of a GL function by name (QOpenGLContext::getProcAddress,
// OSMesaGetProcAddress, ...).
using GlFunctionResolver = std::function<void*(const char*)>;

class SceneRenderer {
 public:
  // Compiles the shaders and uploads the unit shapes; throws std::runtime_error naming the GL
  // function or shader that failed.
  explicit SceneRenderer(const GlFunctionResolver& resolve);
  ~SceneRenderer();  // releases what release() has not
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Frees every GL object; the context must be current. Safe to call twice.
  void release();

  // Draws the scene into the bound framebuffer (viewport width × height pixels). Mesh files
  // are read through `meshes` on first use and uploaded once.
  void render(const Scene& scene, MeshLibrary& meshes, const Camera& camera, int width, int height);

  [[nodiscard]] std::string glVersion() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tipover::studio
