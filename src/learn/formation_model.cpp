#include "fs/learn/formation_model.h"

#include <algorithm>

#include "fs/learn/simd_kernels.h"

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
  for (int u = 1; u <= kNumAgents; ++u) {
    const AgentWeights& aw = weights.agents[u - 1];
    Agent& a = m.agents_[u - 1];
    for (const auto& s : aw.inputs) {
      if (s.is_agent()) {
        a.slots.push_back(m.agent_slot(s.agent));
        a.slots.push_back(m.agent_slot(s.agent) + 1);
      } else if (s.feature == "ball") {
        a.slots.push_back(0);
        a.slots.push_back(1);
      } else if (weights.feature_width(s.feature) == 2) {
        a.slots.push_back(extra_slot(s.feature + "_x"));
        a.slots.push_back(extra_slot(s.feature + "_y"));
      } else {
        a.slots.push_back(extra_slot(s.feature));
      }
    }
    const double inv_k = 1.0 / static_cast<double>(aw.nets.size());
    for (const Mlp& mlp : aw.nets) {
      if (mlp.inputs() > kMaxInputs || mlp.hidden() > kMaxHidden)
        return Error{"agent " + std::to_string(u) + ": net " + std::to_string(mlp.inputs()) + "-" +
                     std::to_string(mlp.hidden()) + "-2 exceeds the inference limits (" + std::to_string(kMaxInputs) +
                     " inputs, " + std::to_string(kMaxHidden) + " hidden)"};
      Net n;
      n.n_in = mlp.inputs();
      n.n_hidden = mlp.hidden();
      n.n_pad = (n.n_hidden + 7) / 8 * 8;
      n.w1t.assign(static_cast<size_t>(n.n_in * n.n_pad), 0.0f);
      n.b1.assign(static_cast<size_t>(n.n_pad), 0.0f);
      n.w2.assign(static_cast<size_t>(2 * n.n_pad), 0.0f);
      const bool logistic = mlp.activation() == Activation::kLogistic;
      const double zscale = logistic ? 0.5 : 1.0;  // logistic(z) = 0.5 + 0.5 tanh(z / 2)
      const auto& is = mlp.input_scaling();
      const auto& os = mlp.output_scaling();
      for (int h = 0; h < n.n_hidden; ++h) {
        double b = mlp.b1()[h];
        for (int i = 0; i < n.n_in; ++i) {
          n.w1t[static_cast<size_t>(i * n.n_pad + h)] = static_cast<float>(zscale * mlp.w1()(h, i) * is.gain[i]);
          b += mlp.w1()(h, i) * (-is.min[i] * is.gain[i] - 1.0);
        }
        n.b1[static_cast<size_t>(h)] = static_cast<float>(zscale * b);
      }
      for (int o = 0; o < 2; ++o) {
        double b = mlp.b2()[o];
        for (int h = 0; h < n.n_hidden; ++h) {
          const double w = logistic ? 0.5 * mlp.w2()(o, h) : mlp.w2()(o, h);
          if (logistic) b += 0.5 * mlp.w2()(o, h);
          n.w2[static_cast<size_t>(o * n.n_pad + h)] = static_cast<float>(inv_k * w / os.gain[o]);
        }
        n.b2[o] = static_cast<float>(inv_k * ((b + 1.0) / os.gain[o] + os.min[o]));
      }
      a.nets.push_back(std::move(n));
    }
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

void FormationModel::eval_agent(int unum, double* slots) const {
  const Agent& a = agents_[unum - 1];
  alignas(32) float x[kMaxInputs];
  const int n_in = static_cast<int>(a.slots.size());
  for (int i = 0; i < n_in; ++i) x[i] = static_cast<float>(slots[a.slots[i]]);
  double out0 = 0.0, out1 = 0.0;
  for (const Net& n : a.nets) {
    float out[2] = {0.0f, 0.0f};
    simd::fused_net({n.w1t.data(), n.b1.data(), n.w2.data(), n.b2, n_in, n.n_pad}, x, out);
    out0 += static_cast<double>(out[0]);
    out1 += static_cast<double>(out[1]);
  }
  slots[agent_slot(unum)] = out0;
  slots[agent_slot(unum) + 1] = out1;
}

int FormationModel::run(const FormationFeatures& f, double* slots, int stop_after) const {
  slots[0] = f.ball.x;
  slots[1] = f.ball.y;
  const size_t n_extra = std::min(f.extra.size(), extra_.size());
  for (size_t i = 0; i < extra_.size(); ++i) slots[2 + i] = i < n_extra ? f.extra[i] : 0.0;
  for (int u : order_) {
    eval_agent(u, slots);
    if (u == stop_after) return u;
  }
  return 0;
}

Targets FormationModel::targets(const FormationFeatures& f) const {
  FS_DEMAND(f.extra.size() >= extra_.size());
  double slots[2 + kMaxInputs + 2 * kNumAgents];
  FS_DEMAND(extra_.size() <= static_cast<size_t>(kMaxInputs));
  run(f, slots, 0);
  Targets t;
  for (int u = 1; u <= kNumAgents; ++u) t[u - 1] = {slots[agent_slot(u)], slots[agent_slot(u) + 1]};
  return t;
}

Vector2D FormationModel::target(int unum, const FormationFeatures& f) const {
  FS_DEMAND(unum >= 1 && unum <= kNumAgents);
  FS_DEMAND(f.extra.size() >= extra_.size());
  double slots[2 + kMaxInputs + 2 * kNumAgents];
  run(f, slots, unum);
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
