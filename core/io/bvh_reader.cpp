#include "core/io/bvh_reader.h"

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/io/cut_motion_error.h"
#include "core/io/file_error.h"
#include "core/io/file_signature.h"
#include "core/io/finite_check.h"
#include "core/io/text_file.h"

namespace chaoreo {

namespace {

constexpr bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// isBlank as a table, for the motion rows' inner loop.
constexpr std::array<bool, 256> kBlankTable = [] {
  std::array<bool, 256> table{};
  for (int c = 0; c < 256; ++c) table[c] = isBlank(static_cast<char>(c));
  return table;
}();
bool isBlankFast(char c) {
  return kBlankTable[static_cast<unsigned char>(c)];
}

// 10^k, exact in a double for k <= 22.
constexpr double kExactPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// The motion rows' common case, plain decimals like "-17.8049" or "0" (fast_float spent ~200
// instructions on each): with at most 15 digits, digits / 10^decimals is one correctly
// rounded division of two exact doubles (Clinger's fast path), so the value equals
// fast_float's bit for bit.
// Returns the end of the number, or nullptr to hand anything else (exponents, long digit
// strings, inf, nan, junk) to fast_float.
const char* parsePlainDecimal(const char* p, const char* end, double& value) {
  const bool negative = p != end && *p == '-';
  if (negative || (p != end && *p == '+')) ++p;
  std::uint64_t digits = 0;
  const char* const start = p;
  while (p != end && static_cast<unsigned>(*p - '0') < 10) {
    digits = digits * 10 + static_cast<unsigned>(*p - '0');
    ++p;
  }
  const char* const integerEnd = p;
  int decimals = 0;
  if (p != end && *p == '.') {
    const char* const fractionStart = ++p;
    while (p != end && static_cast<unsigned>(*p - '0') < 10) {
      digits = digits * 10 + static_cast<unsigned>(*p - '0');
      ++p;
    }
    decimals = static_cast<int>(p - fractionStart);
  }
  // At most 15 digits in all (leading zeros included) keeps digits below 10^15 < 2^53.
  const std::ptrdiff_t digitCount = (integerEnd - start) + decimals;
  if (digitCount == 0 || digitCount > 15) return nullptr;
  if (p != end && (*p == 'e' || *p == 'E')) return nullptr;
  const double magnitude = static_cast<double>(digits) / kExactPowersOfTen[decimals];
  value = negative ? -magnitude : magnitude;
  return p;
}

// A cursor over the text that knows its line number.
class Lexer {
 public:
  Lexer(std::string_view text, std::string_view source)
      : p_(text.data()), end_(text.data() + text.size()), source_(source) {}

  [[noreturn]] void fail(const std::string& problem) const { failAt(line_, problem); }
  [[noreturn]] void failAt(int line, const std::string& problem) const {
    throw FileError(std::string(source_), line, problem);
  }

  int line() const { return line_; }
  bool atEnd() {
    skipSpace();
    return p_ == end_;
  }

  // Next whitespace-separated token, or empty at end of input.
  std::string_view token() {
    skipSpace();
    const char* start = p_;
    while (p_ != end_ && !isBlank(*p_) && *p_ != '\n') ++p_;
    return {start, static_cast<std::size_t>(p_ - start)};
  }

  std::string_view peekToken() {
    const char* saveP = p_;
    const int saveLine = line_;
    const std::string_view t = token();
    p_ = saveP;
    line_ = saveLine;
    return t;
  }

  // The rest of the current line, trimmed (joint names may contain spaces).
  std::string_view restOfLine() {
    while (p_ != end_ && isBlank(*p_)) ++p_;
    const char* start = p_;
    while (p_ != end_ && *p_ != '\n') ++p_;
    const char* stop = p_;
    while (stop > start && isBlank(stop[-1])) --stop;
    return {start, static_cast<std::size_t>(stop - start)};
  }

  void expect(std::string_view word) {
    const std::string_view t = token();
    if (t != word)
      fail(t.empty() ? fmt::format("expected '{}', found end of file", word)
                     : fmt::format("expected '{}', found '{}'", word, printable(t)));
  }

  double number(std::string_view what) {
    const std::string_view t = token();
    if (t.empty()) fail(fmt::format("expected {} (a number), found end of file", what));
    double v = 0.0;
    const char* first = t.data();
    if (*first == '+') ++first;
    const auto r = fast_float::from_chars(first, t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v)) {
      fail(fmt::format("expected {} (a number), found '{}'", what, printable(t)));
    }
    return v;
  }

  // Non-negative integer with an upper bound, checked before anything is sized by it.
  int count(std::string_view what, long long maxValue) {
    const std::string_view t = token();
    long long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || v < 0) {
      fail(fmt::format("expected {} (a whole number), found '{}'", what, printable(t)));
    }
    if (v > maxValue) fail(fmt::format("{} is {}, over the limit of {}", what, v, maxValue));
    return static_cast<int>(v);
  }

