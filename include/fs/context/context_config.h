#pragma once
/// @file
/// The expert's context model (paper §3): contexts, each paired with a modular scheme and a weight file,
/// and prioritised transitions between them, loaded from JSON (formations/contexts.json). The file format
/// is described in docs/modules/context.md.

#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/context/condition.h"

namespace fs::context {

/// One context: a name and the behaviour (formation) used while it is active.
struct Context {
  std::string name;
  std::string scheme;      ///< modular-scheme file of this context, relative to the formations directory
  std::string weights;     ///< learned weight file, relative to the formations directory
  bool dead_ball = false;  ///< a set-play context: transitions into and out of it are immediate by default
};

/// A transition `from` -> `to` taken when `when` holds (long enough).
struct Transition {
  std::vector<int> from;  ///< context indices; empty = "*" (any context other than `to`)
  int to = 0;
  Condition when;
  int priority = 0;        ///< the highest-priority ready transition wins; ties: earlier in the file
  int min_cycles = 1;      ///< consecutive cycles `when` must hold (resolved: per transition or global)
  bool immediate = false;  ///< switch on the first cycle `when` holds, ignoring min_cycles and dwell
  std::string label;       ///< "transitions[3] (normal -> attack)" for messages

  bool applies_from(int context) const;
};

/// A validated model.
struct ContextConfig {
  std::vector<Context> contexts;
  std::vector<Transition> transitions;
  int initial = 0;           ///< index of the initial context
  int min_cycles = 3;        ///< default consecutive cycles a transition condition must hold
  int min_dwell_cycles = 0;  ///< cycles a context stays active before a non-immediate transition may leave
  std::vector<std::string> warnings;  ///< e.g. unreachable contexts; the model is usable

  /// Index of the context named `name`, or -1.
  int find(const std::string& name) const;
};

/// Parses and validates the JSON text; `source` (the file name) starts every message. Errors name the
/// context or transition and the field: "contexts.json: transitions[3] (normal -> attak): field 'to':
/// unknown context 'attak'".
Result<ContextConfig> parse_context_config(const std::string& text, const std::string& source = "contexts");
/// Reads and parses a file.
Result<ContextConfig> load_context_config(const std::string& path);

}  // namespace fs::context
