#include "fs/learn/formation_model.h"

#include <algorithm>
#include <utility>

#include "fs/learn/simd_infer.h"

namespace fs::learn {

namespace {

// Agent aw's ensemble folded into one float net (input/output scaling, logistic units as tanh, the 1/k mean):
// w_at(row, unit) receives the weights of its units (row: input i, n_in = b1, n_in + 1 + o = w2_o); returns b2.
template <class WeightAt>
std::array<float, 2> fold_agent(const AgentWeights& aw, int n_in, WeightAt&& w_at) {
  const double inv_k = 1.0 / static_cast<double>(aw.nets.size());
  double b2[2] = {0.0, 0.0};
  int unit0 = 0;
  for (const Mlp& mlp : aw.nets) {
    const bool logistic = mlp.activation() == Activation::kLogistic;
    const double zscale = logistic ? 0.5 : 1.0;  // logistic(z) = 0.5 + 0.5 tanh(z / 2)
    const auto& is = mlp.input_scaling();
    const auto& os = mlp.output_scaling();
    for (int h = 0; h < mlp.hidden(); ++h) {
      double b = mlp.b1()[h];
      for (int i = 0; i < n_in; ++i) {
        w_at(i, unit0 + h) = static_cast<float>(zscale * mlp.w1()(h, i) * is.gain[i]);
        b += mlp.w1()(h, i) * (-is.min[i] * is.gain[i] - 1.0);
      }
      w_at(n_in, unit0 + h) = static_cast<float>(zscale * b);
    }
    for (int o = 0; o < 2; ++o) {
      double b = mlp.b2()[o];
      for (int h = 0; h < mlp.hidden(); ++h) {
        const double w = logistic ? 0.5 * mlp.w2()(o, h) : mlp.w2()(o, h);
        if (logistic) b += 0.5 * mlp.w2()(o, h);
        w_at(n_in + 1 + o, unit0 + h) = static_cast<float>(inv_k * w / os.gain[o]);
      }
      b2[o] += inv_k * ((b + 1.0) / os.gain[o] + os.min[o]);
    }
    unit0 += mlp.hidden();
  }
  return {static_cast<float>(b2[0]), static_cast<float>(b2[1])};
}

int units_of(const AgentWeights& aw) {
  int units = 0;
  for (const Mlp& mlp : aw.nets) units += mlp.hidden();
  return units;
}

// The plan of `weights`: agents in plan_order, agent u reading agent_ins[u - 1] and writing out_slot[u - 1]
// (shapes checked by the caller). Consecutive agents with the same inputs share a group, its units packed without
// padding between nets.
simd::InferPlan compile_plan(const FormationWeights& weights, const std::vector<int>& plan_order,
                             const std::array<std::vector<int>, kNumAgents>& agent_ins,
                             const std::array<int, kNumAgents>& out_slot) {
  constexpr int L = simd::kInferLanes;
  simd::InferPlan p;
  for (size_t first = 0; first < plan_order.size();) {
    const int u0 = plan_order[first];
    const std::vector<int>& ins = agent_ins[u0 - 1];
    size_t last = first + 1;
    while (last < plan_order.size() && agent_ins[plan_order[last] - 1] == ins) ++last;
    const int n_in = static_cast<int>(ins.size()), stride = (n_in + 3) * L;
    simd::InferGroup g{};
    g.n_in = n_in;
    g.in_off = static_cast<int>(p.inputs.size());
    g.w_off = static_cast<int>(p.weights.size());
    g.net0 = static_cast<int>(p.nets.size());
    g.n_nets = static_cast<int>(last - first);
    p.inputs.insert(p.inputs.end(), ins.begin(), ins.end());
    // Per net: its first unit's position (unit index in the group's stream).
    std::vector<int> unit_first;
    int unit_end = 0;
    for (size_t k = first; k < last; ++k) {
      const int units = units_of(weights.agents[plan_order[k] - 1]);
      // a block holds the end of at most one net, so a net that would begin and end inside one block begins at
      // the next
      if (unit_end % L != 0 && units <= L - unit_end % L) unit_end += L - unit_end % L;
      unit_first.push_back(unit_end);
      unit_end += units;
      g.n_blocks = (unit_end + L - 1) / L;
    }
    p.weights.resize(static_cast<size_t>(g.w_off) + static_cast<size_t>(g.n_blocks) * stride, 0.0f);
    for (size_t k = first; k < last; ++k) {
      const int u = plan_order[k], n = static_cast<int>(k - first);
      const AgentWeights& aw = weights.agents[u - 1];
      simd::InferNet net{};
      net.out_slot = out_slot[u - 1];
      const int end = unit_first[n] + units_of(aw);
      net.end_block = (end - 1) / L;
      net.split = (end - 1) % L + 1;
      const std::array<float, 2> b2 = fold_agent(aw, n_in, [&](int row, int h) -> float& {
        const int unit = unit_first[n] + h;
        return p.weights[g.w_off + (unit / L) * stride + row * L + unit % L];
      });
      net.b2[0] = b2[0];
      net.b2[1] = b2[1];
      p.nets.push_back(net);
    }
    p.groups.push_back(g);
    first = last;
  }
  return p;
}

}  // namespace

Result<FormationModel> FormationModel::create(const FormationWeights& weights) {
  if (auto st = weights.validate(); !st) return st.error();
  FormationModel m;
  m.weights_ = weights;
  m.context_ = weights.context;
  m.order_ = weights.scheme.order();
  // Extra feature columns in first-use order.
  for (const auto& f : weights.scheme.feature_names()) {
    if (f == "ball") continue;
    const int w = weights.feature_width(f);
    if (w == 2) {
      m.extra_.push_back(f + "_x");
      m.extra_.push_back(f + "_y");
    } else {
      m.extra_.push_back(f);
    }
  }
  auto extra_slot = [&](const std::string& col) {
    return 2 + static_cast<int>(std::find(m.extra_.begin(), m.extra_.end(), col) - m.extra_.begin());
  };
  if (m.extra_.size() > static_cast<size_t>(kMaxInputs))
    return Error{"more than " + std::to_string(kMaxInputs) + " extra feature columns"};
  // Input slots of each agent's net (agent slots: agent_slot, i.e. by plan position; agents in unum order until
  // the plan order is known).
  std::array<std::vector<int>, kNumAgents> agent_ins;
  for (int u = 1; u <= kNumAgents; ++u) m.plan_pos_[u - 1] = u - 1;
  auto input_slots = [&](int u) {
    std::vector<int> ins;
    for (const auto& s : weights.agents[u - 1].inputs) {
      if (s.is_agent()) {
        ins.push_back(m.agent_slot(s.agent));
        ins.push_back(m.agent_slot(s.agent) + 1);
      } else if (s.feature == "ball") {
        ins.push_back(0);
        ins.push_back(1);
      } else if (weights.feature_width(s.feature) == 2) {
        ins.push_back(extra_slot(s.feature + "_x"));
        ins.push_back(extra_slot(s.feature + "_y"));
      } else {
        ins.push_back(extra_slot(s.feature));
      }
    }
    return ins;
  };
  for (int u = 1; u <= kNumAgents; ++u) agent_ins[u - 1] = input_slots(u);
  // Plan order: by depth in the DAG (0: reads features only; d: its deepest source has depth d - 1), so leaders
  // still come before their followers; within a depth, agents with the same inputs next to each other (in
  // learning order otherwise), so that they share a group: modular = {1, 4, 7, 10}, {5, 3, 2}, {6, 8}, {9, 11}.
  std::array<int, kNumAgents> depth{};
  for (const int u : m.order_)
    for (const auto& s : weights.agents[u - 1].inputs)
      if (s.is_agent()) depth[u - 1] = std::max(depth[u - 1], depth[s.agent - 1] + 1);
  auto order_by = [&](const std::array<int, kNumAgents>& level) {
    std::vector<int> order;
    for (int d = 0; d <= kNumAgents; ++d)
      for (const int u : m.order_) {
        if (level[u - 1] != d || std::find(order.begin(), order.end(), u) != order.end()) continue;
        for (const int v : m.order_)
          if (level[v - 1] == d && agent_ins[v - 1] == agent_ins[u - 1]) order.push_back(v);
      }
    return order;
  };
  const std::vector<int> plan_order = order_by(depth);
  for (const int u : plan_order)
    for (const Mlp& mlp : weights.agents[u - 1].nets)
      // (validate() checked that the net's inputs match its sources: mlp.inputs() == agent_ins[u - 1].size())
      if (mlp.inputs() > kMaxInputs || mlp.hidden() > kMaxHidden)
        return Error{"agent " + std::to_string(u) + ": net " + std::to_string(mlp.inputs()) + "-" +
                     std::to_string(mlp.hidden()) + "-2 exceeds the inference limits (" + std::to_string(kMaxInputs) +
                     " inputs, " + std::to_string(kMaxHidden) + " hidden)"};
  // The agents' slots in plan order.
  for (size_t k = 0; k < plan_order.size(); ++k) m.plan_pos_[plan_order[k] - 1] = static_cast<int>(k);
  for (int u = 1; u <= kNumAgents; ++u) agent_ins[u - 1] = input_slots(u);
  std::array<int, kNumAgents> out_slot{};
  for (int u = 1; u <= kNumAgents; ++u) out_slot[u - 1] = m.agent_slot(u);
  m.plan_ = compile_plan(weights, plan_order, agent_ins, out_slot);
  for (size_t k = 0; k < plan_order.size(); ++k) m.steps_through_[plan_order[k] - 1] = static_cast<int>(k) + 1;
  return m;
}

Result<FormationModel> FormationModel::load(const std::string& path) {
  auto w = FormationWeights::load(path);
  if (!w) return w.error();
  auto m = create(*w);
  if (!m) return Error{path + ": " + m.error().message};
  return m;
}

void FormationModel::run(const FormationFeatures& f, float* slots, int n_nets) const {
  slots[0] = static_cast<float>(f.ball.x);
  slots[1] = static_cast<float>(f.ball.y);
  for (size_t i = 0; i < extra_.size(); ++i) slots[2 + i] = static_cast<float>(f.extra[i]);
  simd::run_plan(plan_, n_nets, slots);
}

Targets FormationModel::targets(const FormationFeatures& f) const {
  FS_DEMAND(f.extra.size() >= extra_.size());
  float slots[2 + kMaxInputs + 2 * kNumAgents];
  run(f, slots, static_cast<int>(plan_.nets.size()));
  return targets_from(slots, std::make_index_sequence<kNumAgents>{});
}

// Each target constructed from its slots (a `Targets t;` filled afterwards was zeroed first, by a `rep stos`:
// with it a call of 1-unit nets took ~115 ns, without it ~95).
template <size_t... U>
Targets FormationModel::targets_from(const float* slots, std::index_sequence<U...>) const {
  return Targets{Vector2D{slots[agent_slot(U + 1)], slots[agent_slot(U + 1) + 1]}...};
}

Vector2D FormationModel::target(int unum, const FormationFeatures& f) const {
  FS_DEMAND(unum >= 1 && unum <= kNumAgents);
  FS_DEMAND(f.extra.size() >= extra_.size());
  float slots[2 + kMaxInputs + 2 * kNumAgents];
  run(f, slots, steps_through_[unum - 1]);
  return {slots[agent_slot(unum)], slots[agent_slot(unum) + 1]};
}

Result<FormationSet> FormationSet::load(const std::vector<std::string>& paths) {
  FormationSet s;
  for (const auto& p : paths) {
    auto m = FormationModel::load(p);
    if (!m) return m.error();
    const std::string ctx = m->context();
    if (s.models_.count(ctx)) return Error{p + ": context '" + ctx + "' already loaded from another file"};
    s.models_[ctx] = std::make_shared<const FormationModel>(std::move(*m));
  }
  return s;
}

const FormationModel* FormationSet::find(const std::string& context) const {
  const auto it = models_.find(context);
  return it == models_.end() ? nullptr : it->second.get();
}

std::vector<std::string> FormationSet::contexts() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : models_) out.push_back(k);
  return out;
}

}  // namespace fs::learn
