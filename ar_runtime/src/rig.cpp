#include "c3d/ar_runtime/rig.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "c3d/ar_runtime/ar_error.h"
#include "c3d/ar_runtime/tag_family.h"
#include "c3d/core/journal/record_validation.h"

namespace c3d::ar {

Eigen::Isometry3d RigTag::owner_from_tag() const {
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = center;
  return t;
}

std::array<Vec3, 4> RigTag::corners() const {
  const double h = 0.5 * size;
  return {center - h * x + h * y, center + h * x + h * y, center + h * x - h * y, center - h * x - h * y};
}

const RigDevice* Rig::device(const std::string& name) const {
  for (const auto& d : devices)
    if (d.name == name) return &d;
  return nullptr;
}

namespace {

nlohmann::ordered_json tag_json(const RigTag& t) {
  nlohmann::ordered_json j;
  j["id"] = t.id;
  j["size"] = t.size;
  j["center"] = {t.center.x(), t.center.y(), t.center.z()};
  j["x"] = {t.x.x(), t.x.y(), t.x.z()};
  j["y"] = {t.y.x(), t.y.y(), t.y.z()};
  return j;
}

struct Parser {
  std::string source;
  int code_count = 0;
  std::set<int> ids;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw ArError(source + ": " + where + ": " + what);
  }

  Vec3 vec(const nlohmann::ordered_json& j, const std::string& where, const char* key) const {
    if (!j.contains(key)) fail(where, std::string("missing \"") + key + "\"");
    const auto& v = j[key];
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      fail(where, std::string("\"") + key + "\" must be [x, y, z]");
    Vec3 r(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!r.allFinite()) fail(where, std::string("\"") + key + "\" must be finite");
    return r;
  }

  int tag_id(const nlohmann::ordered_json& v, const std::string& where) {
    if (!v.is_number_integer()) fail(where, "a tag id must be an integer");
    const int id = v.get<int>();
    if (id < 0 || id >= code_count)
      fail(where, "tag id " + std::to_string(id) + " is not in the family (0.." +
                      std::to_string(code_count - 1) + ")");
    if (!ids.insert(id).second) fail(where, "tag id " + std::to_string(id) + " is used twice in the rig");
    return id;
  }

  RigTag tag(const nlohmann::ordered_json& j, const std::string& where) {
    if (!j.is_object()) fail(where, "a tag must be an object");
    RigTag t;
    if (!j.contains("id")) fail(where, "missing \"id\"");
    t.id = tag_id(j["id"], where);
    const std::string w = where + " (tag " + std::to_string(t.id) + ")";
    if (!j.contains("size") || !j["size"].is_number()) fail(w, "needs a numeric \"size\" (metres)");
    t.size = j["size"].get<double>();
    if (!(t.size > 0) || !std::isfinite(t.size)) fail(w, "\"size\" must be positive");
    t.center = vec(j, w, "center");
    t.x = j.contains("x") ? vec(j, w, "x") : Vec3::UnitX();
    t.y = j.contains("y") ? vec(j, w, "y") : Vec3::UnitY();
    if (std::abs(t.x.norm() - 1) > 1e-6 || std::abs(t.y.norm() - 1) > 1e-6)
      fail(w, "\"x\" and \"y\" must be unit vectors");
    if (std::abs(t.x.dot(t.y)) > 1e-6) fail(w, "\"x\" and \"y\" must be orthogonal");
    return t;
  }

  std::vector<RigTag> tags(const nlohmann::ordered_json& owner, const std::string& where) {
    if (!owner.is_object() || !owner.contains("tags") || !owner["tags"].is_array() || owner["tags"].empty())
      fail(where, "needs a non-empty \"tags\" array");
    std::vector<RigTag> out;
    for (std::size_t i = 0; i < owner["tags"].size(); ++i)
      out.push_back(tag(owner["tags"][i], where + " tag " + std::to_string(i)));
    return out;
  }
};

void check_device_name(const Parser& p, const std::string& name, const std::string& where) {
  if (!journal::is_valid_device_name(name))
    p.fail(where, "'" + name + "' is not a device name (a letter, then letters, digits or '_')");
}

}  // namespace

