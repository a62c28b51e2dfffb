#pragma once
// Reading and writing the fields of a project document (core/project/project_json.h): each
// reader checks the field's type and range and names the field in its error ("clips[2].path
// is missing"), so a hand-edited or damaged project is refused with the place to look.
// Errors are FormatProblem, turned into FileError(file, 0, what()) at the file boundary.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace chaoreo::json_fields {

// A problem inside the document; becomes FileError(file, 0, what()) at the boundary.
class FormatProblem : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- writing ----

// {"absolute": ..., "relative": ...}: the relative path (against `baseDir`) wins on load when
// that file exists, so a project folder moved with its clips still opens.
nlohmann::json pathToJson(const std::filesystem::path& path, const std::filesystem::path& baseDir);
nlohmann::json vectorToJson(const Eigen::Vector3d& v);

// ---- reading ----

// The names errors give: "where.key" and "where[i]".
std::string child(const std::string& where, std::string_view key);
std::string element(const std::string& where, std::size_t i);

const nlohmann::json& member(const nlohmann::json& object, std::string_view key,
                             const std::string& where);
const nlohmann::json& arrayMember(const nlohmann::json& object, std::string_view key,
                                  const std::string& where);
// An array of at most `limit` entries (docs/limits.md), checked before anything is built
// from it.
const nlohmann::json& arrayMemberAtMost(const nlohmann::json& object, std::string_view key,
                                        const std::string& where, std::size_t limit);

long long asInteger(const nlohmann::json& v, const std::string& where);
int asInt(const nlohmann::json& v, const std::string& where);        // in int's range
double asDouble(const nlohmann::json& v, const std::string& where);  // finite

int intMember(const nlohmann::json& o, std::string_view key, const std::string& where);
double doubleMember(const nlohmann::json& o, std::string_view key, const std::string& where);
bool boolMember(const nlohmann::json& o, std::string_view key, const std::string& where);
std::string stringMember(const nlohmann::json& o, std::string_view key, const std::string& where);
Eigen::Vector3d vectorMember(const nlohmann::json& o, std::string_view key,
                             const std::string& where);
std::vector<int> intArrayMember(const nlohmann::json& o, std::string_view key,
                                const std::string& where);

// A path written by pathToJson: relative (against baseDir) if that file exists, else
// absolute; a missing file keeps the absolute path so the editor can say where the clip used
// to be.
std::filesystem::path pathMember(const nlohmann::json& o, std::string_view key,
                                 const std::string& where, const std::filesystem::path& baseDir);

}  // namespace chaoreo::json_fields
