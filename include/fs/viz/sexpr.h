#pragma once
/// @file
/// A minimal s-expression reader for rcssserver's monitor text lines: atoms, "quoted strings" and nested
/// lists. Atoms are views into the parsed text, which must outlive the tree.

#include <string_view>
#include <vector>

#include "fs/common/result.h"

namespace fs::viz {

/// One node: an atom (`is_list == false`, text in `atom`, quotes stripped) or a list of children.
struct SExpr {
  bool is_list = false;
  bool quoted = false;       ///< atom came from a "quoted string"
  std::string_view atom;
  std::vector<SExpr> items;
  long offset = 0;           ///< byte offset of the node in the parsed text

  /// The first item's atom if this is a list starting with an atom, else "".
  std::string_view head() const {
    return is_list && !items.empty() && !items[0].is_list ? items[0].atom : std::string_view{};
  }
};

/// Parses exactly one s-expression (surrounding white space allowed). Errors name the byte offset:
/// unbalanced parentheses, unterminated strings, trailing text.
Result<SExpr> parse_sexpr(std::string_view text);

}  // namespace fs::viz
