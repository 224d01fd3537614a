#pragma once
/// @file
/// Reader of HELIOS / fedit formation files (librcsc's formats), giving the samples as a SnapshotTable
/// (columns idx, ball_x, ball_y, p1_x .. p11_y) and the roles (names, types, mirror pairs).
/// Formats, detected from the content:
///  - JSON (current librcsc): {"method", "role": [{number,name,type,side,pair}], "data": [{index, ball:{x,y},
///    "1":{x,y} .. "11":{x,y}}]}
///  - CSV (2021): lines Method, RoleNumber, RoleName, RoleType, SymmetryNumber, ..., SampleData, Size, a header
///    `idx,ballX,ballY,1X,1Y,...`, then one line per sample; "Method,Static" files have one `Position,...` line
///  - text v1: "Formation <Method>" (or "... 1"), one line of 11 "<name> <symmetry>" pairs, one line per sample
///    of 24 numbers (ball then players), optional "End"
///  - text v2: "Formation <Method> 2", Begin Roles / "<unum> <name> <symmetry>" / End Roles,
///    "Begin Samples 2 <n>", per sample "----- i -----", "Ball x y", 11 lines "<unum> x y"; End Samples, End
///  - text v3: as v2 with role lines "<unum> <type> <name> <symmetry> <marker> <setplay-marker>"
///  - text Static: "Formation Static", then 11 lines "<unum> <name> x y" (one sample, ball at the centre)
/// Symmetry numbers: 0 = centre role, -1 = has a mirrored partner listed later, k > 0 = mirror of role k.

#include <array>
#include <string>

#include "fs/common/result.h"
#include "fs/learn/formation_trainer.h"
#include "fs/learn/snapshot_table.h"

namespace fs::learn {

struct HeliosRole {
  int number = 0;
  std::string name;
  std::string type;  ///< G, DF, MF, FW (empty when the format has none)
  std::string side;  ///< L, R, C (derived from the symmetry number when the format has none)
  int pair = 0;      ///< mirrored partner, 0 for a centre role
};

struct HeliosFormation {
  std::string format;  ///< "json", "csv", "v1", "v2", "v3", "static"
  std::string method;  ///< e.g. "DelaunayTriangulation", "Static"
  std::array<HeliosRole, kNumAgents> roles;
  SnapshotTable samples;

  /// Mirror pairs for the trainer (centre roles pair with themselves).
  PairTable pairs() const;
  /// The role side file: {"source","format","method","roles":[{number,name,type,side,pair}]}.
  std::string roles_json(const std::string& source) const;
};

/// Parses a formation file's text; errors name the line.
Result<HeliosFormation> parse_helios(const std::string& text, const std::string& source = "<formation>");
Result<HeliosFormation> load_helios(const std::string& path);
/// Reads the pair table from a roles side file written by `roles_json` (or a HELIOS JSON formation file).
Result<PairTable> load_pairs(const std::string& path);

}  // namespace fs::learn
