#pragma once
// Small valid cases the CLI and reader tests build on (one column, one rigid mass), written once.
#include <string>

namespace fowt::test {

/// One column, one rigid mass, three chains (quasi-static), a small regular wave, 1 s at dt 0.1 s;
/// channels Time, PtfmSurge, PtfmHeave, PtfmPitch, FAIRTEN1.
inline const std::string& moored_column_case() {
  static const std::string text =
      "fowtsim: 1\n"
      "environment:\n"
      "  water_depth: 100\n"
      "  waves:\n"
      "    - {type: regular, height: 1.0, period: 10.0, direction_deg: 0}\n"
      "platform:\n"
      "  masses:\n"
      "    - {name: body, mass: 1.61e6, cog: [0, 0, -12], inertia: [1.3e8, 1.3e8, 2.0e7]}\n"
      "  hull:\n"
      "    strip_length: 1.0\n"
      "    members:\n"
      "      - {name: column, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 10, cd: 0.6, ca: 1.0}\n"
      "mooring:\n"
      "  model: quasi_static\n"
      "  line_types:\n"
      "    - {name: chain, diameter: 0.0766, mass_per_length: 113.35, ea: 7.536e8}\n"
      "  lines:\n"
      "    - {name: line1, type: chain, anchor: [400, 0, -100], fairlead: [5, 0, -14], length: 420}\n"
      "    - {name: line2, type: chain, anchor: [-200, 346.41, -100], fairlead: [-2.5, 4.33, -14], length: 420}\n"
      "    - {name: line3, type: chain, anchor: [-200, -346.41, -100], fairlead: [-2.5, -4.33, -14], length: 420}\n"
      "simulation:\n"
      "  dt: 0.1\n"
      "  t_end: 1\n"
      "outputs:\n"
      "  channels: [Time, PtfmSurge, PtfmHeave, PtfmPitch, FAIRTEN1]\n";
  return text;
}

/// One column on a linear mooring in 150 m of water, its one wave system `wave` (a flow mapping),
/// titled `title`; `tail` ends it (the simulation section, and outputs if any).
inline std::string column_case_with_wave(const std::string& wave, const std::string& title,
                                         const std::string& tail = "simulation: {dt: 0.1, t_end: 1}\n") {
  return "fowtsim: 1\n"
         "title: " + title + "\n"
         "environment:\n"
         "  water_depth: 150\n"
         "  waves:\n"
         "    - " + wave + "\n"
         "platform:\n"
         "  masses:\n"
         "    - {name: body, mass: 1.61e6, cog: [0, 0, -12], inertia: [1.3e8, 1.3e8, 2.0e7]}\n"
         "  hull:\n"
         "    members:\n"
         "      - {name: column, end_a: [0, 0, -20], end_b: [0, 0, 10], diameter: 10, cd: 0.6, ca: 1.0}\n"
         "mooring:\n"
         "  model: linear\n"
         "  stiffness: [[1e5, 0, 0, 0, 0, 0], [0, 1e5, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],\n"
         "              [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 1e7]]\n" + tail;
}

}  // namespace fowt::test
