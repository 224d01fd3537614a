#include "fs/learn/scheme.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/depth_first_search.hpp>
#include <nlohmann/json.hpp>

#include "fs/learn/atomic_file.h"

namespace fs::learn {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
using Edge = boost::graph_traits<Graph>::edge_descriptor;

// Records the DFS finish order (= a learning order: sources finish before their learners) and the first
// back edge (a cycle).
struct OrderVisitor : boost::default_dfs_visitor {
  std::vector<Vertex>* finished;
  std::vector<Vertex>* parent;
  std::vector<Vertex>* cycle;
  void tree_edge(Edge e, const Graph& g) const { (*parent)[boost::target(e, g)] = boost::source(e, g); }
  void back_edge(Edge e, const Graph& g) const {
    if (!cycle->empty()) return;
    const Vertex u = boost::source(e, g), v = boost::target(e, g);
    // v is an ancestor of u on the DFS stack: v -> ... -> u -> v.
    std::vector<Vertex> path{u};
    for (Vertex w = u; w != v && (*parent)[w] != w; w = (*parent)[w]) path.push_back((*parent)[w]);
    std::reverse(path.begin(), path.end());
    *cycle = path;
  }
  void finish_vertex(Vertex u, const Graph&) const { finished->push_back(u); }
};

SchemeAgent agent(int unum, std::vector<SchemeSource> from) { return {unum, std::move(from)}; }
SchemeSource feat(const std::string& f) { return {0, f}; }
SchemeSource ag(int a) { return {a, {}}; }
// Built by append: GCC 12 reports a false -Wrestrict for `"p" + std::to_string(u)` inlined here.
SchemeSource player_feat(int unum) {
  std::string f = "p";
  f += std::to_string(unum);
  return feat(f);
}

}  // namespace

const std::vector<SchemeSource>& Scheme::sources(int unum) const {
  FS_DEMAND(unum >= 1 && unum <= kNumAgents);
  return agents_[index_[unum - 1]].from;
}

std::vector<std::string> Scheme::feature_names() const {
  std::vector<std::string> out;
  for (const auto& a : agents_)
    for (const auto& s : a.from)
      if (!s.is_agent() && std::find(out.begin(), out.end(), s.feature) == out.end()) out.push_back(s.feature);
  return out;
}

Status Scheme::finish() {
  const std::string who = "scheme '" + name_ + "': ";
  std::array<int, kNumAgents> seen{};
  for (size_t k = 0; k < agents_.size(); ++k) {
    const int u = agents_[k].unum;
    if (u < 1 || u > kNumAgents) return Error{who + "unknown agent node " + std::to_string(u) + " (agents are 1..11)"};
    if (seen[u - 1]++) return Error{who + "agent " + std::to_string(u) + " listed twice"};
    index_[u - 1] = static_cast<int>(k);
    if (agents_[k].from.empty()) return Error{who + "agent " + std::to_string(u) + " has no inputs"};
    for (const auto& s : agents_[k].from) {
      if (s.is_agent() && (s.agent < 1 || s.agent > kNumAgents))
        return Error{who + "agent " + std::to_string(u) + " learns from unknown node " + std::to_string(s.agent)};
      if (s.is_agent() && s.agent == u) return Error{who + "cycle: agent " + std::to_string(u) + " learns from itself"};
      if (!s.is_agent() && s.feature.empty()) return Error{who + "agent " + std::to_string(u) + " has an empty feature name"};
    }
  }
  for (int u = 1; u <= kNumAgents; ++u)
    if (!seen[u - 1]) return Error{who + "agent " + std::to_string(u) + " missing (every agent 1..11 needs inputs)"};
  for (int l : leaders_)
    if (l < 1 || l > kNumAgents) return Error{who + "unknown leader node " + std::to_string(l)};

  // Vertex k = agents_[k]; edges learner -> source agent, in file order.
  Graph g(agents_.size());
  for (size_t k = 0; k < agents_.size(); ++k)
    for (const auto& s : agents_[k].from)
      if (s.is_agent()) boost::add_edge(k, static_cast<Vertex>(index_[s.agent - 1]), g);
  std::vector<Vertex> finished, parent(agents_.size()), cycle;
  for (size_t k = 0; k < parent.size(); ++k) parent[k] = k;
  OrderVisitor vis;
  vis.finished = &finished;
  vis.parent = &parent;
  vis.cycle = &cycle;
  boost::depth_first_search(g, boost::visitor(vis));
  if (!cycle.empty()) {
    std::string path;
    for (Vertex v : cycle) path += std::to_string(agents_[v].unum) + " -> ";
    path += std::to_string(agents_[cycle.front()].unum);
    return Error{who + "cycle in the dependency graph: " + path + " (read 'learns from')"};
  }
  order_.clear();
  for (Vertex v : finished) order_.push_back(agents_[v].unum);
  for (int u : order_) {
    int lvl = 0;
    for (const auto& s : sources(u))
      if (s.is_agent()) lvl = std::max(lvl, levels_[s.agent - 1] + 1);
    levels_[u - 1] = lvl;
  }
  return ok_status();
}

Result<Scheme> Scheme::from_agents(std::string name, std::vector<SchemeAgent> agents, std::vector<int> leaders) {
  Scheme s;
  s.name_ = std::move(name);
  s.agents_ = std::move(agents);
  s.leaders_ = std::move(leaders);
  if (auto st = s.finish(); !st) return st.error();
  return s;
}

