#pragma once
/// @file
/// A fast, non-owning S-expression reader for rcssserver messages.
///
/// Grammar (what rcssserver prints and accepts): a datagram is one or more top-level lists, optionally followed
/// by NUL bytes (the wire terminator). Inside a list: nested lists, quoted strings `"..."` (may contain spaces
/// and parentheses, no escapes: a string ends at the next `"`), and atoms (any run of bytes that are not
/// whitespace, `(`, `)`, `"` or NUL). Numbers are atoms; `Value::as_double()` reads every form the server
/// prints (`-0`, `4.60298e-18`, `1e+10`, `.5`, `100.`).
///
/// The reader never allocates per token: `Document` keeps one flat node vector that is reused by the next
/// `parse()`, and every node's text is a `std::string_view` into the caller's buffer, which must outlive the
/// document's use. It never reads past the buffer and stops with an `Error` (byte offset + reason) on malformed
/// input or when nesting exceeds `max_depth`.

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "fs/common/result.h"

namespace fs::rcss::sexp {

enum class Kind : std::uint8_t {
  List,    ///< `( ... )`
  Atom,    ///< bare token, e.g. `see`, `-0.5`, `l`
  String,  ///< quoted token; text() is the content without the quotes
};

/// One node of the flat tree. Children of a list are contiguous in document order through `next`.
struct Node {
  Kind kind = Kind::Atom;
  std::uint32_t offset = 0;      ///< byte offset of the token's text (after the opening quote for strings)
  std::uint32_t length = 0;      ///< text length (for lists: whole `(...)` span including the parentheses)
  std::uint32_t first = 0;       ///< index of the first child (lists with children only)
  std::uint32_t next = 0;        ///< index of the next sibling, 0 = none (node 0 is never a sibling)
  std::uint32_t count = 0;       ///< number of children (lists only)
};

class Document;

/// A cheap handle (document pointer + node index) to one node; valid while the document is not re-parsed.
class Value {
 public:
  Value() = default;
  Value(const Document* doc, std::uint32_t index) : doc_(doc), index_(index) {}

  bool valid() const { return doc_ != nullptr; }
  Kind kind() const;
  bool is_list() const { return valid() && kind() == Kind::List; }
  bool is_atom() const { return valid() && kind() == Kind::Atom; }
  bool is_string() const { return valid() && kind() == Kind::String; }
  /// Atom text, string content (without quotes), or the list's full source text.
  std::string_view text() const;
  /// Byte offset of this node in the parsed input (for error messages).
  long offset() const;
  /// Number of children (0 for atoms and strings).
  std::size_t size() const;
  /// Child `i` (O(i)); an invalid Value when out of range or not a list.
  Value operator[](std::size_t i) const;
  /// The next sibling, or an invalid Value.
  Value next() const;
  /// The first child, or an invalid Value.
  Value first() const;
  /// True for an atom whose text equals `s`.
  bool is(std::string_view s) const { return is_atom() && text() == s; }
  /// The atom as a finite double (all rcssserver forms incl. a leading '+'), nullopt for non-numbers.
  std::optional<double> as_double() const;
  /// The atom as an int (decimal digits with optional sign only), nullopt otherwise.
  std::optional<int> as_int() const;

  /// Forward iteration over a list's children: `for (Value c : list)`.
  class Iterator;
  Iterator begin() const;
  Iterator end() const;

 private:
  friend class Document;
  const Document* doc_ = nullptr;
  std::uint32_t index_ = 0;
};

/// Reader limits.
struct ReaderOptions {
  int max_depth = 64;             ///< deepest list nesting accepted (rcssserver messages use <= 5)
  std::size_t max_nodes = 1u << 20;  ///< node budget per parse (guards against pathological input)
};

/// The reusable arena holding the parse of one datagram. Top-level expressions are the children of a
/// synthetic root (node 0); `roots()` iterates them.
class Document {
 public:
  explicit Document(ReaderOptions options = {}) : options_(options) { nodes_.reserve(256); }

  /// Parses `text` (replacing the previous contents). Trailing NUL bytes and whitespace are accepted; data
  /// after a NUL is an error, as are an empty input, unbalanced parentheses, an unterminated string, a bare
  /// atom at top level and nesting deeper than `max_depth`.
  Status parse(std::string_view text);

  /// The synthetic root whose children are the top-level expressions.
  Value roots() const { return Value(this, 0); }
  /// The first top-level expression (valid after a successful parse).
  Value front() const { return roots().first(); }
  std::size_t node_count() const { return nodes_.size(); }
  std::string_view source() const { return text_; }

 private:
  friend class Value;
  ReaderOptions options_;
  std::string_view text_;
  std::vector<Node> nodes_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack_;  // open lists (node, last child), reused
};

/// Parses a number the way rcssserver's readers do (strtod forms, optional leading '+'); nullopt on any
/// trailing garbage or a non-finite result.
std::optional<double> parse_double(std::string_view s);
/// Parses a decimal integer (optional sign); nullopt on garbage or overflow.
std::optional<int> parse_int(std::string_view s);

class Value::Iterator {
 public:
  explicit Iterator(Value v) : v_(v) {}
  Value operator*() const { return v_; }
  Iterator& operator++() {
    v_ = v_.next();
    return *this;
  }
  bool operator==(const Iterator& o) const { return v_.doc_ == o.v_.doc_ && v_.index_ == o.v_.index_; }

 private:
  Value v_;
};
inline Value::Iterator Value::begin() const { return Iterator(first()); }
inline Value::Iterator Value::end() const { return Iterator(Value()); }

inline Kind Value::kind() const { return doc_->nodes_[index_].kind; }
inline std::string_view Value::text() const {
  const Node& n = doc_->nodes_[index_];
  return doc_->text_.substr(n.offset, n.length);
}
inline long Value::offset() const { return valid() ? static_cast<long>(doc_->nodes_[index_].offset) : -1; }
inline std::size_t Value::size() const { return valid() ? doc_->nodes_[index_].count : 0; }
inline Value Value::first() const {
  if (!valid()) return {};
  const Node& n = doc_->nodes_[index_];
  return n.kind == Kind::List && n.count > 0 ? Value(doc_, n.first) : Value();
}
inline Value Value::next() const {
  if (!valid()) return {};
  const std::uint32_t nx = doc_->nodes_[index_].next;
  return nx != 0 ? Value(doc_, nx) : Value();
}
inline Value Value::operator[](std::size_t i) const {
  Value v = first();
  while (i-- > 0 && v.valid()) v = v.next();
  return v;
}
inline std::optional<double> Value::as_double() const {
  return is_atom() ? parse_double(text()) : std::nullopt;
}
inline std::optional<int> Value::as_int() const { return is_atom() ? parse_int(text()) : std::nullopt; }

}  // namespace fs::rcss::sexp
