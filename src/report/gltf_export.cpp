// glTF 2.0 binary writer (Khronos glTF 2.0 specification: Sections 3.6 buffers/accessors,
// 3.11 animations, 4.4 GLB container).
#include <papilio/report/animation_export.hpp>

#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include <papilio/core/json_text.hpp>

#include "report/butterfly_mesh.hpp"
#include "report/export_common.hpp"

namespace papilio::report {
namespace {

using nlohmann::json;
constexpr int k_float = 5126, k_ushort = 5123;
constexpr int k_array_buffer = 34962, k_element_array_buffer = 34963;
constexpr double k_m_per_mm = 1e-3;

// Accumulates the binary chunk and the bufferViews / accessors that describe it.
class GlbBuilder {
 public:
  json doc = json::object();

  int add_view(const void* data, std::size_t bytes, int target) {
    const std::size_t offset = m_bin.size();
    m_bin.append(static_cast<const char*>(data), bytes);
    m_bin.resize((m_bin.size() + 3) / 4 * 4, '\0');
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target) view["target"] = target;
    doc["bufferViews"].push_back(view);
    return int(doc["bufferViews"].size() - 1);
  }

  // Float accessor over rows of `width` components, with min and max per component.
  int add_floats(const std::vector<float>& values, int width, int target) {
    const int view = add_view(values.data(), values.size() * sizeof(float), target);
    json lo = json::array(), hi = json::array();
    for (int k = 0; k < width; ++k) {
      float a = values[std::size_t(k)], b = a;
      for (std::size_t i = std::size_t(k); i < values.size(); i += std::size_t(width)) {
        a = std::min(a, values[i]);
        b = std::max(b, values[i]);
      }
      lo.push_back(a);
      hi.push_back(b);
    }
    static const char* const k_types[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    return add_accessor({{"bufferView", view}, {"componentType", k_float},
                         {"count", values.size() / std::size_t(width)}, {"type", k_types[width]},
                         {"min", lo}, {"max", hi}});
  }

  int add_indices(const std::vector<std::uint16_t>& indices) {
    const int view = add_view(indices.data(), indices.size() * 2, k_element_array_buffer);
    return add_accessor({{"bufferView", view}, {"componentType", k_ushort}, {"count", indices.size()}, {"type", "SCALAR"}});
  }

  std::string finish() {
    doc["buffers"] = json::array({{{"byteLength", m_bin.size()}}});
    std::string text = json_text(doc);
    text.resize((text.size() + 3) / 4 * 4, ' ');
    std::string out;
    const std::uint32_t total = std::uint32_t(12 + 8 + text.size() + 8 + m_bin.size());
    append_u32(out, 0x46546C67u);  // "glTF"
    append_u32(out, 2);
    append_u32(out, total);
    append_u32(out, std::uint32_t(text.size()));
    append_u32(out, 0x4E4F534Au);  // "JSON"
    out += text;
    append_u32(out, std::uint32_t(m_bin.size()));
    append_u32(out, 0x004E4942u);  // "BIN\0"
    out += m_bin;
    return out;
  }

 private:
  int add_accessor(json accessor) {
    doc["accessors"].push_back(std::move(accessor));
    return int(doc["accessors"].size() - 1);
  }
  static void append_u32(std::string& out, std::uint32_t v) {
    for (int b = 0; b < 4; ++b) out.push_back(char((v >> (8 * b)) & 0xFF));
  }
  std::string m_bin;
};

json material(const char* name, std::array<double, 4> rgba, bool double_sided) {
  return {{"name", name}, {"doubleSided", double_sided},
          {"pbrMetallicRoughness", {{"baseColorFactor", rgba}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}};
}

int add_mesh(GlbBuilder& b, const char* name, const detail::Mesh& mesh, int material_index) {
  std::vector<float> pos, nrm;
  for (std::size_t i = 0; i < mesh.positions_mm.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      pos.push_back(float(mesh.positions_mm[i][k] * k_m_per_mm));
      nrm.push_back(mesh.normals[i][k]);
    }
  const int p = b.add_floats(pos, 3, k_array_buffer);
  const int n = b.add_floats(nrm, 3, k_array_buffer);
  const int idx = b.add_indices(mesh.indices);
  b.doc["meshes"].push_back({{"name", name},
      {"primitives", json::array({{{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"indices", idx}, {"material", material_index}}})}});
  return int(b.doc["meshes"].size() - 1);
}

std::vector<double> quat_xyzw(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }

void add_meshes_and_nodes(GlbBuilder& b, const Rig& rig) {
  b.doc["materials"] = json::array({material("body", {0.12, 0.08, 0.05, 1.0}, false),
                                    material("forewing", {0.05, 0.05, 0.06, 1.0}, true),
                                    material("hindwing", {0.10, 0.07, 0.07, 1.0}, true)});
  const double span_mm = detail::forewing_span_mm(rig);
  const RigPose& first = rig.poses.front();
  const Eigen::Vector3d t_m = first.p_world_thorax_mm * k_m_per_mm;
  json body = {{"name", "thorax"}, {"mesh", add_mesh(b, "body", detail::body_mesh(detail::body_length_mm(rig)), 0)},
               {"translation", {t_m.x(), t_m.y(), t_m.z()}},
               {"rotation", quat_xyzw(first.q_world_body)}, {"children", {1, 2, 3, 4}}};
  b.doc["nodes"].push_back(body);
  for (std::size_t w = 0; w < k_wing_count; ++w) {
    const Wing wing = Wing(w);
    const int mat = w < 2 ? 1 : 2;
    const int mesh = add_mesh(b, wing_name(wing), detail::wing_mesh(wing, span_mm), mat);
    b.doc["nodes"].push_back({{"name", wing_name(wing)}, {"mesh", mesh}, {"rotation", quat_xyzw(first.q_body_wing[w])}});
  }
  b.doc["scenes"] = json::array({{{"name", "papilio"}, {"nodes", {0}}}});
  b.doc["scene"] = 0;
}

void add_channel(GlbBuilder& b, json& anim, int input, const std::vector<float>& values, int width, int node, const char* path) {
  const int output = b.add_floats(values, width, 0);
  anim["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
  anim["channels"].push_back({{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
}

void add_animation(GlbBuilder& b, const Rig& rig) {
  std::vector<float> times, translation, body;
  std::array<std::vector<float>, k_wing_count> wings;
  for (std::size_t i = 0; i < rig.poses.size(); ++i) {
    const RigPose& p = rig.poses[i];
    times.push_back(float(double(i) / rig.rate_hz));
    for (int k = 0; k < 3; ++k) translation.push_back(float(p.p_world_thorax_mm[k] * k_m_per_mm));
    for (double v : quat_xyzw(p.q_world_body)) body.push_back(float(v));
    for (std::size_t w = 0; w < k_wing_count; ++w)
      for (double v : quat_xyzw(p.q_body_wing[w])) wings[w].push_back(float(v));
  }
  json anim = {{"name", "flight"}, {"samplers", json::array()}, {"channels", json::array()}};
  const int input = b.add_floats(times, 1, 0);
  add_channel(b, anim, input, translation, 3, 0, "translation");
  add_channel(b, anim, input, body, 4, 0, "rotation");
  for (std::size_t w = 0; w < k_wing_count; ++w) add_channel(b, anim, input, wings[w], 4, int(w + 1), "rotation");
  b.doc["animations"] = json::array({anim});
}

}  // namespace

Expected<std::string> glb_bytes(const Capture& capture, const AnimationOptions& options, AnimationSummary* summary) {
  PAPILIO_TRY(const Rig rig, detail::rig_for_export(capture, options));
  GlbBuilder b;
  b.doc["asset"] = {{"version", "2.0"}, {"generator", std::string("papilio ") + PAPILIO_VERSION}};
  b.doc["extras"] = {{"source", capture.metadata.count("source") ? capture.metadata.at("source") : ""},
                     {"units", "metres, +Y up (capture +Z up converted: x, y, z -> x, z, -y)"},
                     {"rate_hz", rig.rate_hz}};
  add_meshes_and_nodes(b, rig);
  add_animation(b, rig);
  std::string bytes = b.finish();
  if (summary) *summary = detail::summarize(rig, bytes.size());
  return bytes;
}

}  // namespace papilio::report
