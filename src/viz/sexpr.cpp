#include "fs/viz/sexpr.h"

#include <cctype>

namespace fs::viz {
namespace {

constexpr int kMaxDepth = 64;  // show lines nest 4 deep; deeper input is hostile or corrupt

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  Result<SExpr> read_one() {
    skip_space();
    auto node = read_node(0);
    if (!node) return node;
    skip_space();
    if (pos_ != text_.size()) return Error{"trailing text after the closing ')'", static_cast<long>(pos_)};
    return node;
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  Result<SExpr> read_node(int depth) {
    if (pos_ >= text_.size()) return Error{"unexpected end of line", static_cast<long>(pos_)};
    SExpr node;
    node.offset = static_cast<long>(pos_);
    const char c = text_[pos_];
    if (c == '(') {
      if (depth >= kMaxDepth) return Error{"nesting deeper than 64", node.offset};
      node.is_list = true;
      ++pos_;
      for (;;) {
        skip_space();
        if (pos_ >= text_.size()) return Error{"missing ')' (unbalanced parentheses)", node.offset};
        if (text_[pos_] == ')') {
          ++pos_;
          return node;
        }
        auto child = read_node(depth + 1);
        if (!child) return child;
        node.items.push_back(std::move(child).value());
      }
    }
    if (c == ')') return Error{"unexpected ')'", node.offset};
    if (c == '"') {
      const std::size_t start = ++pos_;
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) ++pos_;
        ++pos_;
      }
      if (pos_ >= text_.size()) return Error{"unterminated quoted string", node.offset};
      node.quoted = true;
      node.atom = text_.substr(start, pos_ - start);
      ++pos_;
      return node;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '(' && text_[pos_] != ')' && text_[pos_] != '"' &&
           !std::isspace(static_cast<unsigned char>(text_[pos_])))
      ++pos_;
    node.atom = text_.substr(start, pos_ - start);
    return node;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

Result<SExpr> parse_sexpr(std::string_view text) { return Reader(text).read_one(); }

}  // namespace fs::viz
