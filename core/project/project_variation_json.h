#pragma once
// A project's variation in its JSON form (docs/project-format.md): its parameters, order,
// scored transitions and accepted fills, with their postures in full. Part of the project
// document (project_json.h); errors are json_fields::FormatProblem naming the field.

#include <nlohmann/json.hpp>
#include <string>

#include "core/project/project.h"

namespace chaoreo {

nlohmann::json variationToJson(const ProjectVariation& v);
// `where` names the variation in errors ("variations[3]").
ProjectVariation variationFromJson(const nlohmann::json& o, const std::string& where);

}  // namespace chaoreo
