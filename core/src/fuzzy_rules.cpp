// Rule text of the fuzzy engine: tokenizer, recursive-descent parser to a
// postfix program, and the canonical (fuzzylite-grammar) printer.
//
// Grammar (one rule per line):
//   rule       := "if" or_expr "then" consequent { "and" consequent } [ "with" number ]
//   or_expr    := and_expr { "or" and_expr }
//   and_expr   := unary { "and" unary }
//   unary      := "not" unary | "(" or_expr ")" | input "is" [ "not" ] term
//   consequent := output "is" term
#include <cctype>
#include <cstdlib>
#include <memory>

#include "fuzzy_internal.hpp"

namespace motionlab {

using namespace fuzzy_detail;

namespace fuzzy_detail {

const char* hedge_name(FuzzyHedge h) {
  switch (h) {
    case FuzzyHedge::not_: return "not";
    case FuzzyHedge::very: return "very";
    case FuzzyHedge::somewhat: return "somewhat";
    case FuzzyHedge::extremely: return "extremely";
    case FuzzyHedge::seldom: return "seldom";
    case FuzzyHedge::any: return "any";
  }
  return "?";
}

bool hedge_from_word(const std::string& w, FuzzyHedge& h) {
  for (FuzzyHedge x : {FuzzyHedge::not_, FuzzyHedge::very, FuzzyHedge::somewhat, FuzzyHedge::extremely,
                       FuzzyHedge::seldom, FuzzyHedge::any})
    if (w == hedge_name(x)) {
      h = x;
      return true;
    }
  return false;
}

}  // namespace fuzzy_detail

namespace {

struct Token {
  enum Kind { word, number, lparen, rparen, end } kind;
  std::string text;
  double value = 0.0;
};

std::string describe(const Token& t) { return t.kind == Token::end ? "end of line" : "'" + t.text + "'"; }

std::vector<Token> tokenize(const std::string& s) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char ch = static_cast<unsigned char>(s[i]);
    if (std::isspace(ch)) {
      ++i;
    } else if (ch == '(' || ch == ')') {
      out.push_back({ch == '(' ? Token::lparen : Token::rparen, std::string(1, s[i])});
      ++i;
    } else if (std::isalpha(ch) || ch == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      out.push_back({Token::word, s.substr(i, j - i)});
      i = j;
    } else if (std::isdigit(ch) || ch == '.' || ch == '-' || ch == '+') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' || s[j] == '-' ||
                              s[j] == '+'))
        ++j;
      Token t{Token::number, s.substr(i, j - i)};
      char* endp = nullptr;
      t.value = std::strtod(t.text.c_str(), &endp);
      if (endp == t.text.c_str() || *endp != '\0') throw RuleError("bad token '" + t.text + "'");
      out.push_back(t);
      i = j;
    } else {
      size_t j = i + 1;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      throw RuleError("bad token '" + s.substr(i, j - i) + "'");
    }
  }
  out.push_back({Token::end, ""});
  return out;
}

struct Parser {
  const FuzzySystem& f;
  std::vector<Token> toks;
  size_t pos = 0;
  FuzzyRule rule;
  int depth = 0;
  static constexpr int kMaxDepth = 64;

  const Token& peek() const { return toks[pos]; }
  bool at_word(const char* w) const { return peek().kind == Token::word && peek().text == w; }
  void expect_word(const char* w, const std::string& where) {
    if (!at_word(w)) throw RuleError("expected '" + std::string(w) + "' " + where + ", got " + describe(peek()));
    ++pos;
  }
  std::string name(const char* what) {
    const Token& t = peek();
    if (t.kind != Token::word || is_keyword(t.text))
      throw RuleError(std::string("expected ") + what + ", got " + describe(t));
    ++pos;
    return t.text;
  }
  int term_of(const FuzzyVariable& v, const std::string& term) const {
    const int k = v.term_index(term);
    if (k < 0) {
      std::string list;
      for (const auto& t : v.terms) list += (list.empty() ? "" : ", ") + t.name;
      throw RuleError("unknown term '" + term + "' of variable '" + v.name + "' (its terms: " +
                      (list.empty() ? std::string("none") : list) + ")");
    }
    return k;
  }
  void emit(FuzzyRule::Op op, int input = -1, int term = -1) { rule.program.push_back({op, input, term}); }