Rig parse_rig(const nlohmann::ordered_json& j, const std::string& source) {
  Parser p{source};
  if (!j.is_object()) p.fail("top level", "a rig is a JSON object");
  Rig rig;
  if (j.contains("family")) {
    if (!j["family"].is_string()) p.fail("family", "must be a string");
    rig.family = j["family"].get<std::string>();
  }
  try {
    p.code_count = TagFamily(rig.family).code_count();
  } catch (const ArError& e) {
    p.fail("family", e.what());
  }
  if (!j.contains("world")) p.fail("world", "missing: the world anchor's tags define the world frame");
  rig.world = p.tags(j["world"], "world");
  if (j.contains("camera_device")) {
    if (!j["camera_device"].is_string()) p.fail("camera_device", "must be a string");
    rig.camera_device = j["camera_device"].get<std::string>();
  }
  check_device_name(p, rig.camera_device, "camera_device");
  if (j.contains("devices")) {
    if (!j["devices"].is_object()) p.fail("devices", "must be an object of device names");
    for (auto it = j["devices"].begin(); it != j["devices"].end(); ++it) {
      const std::string where = "device " + it.key();
      check_device_name(p, it.key(), where);
      if (it.key() == rig.camera_device) p.fail(where, "is the camera_device; the camera has no tags");
      RigDevice d;
      d.name = it.key();
      d.tags = p.tags(it.value(), where);
      if (it.value().contains("button")) {
        const auto& b = it.value()["button"];
        if (!b.is_object() || !b.contains("tag")) p.fail(where, "\"button\" must be {\"tag\": id}");
        d.button_tag = p.tag_id(b["tag"], where + " button");
        if (b.contains("size")) {
          // Placement fields as for a tag; the id was checked above.
          nlohmann::ordered_json placed = b;
          placed.erase("when");
          placed.erase("tag");
          placed["id"] = *d.button_tag;
          p.ids.erase(*d.button_tag);
          d.button_placement = p.tag(placed, where + " button");
        }
        if (b.contains("when")) {
          if (b["when"] == "visible") d.button_when_hidden = false;
          else if (b["when"] == "hidden") d.button_when_hidden = true;
          else p.fail(where, "button \"when\" must be \"visible\" or \"hidden\"");
        }
      }
      rig.devices.push_back(std::move(d));
    }
  }
  std::sort(rig.devices.begin(), rig.devices.end(),
            [](const RigDevice& a, const RigDevice& b) { return a.name < b.name; });
  return rig;
}

Rig read_rig_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ArError("rig file " + path + ": cannot be opened");
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ArError("rig file " + path + ": not valid JSON (" + e.what() + ")");
  }
  return parse_rig(j, "rig file " + path);
}

nlohmann::ordered_json Rig::to_json() const {
  nlohmann::ordered_json j;
  j["family"] = family;
  auto w = nlohmann::ordered_json::array();
  for (const auto& t : world) w.push_back(tag_json(t));
  j["world"] = {{"tags", w}};
  nlohmann::ordered_json ds = nlohmann::ordered_json::object();
  for (const auto& d : devices) {
    auto ts = nlohmann::ordered_json::array();
    for (const auto& t : d.tags) ts.push_back(tag_json(t));
    nlohmann::ordered_json dj;
    dj["tags"] = ts;
    if (d.button_tag) {
      nlohmann::ordered_json b;
      b["tag"] = *d.button_tag;
      b["when"] = d.button_when_hidden ? "hidden" : "visible";
      if (d.button_placement) {
        auto t = tag_json(*d.button_placement);
        for (auto it = t.begin(); it != t.end(); ++it)
          if (it.key() != "id") b[it.key()] = it.value();
      }
      dj["button"] = b;
    }
    ds[d.name] = dj;
  }
  j["devices"] = ds;
  j["camera_device"] = camera_device;
  return j;
}

}  // namespace c3d::ar
