// libFuzzer target: couple::LoadCaseFromString on arbitrary bytes. A case file is often someone
// else's, so every bad input must come back as one of the documented exceptions (couple::CaseError,
// or aero::InvalidArgument from the geometry checks); a crash, a sanitizer report, any other
// exception or a non-finite number in a case that loaded is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "aero/error.hpp"
#include "couple/case.hpp"
#include "couple/error.hpp"

namespace {

void RequireFinite(double v, const char* field) {
  if (!std::isfinite(v)) {
    std::fprintf(stderr, "loaded case has %s = %g\n", field, v);
    std::abort();
  }
}

void RequireFinite(const std::vector<double>& vs, const char* field) {
  for (double v : vs) RequireFinite(v, field);
}

// Validate() bounds each field, but a NaN fails every comparison, so a range check written the
// wrong way round lets it through; that is what this looks for.
void CheckLoaded(const couple::Case& c) {
  const couple::FlowConditions& f = c.flow;
  RequireFinite(f.mach, "flow.mach");
  RequireFinite(f.alpha_rad, "flow.alpha");
  RequireFinite(f.beta_rad, "flow.beta");
  RequireFinite(f.altitude, "flow.altitude");
  RequireFinite(f.reynolds_per_length, "flow.reynolds_per_length");
  RequireFinite(f.temperature, "flow.temperature");
  RequireFinite(f.wall_temperature, "flow.wall_temperature");
  RequireFinite(f.transition.x, "flow.transition.x");
  RequireFinite(c.coupling.tolerance, "coupling.tolerance");
  RequireFinite(c.coupling.relaxation, "coupling.relaxation");
  RequireFinite(c.transonic.lower, "transonic.lower");
  RequireFinite(c.transonic.upper, "transonic.upper");
  const aero::Configuration& g = c.configuration;
  RequireFinite(g.body.diameter, "body.diameter");
  RequireFinite(g.body.length, "body.length");
  RequireFinite(g.body.nose.length, "body.nose.length");
  for (const aero::SectionSpec& s : g.body.sections) {
    RequireFinite(s.length, "body.sections.length");
    RequireFinite(s.end_diameter, "body.sections.end_diameter");
    for (const auto& p : s.stations) RequireFinite({p.x(), p.y()}, "body.stations");
  }
  for (const aero::FinSetSpec& fin : g.fins) {
    RequireFinite(fin.root_chord, "fins.root_chord");
    RequireFinite(fin.tip_chord, "fins.tip_chord");
    RequireFinite(fin.span, "fins.span");
    RequireFinite(fin.leading_edge_x, "fins.leading_edge_x");
    RequireFinite(fin.sweep_le, "fins.sweep_le");
  }
  RequireFinite(g.reference.area, "reference.area");
  RequireFinite(g.reference.length, "reference.length");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const couple::Case c = couple::LoadCaseFromString(text, "fuzz.yaml");
    CheckLoaded(c);
    (void)c.Summary();
    (void)couple::CheckedOutputDir(c);
  } catch (const couple::CaseError&) {
  } catch (const couple::InvalidArgument&) {
  } catch (const aero::InvalidArgument&) {
  }
  return 0;
}