  const char*& cursor() { return p_; }
  const char* end() const { return end_; }
  void countLine() { ++line_; }

  static std::string printable(std::string_view t) {
    std::string s(t.substr(0, 40));
    for (char& c : s) {
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    }
    return t.size() > 40 ? s + "..." : s;
  }

 private:
  void skipSpace() {
    while (p_ != end_) {
      if (*p_ == '\n')
        ++line_;
      else if (!isBlank(*p_))
        break;
      ++p_;
    }
  }

  const char* p_;
  const char* end_;
  std::string_view source_;
  int line_ = 1;
};

void parseChannels(Lexer& lex, Joint& joint) {
  const int line = lex.line();
  const int n = lex.count("channel count", 6);
  for (int i = 0; i < n; ++i) {
    const std::string_view name = lex.token();
    const auto channel = parseChannel(name);
    if (!channel) {
      lex.fail(name.empty()
                   ? fmt::format("end of file in the CHANNELS list of joint '{}'", joint.name)
               : name == "}" || name == "JOINT" || name == "End" || name == "OFFSET"
                   ? fmt::format("joint '{}' declares {} channels but lists {}", joint.name, n, i)
                   : fmt::format("unknown channel '{}' (expected Xposition ... Zrotation)",
                                 Lexer::printable(name)));
    }
    if (std::find(joint.channels.begin(), joint.channels.end(), *channel) != joint.channels.end()) {
      lex.failAt(line, fmt::format("joint '{}' lists channel {} twice", joint.name, name));
    }
    joint.channels.push_back(*channel);
  }
}

Eigen::Vector3d parseOffset(Lexer& lex) {
  Eigen::Vector3d o;
  for (int i = 0; i < 3; ++i) {
    o[i] = lex.number("an OFFSET coordinate");
    // Lengths past kMaxLengthValue cannot be written back (glTF floats, world positions):
    // refused here with the line rather than by an exporter that cannot say where (issue 15).
    if (std::fabs(o[i]) > kMaxLengthValue) {
      lex.fail(fmt::format("OFFSET coordinate {:g} is over ±{:g}", o[i], kMaxLengthValue));
    }
  }
  return o;
}

// Parses one "ROOT/JOINT name { ... }" block (the keyword already consumed), iteratively
// so that deep or malicious nesting cannot overflow the stack.
void parseJointTree(Lexer& lex, Skeleton& skeleton, int parentOfFirst) {
  struct Open {
    int joint;
  };
  std::vector<Open> stack;
  auto beginJoint = [&](int parent) {
    const int line = lex.line();
    const std::string_view name = lex.restOfLine();
    if (name.empty() || name == "{") lex.fail("joint without a name");
    if (skeleton.jointCount() >= kMaxBvhJoints) {
      lex.fail(fmt::format("more than {} joints", kMaxBvhJoints));
    }
    if (skeleton.findJoint(name)) {
      lex.failAt(line, fmt::format("duplicate joint name '{}'", Lexer::printable(name)));
    }
    if (static_cast<int>(stack.size()) >= kMaxBvhDepth) {
      lex.fail(fmt::format("hierarchy nested deeper than {} levels", kMaxBvhDepth));
    }
    Joint joint;
    joint.name = std::string(name);
    joint.parent = parent;
    skeleton.joints.push_back(std::move(joint));
    stack.push_back({skeleton.jointCount() - 1});
    lex.expect("{");
  };

  beginJoint(parentOfFirst);
  while (!stack.empty()) {
    const int current = stack.back().joint;
    const int line = lex.line();
    const std::string_view t = lex.token();
    if (t == "OFFSET") {
      skeleton.joints[current].offset = parseOffset(lex);
    } else if (t == "CHANNELS") {
      if (!skeleton.joints[current].channels.empty()) {
        lex.fail(fmt::format("joint '{}' has two CHANNELS lines", skeleton.joints[current].name));
      }
      parseChannels(lex, skeleton.joints[current]);
    } else if (t == "JOINT") {
      beginJoint(current);
    } else if (t == "End") {
      lex.expect("Site");
      lex.expect("{");
      lex.expect("OFFSET");
      skeleton.endSites.push_back({current, parseOffset(lex)});
      lex.expect("}");
    } else if (t == "}") {
      stack.pop_back();
    } else if (t.empty()) {
      lex.failAt(line, fmt::format("end of file inside joint '{}' (missing '}}')",
                                   skeleton.joints[current].name));
    } else if (t == "MOTION" || t == "ROOT") {
      lex.fail(
          fmt::format("'{}' inside joint '{}' (missing '}}')", t, skeleton.joints[current].name));
    } else {
      lex.fail(fmt::format("unexpected '{}' in joint '{}'", Lexer::printable(t),
                           skeleton.joints[current].name));
    }
  }
}

