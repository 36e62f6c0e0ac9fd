#include "glovebridge/hal/board.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/files/number_parse.hpp"

namespace glovebridge::hal {
namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& why) {
  throw BoardError(file + ":" + std::to_string(line) + ": " + why);
}

// Splits a line into tokens; a value may be double-quoted to hold spaces.
std::vector<std::string> tokenize(const std::string& s, const std::string& file, int line) {
  std::vector<std::string> out;
  std::string cur;
  bool in_quotes = false, have = false;
  for (char c : s) {
    if (in_quotes) {
      if (c == '"') {
        in_quotes = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      in_quotes = true;
      have = true;
    } else if (c == ' ' || c == '\t') {
      if (have) out.push_back(cur);
      cur.clear();
      have = false;
    } else {
      cur += c;
      have = true;
    }
  }
  if (in_quotes) fail(file, line, "unterminated quote");
  if (have) out.push_back(cur);
  return out;
}

std::string strip_comment(const std::string& s) {
  bool in_quotes = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '"') in_quotes = !in_quotes;
    if (s[i] == '#' && !in_quotes) return s.substr(0, i);
  }
  return s;
}

bool valid_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';
  });
}

const std::vector<std::string> kKeywords = {"source", "sink", "gpio", "adc", "set"};

// One integer of an option's value (all of it, or one item of a list), decimal
// or 0x-hex; `what` is how a refusal names it ("baud=12x", "header=1,x: 'x'").
long parse_int(const BoardEntry& e, const std::string& text, const std::string& what, long min,
               long max) {
  errno = 0;
  char* end = nullptr;
  const long x = std::strtol(text.c_str(), &end, 0);
  if (text.empty() || *end != '\0') e.refuse(what + " is not an integer");
  if (errno == ERANGE || x < min || x > max)
    e.refuse(what + " is out of range " + std::to_string(min) + ".." + std::to_string(max));
  return x;
}

}  // namespace

