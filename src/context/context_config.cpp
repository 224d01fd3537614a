#include "fs/context/context_config.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "condition_json.h"

namespace fs::context {

bool Transition::applies_from(int context) const {
  if (from.empty()) return context != to;
  return std::find(from.begin(), from.end(), context) != from.end();
}

int ContextConfig::find(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(contexts.size()); ++i)
    if (contexts[i].name == name) return i;
  return -1;
}

namespace {

using nlohmann::json;

Status check_fields(const json& j, std::initializer_list<const char*> allowed, const std::string& where) {
  for (const auto& [key, value] : j.items()) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) return Error{where + ": unknown field '" + key + "'"};
  }
  return ok_status();
}

Result<int> positive_int(const json& j, const char* field, const std::string& where) {
  if (!j[field].is_number_integer() || j[field].get<long long>() < 0 || j[field].get<long long>() > 1000000)
    return Error{where + ": field '" + field + "' must be an integer in [0, 1000000]"};
  return static_cast<int>(j[field].get<long long>());
}

std::string from_text(const json& t) {
  if (!t.contains("from")) return "?";
  if (t["from"].is_string()) return t["from"].get<std::string>();
  if (t["from"].is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < t["from"].size(); ++i)
      s += (i ? "," : "") + (t["from"][i].is_string() ? t["from"][i].get<std::string>() : std::string("?"));
    return s + "]";
  }
  return "?";
}

Status parse_contexts(const json& j, const std::string& src, ContextConfig& cfg) {
  if (!j.contains("contexts") || !j["contexts"].is_array() || j["contexts"].empty())
    return Error{src + ": field 'contexts' must be a non-empty array"};
  const json& list = j["contexts"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& c = list[i];
    std::string where = src + ": contexts[" + std::to_string(i) + "]";
    if (!c.is_object()) return Error{where + ": must be an object"};
    if (!c.contains("name") || !c["name"].is_string() || c["name"].get<std::string>().empty())
      return Error{where + ": field 'name' must be a non-empty string"};
    Context ctx;
    ctx.name = c["name"].get<std::string>();
    where += " (" + ctx.name + ")";
    if (auto s = check_fields(c, {"name", "scheme", "weights", "dead_ball", "comment"}, where); !s.ok())
      return s;
    if (cfg.find(ctx.name) >= 0) return Error{where + ": duplicate context name '" + ctx.name + "'"};
    for (const char* field : {"scheme", "weights"})
      if (!c.contains(field) || !c[field].is_string() || c[field].get<std::string>().empty())
        return Error{where + ": field '" + field + "' must be a non-empty string (a file name)"};
    ctx.scheme = c["scheme"].get<std::string>();
    ctx.weights = c["weights"].get<std::string>();
    if (c.contains("dead_ball")) {
      if (!c["dead_ball"].is_boolean()) return Error{where + ": field 'dead_ball' must be true or false"};
      ctx.dead_ball = c["dead_ball"].get<bool>();
    }
    cfg.contexts.push_back(std::move(ctx));
  }
  return ok_status();
}

