// InflowWind -> wind: steady wind with power-law shear (WindType 1), a TurbSim full field
// (WindType 3) (docs/openfast_import.md, "InflowWind").
#include "io/deck_mapping.hpp"

namespace fowt::io::deck {

void map_inflowwind(const DeckFile& ifw, Context& c) {
  auto W = [&](const std::string& l) { c.out.add("wind", l); };
  const long type = ifw.integer("WindType");
  for (const std::string& n : ifw.out_list("OutList")) c.out.add("channels", n + "|" + ifw.name());
  if (ifw.number("PropagationDir") != 0.0) c.refuse(ifw.get("PropagationDir"), "a wind direction other than 0 is not mapped yet");
  if (ifw.number("VFlowAng") != 0.0) c.refuse(ifw.get("VFlowAng"), "an upflow angle other than 0 is not mapped yet");
  if (type == 1) {
    W("  type: steady" + src(ifw.get("WindType")));
    W("  speed_mps: " + num(ifw.number("HWindSpeed")) + src(ifw.get("HWindSpeed")));
    W("  reference_height_m: " + num(ifw.number("RefHt")) + src(ifw.get("RefHt")));
    W("  shear_exponent: " + num(ifw.number("PLExp")) + src(ifw.get("PLExp")));
  } else if (type == 3) {
    const std::filesystem::path p = c.data_file(ifw, "FileName_BTS");
    W("  type: turbsim" + src(ifw.get("WindType")));
    W("  file: " + c.rel(p) + src(ifw.get("FileName_BTS")));
  } else if (type >= 0 && type <= 8) {
    c.refuse(ifw.get("WindType"), "only steady (1) and TurbSim full-field (3) winds are supported");
  } else {
    ifw.fail(ifw.get("WindType").line, "WindType", "expected 0 to 8, got " + std::to_string(type));
  }
}

}  // namespace fowt::io::deck
