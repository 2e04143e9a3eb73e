// The viewer's probe (the seed's figure 1 made live): point O under a click,
// N, L, V, R as labelled arrows, and the formula with its numbers substituted.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>

#include "viewer/viewer_core.hpp"
#include "gl/framebuffer.hpp"
#include "render/light_markers.hpp"

namespace pv {
namespace {

std::string v3(const glm::dvec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", v.x, v.y, v.z);
  return b;
}

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
}

const glm::vec3 kColourN(0.95f, 0.95f, 0.95f), kColourV(0.3f, 0.85f, 1.0f), kColourL(1.0f, 0.85f, 0.2f),
    kColourR(1.0f, 0.35f, 0.9f), kColourShadow(0.35f, 0.45f, 1.0f);

ImU32 im_colour(const glm::vec3& c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f)); }

// The light's own factors: d and att, the spot cone; "" prefix when both are 1 by construction.
std::string caster_factors_text(const PhongLight& l, const PhongLightTerms& t) {
  const bool attenuated = l.type != LightType::Directional && l.attenuation != glm::dvec3(1, 0, 0);
  if (l.type == LightType::Directional) ImGui::Text("directional: L = -normalize(direction), att = 1");
  if (attenuated) {
    const glm::dvec3 k = l.attenuation;
    ImGui::TextWrapped("d = %.4f, att = 1/(k_c + k_l*d + k_q*d^2) = 1/(%g + %g*%.4f + %g*%.4f^2) = %.4g",
                       t.distance, k.x, k.y, t.distance, k.z, t.distance, t.attenuation);
  }
  if (l.type == LightType::Spot) {
    ImGui::Text("spot axis = %s, P = %s", v3(glm::normalize(l.direction)).c_str(), v3(l.position).c_str());
    const double off_axis = glm::degrees(std::acos(std::clamp(t.spot_cos, -1.0, 1.0)));
    if (t.spot > 0 || t.spot_cos >= std::cos(glm::radians(l.cutoff_deg)))
      ImGui::TextWrapped(
          "spot: s = dot(-L, axis) = %.4f (%.1f deg off the axis, cutoff %.1f): s^e = %.4f^%g = %.4f",
          t.spot_cos, off_axis, l.cutoff_deg, t.spot_cos, l.spot_exponent, t.spot);
    else
      ImGui::TextWrapped("spot: s = %.4f (%.1f deg off the axis) is outside the %.1f deg cone: spot = 0",
                         t.spot_cos, off_axis, l.cutoff_deg);
  }
  if (!attenuated && l.type != LightType::Spot) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.4g * ", t.attenuation * t.spot);
  return b;
}

void light_terms_text(const PhongMaterial& m, const PhongLight& l, const PhongLightTerms& t,
                      const PhongDetail& d, const PhongTerms& terms, bool blinn) {
  ImGui::Text("L = %s   %s = %s", v3(t.to_light).c_str(), blinn ? "H" : "R",
              v3(blinn ? t.half_vector : t.reflected).c_str());
  ImGui::Text("angle(N,L) = %.1f deg, cos(N,L) = %.4f", angle_deg(d.normal, t.to_light), t.cos_nl);
  if (blinn)
    ImGui::Text("angle(N,H) = %.1f deg, cos(N,H) = %.4f (clamped at 0)", angle_deg(d.normal, t.half_vector),
                t.cos_nh);
  else
    ImGui::Text("angle(V,R) = %.1f deg, cos(V,R) = %.4f (clamped at 0)", angle_deg(t.reflected, d.to_viewer),
                t.cos_vr);
  const std::string k = caster_factors_text(l, t);  // "att*spot * " in numbers, or ""
  const char* ks = k.empty() ? "" : "att*spot*";
  const double cos_s = blinn ? t.cos_nh : t.cos_vr;
  const bool has_h = !blinn || glm::dot(t.half_vector, t.half_vector) > 0;
  const bool lit = (t.cos_nl > 0 || terms.ungated_specular) && has_h;
  const double spec_factor = lit ? specular_power(cos_s, m.shininess) : 0.0;
  const char* off = " (switched off)";
  ImGui::TextWrapped("I_a = %sm_a*l_a = %s%s * %s = %s%s", ks, k.c_str(), v3(m.ambient).c_str(),
                     v3(l.ambient).c_str(), v3(t.ambient).c_str(), terms.ambient ? "" : off);
  ImGui::TextWrapped("I_d = %sm_d*l_d*cos(N,L) = %s%s * %s * %.4f = %s%s", ks, k.c_str(),
                     v3(m.diffuse).c_str(), v3(l.diffuse).c_str(), std::max(t.cos_nl, 0.0),
                     v3(t.diffuse).c_str(), terms.diffuse ? "" : off);
  ImGui::TextWrapped("I_s = %sm_s*l_s*cos^a(%s) = %s%s * %s * %.4f^%g = %s * %.4g = %s%s", ks,
                     blinn ? "N,H" : "V,R", k.c_str(), v3(m.specular).c_str(), v3(l.specular).c_str(), cos_s,
                     m.shininess, v3(m.specular * l.specular).c_str(), spec_factor, v3(t.specular).c_str(),
                     terms.specular ? "" : off);
  if (!has_h) ImGui::TextDisabled("L + V = 0: no half vector, I_s = 0");
  if (!(t.cos_nl > 0))
    ImGui::TextDisabled(terms.ungated_specular ? "light behind the face: ungated, I_s kept"
                                               : "light behind the face: I_d = I_s = 0 (gated)");
}

}  // namespace