// An entry made from a command line (the bridge's --view web) has no line.
std::string BoardEntry::where() const {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

std::optional<std::string> BoardEntry::get(const std::string& key) const {
  auto it = options.find(key);
  if (it == options.end()) return std::nullopt;
  return it->second;
}

std::string BoardEntry::get_or(const std::string& key, const std::string& fallback) const {
  return get(key).value_or(fallback);
}

void BoardEntry::refuse(const std::string& why) const {
  throw BoardError(where() + ": " + keyword + (type.empty() ? "" : " " + type) + ": " + why);
}

std::string BoardEntry::require(const std::string& key) const {
  auto v = get(key);
  if (!v) refuse("missing " + key + "=");
  return *v;
}

bool BoardEntry::get_bool(const std::string& key, bool fallback) const {
  auto v = get(key);
  if (!v) return fallback;
  if (*v == "yes") return true;
  if (*v == "no") return false;
  refuse(key + "=" + *v + " is not yes or no");
}

long BoardEntry::get_int(const std::string& key, long fallback, long min, long max) const {
  auto v = get(key);
  if (!v) return fallback;
  return parse_int(*this, *v, key + "=" + *v, min, max);
}

std::vector<long> BoardEntry::get_int_list(const std::string& key, long min, long max,
                                           char sep) const {
  const std::string v = require(key);
  std::vector<long> out;
  std::stringstream ss(v);
  std::string item;
  while (std::getline(ss, item, sep))
    out.push_back(parse_int(*this, item, key + "=" + v + ": '" + item + "'", min, max));
  return out;
}

std::uint64_t BoardEntry::get_unsigned(const std::string& key, std::uint64_t fallback,
                                       std::uint64_t max) const {
  auto v = get(key);
  if (!v) return fallback;
  // strtoull would read "-1" as 2^64 - 1: a sign is refused before it runs.
  if (v->empty() || (*v)[0] < '0' || (*v)[0] > '9')
    refuse(key + "=" + *v + " is not a non-negative integer");
  errno = 0;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(v->c_str(), &end, 0);
  if (*end != '\0') refuse(key + "=" + *v + " is not a non-negative integer");
  if (errno == ERANGE || x > max)
    refuse(key + "=" + *v + " is out of range 0.." + std::to_string(max));
  return x;
}

double BoardEntry::get_double(const std::string& key, double fallback, double min,
                              double max) const {
  auto v = get(key);
  if (!v) return fallback;
  const auto parsed = files::parse_finite(*v);
  if (!parsed) refuse(key + "=" + *v + " is not a finite number");
  const double x = *parsed;
  if (x < min || x > max) {
    char range[64];
    std::snprintf(range, sizeof range, "%g..%g", min, max);
    refuse(key + "=" + *v + " is out of range " + range);
  }
  return x;
}

void BoardEntry::check_keys(const std::vector<std::string>& allowed) const {
  for (const auto& [k, v] : options) {
    // `hand=` belongs to every source line; the board checks it (parse_board).
    if (keyword == "source" && k == "hand") continue;
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      refuse("unknown option " + k + "=");
  }
}

const BoardEntry& Board::source() const {
  for (const auto& e : entries)
    if (e.keyword == "source") return e;
  throw BoardError(file + ": no source line");
}

std::vector<const BoardEntry*> Board::sources() const { return all("source"); }

core::Hand source_hand(const BoardEntry& source) {
  return source.get_or("hand", "right") == "left" ? core::Hand::left : core::Hand::right;
}

std::vector<const BoardEntry*> Board::all(const std::string& keyword) const {
  std::vector<const BoardEntry*> out;
  for (const auto& e : entries)
    if (e.keyword == keyword) out.push_back(&e);
  return out;
}

const BoardEntry* Board::find(const std::string& keyword, const std::string& type) const {
  for (const auto& e : entries)
    if (e.keyword == keyword && e.type == type) return &e;
  return nullptr;
}

const BoardEntry* Board::setting_entry(const std::string& key) const {
  for (const auto& e : entries)
    if (e.keyword == "set" && e.get(key)) return &e;
  return nullptr;
}

std::optional<std::string> Board::setting(const std::string& key) const {
  const BoardEntry* e = setting_entry(key);
  return e ? e->get(key) : std::nullopt;
}

Board parse_board(const std::string& text, const std::string& file) {
  Board board;
  board.file = file;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  int sources = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::string body = strip_comment(raw);
    auto tokens = tokenize(body, file, line);
    if (tokens.empty()) continue;
    const std::string& kw = tokens[0];
    if (kw == "board") {
      if (!board.name.empty()) fail(file, line, "second 'board' line");
      if (tokens.size() != 2 || !valid_name(tokens[1]))
        fail(file, line, "expected 'board NAME' (letters, digits, - _ .)");
      board.name = tokens[1];
      continue;
    }
    if (board.name.empty()) fail(file, line, "the first line must be 'board NAME'");
    if (kw == "description") {
      auto pos = body.find("description") + std::string("description").size();
      std::string d = body.substr(pos);
      d.erase(0, d.find_first_not_of(" \t"));
      d.erase(d.find_last_not_of(" \t") + 1);
      board.description = d;
      continue;
    }
    if (std::find(kKeywords.begin(), kKeywords.end(), kw) == kKeywords.end())
      fail(file, line, "unknown keyword '" + kw + "'");
    BoardEntry e;
    e.keyword = kw;
    e.file = file;
    e.line = line;
    std::size_t first_opt = 1;
    if (kw != "set") {
      if (tokens.size() < 2 || tokens[1].find('=') != std::string::npos || !valid_name(tokens[1]))
        fail(file, line, "expected '" + kw + " TYPE key=value ...'");
      e.type = tokens[1];
      first_opt = 2;
    }
    if (kw == "adc" && std::find(core::kFingerNames.begin(), core::kFingerNames.end(), e.type) ==
                           core::kFingerNames.end())
      fail(file, line, "adc: '" + e.type + "' is not a finger (thumb index middle ring little)");
    for (std::size_t i = first_opt; i < tokens.size(); ++i) {
      auto eq = tokens[i].find('=');
      if (eq == std::string::npos || eq == 0)
        fail(file, line, "expected key=value, got '" + tokens[i] + "'");
      std::string key = tokens[i].substr(0, eq);
      if (!valid_name(key)) fail(file, line, "bad option name '" + key + "'");
      if (!e.options.emplace(key, tokens[i].substr(eq + 1)).second)
        fail(file, line, "option " + key + "= given twice");
    }
    if (kw == "set" && e.options.empty()) fail(file, line, "set: expected key=value");
    if (kw == "source") {
      ++sources;
      if (sources > core::kMaxHands)
        fail(file, line, "a board has one source per hand, two at most");
      if (auto h = e.get("hand"); h && *h != "left" && *h != "right")
        fail(file, line, "source " + e.type + ": hand=" + *h + " is not left or right");
    }
    board.entries.push_back(std::move(e));
  }
  if (board.name.empty()) throw BoardError(file + ": empty board file (no 'board NAME' line)");
  if (sources == 0) throw BoardError(file + ": no 'source' line");
  if (sources == 2) {
    // Two gloves: each line says its hand, and they differ.
    const auto two = board.sources();
    for (const BoardEntry* s : two)
      if (!s->get("hand"))
        fail(file, s->line, "two sources: say which hand this one is (hand=left or hand=right)");
    if (source_hand(*two[0]) == source_hand(*two[1]))
      fail(file, two[1]->line,
           std::string("both sources are the ") + core::hand_name(source_hand(*two[1])) + " hand");
  }
  return board;
}

Board load_board(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw BoardError(path + ": cannot open board file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_board(ss.str(), path);
}

}  // namespace glovebridge::hal
