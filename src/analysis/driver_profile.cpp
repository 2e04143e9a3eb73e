// The driver profiles (see driver_profile.hpp).
#include "analysis/driver_profile.hpp"

#include <sstream>

namespace pv {

DriverProfile DriverProfile::llvmpipe() {
  DriverProfile d;  // the defaults are llvmpipe's
  d.name = "llvmpipe";
  return d;
}

DriverProfile DriverProfile::gpu() {
  DriverProfile d;
  d.name = "gpu";
  d.quick_proof_faces_per_pixel = 0;  // culling spares a GPU too little to pay for a proof of one frame
  d.leave_out_undrawn = false;        // the GPU rasterises them faster than the CPU finds them
  // One call per mesh (the count of corners must fit a GLsizei): nothing is binned on the CPU.
  d.draw_chunk = d.single_frame_draw_chunk = std::size_t(1) << 26;
  d.tune_draw_chunk = false;
  d.warm_up = false;
  return d;
}

DriverProfile DriverProfile::for_renderer(std::string_view gl_renderer) {
  return gl_renderer.find("llvmpipe") != std::string_view::npos ? llvmpipe() : gpu();
}

std::vector<std::pair<std::string, std::string>> describe_profile(const DriverProfile& d) {
  auto yes = [](bool b) { return std::string(b ? "yes" : "no"); };
  auto num = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  return {{"name", d.name},
          {"single_frame_full_analysis_faces", std::to_string(d.single_frame_full_analysis_faces)},
          {"quick_proof_faces_per_pixel", num(d.quick_proof_faces_per_pixel)},
          {"rgb32_positions", yes(d.rgb32_positions)},
          {"index_polygons_when_kept", yes(d.index_polygons_when_kept)},
          {"leave_out_undrawn", yes(d.leave_out_undrawn)},
          {"clip_control", yes(d.clip_control)},
          {"draw_chunk", std::to_string(d.draw_chunk)},
          {"single_frame_draw_chunk", std::to_string(d.single_frame_draw_chunk)},
          {"single_frame_large_triangles", std::to_string(d.single_frame_large_triangles)},
          {"tune_draw_chunk", d.tune_draw_chunk
                                  ? std::to_string(d.tuning.small) + " or " + std::to_string(d.tuning.large) +
                                        ", " + std::to_string(d.tuning.group) + " frames each"
                                  : "no"},
          {"warm_up", yes(d.warm_up)}};
}

}  // namespace pv
