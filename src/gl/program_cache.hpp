// Shader programs compiled per variant: #defines injected after #version,
// cached by the sorted define set, each set compiled once.
#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gl/handles.hpp"

namespace pv::gl {

// The sorted define set that identifies a variant: name -> value.
using ShaderVariantKey = std::map<std::string, std::string>;

std::string describe_key(const ShaderVariantKey& key);  // "PV_DIFFUSE=1 PV_LIGHT_COUNT=2 ..."

// A shader failed to compile or link: the driver's log and the defines.
struct ShaderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ProgramSource {
  std::string name;                      // for messages and the cache
  std::vector<std::string_view> vertex;  // files, in order, without #version
  std::vector<std::string_view> fragment;
  std::vector<std::string_view> geometry = {};  // empty: no geometry stage
};

class ProgramCache {
 public:
  // The program for this source and define set; compiles it on first use.
  Id get(const ProgramSource& src, const ShaderVariantKey& key);
  int compile_count() const { return compiles_; }
  std::size_t size() const { return programs_.size(); }
  void clear() { programs_.clear(); }

 private:
  std::map<std::pair<std::string, ShaderVariantKey>, Program> programs_;
  int compiles_ = 0;
};

}  // namespace pv::gl