// Whether only blanks and line ends remain: the row being read is the file's last.
bool onlyBlanksFrom(const char* p, const char* end) {
  return std::all_of(p, end, [](char c) { return isBlank(c) || c == '\n'; });
}

// The file ends inside frame rows + 1 (at `line`): refused as CutMotionError, or, when asked,
// that frame's values dropped and the `rows` complete frames kept with a warning.
void endInsideFrame(BvhDocument& doc, std::string_view source, const BvhReadOptions& options,
                    int line, int rows, std::string_view what) {
  const std::string problem =
      fmt::format("{}: the file ends inside frame {} ({})", kMotionBlockCutShort, rows + 1, what);
  if (!options.keepCompleteFrames || rows == 0) {
    throw CutMotionError(std::string(source), line,
                         fmt::format("{}; {} complete frame{} of {} declared", problem, rows,
                                     rows == 1 ? "" : "s", doc.frameCount),
                         rows, doc.frameCount);
  }
  doc.values.resize(static_cast<std::size_t>(rows) *
                    static_cast<std::size_t>(doc.skeleton.channelCount()));
  doc.warnings.push_back(fmt::format("{}:{}: {}; kept the {} complete frame{} of {} declared",
                                     source, line, problem, rows, rows == 1 ? "" : "s",
                                     doc.frameCount));
  doc.frameCount = rows;
}

void parseMotionRows(Lexer& lex, BvhDocument& doc, std::string_view source,
                     const BvhReadOptions& options) {
  const int channels = doc.skeleton.channelCount();
  // Never trust the header's count for an allocation: a row needs at least 2 bytes per value.
  const std::size_t bytesLeft = static_cast<std::size_t>(lex.end() - lex.cursor());
  const std::size_t plausibleRows =
      channels > 0 ? bytesLeft / (2 * static_cast<std::size_t>(channels)) + 1 : 0;
  doc.values.reserve(
      std::min<std::size_t>(static_cast<std::size_t>(doc.frameCount), plausibleRows) *
      static_cast<std::size_t>(channels));

  const char*& p = lex.cursor();
  const char* const end = lex.end();
  // Skip the rest of the Frame Time line.
  while (p != end && *p != '\n') {
    if (!isBlank(*p)) lex.fail(fmt::format("unexpected text after Frame Time"));
    ++p;
  }
  // A row can be a couple of bytes while the clip built from it holds every joint: bound the
  // frames by the joints too, so a small file cannot demand terabytes downstream.
  const long long maxRows =
      std::min<long long>(kMaxBvhFrames, kMaxBvhJointFrames / doc.skeleton.jointCount());
  int rows = 0;
  // The line of a last row whose last digit is the file's last byte: that value may be cut.
  int rowEndingTheFile = 0;
  while (p != end) {
    ++p;  // the '\n'
    lex.countLine();
    const int line = lex.line();
    int found = 0;
    while (true) {
      while (p != end && isBlankFast(*p)) ++p;
      if (p == end || *p == '\n') break;
      double v;
      const char* next = parsePlainDecimal(p, end, v);
      bool ok = next != nullptr;
      if (!ok) {
        const char* first = (*p == '+') ? p + 1 : p;
        const auto r = fast_float::from_chars(first, end, v);
        ok = r.ec == std::errc() && std::isfinite(v);
        next = r.ptr;
      }
      if (!ok || (next != end && !isBlankFast(*next) && *next != '\n')) {
        const char* stop = p;
        while (stop != end && !isBlank(*stop) && *stop != '\n') ++stop;
        const std::string token = Lexer::printable({p, static_cast<std::size_t>(stop - p)});
        if (found < channels && onlyBlanksFrom(stop, end)) {
          return endInsideFrame(doc, source, options, line, rows,
                                fmt::format("value {} of {} is '{}'", found + 1, channels, token));
        }
        throw FileError(std::string(source), line,
                        fmt::format("motion value {} is not a number: '{}'", found + 1, token));
      }
      if (std::fabs(v) > kMaxLengthValue) {
        throw FileError(
            std::string(source), line,
            fmt::format("motion value {} is {:g}, over ±{:g}", found + 1, v, kMaxLengthValue));
      }
      if (found == channels) {
        throw FileError(
            std::string(source), line,
            fmt::format("motion row has more than the {} values the hierarchy declares", channels));
      }
      doc.values.push_back(v);
      ++found;
      p = next;
      if (p == end) rowEndingTheFile = line;
    }
    if (found == 0) continue;  // blank line (typically at the end)
    if (found != channels) {
      if (onlyBlanksFrom(p, end)) {
        return endInsideFrame(doc, source, options, line, rows,
                              fmt::format("{} of its {} values", found, channels));
      }
      throw FileError(
          std::string(source), line,
          fmt::format("motion row has {} values, the hierarchy declares {}", found, channels));
    }
    if (++rows > maxRows) {
      throw FileError(std::string(source), line,
                      fmt::format("more than {} frames (limits: {} frames, {} frames x joints)",
                                  maxRows, kMaxBvhFrames, kMaxBvhJointFrames));
    }
  }
  // A file that stops right after a digit, short of the frames it declares, may have lost the
  // rest of that number: that frame is not known to be complete.
  if (rowEndingTheFile > 0 && rows < doc.frameCount) {
    return endInsideFrame(doc, source, options, rowEndingTheFile, rows - 1,
                          "its last value may be cut: no line end follows it");
  }
  if (rows != doc.frameCount) {
    doc.warnings.push_back(
        fmt::format("{}: header says Frames: {} but the file holds {} motion rows; "
                    "all {} rows were loaded",
                    source, doc.frameCount, rows, rows));
    doc.frameCount = rows;
  }
}

}  // namespace