  void or_expr() {
    and_expr();
    while (at_word("or")) {
      ++pos;
      and_expr();
      emit(FuzzyRule::Op::or_);
    }
  }
  void and_expr() {
    unary();
    while (at_word("and")) {
      ++pos;
      unary();
      emit(FuzzyRule::Op::and_);
    }
  }
  void unary() {
    if (at_word("not")) {
      ++pos;
      if (++depth > kMaxDepth) throw RuleError("too deeply nested (more than 64 levels)");
      unary();
      --depth;
      emit(FuzzyRule::Op::not_);
      return;
    }
    if (peek().kind == Token::lparen) {
      ++pos;
      // Bounded recursion: a pathological line must not overflow the stack.
      if (++depth > kMaxDepth) throw RuleError("too deeply nested (more than 64 levels)");
      or_expr();
      --depth;
      if (peek().kind != Token::rparen) throw RuleError("expected ')', got " + describe(peek()));
      ++pos;
      return;
    }
    const std::string var = name("an input variable");
    const int i = f.input_index(var);
    const int o = i < 0 ? f.output_index(var) : -1;  // an output: fuzzylite's chained engines
    if (i < 0 && o < 0) throw RuleError("unknown variable '" + var + "'");
    const FuzzyVariable& v = i >= 0 ? f.inputs()[i] : f.outputs()[o];
    expect_word("is", "after '" + var + "'");
    std::vector<FuzzyHedge> hs = hedges(v);
    if (!hs.empty() && hs.back() == FuzzyHedge::any) {
      emit(FuzzyRule::Op::any, i >= 0 ? i : o, i >= 0 ? 0 : 1);  // "x is [hedges] any": no term
      hs.pop_back();
    } else {
      const int t = term_of(v, name("a term name"));
      if (i >= 0)
        emit(FuzzyRule::Op::degree, i, t);
      else
        emit(FuzzyRule::Op::out_degree, o, t);
    }
    // Nearest the term first.
    for (auto h = hs.rbegin(); h != hs.rend(); ++h) {
      if (*h == FuzzyHedge::not_)
        emit(FuzzyRule::Op::not_);
      else
        emit(FuzzyRule::Op::hedge, static_cast<int>(*h), -1);
    }
  }
  // Hedge words after "is": a word is a hedge when a term (or another hedge)
  // follows it, or when it is "any" and the variable has no term of that name.
  std::vector<FuzzyHedge> hedges(const FuzzyVariable& v) {
    std::vector<FuzzyHedge> hs;
    FuzzyHedge h;
    while (peek().kind == Token::word && hedge_from_word(peek().text, h)) {
      const Token& next = toks[pos + 1];
      const bool word_follows = next.kind == Token::word && !(next.text == "and" || next.text == "or" ||
                                                              next.text == "then" || next.text == "with");
      if (!word_follows && !(h == FuzzyHedge::any && v.term_index("any") < 0)) break;
      hs.push_back(h);
      ++pos;
      if (h == FuzzyHedge::any) break;
    }
    return hs;
  }
  void consequent() {
    const std::string var = name("an output variable");
    const int o = f.output_index(var);
    if (o < 0) {
      if (f.input_index(var) >= 0)
        throw RuleError("'" + var + "' is an input variable; the part after 'then' sets outputs");
      throw RuleError("unknown variable '" + var + "'");
    }
    expect_word("is", "after '" + var + "'");
    std::vector<FuzzyHedge> hs = hedges(f.outputs()[o]);
    if (!hs.empty() && hs.back() == FuzzyHedge::any) throw RuleError("'any' needs a term after 'then'");
    const int t = term_of(f.outputs()[o], name("a term name"));
    rule.consequents.push_back({o, t});
    if (!hs.empty()) {
      rule.consequent_hedges.resize(rule.consequents.size());
      rule.consequent_hedges.back() = hs;
    }
  }
  void parse() {
    if (!at_word("if")) throw RuleError("a rule starts with 'if', got " + describe(peek()));
    ++pos;
    or_expr();
    if (!at_word("then")) {
      if (peek().kind == Token::rparen) throw RuleError("unbalanced ')'");
      throw RuleError("expected 'then' after the condition, got " + describe(peek()));
    }
    ++pos;
    consequent();
    while (at_word("and")) {
      ++pos;
      consequent();
    }
    if (at_word("with")) {
      ++pos;
      if (peek().kind != Token::number) throw RuleError("expected a weight after 'with', got " + describe(peek()));
      const double w = peek().value;
      if (!(w >= 0.0 && w <= 1.0)) throw RuleError("the weight must lie in [0, 1], got " + peek().text);
      rule.weight = w;
      ++pos;
    }
    if (peek().kind != Token::end) throw RuleError("unexpected token " + describe(peek()));
  }
};

