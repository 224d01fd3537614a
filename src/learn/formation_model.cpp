#include "fs/learn/formation_model.h"

#include <algorithm>

#include "fs/learn/simd_infer.h"

namespace fs::learn {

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
  // Input slots of each agent's net.
  std::array<std::vector<int>, kNumAgents> agent_ins;
  for (int u = 1; u <= kNumAgents; ++u) {
    std::vector<int>& ins = agent_ins[u - 1];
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
  }
  // Plan order: by depth in the DAG (0: reads features only; d: its deepest source has depth d - 1), so leaders
  // still come before their followers; within a depth, agents with the same inputs next to each other (in
  // learning order otherwise), so that they share a group: modular = {1, 4, 7, 10}, {5, 3, 2}, {6, 8}, {9, 11}.
  std::array<int, kNumAgents> depth{};
  for (const int u : m.order_)
    for (const auto& s : weights.agents[u - 1].inputs)
      if (s.is_agent()) depth[u - 1] = std::max(depth[u - 1], depth[s.agent - 1] + 1);
  std::vector<int> plan_order;
  for (int d = 0; d <= kNumAgents; ++d)
    for (const int u : m.order_) {
      if (depth[u - 1] != d || std::find(plan_order.begin(), plan_order.end(), u) != plan_order.end()) continue;
      for (const int v : m.order_)
        if (depth[v - 1] == d && agent_ins[v - 1] == agent_ins[u - 1]) plan_order.push_back(v);
    }
  constexpr int L = simd::kInferLanes;
  int unit_end = 0;  // units used in the last group
  for (const int u : plan_order) {
    const AgentWeights& aw = weights.agents[u - 1];
    const std::vector<int>& ins = agent_ins[u - 1];
    const int n_in = static_cast<int>(ins.size());
    int units = 0;
    for (const Mlp& mlp : aw.nets) {
      // (validate() checked that the net's inputs match its sources: mlp.inputs() == n_in)
      if (mlp.inputs() > kMaxInputs || mlp.hidden() > kMaxHidden)
        return Error{"agent " + std::to_string(u) + ": net " + std::to_string(mlp.inputs()) + "-" +
                     std::to_string(mlp.hidden()) + "-2 exceeds the inference limits (" + std::to_string(kMaxInputs) +
                     " inputs, " + std::to_string(kMaxHidden) + " hidden)"};
      units += mlp.hidden();
    }
    // Consecutive agents with the same inputs share a group, their units packed without padding; a block holds
    // the end of at most one net, so a net that would begin and end inside one block begins at the next.
    const bool same_inputs = !m.plan_groups_.empty() && m.plan_groups_.back().n_in == n_in &&
                             std::equal(ins.begin(), ins.end(), m.plan_inputs_.begin() + m.plan_groups_.back().in_off);
    if (!same_inputs) {
      simd::InferGroup g{};
      g.n_in = n_in;
      g.in_off = static_cast<int>(m.plan_inputs_.size());
      g.w_off = static_cast<int>(m.plan_weights_.size());
      g.net0 = static_cast<int>(m.plan_.size());
      m.plan_inputs_.insert(m.plan_inputs_.end(), ins.begin(), ins.end());
      m.plan_groups_.push_back(g);
      unit_end = 0;
    } else if (unit_end % L != 0 && units <= L - unit_end % L) {
      unit_end += L - unit_end % L;
    }
    simd::InferGroup& g = m.plan_groups_.back();
    const int unit_first = unit_end;
    unit_end += units;
    g.n_blocks = (unit_end + L - 1) / L;
    ++g.n_nets;
    simd::InferNet net{};
    net.out_slot = m.agent_slot(u);
    net.end_block = (unit_end - 1) / L;
    net.split = (unit_end - 1) % L + 1;
    const int stride = (n_in + 3) * L;
    m.plan_weights_.resize(static_cast<size_t>(g.w_off) + static_cast<size_t>(g.n_blocks) * stride, 0.0f);
    auto w_at = [&](int row, int unit) -> float& {  // row: input i, n_in = b1, n_in + 1 + o = w2_o
      return m.plan_weights_[g.w_off + (unit / L) * stride + row * L + unit % L];
    };
    const double inv_k = 1.0 / static_cast<double>(aw.nets.size());
    double b2[2] = {0.0, 0.0};
    int unit0 = unit_first;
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
    net.b2[0] = static_cast<float>(b2[0]);
    net.b2[1] = static_cast<float>(b2[1]);
    m.plan_.push_back(net);
    m.steps_through_[u - 1] = static_cast<int>(m.plan_.size());
  }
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
  simd::run_plan(plan_groups_.data(), static_cast<int>(plan_groups_.size()), plan_.data(), n_nets,
                 plan_weights_.data(), plan_inputs_.data(), slots);
}

Targets FormationModel::targets(const FormationFeatures& f) const {
  FS_DEMAND(f.extra.size() >= extra_.size());
  float slots[2 + kMaxInputs + 2 * kNumAgents];
  run(f, slots, static_cast<int>(plan_.size()));
  Targets t;
  const float* est = slots + agent_slot(1);
  for (int u = 0; u < kNumAgents; ++u) t[u] = {est[2 * u], est[2 * u + 1]};
  return t;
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
