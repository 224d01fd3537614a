#include "fs/learn/formation_weights.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "fs/learn/atomic_file.h"

namespace fs::learn {
namespace {

using Json = nlohmann::json;

Json vec_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
Json mat_json(const Eigen::MatrixXd& m) { return std::vector<double>(m.data(), m.data() + m.size()); }

bool all_finite(const std::vector<double>& v) {
  for (double d : v)
    if (!std::isfinite(d)) return false;
  return true;
}

Result<Eigen::VectorXd> read_vec(const Json& j, const char* key, Eigen::Index n, const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_array()) return Error{where + ": '" + key + "' missing"};
  const auto v = j.at(key).get<std::vector<double>>();
  if (static_cast<Eigen::Index>(v.size()) != n)
    return Error{where + ": '" + key + "' has " + std::to_string(v.size()) + " values, expected " + std::to_string(n)};
  if (!all_finite(v)) return Error{where + ": '" + key + "' holds a non-finite value"};
  return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), n));
}

std::uint32_t crc_of(const std::string& s) {
  return static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(s.data()), static_cast<uInt>(s.size())));
}

}  // namespace

int FormationWeights::feature_width(const std::string& name) const {
  if (name == "ball") return 2;
  for (const auto& [n, w] : feature_widths)
    if (n == name) return w;
  return 0;
}

Status FormationWeights::validate() const {
  for (int u = 1; u <= kNumAgents; ++u) {
    const AgentWeights& a = agents[u - 1];
    const std::string who = "agent " + std::to_string(u);
    if (a.unum != u) return Error{who + ": entry holds agent " + std::to_string(a.unum)};
    if (a.nets.empty()) return Error{who + ": no nets"};
    const auto& want = scheme.sources(u);
    bool same = want.size() == a.inputs.size();
    for (size_t i = 0; same && i < want.size(); ++i) same = want[i].to_string() == a.inputs[i].to_string();
    if (!same) return Error{who + ": inputs differ from the scheme's sources"};
    int n_in = 0;
    for (const auto& s : a.inputs) {
      const int w = s.is_agent() ? 2 : feature_width(s.feature);
      if (w == 0) return Error{who + ": input feature '" + s.feature + "' has no recorded width"};
      n_in += w;
    }
    for (const auto& net : a.nets) {
      if (net.inputs() != n_in)
        return Error{who + ": net has " + std::to_string(net.inputs()) + " inputs, its sources need " + std::to_string(n_in)};
      if (net.outputs() != 2) return Error{who + ": net has " + std::to_string(net.outputs()) + " outputs, expected 2"};
      if (net.hidden() < 1) return Error{who + ": net has no hidden units"};
      if (!net.params().allFinite()) return Error{who + ": non-finite weight"};
    }
  }
  return ok_status();
}

std::string FormationWeights::serialize() const {
  Json j;
  j["context"] = context;
  j["scheme"] = Json::parse(scheme.to_json());
  Json widths = Json::object();
  for (const auto& [n, w] : feature_widths) widths[n] = w;
  j["feature_widths"] = widths;
  Json arr = Json::array();
  for (const auto& a : agents) {
    Json ja;
    ja["unum"] = a.unum;
    Json in = Json::array();
    for (const auto& s : a.inputs) {
      if (s.is_agent()) {
        in.push_back(s.agent);
      } else {
        in.push_back(s.feature);
      }
    }
    ja["inputs"] = in;
    Json nets = Json::array();
    for (const auto& n : a.nets) {
      Json jn;
      jn["inputs"] = n.inputs();
      jn["hidden"] = n.hidden();
      jn["outputs"] = n.outputs();
      jn["activation"] = to_string(n.activation());
      jn["in_min"] = vec_json(n.input_scaling().min);
      jn["in_gain"] = vec_json(n.input_scaling().gain);
      jn["out_min"] = vec_json(n.output_scaling().min);
      jn["out_gain"] = vec_json(n.output_scaling().gain);
      jn["w1"] = mat_json(n.w1());
      jn["b1"] = vec_json(n.b1());
      jn["w2"] = mat_json(n.w2());
      jn["b2"] = vec_json(n.b2());
      nets.push_back(jn);
    }
    ja["nets"] = nets;
    arr.push_back(ja);
  }
  j["agents"] = arr;
  Json meta = Json::parse(meta_json.empty() ? "{}" : meta_json, nullptr, false);
  j["meta"] = meta.is_discarded() ? Json::object() : meta;
  const std::string body = j.dump();
  char crc[16];
  std::snprintf(crc, sizeof crc, "%08x", crc_of(body));
  return std::string(kWeightFileMagic) + " " + std::to_string(kWeightFileVersion) + "\n" + body + "\nCRC32 " + crc + "\n";
}

