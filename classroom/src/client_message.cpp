#include "c3d/classroom/client_message.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "c3d/classroom/class_error.h"
#include "c3d/core/interaction/desktop_rig.h"

namespace c3d::classroom {

namespace {

using nlohmann::json;

double number(const json& j, const char* what) {
  if (!j.is_number()) throw ClassError(std::string(what) + " must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw ClassError(std::string(what) + " must be finite");
  return v;
}

double client_time(const json& msg) {
  const auto it = msg.find("t");
  if (it == msg.end()) throw ClassError("the message has no \"t\" (the client's clock in seconds)");
  const double t = number(*it, "\"t\"");
  if (std::abs(t) > kMaxClientTime) throw ClassError("\"t\" is out of range");
  return t;
}

template <std::size_t N>
std::array<double, N> numbers(const json& j, const char* what) {
  if (!j.is_array() || j.size() != N)
    throw ClassError(std::string(what) + " must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = number(j[i], what);
  return out;
}

/// pos and rot of a pose object, checked as a journal checks a sample's.
void read_pose(const json& s, const char* what, Vec3& pos, std::array<double, 4>& rot) {
  if (!s.contains("pos")) throw ClassError(std::string("the ") + what + " has no \"pos\"");
  if (!s.contains("rot")) throw ClassError(std::string("the ") + what + " has no \"rot\"");
  const auto p = numbers<3>(s["pos"], "\"pos\"");
  for (double v : p)
    if (std::abs(v) > kMaxCoordinate) throw ClassError("\"pos\" is more than 1000 m from the origin");
  pos = Vec3(p[0], p[1], p[2]);
  rot = numbers<4>(s["rot"], "\"rot\"");
  const double norm = std::sqrt(rot[0] * rot[0] + rot[1] * rot[1] + rot[2] * rot[2] + rot[3] * rot[3]);
  if (std::abs(norm - 1.0) > 1e-3)
    throw ClassError("\"rot\" is not a unit quaternion [w, x, y, z] (its norm is " + std::to_string(norm) + ")");
}

PlaceMessage place_of(const json& msg) {
  const json& p = msg["place"];
  if (!p.is_object()) throw ClassError("\"place\" must be an object");
  PlaceMessage out;
  out.t = client_time(msg);
  read_pose(p, "placement", out.pos, out.rot);
  return out;
}

SampleMessage sample_of(const json& msg) {
  const json& s = msg["sample"];
  if (!s.is_object()) throw ClassError("\"sample\" must be an object");
  SampleMessage out;
  out.t = client_time(msg);
  const auto dev = s.find("device");
  if (dev == s.end() || !dev->is_string()) throw ClassError("the sample has no \"device\"");
  const std::string d = dev->get<std::string>();
  if (d == "pen") out.device = interaction::DeviceType::Pen;
  else if (d == "pip") out.device = interaction::DeviceType::Pip;
  else if (d == "hmd") out.device = interaction::DeviceType::Hmd;
  else throw ClassError("unknown device \"" + d.substr(0, 32) + "\" (pen, pip or hmd)");
  read_pose(s, "sample", out.pos, out.rot);
  if (const auto b = s.find("buttons"); b != s.end()) {
    if (!b->is_number_integer() || b->get<int64_t>() < 0 || b->get<int64_t>() > 255)
      throw ClassError("\"buttons\" must be an integer bit mask from 0 to 255");
    out.buttons = b->get<int64_t>();
  }
  return out;
}

KeyMessage key_of(const json& msg) {
  KeyMessage out;
  out.t = client_time(msg);
  const json& k = msg["key"];
  if (!k.is_string()) throw ClassError("\"key\" must be a key name");
  out.key = k.get<std::string>();
  const auto& names = interaction::DesktopRig::key_names();
  if (std::find(names.begin(), names.end(), out.key) == names.end())
    throw ClassError("unknown key \"" + out.key.substr(0, 32) + "\" (the desktop key map's names)");
  const auto down = msg.find("down");
  if (down == msg.end() || !down->is_boolean()) throw ClassError("\"down\" must be true or false");
  out.down = down->get<bool>();
  return out;
}

}  // namespace

ClientMessage parse_client_message(std::string_view text) {
  json msg;
  try {
    msg = json::parse(text.begin(), text.end());
  } catch (const json::exception&) {
    throw ClassError("the message is not JSON");
  }
  if (!msg.is_object()) throw ClassError("the message must be a JSON object");
  if (msg.contains("sample")) return sample_of(msg);
  if (msg.contains("key")) return key_of(msg);
  if (msg.contains("place")) return place_of(msg);
  if (msg.contains("ping")) return PingMessage{number(msg["ping"], "\"ping\"")};
  throw ClassError("unknown message: it has no \"sample\", \"key\", \"place\" or \"ping\"");
}

}  // namespace c3d::classroom
