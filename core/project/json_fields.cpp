#include "core/project/json_fields.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <system_error>

namespace chaoreo::json_fields {

namespace fs = std::filesystem;
using nlohmann::json;

json pathToJson(const fs::path& path, const fs::path& baseDir) {
  json out = json::object();
  const fs::path absolute = path.empty() ? path : fs::absolute(path).lexically_normal();
  out["absolute"] = absolute.generic_string();
  std::string relative;
  if (!absolute.empty() && !baseDir.empty()) {
    relative =
        absolute.lexically_relative(fs::absolute(baseDir).lexically_normal()).generic_string();
  }
  out["relative"] = relative;
  return out;
}

json vectorToJson(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

std::string child(const std::string& where, std::string_view key) {
  return where.empty() ? std::string(key) : where + "." + std::string(key);
}
std::string element(const std::string& where, std::size_t i) {
  return fmt::format("{}[{}]", where, i);
}

const json& member(const json& object, std::string_view key, const std::string& where) {
  if (!object.is_object()) throw FormatProblem(where + " is not an object");
  auto it = object.find(key);
  if (it == object.end()) throw FormatProblem(child(where, key) + " is missing");
  return *it;
}

const json& arrayMember(const json& object, std::string_view key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_array()) throw FormatProblem(child(where, key) + " is not an array");
  return v;
}

const json& arrayMemberAtMost(const json& object, std::string_view key, const std::string& where,
                              std::size_t limit) {
  const json& v = arrayMember(object, key, where);
  if (v.size() > limit) {
    throw FormatProblem(
        fmt::format("{} has {} entries, over the limit of {}", child(where, key), v.size(), limit));
  }
  return v;
}

long long asInteger(const json& v, const std::string& where) {
  if (!v.is_number_integer()) throw FormatProblem(where + " is not an integer");
  return v.get<long long>();
}

int asInt(const json& v, const std::string& where) {
  const long long value = asInteger(v, where);
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    throw FormatProblem(fmt::format("{} = {} is out of range", where, value));
  }
  return static_cast<int>(value);
}

double asDouble(const json& v, const std::string& where) {
  if (!v.is_number()) throw FormatProblem(where + " is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw FormatProblem(where + " is not finite");
  return d;
}

int intMember(const json& o, std::string_view key, const std::string& where) {
  return asInt(member(o, key, where), child(where, key));
}
double doubleMember(const json& o, std::string_view key, const std::string& where) {
  return asDouble(member(o, key, where), child(where, key));
}
bool boolMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = member(o, key, where);
  if (!v.is_boolean()) throw FormatProblem(child(where, key) + " is not true or false");
  return v.get<bool>();
}
std::string stringMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = member(o, key, where);
  if (!v.is_string()) throw FormatProblem(child(where, key) + " is not a string");
  return v.get<std::string>();
}

Eigen::Vector3d vectorMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = arrayMember(o, key, where);
  const std::string at = child(where, key);
  if (v.size() != 3) throw FormatProblem(at + " does not have 3 numbers");
  return {asDouble(v[0], element(at, 0)), asDouble(v[1], element(at, 1)),
          asDouble(v[2], element(at, 2))};
}

std::vector<int> intArrayMember(const json& o, std::string_view key, const std::string& where) {
  const json& v = arrayMember(o, key, where);
  const std::string at = child(where, key);
  std::vector<int> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(asInt(v[i], element(at, i)));
  return out;
}

fs::path pathMember(const json& o, std::string_view key, const std::string& where,
                    const fs::path& baseDir) {
  const json& p = member(o, key, where);
  const std::string at = child(where, key);
  const std::string absolute = stringMember(p, "absolute", at);
  const std::string relative = stringMember(p, "relative", at);
  std::error_code ec;
  if (!relative.empty() && !baseDir.empty()) {
    const fs::path candidate = (fs::absolute(baseDir) / relative).lexically_normal();
    if (fs::exists(candidate, ec)) return candidate;
  }
  if (!absolute.empty()) return fs::path(absolute);
  if (!relative.empty() && !baseDir.empty())
    return (fs::absolute(baseDir) / relative).lexically_normal();
  return {};
}

}  // namespace chaoreo::json_fields
