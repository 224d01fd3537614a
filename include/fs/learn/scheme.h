#pragma once
/// @file
/// Scheme: the modular scheme of one context (paper §4.2) as a dependency graph. Nodes are feature nodes
/// (`"ball"`, or any data column name: a name `foo` means the columns `foo_x,foo_y` when both exist, else the
/// single column `foo`) and agent nodes 1..11. Each agent has an ordered list of sources it learns from:
/// a JSON number is an agent node (its *estimated* position is used, the DAG edge of the paper), a JSON string
/// is a feature node read from the data (e.g. `"ball"`, or `"p4"` = agent 4's observed position).
///
/// JSON file (one per context):
/// ```
/// { "name": "modular", "context": "normal", "leaders": [4, 7, 10],
///   "agents": [ {"agent": 1, "from": ["ball"]}, {"agent": 5, "from": ["ball", 4]}, ... ] }
/// ```
/// Every agent 1..11 must appear exactly once with at least one source. The learning order is computed with
/// Boost.Graph (depth_first_search on the learns-from graph, visiting agents in file order): an agent comes
/// after all the agents it learns from, otherwise file order is kept. A cycle, an unknown node or an agent
/// without inputs is an error naming it.

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

/// One source of an agent: an agent number (estimated position) or a feature name (data columns).
struct SchemeSource {
  int agent = 0;        ///< 1..11 for an agent node, 0 for a feature
  std::string feature;  ///< feature name when agent == 0
  bool is_agent() const { return agent != 0; }
  std::string to_string() const { return is_agent() ? std::to_string(agent) : feature; }
};

struct SchemeAgent {
  int unum = 0;
  std::vector<SchemeSource> from;
};

class Scheme {
 public:
  /// Parses and validates scheme JSON text.
  static Result<Scheme> parse_json(const std::string& text, const std::string& source = "<scheme>");
  /// Loads a scheme file, or a built-in scheme by name (ball, ball_teammates, modular, modular_direct).
  static Result<Scheme> load(const std::string& file_or_name);
  /// A built-in scheme.
  static Result<Scheme> builtin(const std::string& name);
  /// Names of the built-in schemes.
  static std::vector<std::string> builtin_names();
  /// Built from agents (validated as parse_json does).
  static Result<Scheme> from_agents(std::string name, std::vector<SchemeAgent> agents, std::vector<int> leaders = {});

  /// The scheme as JSON text (round-trips through parse_json).
  std::string to_json() const;

  const std::string& name() const { return name_; }
  const std::string& context() const { return context_; }
  void set_context(std::string c) { context_ = std::move(c); }
  const std::vector<int>& leaders() const { return leaders_; }
  /// Agent entries in file order.
  const std::vector<SchemeAgent>& agents() const { return agents_; }
  /// Sources of agent `unum`.
  const std::vector<SchemeSource>& sources(int unum) const;
  /// Learning order (agent numbers).
  const std::vector<int>& order() const { return order_; }
  /// Topological level of each agent (index unum-1): 0 = learns from features only.
  const std::array<int, kNumAgents>& levels() const { return levels_; }
  /// Every feature name used.
  std::vector<std::string> feature_names() const;

  /// Columns of `table` feeding a feature (1 or 2 column indices), or an error naming the feature.
  static Result<std::vector<int>> feature_columns(const SnapshotTable& table, const std::string& feature);
  /// Checks that every feature exists in `table` (error names the first unknown one).
  Status check_columns(const SnapshotTable& table) const;

 private:
  Status finish();  // validation + order

  std::string name_;
  std::string context_;
  std::vector<int> leaders_;
  std::vector<SchemeAgent> agents_;
  std::vector<int> order_;
  std::array<int, kNumAgents> levels_{};
  std::array<int, kNumAgents> index_{};  // unum-1 -> position in agents_
};

}  // namespace fs::learn
