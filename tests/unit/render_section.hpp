// Loading a scene file whose "render" section is under test: a fixed body
// (objects, lights) with the given section and --set overrides.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/input_error.hpp"
#include "io/scene_json.hpp"

namespace pv::test {

// body: the scene's other members, e.g. R"("objects": [...])"; file: the name errors give.
inline Scene load_render_section(const std::string& body, const std::string& file, const std::string& render,
                                 const std::vector<std::string>& sets = {}) {
  std::vector<SceneOverride> ov;
  for (const auto& s : sets) ov.push_back(parse_override(s));
  const std::string text = "{" + body + (render.empty() ? "" : ", \"render\": " + render) + "}";
  return load_scene_json(text, file, ".", ov);
}

// The error loading it gives; a test failure (and "") when it loads.
inline std::string render_section_error(const std::string& body, const std::string& file,
                                        const std::string& render,
                                        const std::vector<std::string>& sets = {}) {
  try {
    load_render_section(body, file, render, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << render;
  return "";
}

}  // namespace pv::test
