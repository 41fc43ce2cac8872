#pragma once
// Column names of the coefficient tables (run's and inviscid's results.csv), Missile DATCOM's
// names with the unit of every dimensional column in brackets: the coefficients are
// dimensionless and stand alone; XCP is in reference lengths from the nose; the derivatives are
// per radian, or per degree with --per-degree.
#include <CLI/CLI.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace aerocouple_cli {

/// CN CM CA CY CLN CLL CL CD XCP CNA CMA CYB CLNB CLLB, in that order, with their units.
inline std::vector<std::string> CoefficientColumns(bool per_degree) {
  const std::string d = per_degree ? " [1/deg]" : " [1/rad]";
  return {"CN", "CM",          "CA",      "CY",      "CLN",     "CLL",      "CL",
          "CD", "XCP [l_ref]", "CNA" + d, "CMA" + d, "CYB" + d, "CLNB" + d, "CLLB" + d};
}

/// What a derivative per radian is multiplied by for the table.
inline double DerivativeScale(bool per_degree) {
  return per_degree ? std::numbers::pi / 180.0 : 1.0;
}

inline void AddPerDegreeFlag(CLI::App& cmd, bool& per_degree) {
  cmd.add_flag("--per-degree", per_degree,
               "write the derivatives CNA, CMA, CYB, CLNB, CLLB of results.csv per degree "
               "(columns 'CNA [1/deg]' ...) instead of per radian; results.json keeps them per "
               "radian (derivatives_per_rad)");
}

}  // namespace aerocouple_cli
