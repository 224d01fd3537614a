#pragma once
/// @file
/// FormationWeights: everything trained for one context (the scheme, and per agent its inputs and its
/// ensemble of nets), and the versioned weight file that stores it.
///
/// Weight file format (text):
/// ```
/// FSFORMATION-WEIGHTS 1            <- magic and format version
/// <one line of JSON: {"context","scheme" (scheme JSON object),"agents":[{"unum","inputs":[...],
///   "nets":[{"inputs","hidden","outputs","activation","in_min","in_gain","out_min","out_gain",
///            "w1","b1","w2","b2"}]}], "meta":{...}}>
/// CRC32 <8 hex digits>             <- zlib crc32 of the JSON line's bytes (without its newline)
/// ```
/// Doubles are written with round-trip precision. w1 is hidden x inputs and w2 outputs x hidden, both
/// column-major; scaling is mapminmax: scaled = (raw - min) * gain - 1. Written atomically (temp + rename).

#include <array>
#include <string>
#include <vector>

#include "fs/common/result.h"
#include "fs/learn/mlp.h"
#include "fs/learn/scheme.h"

namespace fs::learn {

inline constexpr int kWeightFileVersion = 1;
inline constexpr const char* kWeightFileMagic = "FSFORMATION-WEIGHTS";

struct AgentWeights {
  int unum = 0;
  std::vector<SchemeSource> inputs;  ///< the scheme's sources, in the net's input order
  std::vector<Mlp> nets;             ///< ensemble; the output is the mean of the nets
};

struct FormationWeights {
  std::string context;  ///< context name (e.g. "normal")
  Scheme scheme;
  std::array<AgentWeights, kNumAgents> agents;  ///< index unum-1
  std::string meta_json = "{}";                 ///< free-form training metadata (JSON object text)

  /// Checks the shape: each agent has >= 1 net whose input count matches its sources (ball/agents = 2
  /// inputs; other features as recorded in `feature_widths`), 2 outputs, finite weights.
  Status validate() const;
  /// Number of inputs of feature `name` (1 or 2) as used at training time.
  std::vector<std::pair<std::string, int>> feature_widths;

  std::string serialize() const;
  static Result<FormationWeights> parse(const std::string& text, const std::string& source = "<weights>");
  Status save(const std::string& path) const;
  static Result<FormationWeights> load(const std::string& path);
  int feature_width(const std::string& name) const;
};

}  // namespace fs::learn
