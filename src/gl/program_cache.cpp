// Compiling and caching shader variants.
#include "gl/program_cache.hpp"
#include "gl/gl.hpp"

namespace pv::gl {

std::string describe_key(const ShaderVariantKey& key) {
  std::string s;
  for (const auto& [k, v] : key) s += (s.empty() ? "" : " ") + k + "=" + v;
  return s;
}

static Shader compile(GLenum stage, const std::vector<std::string_view>& files, const ShaderVariantKey& key,
                      const std::string& name) {
  // #version first, the defines, then each file starting at its own #line 1.
  std::vector<std::string> parts{"#version 330 core\n"};
  for (const auto& [k, v] : key) parts.push_back("#define " + k + " " + v + "\n");
  for (std::size_t i = 0; i < files.size(); ++i)
    parts.push_back("#line 1 " + std::to_string(i + 1) + "\n" + std::string(files[i]) + "\n");
  std::vector<const GLchar*> ptrs;
  for (const auto& p : parts) ptrs.push_back(p.c_str());
  Shader sh(glCreateShader(stage));
  glShaderSource(sh.get(), static_cast<GLsizei>(ptrs.size()), ptrs.data(), nullptr);
  glCompileShader(sh.get());
  GLint ok = 0;
  glGetShaderiv(sh.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(sh.get(), sizeof log, nullptr, log);
    const char* ext = stage == GL_VERTEX_SHADER ? ".vert" : stage == GL_GEOMETRY_SHADER ? ".geom" : ".frag";
    throw ShaderError(name + ext + " failed to compile with [" + describe_key(key) + "]: " + log);
  }
  return sh;
}

GLuint ProgramCache::get(const ProgramSource& src, const ShaderVariantKey& key) {
  auto cache_key = std::make_pair(src.name, key);
  if (auto it = programs_.find(cache_key); it != programs_.end()) return it->second.get();
  Shader vs = compile(GL_VERTEX_SHADER, src.vertex, key, src.name);
  Shader fs = compile(GL_FRAGMENT_SHADER, src.fragment, key, src.name);
  Program prog(glCreateProgram());
  glAttachShader(prog.get(), vs.get());
  glAttachShader(prog.get(), fs.get());
  Shader gs;
  if (!src.geometry.empty()) {
    gs = compile(GL_GEOMETRY_SHADER, src.geometry, key, src.name);
    glAttachShader(prog.get(), gs.get());
  }
  glLinkProgram(prog.get());
  GLint ok = 0;
  glGetProgramiv(prog.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(prog.get(), sizeof log, nullptr, log);
    throw ShaderError(src.name + " failed to link with [" + describe_key(key) + "]: " + log);
  }
  ++compiles_;
  const GLuint id = prog.get();
  programs_.emplace(std::move(cache_key), std::move(prog));
  return id;
}

}  // namespace pv::gl