Result<Scheme> Scheme::parse_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    return Error{source + ": not valid JSON: " + e.what()};
  }
  try {
    if (!j.is_object()) return Error{source + ": top level must be an object"};
    for (auto it = j.begin(); it != j.end(); ++it) {
      static const char* known[] = {"name", "context", "leaders", "agents", "comment"};
      if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return it.key() == k; }) == std::end(known))
        return Error{source + ": unknown key '" + it.key() + "'"};
    }
    Scheme s;
    s.name_ = j.value("name", std::string("unnamed"));
    s.context_ = j.value("context", std::string());
    if (j.contains("leaders")) s.leaders_ = j.at("leaders").get<std::vector<int>>();
    if (!j.contains("agents") || !j.at("agents").is_array()) return Error{source + ": 'agents' array missing"};
    for (const auto& a : j.at("agents")) {
      if (!a.is_object() || !a.contains("agent")) return Error{source + ": each agents[] entry needs \"agent\""};
      SchemeAgent sa;
      if (!a.at("agent").is_number_integer()) return Error{source + ": agent must be an integer 1..11, got " + a.at("agent").dump()};
      sa.unum = a.at("agent").get<int>();
      if (a.contains("from")) {
        if (!a.at("from").is_array()) return Error{source + ": agent " + std::to_string(sa.unum) + ": 'from' must be an array"};
        for (const auto& f : a.at("from")) {
          if (f.is_number_integer()) {
            sa.from.push_back(ag(f.get<int>()));
          } else if (f.is_string()) {
            sa.from.push_back(feat(f.get<std::string>()));
          } else {
            return Error{source + ": agent " + std::to_string(sa.unum) + ": unknown node " + f.dump()};
          }
        }
      }
      s.agents_.push_back(std::move(sa));
    }
    if (auto st = s.finish(); !st) return Error{source + ": " + st.error().message};
    return s;
  } catch (const std::exception& e) {
    return Error{source + ": malformed scheme: " + e.what()};
  }
}

std::string Scheme::to_json() const {
  nlohmann::ordered_json j;
  j["name"] = name_;
  if (!context_.empty()) j["context"] = context_;
  j["leaders"] = leaders_;
  auto arr = nlohmann::ordered_json::array();
  for (const auto& a : agents_) {
    nlohmann::ordered_json e;
    e["agent"] = a.unum;
    auto from = nlohmann::ordered_json::array();
    for (const auto& s : a.from) {
      if (s.is_agent()) {
        from.push_back(s.agent);
      } else {
        from.push_back(s.feature);
      }
    }
    e["from"] = from;
    arr.push_back(e);
  }
  j["agents"] = arr;
  return j.dump(2) + "\n";
}

std::vector<std::string> Scheme::builtin_names() { return {"ball", "ball_teammates", "modular", "modular_direct"}; }

Result<Scheme> Scheme::builtin(const std::string& name) {
  std::vector<SchemeAgent> agents;
  // Paper Fig. 6 (normal context): goalie alone; defenders led by 4, midfielders by 7, attackers by 10; the
  // leaders follow the ball. Listed in the paper's learning order 1-4-5-3-2-7-6-8-10-9-11.
  const std::vector<std::pair<int, int>> modular = {{1, 0}, {4, 0}, {5, 4}, {3, 4}, {2, 4}, {7, 0},
                                                    {6, 7}, {8, 7}, {10, 0}, {9, 10}, {11, 10}};
  if (name == "ball") {
    for (int u = 1; u <= kNumAgents; ++u) agents.push_back(agent(u, {feat("ball")}));
    return from_agents(name, agents);
  }
  if (name == "ball_teammates") {
    for (int u = 1; u <= kNumAgents; ++u) {
      std::vector<SchemeSource> from{feat("ball")};
      for (int v = 1; v <= kNumAgents; ++v)
        if (v != u) from.push_back(player_feat(v));
      agents.push_back(agent(u, from));
    }
    return from_agents(name, agents);
  }
  if (name == "modular") {
    for (auto [u, leader] : modular)
      agents.push_back(leader ? agent(u, {feat("ball"), ag(leader)}) : agent(u, {feat("ball")}));
    return from_agents(name, agents, {4, 7, 10});
  }
  if (name == "modular_direct") {
    // Every feature that reaches an agent in the modular scheme, given directly from the data: followers
    // see the ball and their leader's observed position instead of the leader net's estimate.
    for (auto [u, leader] : modular)
      agents.push_back(leader ? agent(u, {feat("ball"), player_feat(leader)}) : agent(u, {feat("ball")}));
    return from_agents(name, agents, {4, 7, 10});
  }
  return Error{"unknown built-in scheme '" + name + "' (ball, ball_teammates, modular, modular_direct)"};
}

Result<Scheme> Scheme::load(const std::string& file_or_name) {
  const auto names = builtin_names();
  if (std::find(names.begin(), names.end(), file_or_name) != names.end()) return builtin(file_or_name);
  auto text = read_file(file_or_name);
  if (!text) return text.error();
  return parse_json(*text, file_or_name);
}

Result<std::vector<int>> Scheme::feature_columns(const SnapshotTable& table, const std::string& feature) {
  const int cx = table.column(feature + "_x"), cy = table.column(feature + "_y");
  if (cx >= 0 && cy >= 0) return std::vector<int>{cx, cy};
  const int c = table.column(feature);
  if (c >= 0) return std::vector<int>{c};
  return Error{"unknown feature node '" + feature + "': no column '" + feature + "' or '" + feature + "_x'/'" +
               feature + "_y' in the data"};
}

Status Scheme::check_columns(const SnapshotTable& table) const {
  for (const auto& f : feature_names())
    if (auto c = feature_columns(table, f); !c) return Error{"scheme '" + name_ + "': " + c.error().message};
  return ok_status();
}

}  // namespace fs::learn
