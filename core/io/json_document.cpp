#include "core/io/json_document.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/io/file_error.h"
#include "core/io/text_file.h"

namespace chaoreo {

namespace {

using nlohmann::json;

// Byte offset of the first bracket that opens level maxDepth + 1, outside strings, or npos.
// Scanned before parsing so that a file of nested brackets never becomes a deep tree (whose
// destructor and dump recurse once per level).
std::size_t tooDeepAt(std::string_view text, int maxDepth) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

// The byte where a number too large for a double starts (nlohmann reports no position).
std::size_t hugeNumberAt(std::string_view text) {
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
      continue;
    }
    if (c != '-' && !std::isdigit(static_cast<unsigned char>(c))) continue;
    std::size_t end = i;
    while (end < text.size() &&
           (std::isdigit(static_cast<unsigned char>(text[end])) ||
            std::string_view("+-.eE").find(text[end]) != std::string_view::npos))
      ++end;
    const std::string number(text.substr(i, end - i));
    char* stop = nullptr;
    const double v = std::strtod(number.c_str(), &stop);
    if (std::abs(v) == HUGE_VAL) return i;
    i = end - 1;
  }
  return 0;
}

}  // namespace

int lineOfByte(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

json parseJsonDocument(std::string_view text, const std::string& fileName, const JsonLimits& limits,
                       std::string_view what, int firstLine) {
  const auto lineAt = [&](std::size_t byte) { return firstLine - 1 + lineOfByte(text, byte); };
  if (text.size() > limits.maxBytes) {
    throw FileError(fileName, 0,
                    fmt::format("{} bytes, over the limit of {}", text.size(), limits.maxBytes));
  }
  if (const std::size_t at = tooDeepAt(text, limits.maxDepth); at != std::string_view::npos) {
    throw FileError(fileName, lineAt(at),
                    fmt::format("JSON nested deeper than {} levels", limits.maxDepth));
  }
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const bool truncated = e.byte >= text.size();
    throw FileError(fileName, lineAt(e.byte == 0 ? 0 : e.byte - 1),
                    truncated ? fmt::format("truncated: the JSON ends before the {} does", what)
                              : std::string("corrupt JSON: ") + e.what());
  } catch (const json::exception& e) {
    // Not a syntax error: a number too large for a double ("1e999"), found by fuzzing.
    throw FileError(fileName, lineAt(hugeNumberAt(text)), std::string("corrupt JSON: ") + e.what());
  }
}

json readJsonFile(const std::filesystem::path& path, const JsonLimits& limits,
                  std::string_view what) {
  const std::string text = readWholeFile(path, limits.maxBytes);
  return parseJsonDocument(text, path.string(), limits, what);
}

}  // namespace chaoreo
