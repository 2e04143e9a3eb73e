// Move-only RAII handles for GL objects; the context must outlive them.
#pragma once
#include <cstdint>
#include <utility>

// No glad here: an object name is a plain 32-bit integer (gl.cpp checks
// that it is Id), so headers above gl/ can hold handles without GL.

namespace pv::gl {

using Id = std::uint32_t;  // a GL object name (Id)

template <void (*Delete)(Id)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(Id id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Id get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_) Delete(id_);
    id_ = 0;
  }

 private:
  Id id_ = 0;
};

void delete_buffer(Id id);
void delete_vertex_array(Id id);
void delete_texture(Id id);
void delete_renderbuffer(Id id);
void delete_framebuffer(Id id);
void delete_program(Id id);
void delete_shader(Id id);

using Buffer = Handle<delete_buffer>;
using VertexArray = Handle<delete_vertex_array>;
using Texture = Handle<delete_texture>;
using Renderbuffer = Handle<delete_renderbuffer>;
using Framebuffer = Handle<delete_framebuffer>;
using Program = Handle<delete_program>;
using Shader = Handle<delete_shader>;

Buffer make_buffer();
VertexArray make_vertex_array();
Renderbuffer make_renderbuffer();
Framebuffer make_framebuffer();

}  // namespace pv::gl