void ViewerCore::update_probe(int fb_w, int fb_h) {
  if (probe_request_) {
    const auto [x, y] = *probe_request_;
    probe_request_.reset();
    if (x >= 0 && y >= 0 && x < fb_w && y < fb_h) {
      // The click: the same evaluation as `phongview probe` at that pixel; its O is kept.
      probe_ =
          ViewerProbe{x, y, probe_pixel(scene_, raycaster(), fb_w, fb_h, x, y, effective_terms(ui_)), {}};
      probe_->anchor = probe_->result.hit;
      probe_->result.rendered_rgb8 = gl::read_bound_pixel_rgb8(x, y, fb_h);
      return;
    }
  }
  if (!probe_) return;
  if (probe_->anchor) {
    // Every later frame: O itself, where it projects now, so orbit, pan and zoom
    // keep explaining the same point (and the sliders' changes at it).
    PointProbe pp = probe_point(scene_, raycaster(), fb_w, fb_h, *probe_->anchor, effective_terms(ui_));
    probe_->visibility = pp.visibility;
    probe_->x = pp.probe.x;
    probe_->y = pp.probe.y;
    probe_->result = std::move(pp.probe);
    if (probe_->visibility == ProbeVisibility::Visible)
      probe_->result.rendered_rgb8 = gl::read_bound_pixel_rgb8(probe_->x, probe_->y, fb_h);
    return;
  }
  if (probe_->x >= fb_w || probe_->y >= fb_h) return;
  // A background click has no point to follow: its pixel is probed again.
  probe_->result = probe_pixel(scene_, raycaster(), fb_w, fb_h, probe_->x, probe_->y, effective_terms(ui_));
  probe_->result.rendered_rgb8 = gl::read_bound_pixel_rgb8(probe_->x, probe_->y, fb_h);
}

void ViewerCore::draw_overlays() {
  std::vector<OverlayVertex> lines;
  const glm::dvec3 origin = renderer_->origin();
  const double radius = renderer_->scene_radius();
  append_light_markers(lines, scene_.lights, 0.04 * radius, origin);
  append_light_directions(lines, scene_.lights, scene_bounds(scene_).centre(), radius, origin);
  if (probe_ && probe_->result.hit) {
    const PixelProbe& p = probe_->result;
    const glm::dvec3 o = p.hit->point;
    const double len = 0.5 * radius;
    append_arrow(lines, o, p.detail.normal, len, kColourN, origin);
    append_arrow(lines, o, p.detail.to_viewer, len, kColourV, origin);
    const bool blinn = scene_.render.specular_model == SpecularModel::Blinn;
    // docs/contract.md, Light casters and shadows: a shadowed light's ray, from O to its blocker.
    for (const ShadowRay& r : p.shadows)
      if (r.blocker)
        append_arrow(lines, o, glm::normalize(r.blocker->point - o), r.blocker->t, kColourShadow, origin);
    for (const auto& t : p.detail.lights) {
      append_arrow(lines, o, t.to_light, len, kColourL, origin);
      append_arrow(lines, o, blinn ? t.half_vector : t.reflected, len, kColourR, origin);
    }
  }
  append_face_construction(lines);
  lines_.draw(renderer_->programs(), renderer_->view_projection(), lines);
  const ImGuiIO& io = ImGui::GetIO();
  if (ui_.show_ui) probe_labels(io.DisplaySize.x, io.DisplaySize.y);  // ImGui draws in window coordinates
  if (ui_.show_ui) face_labels(io.DisplaySize.x, io.DisplaySize.y);
}

