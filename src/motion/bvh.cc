#include "motion/bvh.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <unordered_map>

#include "motion/joint_trajectory.h"
#include "motion/text_encoding.h"

namespace odori {
namespace {

constexpr int kMaxChannelsPerJoint = 6;

// A whitespace-separated word and the line it starts on.
struct Token {
  std::string_view text;
  int line = 0;
  bool eof() const { return text.empty(); }
};

// Splits BVH text into words, tracking line numbers; one pass, no copies.
class Scanner {
 public:
  Scanner(const std::string& text, const std::string& origin)
      : p_(text.data()), end_(text.data() + text.size()), origin_(origin) {}

  // The next word anywhere, or an eof token.
  Token Next() {
    SkipSpace(/*cross_lines=*/true);
    return Word();
  }
  // The next word if it is on the current line, else an eof token.
  Token NextOnLine() {
    SkipSpace(/*cross_lines=*/false);
    if (p_ < end_ && *p_ == '\n') return Token{{}, line_};
    return Word();
  }
  // Skips to the start of the next line; false at end of text.
  bool NextLine() {
    while (p_ < end_ && *p_ != '\n') ++p_;
    if (p_ == end_) return false;
    ++p_;
    ++line_;
    return true;
  }
  // Counts the words left on the current line without consuming them.
  int CountWordsOnLine() const {
    int count = 0;
    const char* q = p_;
    while (q < end_ && *q != '\n') {
      while (q < end_ && (*q == ' ' || *q == '\t' || *q == '\r')) ++q;
      if (q == end_ || *q == '\n') break;
      ++count;
      while (q < end_ && !IsSpace(*q)) ++q;
    }
    return count;
  }
  int line() const { return line_; }
  bool at_end() const { return p_ == end_; }
  long long bytes_left() const { return end_ - p_; }

  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw MotionInputError(origin_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  void SkipSpace(bool cross_lines) {
    while (p_ < end_ && IsSpace(*p_)) {
      if (*p_ == '\n') {
        if (!cross_lines) return;
        ++line_;
      }
      ++p_;
    }
  }
  Token Word() {
    const char* start = p_;
    while (p_ < end_ && !IsSpace(*p_)) ++p_;
    return Token{std::string_view(start, p_ - start), line_};
  }

  const char* p_;
  const char* end_;
  const std::string& origin_;
  int line_ = 1;
};

std::string Quote(std::string_view s) {
  constexpr size_t kMaxShown = 40;
  std::string shown(s.substr(0, kMaxShown));
  if (s.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

// Parses a whole word as a finite double; `what` names the value in errors.
double ParseNumber(const Scanner& scanner, const Token& token, const std::string& what) {
  if (token.eof())
    scanner.Fail(token.line,
                 "truncated: expected a number for " + what + ", found the end of the line or file");
  double value = 0.0;
  const char* first = token.text.data();
  const char* last = first + token.text.size();
  if (*first == '+') ++first;  // from_chars rejects a leading '+'
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range) {
    scanner.Fail(token.line,
                 "value " + Quote(token.text) + " for " + what + " is out of the range of a double");
  }
  if (ec != std::errc() || ptr != last) {
    scanner.Fail(token.line,
                 "non-numeric value " + Quote(token.text) + " for " + what + " (expected a number)");
  }
  if (!std::isfinite(value)) {
    scanner.Fail(token.line, "value " + Quote(token.text) + " for " + what +
                                 " is NaN or infinity (expected a finite number)");
  }
  return value;
}

bool ParseChannelName(std::string_view name, BvhChannel* channel) {
  static const std::pair<const char*, BvhChannel> kNames[] = {
      {"Xposition", BvhChannel::kXposition}, {"Yposition", BvhChannel::kYposition},
      {"Zposition", BvhChannel::kZposition}, {"Xrotation", BvhChannel::kXrotation},
      {"Yrotation", BvhChannel::kYrotation}, {"Zrotation", BvhChannel::kZrotation}};
  for (const auto& [text, value] : kNames) {
    if (name == text) {
      *channel = value;
      return true;
    }
  }
  return false;
}

// An OFFSET or channel value: finite and at most kBvhMaxMagnitude, so that
// bone lengths and poses stay far from overflow (a 1e200 offset once gave a
// bone of infinite length and silently meaningless angles).
double ParseValue(const Scanner& scanner, const Token& token, const std::string& what) {
  const double value = ParseNumber(scanner, token, what);
  if (std::abs(value) > kBvhMaxMagnitude) {
    scanner.Fail(token.line, "value " + Quote(token.text) + " for " + what +
                                 " exceeds 1e6 in magnitude (no capture is that large: a corrupt file?)");
  }
  return value;
}

Eigen::Vector3d ParseOffset(Scanner& scanner, const std::string& what) {
  Eigen::Vector3d offset;
  for (int i = 0; i < 3; ++i) offset[i] = ParseValue(scanner, scanner.Next(), what);
  return offset;
}

// Reads the HIERARCHY section up to and including the word MOTION.
void ParseHierarchy(Scanner& scanner, BvhClip* clip) {
  Token first = scanner.Next();
  if (first.text != "HIERARCHY") {
    scanner.Fail(first.line, "expected 'HIERARCHY' as the first word, found " + Quote(first.text));
  }
  std::unordered_map<std::string, int> index_of;
  std::vector<bool> has_offset;
  std::vector<int> open;  // joints whose '{' is not closed yet, innermost last

  // a new ROOT or JOINT: name on the rest of its line, then '{'
  auto start_joint = [&](const Token& keyword, int parent) {
    std::string name;
    for (Token word = scanner.NextOnLine(); !word.eof(); word = scanner.NextOnLine()) {
      if (word.text == "{")
        scanner.Fail(word.line, "expected a joint name after " + std::string(keyword.text) + ", found '{'");
      if (!name.empty()) name += ' ';
      name += word.text;
    }
    if (name.empty()) scanner.Fail(keyword.line, "expected a joint name after " + std::string(keyword.text));
    if (!IsValidUtf8(name)) scanner.Fail(keyword.line, "the joint name is not UTF-8 text");
    if (static_cast<int>(clip->joints.size()) >= kBvhMaxJoints) {
      scanner.Fail(keyword.line, "too many joints: more than the cap of " + std::to_string(kBvhMaxJoints));
    }
    auto [it, inserted] = index_of.emplace(name, static_cast<int>(clip->joints.size()));
    if (!inserted) {
      scanner.Fail(keyword.line, "duplicate joint name '" + name + "' (first defined on line " +
                                     std::to_string(clip->joints[it->second].line) +
                                     "); joint names must be unique");
    }
    BvhJoint joint;
    joint.name = name;
    joint.parent = parent;
    joint.line = keyword.line;
    joint.first_channel = clip->num_channels;
    clip->joints.push_back(std::move(joint));
    has_offset.push_back(false);
    Token brace = scanner.Next();
    if (brace.text != "{") {
      scanner.Fail(brace.line, "expected '{' after joint '" + name + "', found " +
                                   (brace.eof() ? std::string("the end of the file (truncated hierarchy)")
                                                : Quote(brace.text)));
    }
    open.push_back(static_cast<int>(clip->joints.size()) - 1);
  };

  while (true) {
    Token token = scanner.Next();
    if (open.empty()) {
      if (token.eof()) {
        scanner.Fail(token.line,
                     clip->joints.empty()
                         ? "truncated hierarchy: expected ROOT, found the end of the file"
                         : "truncated file: expected MOTION after the hierarchy, found the end of the file");
      }
      if (token.text == "ROOT") {
        start_joint(token, -1);
      } else if (token.text == "MOTION") {
        if (clip->joints.empty())
          scanner.Fail(token.line, "expected ROOT before MOTION (the hierarchy has no joints)");
        return;
      } else if (token.text == "}") {
        scanner.Fail(token.line, "unbalanced braces: '}' with no open joint");
      } else {
        scanner.Fail(token.line, "expected ROOT or MOTION, found " + Quote(token.text));
      }
      continue;
    }
    BvhJoint& joint = clip->joints[open.back()];
    const std::string in_joint = " in joint '" + joint.name + "'";
    if (token.eof()) {
      scanner.Fail(token.line, "truncated hierarchy: joint '" + joint.name + "' opened on line " +
                                   std::to_string(joint.line) + " is not closed by '}' (end of file)");
    } else if (token.text == "OFFSET") {
      joint.offset = ParseOffset(scanner, "OFFSET" + in_joint);
      has_offset[open.back()] = true;
    } else if (token.text == "CHANNELS") {
      if (!joint.channels.empty()) scanner.Fail(token.line, "second CHANNELS line" + in_joint);
      const Token count_token = scanner.Next();
      const double count = ParseNumber(scanner, count_token, "the CHANNELS count" + in_joint);
      if (count != std::floor(count) || count < 0 || count > kMaxChannelsPerJoint) {
        scanner.Fail(count_token.line, "CHANNELS count " + Quote(count_token.text) + in_joint +
                                           " must be an integer in [0, 6]");
      }
      if (clip->num_channels + count > kBvhMaxChannels) {
        scanner.Fail(count_token.line,
                     "too many channels: more than the cap of " + std::to_string(kBvhMaxChannels));
      }
      for (int i = 0; i < static_cast<int>(count); ++i) {
        const Token name = scanner.Next();
        BvhChannel channel;
        if (!ParseChannelName(name.text, &channel)) {
          scanner.Fail(name.line,
                       "unknown channel name " + Quote(name.text) + in_joint +
                           " (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)");
        }
        for (BvhChannel seen : joint.channels) {
          if (seen == channel)
            scanner.Fail(name.line, "channel " + Quote(name.text) + " repeated" + in_joint);
        }
        joint.channels.push_back(channel);
      }
      joint.first_channel = clip->num_channels;
      clip->num_channels += static_cast<int>(count);
    } else if (token.text == "JOINT") {
      if (!has_offset[open.back()])
        scanner.Fail(token.line, "expected OFFSET before the first child" + in_joint);
      start_joint(token, open.back());
    } else if (token.text == "End") {
      const Token site = scanner.Next();
      if (site.text != "Site")
        scanner.Fail(site.line, "expected 'Site' after 'End'" + in_joint + ", found " + Quote(site.text));
      const Token brace = scanner.Next();
      if (brace.text != "{")
        scanner.Fail(brace.line, "expected '{' after End Site" + in_joint + ", found " + Quote(brace.text));
      const Token offset = scanner.Next();
      if (offset.text != "OFFSET")
        scanner.Fail(offset.line,
                     "expected OFFSET in the End Site" + in_joint + ", found " + Quote(offset.text));
      joint.end_site = ParseOffset(scanner, "the End Site OFFSET" + in_joint);
      joint.has_end_site = true;
      const Token close = scanner.Next();
      if (close.text != "}") {
        scanner.Fail(close.line, "unbalanced braces: expected '}' closing the End Site" + in_joint +
                                     ", found " +
                                     (close.eof() ? std::string("the end of the file") : Quote(close.text)));
      }
    } else if (token.text == "}") {
      if (!has_offset[open.back()]) scanner.Fail(token.line, "joint '" + joint.name + "' has no OFFSET");
      open.pop_back();
    } else if (token.text == "MOTION" || token.text == "ROOT") {
      scanner.Fail(token.line, "unbalanced braces: " + std::string(token.text) + " while joint '" +
                                   joint.name + "' opened on line " + std::to_string(joint.line) +
                                   " is not closed by '}'");
    } else {
      scanner.Fail(token.line, "unexpected " + Quote(token.text) + in_joint +
                                   " (expected OFFSET, CHANNELS, JOINT, End Site or '}')");
    }
  }
}

// Reads Frames, Frame Time and the rows of values.
void ParseMotion(Scanner& scanner, BvhClip* clip) {
  if (clip->num_channels == 0)
    scanner.Fail(scanner.line(), "the hierarchy declares no channels, so there is no motion to read");
  const int channels = clip->num_channels;

  // Frames: N
  const Token frames_word = scanner.Next();
  if (frames_word.text != "Frames:") {
    scanner.Fail(frames_word.line,
                 "expected 'Frames:' after MOTION, found " +
                     (frames_word.eof() ? std::string("the end of the file (truncated motion)")
                                        : Quote(frames_word.text)));
  }
  const Token frames_token = scanner.Next();
  const double frames_value = ParseNumber(scanner, frames_token, "Frames");
  if (frames_value != std::floor(frames_value) || frames_value < 0) {
    scanner.Fail(frames_token.line, "Frames: " + std::string(frames_token.text) + " must be a whole number");
  }
  if (frames_value == 0)
    scanner.Fail(frames_token.line, "zero frames: 'Frames: 0' (expected at least 1 frame)");
  if (frames_value > kBvhMaxFrames) {
    scanner.Fail(frames_token.line, "Frames: " + std::string(frames_token.text) + " exceeds the cap of " +
                                        std::to_string(kBvhMaxFrames) + " frames");
  }
  const int frames = static_cast<int>(frames_value);
  if (static_cast<long long>(frames) * channels > kBvhMaxValues) {
    scanner.Fail(frames_token.line, "Frames: " + std::to_string(frames) + " x " + std::to_string(channels) +
                                        " channels exceeds the cap of " + std::to_string(kBvhMaxValues) +
                                        " values");
  }

  // Frame Time: t
  const Token frame_word = scanner.Next();
  const Token time_word = scanner.Next();
  if (frame_word.text != "Frame" || time_word.text != "Time:") {
    scanner.Fail(frame_word.line,
                 "expected 'Frame Time:' after Frames, found " +
                     (frame_word.eof() ? std::string("the end of the file (truncated motion)")
                                       : Quote(frame_word.text)));
  }
  const Token time_token = scanner.Next();
  clip->frame_time_s = ParseNumber(scanner, time_token, "Frame Time");
  if (clip->frame_time_s <= 0.0) {
    scanner.Fail(time_token.line, "Frame Time " + std::string(time_token.text) + " must be > 0 seconds");
  }
  if (clip->frame_time_s < kBvhMinFrameTime || clip->frame_time_s > kBvhMaxFrameTime) {
    scanner.Fail(time_token.line, "Frame Time " + std::string(time_token.text) +
                                      " s is outside [0.0001, 1] s (10 kHz to 1 Hz capture)");
  }
  if ((frames - 1) * clip->frame_time_s > kMaxMotionSeconds) {
    scanner.Fail(time_token.line, "Frames: " + std::to_string(frames) + " at Frame Time " +
                                      std::string(time_token.text) + " s last longer than the cap of 24 h");
  }
  const int frames_line = frames_token.line;
  if (const Token extra = scanner.NextOnLine(); !extra.eof()) {
    scanner.Fail(extra.line, "unexpected " + Quote(extra.text) +
                                 " after the Frame Time value (frames start on the next line)");
  }

  // each value takes at least one character and a separator, so the text
  // left starts at most this many frames: a corrupt frame count sets aside
  // no more memory than the text could fill (a frame past it would run
  // into the end of the file and fail as truncated)
  const long long values_left = (scanner.bytes_left() + 1) / 2;
  const int rows = static_cast<int>(std::min<long long>(frames, (values_left + channels - 1) / channels));
  clip->motion.resize(rows, channels);

  // rows: one frame per row, a row may wrap lines but must end its frame at a line end
  int frame = 0;       // frames completed
  int in_frame = 0;    // values read of the current frame
  int frame_line = 0;  // line where the current frame started
  const std::string per_frame = std::to_string(channels) + " values per frame";
  while (scanner.NextLine()) {
    for (Token token = scanner.NextOnLine(); !token.eof(); token = scanner.NextOnLine()) {
      if (frame == frames) {
        scanner.Fail(token.line, "frame count disagrees with the rows: 'Frames: " + std::to_string(frames) +
                                     "' (line " + std::to_string(frames_line) +
                                     ") but more values follow the last frame");
      }
      if (in_frame == 0) frame_line = token.line;
      const double value =
          ParseValue(scanner, token,
                     "channel " + std::to_string(in_frame + 1) + " of frame " + std::to_string(frame + 1));
      if (frame >= rows) throw std::logic_error(clip->origin + ": BVH rows outgrew the bound of the text left");
      clip->motion(frame, in_frame) = value;
      if (++in_frame == channels) {
        const int left = scanner.CountWordsOnLine();
        if (left > 0) {
          scanner.Fail(token.line, "row with too many values: frame " + std::to_string(frame + 1) +
                                       " (from line " + std::to_string(frame_line) + ") has " +
                                       std::to_string(channels + left) +
                                       " values up to the end of this line, expected " + per_frame +
                                       " (or the previous row had too few)");
        }
        ++frame;
        in_frame = 0;
      }
    }
  }
  if (in_frame > 0) {
    scanner.Fail(frame_line, "row with too few values: frame " + std::to_string(frame + 1) + " has " +
                                 std::to_string(in_frame) + " values at the end of the file, expected " +
                                 per_frame + " (truncated motion)");
  }
  if (frame < frames) {
    scanner.Fail(scanner.line(), "truncated motion: 'Frames: " + std::to_string(frames) + "' (line " +
                                     std::to_string(frames_line) + ") but the file ends after " +
                                     std::to_string(frame) + " frames");
  }
}

}  // namespace

const char* BvhChannelName(BvhChannel channel) {
  switch (channel) {
    case BvhChannel::kXposition:
      return "Xposition";
    case BvhChannel::kYposition:
      return "Yposition";
    case BvhChannel::kZposition:
      return "Zposition";
    case BvhChannel::kXrotation:
      return "Xrotation";
    case BvhChannel::kYrotation:
      return "Yrotation";
    case BvhChannel::kZrotation:
      return "Zrotation";
  }
  return "?";
}

int BvhClip::JointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

BvhClip ParseBvhString(const std::string& text, const std::string& origin) {
  // empty and binary files are rejected before any parsing
  if (const void* nul = std::memchr(text.data(), '\0', text.size())) {
    const long offset = static_cast<const char*>(nul) - text.data();
    throw MotionInputError(origin + ":1: binary file (NUL byte at offset " + std::to_string(offset) +
                           "), expected BVH text");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw MotionInputError(origin + ":1: empty file, expected BVH text starting with 'HIERARCHY'");
  }
  // a CR that no LF follows: classic Mac line ends, which the scanner would read as one line
  for (size_t cr = text.find('\r'); cr != std::string::npos; cr = text.find('\r', cr + 1)) {
    if (cr + 1 < text.size() && text[cr + 1] == '\n') continue;
    if (cr + 1 == text.size()) break;  // a CR at the very end ends nothing
    const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(cr), '\n'));
    throw MotionInputError(origin + ":" + std::to_string(line) +
                           ": a carriage return without a line feed: CR-only (classic Mac) line ends; odori reads "
                           "LF or CRLF line ends (convert the file, e.g. tr '\\r' '\\n')");
  }
  BvhClip clip;
  clip.origin = origin;
  Scanner scanner(text, origin);
  ParseHierarchy(scanner, &clip);
  ParseMotion(scanner, &clip);
  return clip;
}

BvhClip ParseBvhFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) throw MotionInputError(path + ":0: cannot read the BVH clip: it is a directory");
  if (status.type() == fs::file_type::not_found) throw MotionInputError(path + ":0: cannot read the BVH clip (no such file)");
  if (!fs::is_regular_file(status)) throw MotionInputError(path + ":0: not a regular file (a BVH file is read whole)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw MotionInputError(path + ":0: cannot read the file size: " + ec.message());
  if (size > static_cast<std::uintmax_t>(kBvhMaxFileBytes)) {
    throw MotionInputError(path + ":0: the file has " + std::to_string(size) + " bytes, more than the cap of " +
                           std::to_string(kBvhMaxFileBytes) + " (64 MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MotionInputError(path + ":0: cannot open the file for reading: " + std::strerror(errno));
  // one bounded read: the file may have grown since the size was taken
  std::string text(static_cast<size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw MotionInputError(path + ":0: read error");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > size) throw MotionInputError(path + ":0: the file grew while it was read");
  return ParseBvhString(text, path);
}

}  // namespace odori