BvhDocument parseBvh(std::string_view text, std::string_view source,
                     const BvhReadOptions& options) {
  if (text.empty()) throw FileError(std::string(source), 0, "empty file");
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
  // Another kind of file (a clip through the wrong command, a sound, an image): said so.
  if (const std::string_view kind = recognisedFileKind(text.substr(0, 4096)); !kind.empty()) {
    throw FileError(std::string(source), 0, fmt::format("this is {}, not a BVH file", kind));
  }
  const std::size_t nul = text.substr(0, 1 << 16).find('\0');
  if (nul != std::string_view::npos) {
    throw FileError(std::string(source), 0,
                    fmt::format("binary data (a NUL byte at offset {}): not a BVH text file", nul));
  }

  // Classic Mac OS files end lines with CR alone; the lexer counts LF. Read them as LF (a
  // copy, only for such files) so that names end at the line's end and errors have lines.
  std::string lfText;
  if (text.find('\n') == std::string_view::npos && text.find('\r') != std::string_view::npos) {
    lfText.assign(text);
    std::replace(lfText.begin(), lfText.end(), '\r', '\n');
    text = lfText;
  }
  Lexer lex(text, source);
  BvhDocument doc;
  const std::string_view first = lex.token();
  if (first.empty()) lex.fail("file holds only whitespace");
  if (first != "HIERARCHY") {
    lex.fail(fmt::format("expected 'HIERARCHY' at the start of a BVH file, found '{}'",
                         Lexer::printable(first)));
  }
  while (true) {
    const std::string_view t = lex.token();
    if (t == "ROOT") {
      parseJointTree(lex, doc.skeleton, -1);
    } else if (t == "MOTION") {
      break;
    } else if (t.empty()) {
      lex.fail("end of file before MOTION");
    } else if (t == "}") {
      lex.fail("unmatched '}'");
    } else {
      lex.fail(fmt::format("expected ROOT or MOTION, found '{}'", Lexer::printable(t)));
    }
  }
  if (doc.skeleton.joints.empty()) lex.fail("no ROOT joint in HIERARCHY");
  if (doc.skeleton.channelCount() == 0) lex.fail("no joint has CHANNELS");

  lex.expect("Frames:");
  doc.frameCount = lex.count("Frames", kMaxBvhFrames);
  lex.expect("Frame");
  lex.expect("Time:");
  const int frameTimeLine = lex.line();
  doc.frameTime = lex.number("Frame Time");
  // 0 (or negative) is a common placeholder in single-pose files: warned, read as 1/30 s. A
  // positive time outside (1 µs, 10 s) is a broken file: its times would collapse to 0 or
  // overflow in every format we write.
  if (doc.frameTime > 0.0 && !frameTimeInRange(doc.frameTime)) {
    lex.failAt(frameTimeLine, fmt::format("Frame Time {} s is outside ({} s, {} s)", doc.frameTime,
                                          kMinFrameTimeSeconds, kMaxFrameTimeSeconds));
  }
  if (!(doc.frameTime > 0.0)) {
    doc.warnings.push_back(fmt::format("{}:{}: Frame Time {} is not positive; using 1/30 s",
                                       source, lex.line(), doc.frameTime));
    doc.frameTime = 1.0 / 30.0;
  }
  parseMotionRows(lex, doc, source, options);
  return doc;
}

BvhDocument readBvhDocument(const std::filesystem::path& path, const BvhReadOptions& options) {
  const std::string text = readWholeFile(path);
  return parseBvh(text, path.string(), options);
}

}  // namespace chaoreo
