// A small mathtext: the part of matplotlib's $...$ syntax that axis labels,
// titles and legends of the papers' figures use (Greek letters, a few
// symbols, sub- and superscripts). Layout is a row of runs, each with its
// own size and baseline; both backends draw those runs.
#include <cctype>
#include <string>
#include <unordered_map>
#include <vector>

#include "scene.hpp"

namespace motionlab {
namespace render {
namespace detail {
namespace {

const std::unordered_map<std::string, const char*>& symbols() {
  static const std::unordered_map<std::string, const char*> table = {
      {"alpha", "α"}, {"beta", "β"}, {"gamma", "γ"}, {"delta", "δ"}, {"epsilon", "ϵ"},
      {"varepsilon", "ε"}, {"zeta", "ζ"}, {"eta", "η"}, {"theta", "θ"}, {"vartheta", "ϑ"},
      {"iota", "ι"}, {"kappa", "κ"}, {"lambda", "λ"}, {"mu", "μ"}, {"nu", "ν"}, {"xi", "ξ"},
      {"pi", "π"}, {"rho", "ρ"}, {"sigma", "σ"}, {"tau", "τ"}, {"upsilon", "υ"}, {"phi", "ϕ"},
      {"varphi", "φ"}, {"chi", "χ"}, {"psi", "ψ"}, {"omega", "ω"},
      {"Gamma", "Γ"}, {"Delta", "Δ"}, {"Theta", "Θ"}, {"Lambda", "Λ"}, {"Xi", "Ξ"}, {"Pi", "Π"},
      {"Sigma", "Σ"}, {"Upsilon", "Υ"}, {"Phi", "Φ"}, {"Psi", "Ψ"}, {"Omega", "Ω"},
      {"infty", "∞"}, {"times", "×"}, {"cdot", "·"}, {"pm", "±"}, {"mp", "∓"}, {"div", "÷"},
      {"leq", "≤"}, {"le", "≤"}, {"geq", "≥"}, {"ge", "≥"}, {"neq", "≠"}, {"ne", "≠"},
      {"approx", "≈"}, {"sim", "∼"}, {"equiv", "≡"}, {"propto", "∝"}, {"ll", "≪"}, {"gg", "≫"},
      {"rightarrow", "→"}, {"to", "→"}, {"leftarrow", "←"}, {"Rightarrow", "⇒"},
      {"leftrightarrow", "↔"}, {"mapsto", "↦"}, {"uparrow", "↑"}, {"downarrow", "↓"},
      {"partial", "∂"}, {"nabla", "∇"}, {"sum", "∑"}, {"prod", "∏"}, {"int", "∫"},
      {"sqrt", "√"}, {"circ", "∘"}, {"degree", "°"}, {"prime", "′"}, {"ell", "ℓ"},
      {"hbar", "ℏ"}, {"ldots", "…"}, {"dots", "…"}, {"cdots", "⋯"}, {"perp", "⊥"},
      {"parallel", "∥"}, {"in", "∈"}, {"notin", "∉"}, {"subset", "⊂"}, {"cup", "∪"},
      {"cap", "∩"}, {"forall", "∀"}, {"exists", "∃"}, {"langle", "⟨"}, {"rangle", "⟩"},
      {"lVert", "‖"}, {"rVert", "‖"}, {"Vert", "‖"}, {"vert", "|"}, {"star", "⋆"},
      {"ast", "∗"}, {"bullet", "•"}, {"minus", "−"}, {"quad", "  "}, {"qquad", "    "},
  };
  return table;
}

bool text_command(const std::string& name) {
  return name == "mathrm" || name == "text" || name == "mathit" || name == "mathbf" ||
         name == "operatorname" || name == "mathsf" || name == "textrm";
}

// Sub- and superscripts shrink by this factor per level and move by these
// fractions of the enclosing size (close to TeX's defaults for a sans font).
constexpr double kScriptScale = 0.7;
constexpr double kSuperRise = 0.42;
constexpr double kSubDrop = 0.22;

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  std::vector<TextRun> parse() {
    bool math = false;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\\' && i_ + 1 < s_.size() && s_[i_ + 1] == '$') {
        put("$", 1.0, 0.0);
        i_ += 2;
      } else if (c == '$') {
        math = !math;
        operand_ = false;  // each $...$ starts afresh, as in TeX
        ++i_;
      } else if (math) {
        atom(1.0, 0.0);
      } else {
        put(std::string(1, c), 1.0, 0.0);
        ++i_;
      }
    }
    return runs_;
  }

 private:
  // Appends text at (scale, rise), merging with the last run when they match.
  void put(const std::string& t, double scale, double rise) {
    if (!runs_.empty() && runs_.back().scale == scale && runs_.back().rise == rise) {
      runs_.back().text += t;
    } else {
      runs_.push_back({t, scale, rise});
    }
  }