Result<FormationWeights> FormationWeights::parse(const std::string& text, const std::string& source) {
  const size_t nl1 = text.find('\n');
  if (text.empty()) return Error{source + ": empty weight file"};
  const std::string magic_line = text.substr(0, nl1);
  const std::string magic = kWeightFileMagic;
  if (magic_line.rfind(magic + " ", 0) != 0) return Error{source + ":1: not a formation weight file (no '" + magic + "' line)"};
  int version = -1;
  try {
    version = std::stoi(magic_line.substr(magic.size() + 1));
  } catch (...) {
    return Error{source + ":1: bad version in '" + magic_line + "'"};
  }
  if (version != kWeightFileVersion)
    return Error{source + ":1: weight file version " + std::to_string(version) + ", this build reads version " +
                 std::to_string(kWeightFileVersion)};
  if (nl1 == std::string::npos) return Error{source + ": truncated (no body)"};
  const size_t nl2 = text.find('\n', nl1 + 1);
  if (nl2 == std::string::npos) return Error{source + ": truncated (no checksum line)"};
  const std::string body = text.substr(nl1 + 1, nl2 - nl1 - 1);
  std::string crc_line = text.substr(nl2 + 1);
  while (!crc_line.empty() && (crc_line.back() == '\n' || crc_line.back() == '\r')) crc_line.pop_back();
  if (crc_line.rfind("CRC32 ", 0) != 0 || crc_line.size() != 14) return Error{source + ":3: truncated or missing checksum line"};
  char expect[16];
  std::snprintf(expect, sizeof expect, "%08x", crc_of(body));
  if (crc_line.substr(6) != expect)
    return Error{source + ": checksum mismatch (file says " + crc_line.substr(6) + ", content gives " + expect + "): corrupt file"};

  Json j;
  try {
    j = Json::parse(body);
  } catch (const std::exception& e) {
    return Error{source + ":2: bad JSON: " + e.what()};
  }
  FormationWeights w;
  try {
    w.context = j.at("context").get<std::string>();
    auto scheme = Scheme::parse_json(j.at("scheme").dump(), source + " (scheme)");
    if (!scheme) return scheme.error();
    w.scheme = std::move(*scheme);
    for (auto it = j.at("feature_widths").begin(); it != j.at("feature_widths").end(); ++it)
      w.feature_widths.emplace_back(it.key(), it.value().get<int>());
    const Json& arr = j.at("agents");
    if (!arr.is_array() || arr.size() != kNumAgents)
      return Error{source + ": expected 11 agents, found " + std::to_string(arr.is_array() ? arr.size() : 0)};
    for (const Json& ja : arr) {
      const int u = ja.at("unum").get<int>();
      if (u < 1 || u > kNumAgents) return Error{source + ": bad agent number " + std::to_string(u)};
      AgentWeights& a = w.agents[u - 1];
      if (a.unum != 0) return Error{source + ": agent " + std::to_string(u) + " twice"};
      a.unum = u;
      for (const Json& s : ja.at("inputs")) {
        if (s.is_number_integer()) {
          a.inputs.push_back({s.get<int>(), {}});
        } else {
          a.inputs.push_back({0, s.get<std::string>()});
        }
      }
      for (const Json& jn : ja.at("nets")) {
        const std::string where = source + ": agent " + std::to_string(u);
        const int ni = jn.at("inputs").get<int>(), nh = jn.at("hidden").get<int>(), no = jn.at("outputs").get<int>();
        if (ni < 1 || nh < 1 || no < 1 || ni > 4096 || nh > 4096 || no > 64) return Error{where + ": bad layer sizes"};
        auto act = activation_from_string(jn.at("activation").get<std::string>());
        if (!act) return Error{where + ": " + act.error().message};
        Mlp net(ni, nh, no, *act);
        Eigen::VectorXd p(net.num_params());
        auto w1 = read_vec(jn, "w1", nh * ni, where);
        auto b1 = read_vec(jn, "b1", nh, where);
        auto w2 = read_vec(jn, "w2", no * nh, where);
        auto b2 = read_vec(jn, "b2", no, where);
        auto imin = read_vec(jn, "in_min", ni, where);
        auto igain = read_vec(jn, "in_gain", ni, where);
        auto omin = read_vec(jn, "out_min", no, where);
        auto ogain = read_vec(jn, "out_gain", no, where);
        for (const auto* r : {&w1, &b1, &w2, &b2, &imin, &igain, &omin, &ogain})
          if (!*r) return r->error();
        p << *w1, *b1, *w2, *b2;
        net.set_params(p);
        net.input_scaling() = {*imin, *igain};
        net.output_scaling() = {*omin, *ogain};
        if ((igain->array() == 0).any() || (ogain->array() == 0).any()) return Error{where + ": zero scaling gain"};
        a.nets.push_back(std::move(net));
      }
    }
    if (j.contains("meta")) w.meta_json = j.at("meta").dump();
  } catch (const std::exception& e) {
    return Error{source + ": malformed weight file: " + e.what()};
  }
  if (auto st = w.validate(); !st) return Error{source + ": " + st.error().message};
  return w;
}

Status FormationWeights::save(const std::string& path) const {
  if (auto st = validate(); !st) return st;
  return write_file_atomic(path, serialize());
}

Result<FormationWeights> FormationWeights::load(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  return parse(*text, path);
}

}  // namespace fs::learn
