#include "fs/learn/helios_import.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fs/common/vector2d.h"
#include "fs/learn/atomic_file.h"

namespace fs::learn {
namespace {

using fs::Vector2D;

using Json = nlohmann::json;

std::vector<std::string> standard_columns() {
  std::vector<std::string> c{"idx", "ball_x", "ball_y"};
  for (int u = 1; u <= kNumAgents; ++u) {
    c.push_back(agent_column(u, 'x'));
    c.push_back(agent_column(u, 'y'));
  }
  return c;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

bool skip_line(const std::string& l) { return l.empty() || l[0] == '#' || l.rfind("//", 0) == 0; }

// Lines with their 1-based numbers, comments and blank lines removed.
struct Lines {
  std::vector<std::pair<int, std::string>> v;
  size_t pos = 0;
  explicit Lines(const std::string& text) {
    std::istringstream in(text);
    std::string l;
    int n = 0;
    while (std::getline(in, l)) {
      ++n;
      l = trim(l);
      if (!skip_line(l)) v.emplace_back(n, l);
    }
  }
  bool done() const { return pos >= v.size(); }
  const std::string& peek() const { return v[pos].second; }
  int line() const { return done() ? (v.empty() ? 1 : v.back().first + 1) : v[pos].first; }
};

std::string at(const std::string& src, int line) { return src + ":" + std::to_string(line) + ": "; }

bool finite_all(std::initializer_list<double> xs) {
  for (double x : xs)
    if (!std::isfinite(x)) return false;
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(trim(cur));
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

bool to_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

bool to_int(const std::string& s, int& v) {
  double d;
  if (!to_double(s, d) || d != std::floor(d)) return false;
  v = static_cast<int>(d);
  return true;
}

// Fills pairs/sides from symmetry numbers (0 centre, -1 original with a partner, k mirror of k).
Status apply_symmetry(HeliosFormation& f, const std::array<int, kNumAgents>& sym, const std::string& src) {
  for (int u = 1; u <= kNumAgents; ++u) {
    HeliosRole& r = f.roles[u - 1];
    const int s = sym[u - 1];
    if (s == 0) {
      r.pair = 0;
      if (r.side.empty()) r.side = "C";
    } else if (s > 0) {
      if (s > kNumAgents || s == u) return Error{src + ": role " + std::to_string(u) + " has bad symmetry number " + std::to_string(s)};
      r.pair = s;
      f.roles[s - 1].pair = u;
      if (r.side.empty()) r.side = "R";
      if (f.roles[s - 1].side.empty()) f.roles[s - 1].side = "L";
    } else if (s != -1) {
      return Error{src + ": role " + std::to_string(u) + " has bad symmetry number " + std::to_string(s)};
    }
  }
  for (int u = 1; u <= kNumAgents; ++u)
    if (sym[u - 1] == -1 && f.roles[u - 1].pair == 0)
      return Error{src + ": role " + std::to_string(u) + " is marked as having a mirror partner, but none names it"};
  return ok_status();
}

void add_sample(HeliosFormation& f, int idx, double bx, double by, const std::array<Vector2D, kNumAgents>& p, int line) {
  std::vector<double> row{static_cast<double>(idx), bx, by};
  for (const auto& v : p) {
    row.push_back(v.x);
    row.push_back(v.y);
  }
  f.samples.add_row(row, "", line);
}

Result<HeliosFormation> parse_json_format(const std::string& text, const std::string& src) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const std::exception& e) {
    return Error{src + ": bad JSON: " + e.what()};
  }
  HeliosFormation f;
  f.format = "json";
  f.samples = SnapshotTable(standard_columns());
  try {
    f.method = j.value("method", std::string());
    const Json& roles = j.at("role");
    if (!roles.is_array() || roles.size() != kNumAgents) return Error{src + ": 'role' must list 11 roles"};
    for (const Json& r : roles) {
      const int n = r.at("number").get<int>();
      if (n < 1 || n > kNumAgents) return Error{src + ": bad role number " + std::to_string(n)};
      HeliosRole& hr = f.roles[n - 1];
      hr.number = n;
      hr.name = r.value("name", std::string());
      hr.type = r.value("type", std::string());
      hr.side = r.value("side", std::string());
      hr.pair = r.value("pair", 0);
      if (hr.pair < 0 || hr.pair > kNumAgents || hr.pair == n) return Error{src + ": role " + std::to_string(n) + " has bad pair"};
    }
    for (int u = 1; u <= kNumAgents; ++u)
      if (f.roles[u - 1].number != u) return Error{src + ": role " + std::to_string(u) + " missing"};
    int k = 0;
    for (const Json& d : j.at("data")) {
      const std::string where = src + ": data[" + std::to_string(k) + "]";
      const double bx = d.at("ball").at("x").get<double>(), by = d.at("ball").at("y").get<double>();
      std::array<Vector2D, kNumAgents> p;
      for (int u = 1; u <= kNumAgents; ++u) {
        const Json& pj = d.at(std::to_string(u));
        p[u - 1] = {pj.at("x").get<double>(), pj.at("y").get<double>()};
        if (!finite_all({p[u - 1].x, p[u - 1].y})) return Error{where + ": non-finite position"};
      }
      if (!finite_all({bx, by})) return Error{where + ": non-finite ball"};
      add_sample(f, d.value("index", k), bx, by, p, 0);
      ++k;
    }
  } catch (const std::exception& e) {
    return Error{src + ": malformed formation JSON: " + e.what()};
  }
  return f;
}

Result<HeliosFormation> parse_csv_format(const std::string& text, const std::string& src) {
  HeliosFormation f;
  f.format = "csv";
  f.samples = SnapshotTable(standard_columns());
  Lines L(text);
  std::array<int, kNumAgents> sym{};
  int size = -1;
  bool in_data = false, saw_header = false;
  for (; !L.done(); ++L.pos) {
    const int ln = L.line();
    const auto cells = split(L.peek(), ',');
    const std::string& key = cells[0];
    if (!in_data) {
      auto need11 = [&]() -> Status {
        if (cells.size() != kNumAgents + 1) return Error{at(src, ln) + key + " needs 11 values, found " + std::to_string(cells.size() - 1)};
        return ok_status();
      };
      if (key == "Method") {
        f.method = cells.size() > 1 ? cells[1] : "";
      } else if (key == "RoleNumber") {
        if (auto st = need11(); !st) return st.error();
        for (int u = 1; u <= kNumAgents; ++u) {
          int n = 0;
          if (!to_int(cells[u], n) || n != u) return Error{at(src, ln) + "RoleNumber " + std::to_string(u) + " is '" + cells[u] + "'"};
          f.roles[u - 1].number = u;
        }
      } else if (key == "RoleName") {
        if (auto st = need11(); !st) return st.error();
        for (int u = 1; u <= kNumAgents; ++u) f.roles[u - 1].name = cells[u];
      } else if (key == "RoleType") {
        if (auto st = need11(); !st) return st.error();
        for (int u = 1; u <= kNumAgents; ++u) f.roles[u - 1].type = cells[u];
      } else if (key == "SymmetryNumber") {
        if (auto st = need11(); !st) return st.error();
        for (int u = 1; u <= kNumAgents; ++u)
          if (!to_int(cells[u], sym[u - 1])) return Error{at(src, ln) + "bad symmetry number '" + cells[u] + "'"};
      } else if (key == "Position") {  // Static: one sample, ball at the centre spot
        if (cells.size() != 2 * kNumAgents + 1) return Error{at(src, ln) + "Position needs 22 values"};
        std::array<Vector2D, kNumAgents> p;
        for (int u = 0; u < kNumAgents; ++u)
          if (!to_double(cells[1 + 2 * u], p[u].x) || !to_double(cells[2 + 2 * u], p[u].y)) return Error{at(src, ln) + "bad number"};
        add_sample(f, 0, 0.0, 0.0, p, ln);
      } else if (key == "SampleData") {
        in_data = true;
      }
      continue;  // Marker, SetplayMarker and unknown keys are not needed
    }
    if (key == "Size") {
      if (cells.size() < 2 || !to_int(cells[1], size) || size < 0) return Error{at(src, ln) + "bad Size line"};
      continue;
    }
    if (!saw_header) {
      if (key != "idx" || cells.size() != 2 * kNumAgents + 3) return Error{at(src, ln) + "expected the sample header 'idx,ballX,ballY,1X,...'"};
      saw_header = true;
      continue;
    }
    if (cells.size() != 2 * kNumAgents + 3)
      return Error{at(src, ln) + "expected 25 values, found " + std::to_string(cells.size())};
    double v[2 * kNumAgents + 3];
    for (size_t i = 0; i < cells.size(); ++i)
      if (!to_double(cells[i], v[i])) return Error{at(src, ln) + "'" + cells[i] + "' is not a finite number"};
    std::array<Vector2D, kNumAgents> p;
    for (int u = 0; u < kNumAgents; ++u) p[u] = {v[3 + 2 * u], v[4 + 2 * u]};
    add_sample(f, static_cast<int>(v[0]), v[1], v[2], p, ln);
  }
  for (int u = 1; u <= kNumAgents; ++u) f.roles[u - 1].number = u;
  if (f.method == "Static") {
    f.format = "static";
    if (f.samples.rows() != 1) return Error{src + ": Static formation needs one Position line"};
  } else {
    if (!in_data) return Error{src + ": no SampleData section"};
    if (size >= 0 && size != f.samples.rows())
      return Error{src + ": Size says " + std::to_string(size) + " samples, found " + std::to_string(f.samples.rows())};
  }
  if (auto st = apply_symmetry(f, sym, src); !st) return st.error();
  return f;
}

Result<HeliosFormation> parse_text_format(const std::string& text, const std::string& src) {
  HeliosFormation f;
  f.samples = SnapshotTable(standard_columns());
  Lines L(text);
  if (L.done()) return Error{src + ": empty formation file"};
  char method[64] = {0};
  int ver = 0;
  const int n_head = std::sscanf(L.peek().c_str(), "Formation %63s %d", method, &ver);
  if (n_head < 1) return Error{at(src, L.line()) + "expected 'Formation <method> [version]'"};
  f.method = method;
  if (n_head == 1) ver = 1;
  ++L.pos;
  std::array<int, kNumAgents> sym{};
  for (int u = 1; u <= kNumAgents; ++u) f.roles[u - 1].number = u;

  if (f.method == "Static" && n_head == 1) {
    f.format = "static";
    std::array<Vector2D, kNumAgents> p;
    for (int u = 1; u <= kNumAgents; ++u, ++L.pos) {
      if (L.done()) return Error{at(src, L.line()) + "expected 11 role lines '<unum> <name> x y'"};
      int n = 0;
      char name[128];
      double x, y;
      if (std::sscanf(L.peek().c_str(), "%d %127s %lf %lf", &n, name, &x, &y) != 4 || n != u || !finite_all({x, y}))
        return Error{at(src, L.line()) + "expected '" + std::to_string(u) + " <name> x y'"};
      f.roles[u - 1].name = name;
      f.roles[u - 1].side = "C";
      p[u - 1] = {x, y};
    }
    add_sample(f, 0, 0.0, 0.0, p, L.line());
    return f;
  }
  if (ver == 1) {
    f.format = "v1";
    if (L.done()) return Error{at(src, L.line()) + "missing role line"};
    std::istringstream in(L.peek());
    for (int u = 1; u <= kNumAgents; ++u) {
      if (!(in >> f.roles[u - 1].name >> sym[u - 1])) return Error{at(src, L.line()) + "role line needs 11 '<name> <symmetry>' pairs"};
    }
    ++L.pos;
    int idx = 0;
    for (; !L.done() && L.peek() != "End"; ++L.pos, ++idx) {
      std::istringstream ds(L.peek());
      double v[2 * kNumAgents + 2];
      for (double& d : v)
        if (!(ds >> d) || !std::isfinite(d)) return Error{at(src, L.line()) + "sample needs 24 finite numbers"};
      std::string extra;
      if (ds >> extra) return Error{at(src, L.line()) + "sample has more than 24 values"};
      std::array<Vector2D, kNumAgents> p;
      for (int u = 0; u < kNumAgents; ++u) p[u] = {v[2 + 2 * u], v[3 + 2 * u]};
      add_sample(f, idx, v[0], v[1], p, L.line());
    }
  } else if (ver == 2 || ver == 3) {
    f.format = ver == 2 ? "v2" : "v3";
    if (L.done() || L.peek() != "Begin Roles") return Error{at(src, L.line()) + "expected 'Begin Roles'"};
    ++L.pos;
    for (int u = 1; u <= kNumAgents; ++u, ++L.pos) {
      if (L.done()) return Error{at(src, L.line()) + "role " + std::to_string(u) + " missing"};
      int n = 0;
      char name[128], type[8], m1[32], m2[32];
      bool ok;
      if (ver == 2) {
        ok = std::sscanf(L.peek().c_str(), "%d %127s %d", &n, name, &sym[u - 1]) == 3;
      } else {
        ok = std::sscanf(L.peek().c_str(), "%d %7s %127s %d %31s %31s", &n, type, name, &sym[u - 1], m1, m2) == 6;
        if (ok) f.roles[u - 1].type = type;
      }
      if (!ok || n != u) return Error{at(src, L.line()) + "bad role line for role " + std::to_string(u)};
      f.roles[u - 1].name = name;
    }
    if (L.done() || L.peek() != "End Roles") return Error{at(src, L.line()) + "expected 'End Roles'"};
    ++L.pos;
    int dver = 0, n = 0;
    if (L.done() || std::sscanf(L.peek().c_str(), "Begin Samples %d %d", &dver, &n) != 2 || n < 0)
      return Error{at(src, L.line()) + "expected 'Begin Samples 2 <count>'"};
    ++L.pos;
    for (int i = 0; i < n; ++i) {
      int idx = -1;
      if (L.done() || std::sscanf(L.peek().c_str(), "----- %d -----", &idx) != 1 || idx != i)
        return Error{at(src, L.line()) + "expected '----- " + std::to_string(i) + " -----'"};
      const int sample_line = L.line();
      ++L.pos;
      double bx, by;
      if (L.done() || std::sscanf(L.peek().c_str(), "Ball %lf %lf", &bx, &by) != 2 || !finite_all({bx, by}))
        return Error{at(src, L.line()) + "expected 'Ball x y'"};
      ++L.pos;
      std::array<Vector2D, kNumAgents> p;
      for (int u = 1; u <= kNumAgents; ++u, ++L.pos) {
        int k = 0;
        double x, y;
        if (L.done() || std::sscanf(L.peek().c_str(), "%d %lf %lf", &k, &x, &y) != 3 || k != u || !finite_all({x, y}))
          return Error{at(src, L.line()) + "expected '" + std::to_string(u) + " x y'"};
        p[u - 1] = {x, y};
      }
      add_sample(f, i, bx, by, p, sample_line);
    }
    if (L.done() || L.peek() != "End Samples") return Error{at(src, L.line()) + "expected 'End Samples'"};
  } else {
    return Error{at(src, 1) + "unsupported formation version " + std::to_string(ver)};
  }
  if (auto st = apply_symmetry(f, sym, src); !st) return st.error();
  return f;
}

}  // namespace

PairTable HeliosFormation::pairs() const {
  PairTable p{};
  for (int u = 1; u <= kNumAgents; ++u) p[u - 1] = roles[u - 1].pair ? roles[u - 1].pair : u;
  return p;
}

std::string HeliosFormation::roles_json(const std::string& source) const {
  nlohmann::ordered_json j;
  j["source"] = source;
  j["format"] = format;
  j["method"] = method;
  auto arr = nlohmann::ordered_json::array();
  for (const auto& r : roles) {
    nlohmann::ordered_json e;
    e["number"] = r.number;
    e["name"] = r.name;
    e["type"] = r.type;
    e["side"] = r.side;
    e["pair"] = r.pair;
    arr.push_back(e);
  }
  j["roles"] = arr;
  return j.dump(2) + "\n";
}

Result<HeliosFormation> parse_helios(const std::string& text, const std::string& source) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return Error{source + ": empty formation file"};
  Result<HeliosFormation> r = text[first] == '{' ? parse_json_format(text, source)
                              : (text.find("Method,") != std::string::npos || text.find("SampleData") != std::string::npos)
                                  ? parse_csv_format(text, source)
                                  : parse_text_format(text, source);
  if (!r) return r;
  if (r->samples.rows() == 0) return Error{source + ": no samples"};
  for (const auto& role : r->roles)
    if (role.pair && r->roles[role.pair - 1].pair != role.number)
      return Error{source + ": role " + std::to_string(role.number) + " pairs with " + std::to_string(role.pair) + " but not back"};
  return r;
}

Result<HeliosFormation> load_helios(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  return parse_helios(*text, path);
}

Result<PairTable> load_pairs(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  try {
    const Json j = Json::parse(*text);
    const Json& roles = j.contains("roles") ? j.at("roles") : j.at("role");
    PairTable p{};
    for (const Json& r : roles) {
      const int n = r.at("number").get<int>(), q = r.value("pair", 0);
      if (n < 1 || n > kNumAgents || q < 0 || q > kNumAgents) return Error{path + ": bad role/pair numbers"};
      p[n - 1] = q ? q : n;
    }
    for (int u = 1; u <= kNumAgents; ++u)
      if (p[u - 1] == 0 || p[p[u - 1] - 1] != u) return Error{path + ": pair table not symmetric at role " + std::to_string(u)};
    return p;
  } catch (const std::exception& e) {
    return Error{path + ": cannot read pairs: " + e.what()};
  }
}

}  // namespace fs::learn
