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
  /// The memory that grows with the run or the input: a binary output's rows (an .outb is written
  /// whole at the end, its rows held as float64 until then) and a full-field wind's grid (float32).
  /// The rest (models, the wave kinematics' blocks, a text .out's buffer) does not grow with t_end.
  double memory_bytes = 0.0;
};

/// The estimate for `sys` writing `channels` output channels.
RunEstimate estimate_run(const coupling::SystemDefinition& sys, std::size_t channels);

/// Warnings worth a line before the run: past 1e8 steps, 10 GB of output, 50 000 wave components or
/// a quarter of `physical_memory_bytes` (0: not known) of memory (each with the figure and what to
/// change).
std::vector<std::string> estimate_warnings(const RunEstimate& e, double physical_memory_bytes = 0.0);

/// Why the run cannot fit the machine's memory ("" if it can): its memory_bytes past
/// `physical_memory_bytes` (0: not known, never refused).
std::string memory_refusal(const RunEstimate& e, double physical_memory_bytes);

/// This machine's physical memory in bytes (0 if not known).
double physical_memory_bytes();

/// "1.2 GB" / "340 MB" / "12 kB".
std::string byte_text(double bytes);

}  // namespace fowt::analysis