void ViewerCore::probe_labels(float win_w, float win_h) {
  if (!probe_ || !probe_->result.hit) return;
  const PixelProbe& p = probe_->result;
  const glm::dvec3 o = p.hit->point;
  const double len = 0.5 * renderer_->scene_radius() * 1.08;  // just past the arrow tips
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const auto label = [&](const glm::dvec3& w, const glm::vec3& c, const std::string& text) {
    const glm::vec4 clip = renderer_->view_projection() * glm::vec4(glm::vec3(w - renderer_->origin()), 1.0f);
    if (clip.w <= 0.0f) return;
    const ImVec2 s((clip.x / clip.w * 0.5f + 0.5f) * win_w, (0.5f - clip.y / clip.w * 0.5f) * win_h);
    dl->AddText(ImVec2(s.x - 4, s.y - 7), im_colour(c), text.c_str());
  };
  label(o, glm::vec3(1.0f), "O");
  label(o + p.detail.normal * len, kColourN, "N");
  label(o + p.detail.to_viewer * len, kColourV, "V");
  const bool many = p.detail.lights.size() > 1;
  for (std::size_t i = 0; i < p.detail.lights.size(); ++i) {
    const std::string n = many ? std::to_string(i) : "";
    label(o + p.detail.lights[i].to_light * len, kColourL, "L" + n);
    const bool blinn = scene_.render.specular_model == SpecularModel::Blinn;
    label(o + (blinn ? p.detail.lights[i].half_vector : p.detail.lights[i].reflected) * len, kColourR,
          (blinn ? "H" : "R") + n);
    if (i < p.shadows.size() && p.shadows[i].blocker)
      label(p.shadows[i].blocker->point, kColourShadow, "B" + n);
  }
}

void ViewerCore::probe_panel() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - 8, 8), ImGuiCond_Always,
                          ImVec2(1, 0));  // kept at the right edge as it grows
  ImGui::SetNextWindowSize(
      ImVec2(std::min(500.0f, io.DisplaySize.x * 0.45f), 0.0f));  // height 0: fit the content
  ImGui::SetNextWindowBgAlpha(0.92f);
  if (!ImGui::Begin("Probe: point O")) {
    ImGui::End();
    return;
  }
  ImGui::PushTextWrapPos(0.0f);  // wrap at the window's edge
  if (!probe_) {
    ImGui::TextWrapped("Click a point of the surface (without dragging) to explain its pixel.");
  } else {
    const PixelProbe& p = probe_->result;
    if (probe_->visibility == ProbeVisibility::Visible) ImGui::Text("pixel (%d, %d)", p.x, p.y);
    else if (probe_->visibility == ProbeVisibility::Hidden)
      ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1),
                         "O is hidden: another face is in front of it (pixel (%d, %d))", p.x, p.y);
    else ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "O is off screen");
    if (!p.hit) {
      ImGui::Text("background: %s", v3(p.total).c_str());
    } else {
      const SceneObject& obj = scene_.objects[p.hit->object];
      ImGui::Text("object %zu \"%s\", face %zu", p.hit->object, obj.name.c_str(), p.hit->face);
      ImGui::Text("O = %s", v3(p.hit->point).c_str());
      ImGui::Text("N = %s   V = %s", v3(p.detail.normal).c_str(), v3(p.detail.to_viewer).c_str());
      for (std::size_t i = 0; i < p.detail.lights.size() && i < scene_.lights.size(); ++i) {
        ImGui::Separator();
        ImGui::Text("light %zu (%s)", i, light_type_name(scene_.lights[i].type));
        light_terms_text(obj.material, scene_.lights[i], p.detail.lights[i], p.detail, effective_terms(ui_),
                         scene_.render.specular_model == SpecularModel::Blinn);
        if (i < p.shadows.size() && p.shadows[i].blocker) {
          const SurfaceHit& b = *p.shadows[i].blocker;
          ImGui::TextWrapped(
              "shadow ray: blocked by object %zu \"%s\", face %zu at B = %s: vis = 0, I_d = I_s = 0",
              b.object, scene_.objects[b.object].name.c_str(), b.face, v3(b.point).c_str());
        } else if (i < p.shadows.size()) {
          ImGui::TextDisabled("shadow ray: reaches the light, vis = 1");
        }
      }
      ImGui::Separator();
      const bool extra = p.detail.emission != rgb(0.0) || p.detail.scene_ambient != rgb(0.0);
      if (extra)
        ImGui::TextWrapped("m_e = %s   m_a*g_a = %s * %s = %s", v3(p.detail.emission).c_str(),
                           v3(obj.material.ambient).c_str(), v3(scene_.ambient).c_str(),
                           v3(p.detail.scene_ambient).c_str());
      ImGui::Text("I = %ssum over lights = %s", extra ? "m_e + m_a*g_a + " : "", v3(p.total).c_str());
    }
    ImGui::Text("predicted 8-bit: (%d, %d, %d)", p.expected_rgb8[0], p.expected_rgb8[1], p.expected_rgb8[2]);
    if (p.rendered_rgb8)
      ImGui::Text("rendered there:  (%d, %d, %d)%s", (*p.rendered_rgb8)[0], (*p.rendered_rgb8)[1],
                  (*p.rendered_rgb8)[2],
                  ui_.view != ViewMode::Lit    ? "  (a false-colour view is shown)"
                  : scene_.render.show_normals ? "  (normals overlay included)"
                                               : "");
    if (ImGui::SmallButton("clear probe")) {
      probe_.reset();
      ui_.scene_changed = true;
    }
  }
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace pv
