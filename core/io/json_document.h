#pragma once
// The one way every JSON loader reads its file (project, autosave, vocabulary, variation
// record, grammar model): the same size and nesting limits, checked before the tree is built,
// and the same errors, FileError(file, line, problem) with the line where the text goes wrong.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace chaoreo {

struct JsonLimits {
  std::uintmax_t maxBytes = std::uintmax_t{1} << 30;  // as kMaxInputFileBytes
  int maxDepth = 64;                                  // nested arrays and objects
};

// Parses `text` (of `fileName`; its first line is `firstLine`). Throws FileError:
//   over maxBytes                 line 0, "N bytes, over the limit of M"
//   nested deeper than maxDepth   the line of the bracket, "JSON nested deeper than N levels"
//   ends early                    the last line, "truncated: the JSON ends before the <what> does"
//   a syntax error                its line, "corrupt JSON: ..."
//   a number beyond a double      its line, "corrupt JSON: number ... is out of range"
// `what` names the document in the truncation message ("project", "model", ...).
nlohmann::json parseJsonDocument(std::string_view text, const std::string& fileName,
                                 const JsonLimits& limits, std::string_view what = "document",
                                 int firstLine = 1);

// readWholeFile (with limits.maxBytes) + parseJsonDocument.
nlohmann::json readJsonFile(const std::filesystem::path& path, const JsonLimits& limits,
                            std::string_view what = "document");

// 1-based line of byte offset `byte` in `text`.
int lineOfByte(std::string_view text, std::size_t byte);

}  // namespace chaoreo