Status parse_transitions(const json& j, const std::string& src, ContextConfig& cfg) {
  if (!j.contains("transitions")) return ok_status();
  if (!j["transitions"].is_array()) return Error{src + ": field 'transitions' must be an array"};
  const json& list = j["transitions"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& t = list[i];
    std::string where = src + ": transitions[" + std::to_string(i) + "]";
    if (!t.is_object()) return Error{where + ": must be an object"};
    const std::string to_name = t.contains("to") && t["to"].is_string() ? t["to"].get<std::string>() : "?";
    Transition tr;
    tr.label = "transitions[" + std::to_string(i) + "] (" + from_text(t) + " -> " + to_name + ")";
    where = src + ": " + tr.label;
    if (auto s =
            check_fields(t, {"from", "to", "when", "priority", "min_cycles", "immediate", "comment"}, where);
        !s.ok())
      return s;

    if (!t.contains("to") || !t["to"].is_string())
      return Error{where + ": field 'to' must be a context name"};
    tr.to = cfg.find(to_name);
    if (tr.to < 0) return Error{where + ": field 'to': unknown context '" + to_name + "'"};

    if (!t.contains("from"))
      return Error{where + ": field 'from' is missing (a context name, a list, or \"*\")"};
    std::vector<std::string> names;
    if (t["from"].is_string()) {
      if (t["from"].get<std::string>() != "*") names.push_back(t["from"].get<std::string>());
    } else if (t["from"].is_array() && !t["from"].empty()) {
      for (const auto& n : t["from"]) {
        if (!n.is_string()) return Error{where + ": field 'from' must hold context names"};
        names.push_back(n.get<std::string>());
      }
    } else {
      return Error{where + ": field 'from' must be a context name, a non-empty list of names, or \"*\""};
    }
    for (const auto& n : names) {
      const int idx = cfg.find(n);
      if (idx < 0) return Error{where + ": field 'from': unknown context '" + n + "'"};
      tr.from.push_back(idx);
    }

    if (!t.contains("when")) return Error{where + ": field 'when' (the condition) is missing"};
    auto cond = detail::parse_condition(t["when"], where + ": when");
    if (!cond.ok()) return cond.error();
    tr.when = std::move(*cond);

    if (t.contains("priority")) {
      if (!t["priority"].is_number_integer()) return Error{where + ": field 'priority' must be an integer"};
      tr.priority = t["priority"].get<int>();
    }
    tr.min_cycles = cfg.min_cycles;
    if (t.contains("min_cycles")) {
      auto m = positive_int(t, "min_cycles", where);
      if (!m.ok()) return m.error();
      if (*m < 1) return Error{where + ": field 'min_cycles' must be >= 1"};
      tr.min_cycles = *m;
    }
    // Set plays switch at once: into a dead-ball context, or out of dead-ball contexts only.
    bool all_from_dead = !tr.from.empty();
    for (int f : tr.from) all_from_dead = all_from_dead && cfg.contexts[f].dead_ball;
    tr.immediate = cfg.contexts[tr.to].dead_ball || all_from_dead;
    if (t.contains("immediate")) {
      if (!t["immediate"].is_boolean()) return Error{where + ": field 'immediate' must be true or false"};
      tr.immediate = t["immediate"].get<bool>();
    }
    if (tr.from.size() == 1 && tr.from[0] == tr.to)
      cfg.warnings.push_back(where + ": goes from '" + to_name + "' to itself and never fires");
    cfg.transitions.push_back(std::move(tr));
  }
  return ok_status();
}

void warn_unreachable(const std::string& src, ContextConfig& cfg) {
  std::vector<char> reached(cfg.contexts.size(), 0);
  reached[cfg.initial] = 1;
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& t : cfg.transitions) {
      if (reached[t.to]) continue;
      bool from_reached = false;
      for (int c = 0; c < static_cast<int>(cfg.contexts.size()) && !from_reached; ++c)
        from_reached = reached[c] && t.applies_from(c);
      if (from_reached) reached[t.to] = grew = 1;
    }
  }
  for (std::size_t c = 0; c < cfg.contexts.size(); ++c)
    if (!reached[c])
      cfg.warnings.push_back(src + ": context '" + cfg.contexts[c].name +
                             "' is unreachable from the initial context '" + cfg.contexts[cfg.initial].name +
                             "'");
}

}  // namespace

Result<ContextConfig> parse_context_config(const std::string& text, const std::string& src) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error{src + ": not valid JSON: " + e.what(), static_cast<long>(e.byte)};
  }
  if (!j.is_object()) return Error{src + ": top level must be a JSON object"};
  if (auto s = check_fields(j,
                            {"format", "version", "initial", "min_cycles", "min_dwell_cycles", "contexts",
                             "transitions", "comment"},
                            src);
      !s.ok())
    return s.error();
  if (!j.contains("format") || j["format"] != "fs-contexts")
    return Error{src + ": field 'format' must be \"fs-contexts\""};
  if (!j.contains("version") || j["version"] != 1) return Error{src + ": field 'version' must be 1"};

  ContextConfig cfg;
  if (j.contains("min_cycles")) {
    auto m = positive_int(j, "min_cycles", src);
    if (!m.ok()) return m.error();
    if (*m < 1) return Error{src + ": field 'min_cycles' must be >= 1"};
    cfg.min_cycles = *m;
  }
  if (j.contains("min_dwell_cycles")) {
    auto m = positive_int(j, "min_dwell_cycles", src);
    if (!m.ok()) return m.error();
    cfg.min_dwell_cycles = *m;
  }
  if (auto s = parse_contexts(j, src, cfg); !s.ok()) return s.error();
  if (!j.contains("initial")) return Error{src + ": no initial context (field 'initial' is missing)"};
  if (!j["initial"].is_string()) return Error{src + ": field 'initial' must be a context name"};
  cfg.initial = cfg.find(j["initial"].get<std::string>());
  if (cfg.initial < 0)
    return Error{src + ": field 'initial': unknown context '" + j["initial"].get<std::string>() + "'"};
  if (auto s = parse_transitions(j, src, cfg); !s.ok()) return s.error();
  warn_unreachable(src, cfg);
  return cfg;
}

Result<ContextConfig> load_context_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open: " + std::strerror(errno)};
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_context_config(ss.str(), path);
}

}  // namespace fs::context