// Tree form of a postfix program, for printing.
struct Node {
  FuzzyRule::Op op;
  int input = -1, term = -1;
  std::unique_ptr<Node> a, b;
};

std::string print(const FuzzySystem& f, const Node& n, bool neg, int parent) {
  using Op = FuzzyRule::Op;
  // A hedged proposition: hedges from the outside in, then the leaf.
  auto proposition = [&](const Node& top) -> std::string {
    std::string words = neg ? "not " : "";
    const Node* x = &top;
    while (x->op == Op::hedge || x->op == Op::not_) {
      words += x->op == Op::not_ ? std::string("not ") : std::string(hedge_name(static_cast<FuzzyHedge>(x->input))) + " ";
      x = x->a.get();
    }
    if (x->op == Op::any) {
      const auto& v = x->term == 0 ? f.inputs()[x->input] : f.outputs()[x->input];
      return v.name + " is " + words + "any";
    }
    const auto& v = x->op == Op::degree ? f.inputs()[x->input] : f.outputs()[x->input];
    return v.name + " is " + words + v.terms[x->term].name;
  };
  switch (n.op) {
    case Op::degree:
    case Op::out_degree:
    case Op::hedge: return proposition(n);
    case Op::any: return proposition(n);
    case Op::not_: {
      // "not" over a proposition (possibly hedged) prints as a hedge.
      const Node* x = n.a.get();
      while (x->op == Op::hedge || x->op == Op::not_) x = x->a.get();
      if (x->op == Op::degree || x->op == Op::out_degree || x->op == Op::any) {
        if (n.a->op == Op::degree || n.a->op == Op::out_degree) return print(f, *n.a, !neg, parent);
        return proposition(n);
      }
      return print(f, *n.a, !neg, parent);
    }
    default: {
      // De Morgan: not (a and b) = (not a) or (not b) with min/max/1-x.
      const bool is_and = (n.op == Op::and_) != neg;
      const int eff = is_and ? 1 : 2;
      std::string s = print(f, *n.a, neg, eff) + (is_and ? " and " : " or ") + print(f, *n.b, neg, eff);
      return (parent != 0 && parent != eff) ? "(" + s + ")" : s;
    }
  }
}

}  // namespace

FuzzyRule FuzzySystem::parse_rule(const std::string& line) const {
  Parser p{*this, tokenize(line), 0, FuzzyRule(), 0};
  p.parse();
  p.rule.text = line;
  return p.rule;
}

namespace fuzzy_detail {

std::string canonical_rule(const FuzzySystem& f, const FuzzyRule& r) {
  std::vector<std::unique_ptr<Node>> st;
  for (const auto& ins : r.program) {
    auto n = std::make_unique<Node>();
    n->op = ins.op;
    if (ins.op == FuzzyRule::Op::degree || ins.op == FuzzyRule::Op::out_degree || ins.op == FuzzyRule::Op::any) {
      n->input = ins.input;
      n->term = ins.term;
    } else if (ins.op == FuzzyRule::Op::not_ || ins.op == FuzzyRule::Op::hedge) {
      n->input = ins.input;
      n->a = std::move(st.back());
      st.pop_back();
    } else {
      n->b = std::move(st.back());
      st.pop_back();
      n->a = std::move(st.back());
      st.pop_back();
    }
    st.push_back(std::move(n));
  }
  std::string s = "if " + print(f, *st.back(), false, 0) + " then ";
  for (size_t k = 0; k < r.consequents.size(); ++k) {
    const auto& v = f.outputs()[r.consequents[k].first];
    std::string hs;
    if (k < r.consequent_hedges.size())
      for (FuzzyHedge h : r.consequent_hedges[k]) hs += std::string(hedge_name(h)) + " ";
    s += (k ? " and " : "") + v.name + " is " + hs + v.terms[r.consequents[k].second].name;
  }
  if (r.weight != 1.0) s += " with " + number_text(r.weight);
  return s;
}

}  // namespace fuzzy_detail
}  // namespace motionlab