  // One element of math at (scale, rise): a symbol, a group, a script.
  void atom(double scale, double rise) {
    const char c = s_[i_];
    if (c == '$') return;  // the caller ends math mode
    if (c == ' ' || c == '\t') {
      ++i_;
      return;
    }
    if (c == '{') {
      ++i_;
      const bool outer = operand_;
      operand_ = false;
      group(scale, rise);
      operand_ = outer || operand_;
      return;
    }
    if (c == '}') {  // unbalanced: keep it visible
      put("}", scale, rise);
      ++i_;
      return;
    }
    if (c == '_' || c == '^') {
      ++i_;
      const double inner = scale * kScriptScale;
      const double shift = c == '^' ? rise + kSuperRise * scale : rise - kSubDrop * scale;
      const bool outer = operand_;
      operand_ = false;
      if (i_ < s_.size() && s_[i_] != '$') atom(inner, shift);
      operand_ = outer;
      return;
    }
    if (c == '\\') {
      command(scale, rise);
      return;
    }
    // Relations get a space either side, binary + and - only after an
    // operand (a leading minus stays tight), as TeX spaces them; '-' is a
    // true minus sign.
    if (c == '=' || c == '<' || c == '>') {
      put(std::string(" ") + c + " ", scale, rise);
      operand_ = false;
      ++i_;
      return;
    }
    if (c == '+' || c == '-') {
      const std::string sign = c == '+' ? "+" : "−";
      put(operand_ ? " " + sign + " " : sign, scale, rise);
      operand_ = false;
      ++i_;
      return;
    }
    // One UTF-8 character.
    size_t n = 1;
    while (i_ + n < s_.size() && (static_cast<unsigned char>(s_[i_ + n]) & 0xC0) == 0x80) ++n;
    put(s_.substr(i_, n), scale, rise);
    operand_ = c != '(' && c != '[' && c != ',';
    i_ += n;
  }

  bool relation(const std::string& name) const {
    return name == "leq" || name == "le" || name == "geq" || name == "ge" || name == "neq" || name == "ne" ||
           name == "approx" || name == "sim" || name == "equiv" || name == "propto" || name == "ll" ||
           name == "gg" || name == "rightarrow" || name == "to" || name == "leftarrow" ||
           name == "Rightarrow" || name == "leftrightarrow" || name == "mapsto" || name == "in" ||
           name == "notin" || name == "subset";
  }
  bool binary(const std::string& name) const {
    return name == "times" || name == "cdot" || name == "pm" || name == "mp" || name == "div" ||
           name == "cup" || name == "cap" || name == "circ";
  }

  void group(double scale, double rise) {
    while (i_ < s_.size() && s_[i_] != '}' && s_[i_] != '$') atom(scale, rise);
    if (i_ < s_.size() && s_[i_] == '}') ++i_;
  }

  void command(double scale, double rise) {
    ++i_;  // the backslash
    if (i_ >= s_.size()) {
      put("\\", scale, rise);
      return;
    }
    if (!std::isalpha(static_cast<unsigned char>(s_[i_]))) {
      const char c = s_[i_++];
      if (c == ',' || c == ';' || c == ' ' || c == ':' || c == '!') {
        if (c != '!') put(" ", scale, rise);
      } else {
        put(std::string(1, c), scale, rise);  // \{ \} \_ \^ \% \# \&
      }
      return;
    }
    size_t j = i_;
    while (j < s_.size() && std::isalpha(static_cast<unsigned char>(s_[j]))) ++j;
    const std::string name = s_.substr(i_, j - i_);
    i_ = j;
    if (text_command(name)) {
      // Upright text with its spaces kept.
      if (i_ < s_.size() && s_[i_] == '{') {
        ++i_;
        int depth = 0;
        std::string t;
        while (i_ < s_.size() && !(s_[i_] == '}' && depth == 0) && s_[i_] != '$') {
          if (s_[i_] == '{') ++depth;
          if (s_[i_] == '}') --depth;
          if (s_[i_] != '{' && s_[i_] != '}') t += s_[i_];
          ++i_;
        }
        if (i_ < s_.size() && s_[i_] == '}') ++i_;
        put(t, scale, rise);
      }
      return;
    }
    const auto& table = symbols();
    const auto it = table.find(name);
    const std::string sym = it != table.end() ? std::string(it->second) : "\\" + name;
    if (relation(name) || (binary(name) && operand_)) {
      put(" " + sym + " ", scale, rise);
      operand_ = false;
    } else {
      put(sym, scale, rise);
      operand_ = !binary(name) && name != "quad" && name != "qquad";
    }
  }

  const std::string& s_;
  size_t i_ = 0;
  bool operand_ = false;  // something a binary operator can follow
  std::vector<TextRun> runs_;
};

// Unescaped dollar signs; math needs them in pairs.
int dollars(const std::string& s) {
  int n = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '$') {
      ++i;
      continue;
    }
    if (s[i] == '$') ++n;
  }
  return n;
}

}  // namespace

std::vector<TextRun> mathtext_runs(const std::string& s) {
  const int n = dollars(s);
  if (n == 0 || n % 2 == 1) {
    if (s.find("\\$") == std::string::npos) return {TextRun{s, 1.0, 0.0}};
    // Only the escapes to resolve.
    std::string t;
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '$') continue;
      t += s[i];
    }
    return {TextRun{t, 1.0, 0.0}};
  }
  std::vector<TextRun> runs = Parser(s).parse();
  if (runs.empty()) runs.push_back({"", 1.0, 0.0});
  return runs;
}

}  // namespace detail
}  // namespace render
}  // namespace motionlab
