#pragma once
/// \file What a run will cost, known before it starts (issue #25 item 6): steps, output rows and
/// bytes, wave components. `fowtsim run` refuses a run whose output cannot fit the free space of
/// its folder and warns about the rest; `fowtsim check` prints the estimate.
#include <cstddef>
#include <string>
#include <vector>

#include "coupling/system_definition.hpp"

namespace fowt::analysis {

struct RunEstimate {
  double steps = 0.0;             ///< t_end / dt
  double rows = 0.0;              ///< output rows (steps / decimation + 1)
  std::size_t channels = 0;
  double output_bytes = 0.0;      ///< the .out (text: 15 characters a value) or .outb
  std::size_t wave_components = 0;  ///< the sea's, every system and direction bin
};

/// The estimate for `sys` writing `channels` output channels.
RunEstimate estimate_run(const coupling::SystemDefinition& sys, std::size_t channels);

/// Warnings worth a line before the run: past 1e8 steps, 10 GB of output or 50 000 wave components
/// (each with the figure and what to change).
std::vector<std::string> estimate_warnings(const RunEstimate& e);

/// "1.2 GB" / "340 MB" / "12 kB".
std::string byte_text(double bytes);

}  // namespace fowt::analysis
