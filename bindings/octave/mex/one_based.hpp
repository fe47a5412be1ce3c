// Octave counts from 1, the core (and Python) from 0. The core's messages
// name elements 0-based; the gateway's error path passes every
// motionlab:invalidArgument message through one_based_message() so an Octave
// user reads the index they would type (a runtime error carries the text of
// the user's own cost function and is left alone). The rule (docs/octave.md, "Indices count from 1"):
//   name[k]          -> name(k+1)          lengths[1] = 0  -> lengths(2) = 0
//   name[i, j]       -> name(i+1, j+1)     M[2, 2]         -> M(3, 3)
//   cell (r, c)      -> cell (r+1, c+1)    also "cell: (r, c)"
//   <word> k         -> <word> k+1  for the index words circle, obstacle,
//                       segment, vertex, entry, coordinate, row
// Only whole numbers in those places change: values ("= 0", "got 0.5"),
// counts, shapes and line numbers (already 1-based) stay. Text in single
// quotes (echoed names, file text) and whitespace-free tokens holding a
// '/' or '\' (file paths) are copied unchanged.
#pragma once

#include <regex>
#include <string>

namespace motionlab_mex {

namespace detail {

inline std::string plus_one(const std::string& digits) { return std::to_string(std::stoll(digits) + 1); }

// Applies the rules to text that holds no quoted span and no path.
inline std::string one_based_span(std::string s) {
  // name[i, j, ...] after a name character or a closing bracket; repeated
  // until no bracket is left so a[1][2] becomes a(2)(3).
  static const std::regex bracket(R"(([A-Za-z0-9_)\]])\[(\d+(?:, ?\d+)*)\])");
  static const std::regex number(R"(\d+)");
  for (;;) {
    std::smatch m;
    if (!std::regex_search(s, m, bracket)) break;
    std::string inner = m[2].str(), shifted;
    for (std::sregex_iterator it(inner.begin(), inner.end(), number), end; it != end; ++it)
      shifted += (shifted.empty() ? "" : ", ") + plus_one(it->str());
    s = m.prefix().str() + m[1].str() + "(" + shifted + ")" + m.suffix().str();
  }
  static const std::regex cell(R"(\bcell(:?) \((-?\d+), (-?\d+)\))");
  static const std::regex word(R"(\b(circle|obstacle|segment|vertex|entry|coordinate|row) (\d+)\b(?!\.\d))");
  std::string out;
  auto rest = s.cbegin();
  for (std::sregex_iterator it(s.cbegin(), s.cend(), cell), end; it != end; ++it) {
    const auto& m = *it;
    out.append(rest, m[0].first);
    out += "cell" + m[1].str() + " (" + plus_one(m[2].str()) + ", " + plus_one(m[3].str()) + ")";
    rest = m[0].second;
  }
  out.append(rest, s.cend());
  s.swap(out);
  out.clear();
  rest = s.cbegin();
  for (std::sregex_iterator it(s.cbegin(), s.cend(), word), end; it != end; ++it) {
    const auto& m = *it;
    out.append(rest, m[0].first);
    out += m[1].str() + " " + plus_one(m[2].str());
    rest = m[0].second;
  }
  out.append(rest, s.cend());
  return out;
}

}  // namespace detail

inline std::string one_based_message(const std::string& msg) {
  std::string out, span;
  auto flush = [&] {
    out += detail::one_based_span(span);
    span.clear();
  };
  size_t i = 0;
  while (i < msg.size()) {
    const char c = msg[i];
    if (c == '\'') {  // a quoted span, copied through its closing quote
      const size_t close = msg.find('\'', i + 1);
      const size_t stop = close == std::string::npos ? msg.size() : close + 1;
      flush();
      out.append(msg, i, stop - i);
      i = stop;
      continue;
    }
    if (c != ' ' && (i == 0 || msg[i - 1] == ' ' || msg[i - 1] == '\n')) {  // a token start
      size_t stop = msg.find_first_of(" \n", i);
      if (stop == std::string::npos) stop = msg.size();
      const std::string token = msg.substr(i, stop - i);
      if (token.find_first_of("/\\") != std::string::npos && token.find('\'') == std::string::npos) {
        flush();
        out += token;
        i = stop;
        continue;
      }
    }
    span += c;
    ++i;
  }
  flush();
  return out;
}

}  // namespace motionlab_mex
